/* sim_kernels.h — the simulator's specialised loops: one force kernel per
 * built contact model (sim_contact.h) and the integrator's passes over the
 * grains, at every vector width the machine has, chosen once per run. */
#ifndef JAM_SIM_KERNELS_H
#define JAM_SIM_KERNELS_H

#include "sim_state.h"
#include "status.h"

/* The scene's contact model (s->contact, its name s->force_kernel), and the
 * kernels for it at the widest vector width here, capped by JAM_SIMD=1|2|4|8
 * in the environment (s->simd; for tests: every width gives the same bits):
 * s->forces, s->drift, s->kick.  A model that is not built: bad input. */
jam_status jam_sim_kernels_choose(jam_sim *s);

#endif
