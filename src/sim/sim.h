/* sim.h — the discrete-element simulator: one packing, made by the paper's
 * protocol (inflate radii by a common factor rs driven by the pressure
 * controller, with global drag) or advanced from a given configuration.
 *
 * Units: rho = E = 1 and the initial mean diameter is 1.  The box is fixed;
 * radii are rs * R0.  The box is chosen so that rs ends near 1, hence the
 * simulation time is in units of the final t0 = <d> sqrt(rho/E) to within
 * |rs_final - 1| (recorded).  jam_sim_packing() rescales lengths by 1/rs so
 * that the written packing has <d> = 1 exactly. */
#ifndef JAM_SIM_H
#define JAM_SIM_H

#include "neighbor.h"
#include "packing.h"
#include "scene.h"
#include "sim_contact.h"
#include "status.h"

typedef struct jam_sim jam_sim;
typedef void (*jam_force_fn)(jam_sim *s);
typedef double (*jam_drift_fn)(jam_sim *s, double f, double h, int use_drag);
typedef void (*jam_kick_fn)(jam_sim *s, double f, double h, int use_drag);

struct jam_sim {
    jam_scene sc;
    int n;
    double L;                    /* box edge                                  */
    double *x, *y, *vx, *vy, *w; /* state                                     */
    double *fx, *fy, *tq;        /* contact forces and torques (no drag)      */
    double *r0;                  /* radii at rs = 1 (mean diameter 1)         */
    double *invm0, *invI0;       /* inverse mass and inertia at rs = 1        */
    double r0max, r0min;
    double rs, rs_dot;           /* common radius scale and its rate          */
    double rs_limit;             /* rs at which contacts reach L/2 (checked)  */
    int controller;              /* 1: rs follows the pressure controller     */
    int friction;                /* mu > 0: tangential forces and rotation    */
    jam_sim_contact contact;     /* the contact model's pieces (sim_contact.h) */
    int spin;                    /* its kernels have a spin pass (tangential piece) */
    double dt, time;
    long step;
    /* from the last force evaluation */
    double p_hat;                /* dimensionless pressure p/(E <d>)          */
    double kmax;                 /* stiffest spring                           */
    double p_slope;              /* rs d(p_hat)/d rs (with the controller)    */
    long changes;                /* contacts made or broken since last check  */
    int ncontacts;
    double fn_sum, delta_sum;    /* sums over contacts (mean force, overlap),  */
    int sums_due;                /* ... computed only when this is set        */
    /* damping */
    int stage;                   /* 0: damp_initial, 1: damp_final, 2: damp_settle,
                                  * 3: no drag (drag_off, once the packing is made) */
    long p_hold;                 /* steps the pressure has held (stage 1 only) */
    double t_c;                  /* contact time of the smallest pair at p_t  */
    double dt_cap;               /* step bound from the target-pressure stiffness */
    /* stopping rule */
    long hold;                   /* steps for which every criterion held      */
    int converged;
    double last_ke, last_fres, last_tres, last_fmean;   /* diagnostics        */
    double last_accel;           /* max acceleration (stop_rule accel only)   */
    double m_scale, I_scale;     /* inverse mass factors at the current rs    */
    jam_force_fn forces;         /* specialised force loop, chosen once       */
    jam_drift_fn drift;          /* the step's two passes over the grains,    */
    jam_kick_fn kick;            /* ... at the same vector width              */
    char force_kernel[JAM_CONTACT_NAME_MAX];   /* the contact model's name */
    jam_neighbor_list nl;
    /* internal: cached constants of the force loop */
    double mass_fac;             /* largest omega^2 per unit stiffness at rs = 1 */
    double disp;                 /* bound on any grain's move since the last list build */
    double *pair_r0i, *pair_r0j; /* per listed pair: R0 of i and j, ...        */
    double *pair_rstar0;         /* ... R0i R0j / (R0i + R0j), ...            */
    double *pair_mstar0;         /* ... and 1 / (1/m0_i + 1/m0_j)             */
    int pair_cap;                /* their capacity (renewed when nl.rebuilt)  */
    int simd;                    /* vector width the force loop uses (1, 2, 4, 8) */
};

/* A fresh dilute random state for the scene's (mu, p_target), seeded by seed. */
jam_status jam_sim_init_random(jam_sim *s, const jam_scene *sc, unsigned long seed);
/* Start from a given packing (positions, radii, velocities, box); the
 * controller is off and rs stays 1.  Contact history starts empty. */
jam_status jam_sim_init_from(jam_sim *s, const jam_scene *sc, const jam_packing *pk);
void jam_sim_free(jam_sim *s);

/* Advance up to nsteps steps; stops early when converged (s->converged). */
jam_status jam_sim_advance(jam_sim *s, long nsteps);
/* Enter the settling stage's contact damping (scene settle_contact); called
 * when the stage switches to 2 and when a checkpoint in stage 2 is read. */
jam_status jam_sim_enter_settle(jam_sim *s);
/* Evaluate forces at the current state without moving (for --evaluate). */
jam_status jam_sim_evaluate(jam_sim *s);

/* The packing as it is now, rescaled to <d> = 1 (forces in E<d>^2). */
jam_status jam_sim_packing(const jam_sim *s, jam_packing *pk);
/* Recompute the inverse-mass factors after rs changed. */
void jam_sim_update_mass_scale(jam_sim *s);
/* Total kinetic energy (translation + rotation). */
double jam_sim_kinetic(const jam_sim *s);

#endif
