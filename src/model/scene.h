/* scene.h — the parameter table, the single truth about a scene.
 *
 * A scene file is `key = value` lines ('#' starts a comment).  Every key is
 * a row of the table in scene.c (name, type, default, unit, range, doc, and
 * whether it changes the physics of a packing); an unknown key is an error.
 * Lines `override MU P key = value` change one key for one (mu, p) point;
 * the point's mu and p are checked against the ranges of mu_list / p_list. */
#ifndef JAM_SCENE_H
#define JAM_SCENE_H

#include <stdio.h>

#include "status.h"

#define JAM_MAX_GRID 64

typedef enum { JAM_LAW_HERTZ = 0, JAM_LAW_LINEAR = 1 } jam_normal_law;
typedef enum { JAM_POLY_FLAT = 0, JAM_POLY_GAUSSIAN = 1 } jam_poly_shape;
typedef enum { JAM_MASS_SPHERE = 0, JAM_MASS_DISK = 1 } jam_mass_model;
/* forces: net force, torque, kinetic energy, rs rate (the project's rule);
 * accel: every grain's acceleration (Somfai et al. 2005's rule) */
typedef enum { JAM_STOP_FORCES = 0, JAM_STOP_ACCEL = 1 } jam_stop_rule;

typedef struct {
    /* system */
    int n;                  /* particles                                  */
    int poly_shape;         /* jam_poly_shape                             */
    double poly_width;      /* flat: half-width / <d>; gaussian: sigma/<d> */
    int mass_model;         /* jam_mass_model                             */
    /* contact model */
    int normal_law;         /* jam_normal_law                             */
    double k_n;             /* linear spring stiffness (units E<d>)       */
    double kt_ratio;        /* k_t / k_n                                  */
    int mindlin_rescale;    /* 1: scale F_t by a/a_prev on unloading      */
    double mu;              /* friction (set per point)                   */
    double mu_roll;         /* rolling friction mu_r (0 = off)            */
    double kr_ratio;        /* rolling stiffness k_r / (k R*^2)           */
    double p_target;        /* target pressure p/(E<d>) (set per point)   */
    /* damping */
    double damp_initial;    /* global drag gamma * t_c, first stage       */
    double damp_final;      /* global drag gamma * t_c, last stage        */
    double damp_switch_ke;  /* switch when KE/N < this * p_target         */
    double damp_contact;    /* contact dashpot damping ratio (0 = off)    */
    double damp_settle;     /* global drag gamma * t_c, settling stage    */
    long settle_hold;       /* enter it once p held this many steps (0 = never) */
    double settle_contact;  /* contact dashpot ratio from then on (0 = as before) */
    int drag_off;           /* 1: global drag off once the packing is made, made again */
    /* protocol */
    double omega0;          /* radius controller frequency (1/t0)         */
    double controller_dt;   /* bound on Omega_c dt of the controller       */
    double phi_init;        /* initial packing fraction                   */
    double phi_guess;       /* jammed fraction guess that sets the box    */
    double v_init;          /* initial rms velocity per component         */
    double dt_fraction;     /* dt = fraction * shortest contact period    */
    double skin;            /* Verlet skin (units <d>)                    */
    /* stopping rule */
    double tol_pressure;    /* |p/p_t - 1|                                */
    double tol_force;       /* max |F_i| / F_mean, max |tau_i|/(F_mean R) */
    double tol_ke;          /* KE/N / (F_mean delta_mean)                 */
    double tol_rs;          /* |rs'|/rs * t0                              */
    int stop_rule;          /* jam_stop_rule                              */
    double tol_accel;       /* accel: max |a_i| (translation, R*rotation)  */
    long hold_steps;        /* all must hold this long                    */
    long max_steps;         /* cap                                        */
    long checkpoint_every;  /* steps between checkpoints (0 = never)      */
    /* grid and seeds */
    unsigned long seed;
    int realizations;
    double extrapolate_p_max;   /* analysis: p -> 0 fits use p <= this       */
    int n_mu, n_p;
    double mu_list[JAM_MAX_GRID], p_list[JAM_MAX_GRID];
    char mu_text[JAM_MAX_GRID][32], p_text[JAM_MAX_GRID][32];
    char name[64];
} jam_scene;

/* Defaults for every key (mu_list/p_list empty). */
void jam_scene_defaults(jam_scene *s);
/* Parse a scene file; with point_mu/point_p non-NULL, also apply the
 * override lines of that point.  Names file, line and key on error. */
jam_status jam_scene_load(const char *path, jam_scene *s,
                          const char *point_mu, const char *point_p);
/* A command-line value of a scene quantity, checked as the table checks
 * it: KEY is a numeric key of the table, or "mu" / "p" (one point of a grid:
 * the range of mu_list / p_list), or "realization" (a packing's index: an
 * integer from 0 to the most realizations a scene may have, minus one).  A
 * refusal is JAM_ERR_INPUT with a message naming OPTION and TEXT. */
jam_status jam_scene_parse_arg(const char *option, const char *key, const char *text,
                               double *v);
/* The value of a numeric key (an enum: its index), or of "mu" / "p_target"
 * (the point's): what a contact piece reads (sim_contact.h).  An unknown or
 * non-numeric key is bad input. */
jam_status jam_scene_number(const jam_scene *s, const char *key, double *v);
/* Set one key from text (range-checked). */
jam_status jam_scene_set(jam_scene *s, const char *key, const char *value);
/* Range checks that involve several keys. */
jam_status jam_scene_validate(const jam_scene *s);

/* Write every physics parameter as "key = value" lines: the per-point stamp
 * (same content => same bytes, so Make reruns a point only when it changed). */
void jam_scene_write_physics(FILE *f, const jam_scene *s);
/* Every parameter as text, for a packing's metadata (sim_run.c): "scene"
 * (its name), each key of the table in order, then "mu" and "p_target";
 * put(ctx, key, value) for each, stopping at its first error.  (The scene
 * does not know the packing file: the caller puts them there.) */
typedef jam_status (*jam_scene_put_fn)(void *ctx, const char *key, const char *value);
jam_status jam_scene_each_value(const jam_scene *s, jam_scene_put_fn put, void *ctx);
/* --help text: one line per key with type, default, unit, range and doc. */
void jam_scene_print_help(FILE *f);

/* Seed of one packing: a hash of (scene seed, mu, p, realization). */
unsigned long jam_scene_point_seed(const jam_scene *s, double mu, double p, int r);

#endif
