/* protocol_plan.h — the event-log side of the protocol study's predicted CPU
 * (`make protocol-plan`, pipeline/protocol_plan.sh, `jam_plan --packings`):
 * the simulator's last finish event of each packing, the default-protocol
 * ones as the input of jam_plan's model, and a variant scene's cost ratio
 * to the reference scene on the packings both have run.
 *
 * A packing is (scene, mu, p, realization, n): the simulator's own finish
 * event carries them and its steps (the wrapper's finish event carries no
 * steps and is not one); a packing run again (a re-simulation) counts once,
 * with its last event. */
#ifndef JAM_PROTOCOL_PLAN_H
#define JAM_PROTOCOL_PLAN_H

#include "status.h"

typedef struct {
    char scene[256];           /* "" where the event names none            */
    double mu, p, realization, n, cpu_s;
    char *line;                /* the event as the log has it, newline too */
} jam_protocol_plan_packing;

typedef struct {
    jam_protocol_plan_packing *pk;   /* in the order first seen            */
    int n, cap;
} jam_protocol_plan_packings;

/* Add the packings of the log at PATH (a later event of a packing already
 * held replaces it in place).  A missing log is no error (a scene not run
 * yet); JAM_ERR_IO: unreadable; JAM_ERR_NOMEM. */
jam_status jam_protocol_plan_read_log(const char *path, jam_protocol_plan_packings *ps);
void jam_protocol_plan_packings_free(jam_protocol_plan_packings *ps);

/* VARIANT's CPU summed over the packings that REF has run too (same mu, p,
 * realization, n: the same start), over REF's sum on those; the number of
 * such pairs.  *ratio NaN without a pair or with REF's sum <= 0. */
int jam_protocol_plan_cost_ratio(const jam_protocol_plan_packings *ps, const char *variant,
                                 const char *ref, double *ratio);

/* The events of the packings whose scene is none of SKIP[0..NSKIP) into OUT
 * (atomic; empty where none is left). */
jam_status jam_protocol_plan_write(const jam_protocol_plan_packings *ps, const char **skip, int nskip,
                                   const char *out);

#endif
