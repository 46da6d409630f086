/* run_cost.h — what a scene's run cost, point by point, next to what its
 * plan (plan.h) predicted: `jam_plan --actual LOG`, results/<scene>/cost.tsv.
 * The actual packings are the simulator's finish events of the scene's own
 * log (jam_plan_read_log) at the scene's N; the prediction is made from the
 * other logs, so that it is the one `make plan` gave before the run. */
#ifndef JAM_RUN_COST_H
#define JAM_RUN_COST_H

#include <stdio.h>

#include "plan.h"
#include "status.h"

typedef struct {
    double mu, p;
    double pred_cpu, pred_steps;  /* predicted per packing                 */
    int done;                     /* finished packings of the actual log    */
    double cpu, cpu_se;           /* their mean CPU s and its standard error */
    double steps;                 /* their mean steps                       */
    double cpu_sum;               /* their total CPU s                      */
} jam_run_cost_point;

typedef struct {
    jam_run_cost_point *pts;      /* in the plan's order: costliest first   */
    int npt;
    int done, expected;           /* packings finished, of the scene's      */
    double cpu_sum;               /* CPU s of the finished packings         */
    double pred_sum;              /* ... as predicted for those packings    */
    double pred_total;            /* the whole scene, predicted             */
} jam_run_cost;

/* Match the ACTUAL runs at N to the points of PL (same mu, p).  Runs at a
 * point the plan does not have, or at another N, are not counted. */
jam_status jam_run_cost_make(const jam_plan *pl, const jam_plan_runs *actual, double n,
                             int realizations, jam_run_cost *rc);
void jam_run_cost_free(jam_run_cost *rc);
/* Two lines: packings done, their CPU, the prediction for them, the ratio. */
void jam_run_cost_print(FILE *out, const jam_run_cost *rc);
/* The per-point table as TSV (atomic). */
jam_status jam_run_cost_write_tsv(const jam_run_cost *rc, const char *scene_path,
                                  const char *tsv);

#endif
