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

#include "packing.h"
#include "scene.h"
#include "sim_contact.h"
#include "sim_state.h"
#include "status.h"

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
/* History double k of the piece in slot (the array over the listed pairs,
 * sim_contact.h): NULL when that piece keeps fewer.  The tangential piece's
 * double 0 is F_t (JAM_MINDLIN_COULOMB_FT). */
double *jam_sim_history(const jam_sim *s, jam_contact_slot slot, int k);
/* Recompute the inverse-mass factors after rs changed. */
void jam_sim_update_mass_scale(jam_sim *s);
/* Total kinetic energy (translation + rotation). */
double jam_sim_kinetic(const jam_sim *s);

#endif
