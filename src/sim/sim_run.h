/* sim_run.h — one run of the simulator from start to written packing, as
 * jam_simulate makes it: a packing of a scene at one (mu, p, realization)
 * from a random dilute start, or a configuration made elsewhere evaluated or
 * advanced; resumed from its checkpoint when one is there, checkpointed on
 * the scene's schedule and when asked to stop, with start, checkpoint and
 * finish events in the event log.  Everything it allocates is freed on one
 * path, whatever the outcome. */
#ifndef JAM_SIM_RUN_H
#define JAM_SIM_RUN_H

#include <signal.h>
#include <stdio.h>

#include "scene.h"
#include "status.h"

typedef struct {
    const char *tool;            /* the events' "tool" and the messages' prefix  */
    const char *out;             /* the packing to write (.h5)                  */
    const char *checkpoint;      /* NULL: no checkpoints                        */
    const char *event_log;       /* NULL: no events                             */
    const char *from;            /* a configuration (.h5 packing, or text); NULL:
                                  * a random start with the controller           */
    const char *vel;             /* its velocities (text configurations)        */
    int evaluate;                /* --from: evaluate the forces, no steps        */
    long steps;                  /* --from: the steps to run                     */
    int realization;
    FILE *report;                /* warnings, and unless quiet progress and the
                                  * closing line (the tool's stderr)             */
    int quiet;
    int report_tty;              /* report is a terminal: progress rewritten in
                                  * place every 0.5 s, else a line a minute      */
    FILE *cone_trace;            /* NULL, or every cone_every steps a line: the
                                  * contacts on and near the Coulomb cone (the
                                  * packing's own count, jam_sim_cone_count)     */
    long cone_every;             /* steps between its lines (> 0 with a trace)   */
    volatile sig_atomic_t *stop; /* set (to the signal) to stop: checkpoint and
                                  * JAM_INTERRUPTED (NULL: never)               */
    double wall0, cpu0;          /* the tool's start (jam_wall/cpu_seconds)      */
} jam_sim_run_opts;

/* Runs sc (mu and p_target set; p_target 0 for a --from run without one).
 * Returns a failure (message in jam_last_error(); nothing written but the
 * checkpoint) or JAM_OK with *outcome the run's result: JAM_OK (converged,
 * or a --from run that did its steps or its evaluation) or JAM_NOT_CONVERGED
 * (the packing written and flagged). */
jam_status jam_sim_run(const jam_sim_run_opts *o, const jam_scene *sc, jam_status *outcome);

#endif
