/* sim_checkpoint.h — the full simulator state in one HDF5 file, so that a
 * resumed run is bit-identical to an uninterrupted one (sim_checkpoint.c
 * lists what is saved). */
#ifndef JAM_SIM_CHECKPOINT_H
#define JAM_SIM_CHECKPOINT_H

#include "scene.h"
#include "sim.h"
#include "status.h"

/* Writes s to path atomically (temp + rename); stamp names the physics of
 * the run (the scene's physics lines and the realization). */
jam_status jam_sim_checkpoint_write(const jam_sim *s, const char *path, const char *stamp);
/* Restores into s, set up for the same scene and grains, the state written
 * with the same stamp; a checkpoint made with another stamp, another number
 * of grains, or unreadable is bad input (s then must be set up afresh). */
jam_status jam_sim_checkpoint_read(jam_sim *s, const jam_scene *sc, const char *path,
                                   const char *stamp);

#endif
