/* sim_state.h — the simulator's state (struct jam_sim) and the types of
 * its specialised loops: what the kernels (sim_kernels.c) work on, apart
 * from the functions of sim.h that drive them, so that the simulator uses
 * the kernels and the kernels use only this (one way). */
#ifndef JAM_SIM_STATE_H
#define JAM_SIM_STATE_H

#include "neighbor.h"
#include "scene.h"
#include "sim_contact.h"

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

#endif
