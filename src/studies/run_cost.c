/* run_cost.c — see run_cost.h. */
#include "run_cost.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_statistics_double.h>

#include "tsv.h"

static int same(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b)); }

/* The mean, its standard error and the sum of the CPU and the mean steps of
 * the actual runs at (mu, p, n). */
static jam_status measure(const jam_plan_runs *actual, double n, jam_run_cost_point *q)
{
    double *cpu = malloc(sizeof *cpu * (size_t)(actual->n ? actual->n : 1));
    double *steps = malloc(sizeof *steps * (size_t)(actual->n ? actual->n : 1));
    if (!cpu || !steps) {
        free(cpu);
        free(steps);
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    }
    int k = 0;
    for (int i = 0; i < actual->n; i++) {
        const jam_plan_run *r = &actual->r[i];
        if (same(r->mu, q->mu) && same(r->p, q->p) && same(r->n, n)) {
            cpu[k] = r->cpu;
            steps[k++] = r->steps;
        }
    }
    q->done = k;
    q->cpu = k ? gsl_stats_mean(cpu, 1, (size_t)k) : NAN;
    q->cpu_se = k > 1 ? gsl_stats_sd(cpu, 1, (size_t)k) / sqrt(k) : NAN;
    q->steps = k ? gsl_stats_mean(steps, 1, (size_t)k) : NAN;
    q->cpu_sum = k ? q->cpu * k : 0;
    free(cpu);
    free(steps);
    return JAM_OK;
}

jam_status jam_run_cost_make(const jam_plan *pl, const jam_plan_runs *actual, double n,
                             int realizations, jam_run_cost *rc)
{
    *rc = (jam_run_cost){0};
    rc->pts = calloc((size_t)(pl->npt ? pl->npt : 1), sizeof *rc->pts);
    if (!rc->pts)
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    rc->npt = pl->npt;
    rc->expected = pl->npt * realizations;
    rc->pred_total = pl->total;
    for (int k = 0; k < pl->npt; k++) {
        jam_run_cost_point *q = &rc->pts[k];
        q->mu = pl->pts[k].mu;
        q->p = pl->pts[k].p;
        q->pred_cpu = pl->pts[k].cpu;
        q->pred_steps = pl->pts[k].steps;
        jam_status st = measure(actual, n, q);
        if (st) {
            jam_run_cost_free(rc);
            return st;
        }
        rc->done += q->done;
        rc->cpu_sum += q->cpu_sum;
        rc->pred_sum += q->done * q->pred_cpu;
    }
    return JAM_OK;
}

void jam_run_cost_free(jam_run_cost *rc)
{
    free(rc->pts);
    *rc = (jam_run_cost){0};
}

void jam_run_cost_print(FILE *out, const jam_run_cost *rc)
{
    fprintf(out, "actual: %d of %d packings finished, CPU %.2f h; predicted for them %.2f h"
            " (actual / predicted = %.3f)\n", rc->done, rc->expected, rc->cpu_sum / 3600,
            rc->pred_sum / 3600, rc->pred_sum > 0 ? rc->cpu_sum / rc->pred_sum : NAN);
    if (rc->done > 0 && rc->done < rc->expected)
        fprintf(out, "actual: the whole scene at that ratio: %.2f h\n",
                rc->pred_total * rc->cpu_sum / rc->pred_sum / 3600);
}

jam_status jam_run_cost_write_tsv(const jam_run_cost *rc, const char *scene_path,
                                  const char *tsv)
{
    enum { NCOL = 10 };
    static const char *const names[NCOL] = {"mu", "p_target", "pred_steps", "pred_cpu_s", "done",
                                            "steps", "cpu_s", "cpu_s_se", "cpu_s_all", "ratio"};
    static const char *const docs[NCOL] = {
        "1, friction coefficient", "E<d>, target pressure",
        "steps, predicted per packing (make plan, from the other scenes' logs)",
        "s, predicted CPU per packing", "1, packings of this point finished",
        "steps, their mean", "s, their mean CPU", "s, standard error of cpu_s (nan if done < 2)",
        "s, their total CPU", "1, cpu_s / pred_cpu_s"};
    jam_tsv_writer w;
    jam_status st = jam_tsv_open(&w, tsv);
    if (st)
        return st;
    jam_tsv_comment(&w, "tool: jam_plan --actual");
    jam_tsv_comment(&w, "scene: %s", scene_path);
    jam_tsv_comment(&w, "done: %d of %d packings", rc->done, rc->expected);
    jam_tsv_comment(&w, "cpu_done_s: %.6g", rc->cpu_sum);
    jam_tsv_comment(&w, "pred_done_s: %.6g", rc->pred_sum);
    jam_tsv_comment(&w, "pred_total_s: %.6g", rc->pred_total);
    jam_tsv_columns(&w, NCOL, names, docs);
    for (int k = 0; k < rc->npt; k++) {
        const jam_run_cost_point *q = &rc->pts[k];
        double row[NCOL] = {q->mu, q->p, q->pred_steps, q->pred_cpu, q->done, q->steps,
                            q->cpu, q->cpu_se, q->cpu_sum, q->done ? q->cpu / q->pred_cpu : NAN};
        jam_tsv_row(&w, row);
    }
    return jam_tsv_commit(&w);
}
