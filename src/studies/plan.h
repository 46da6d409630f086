/* plan.h — the CPU and wall time of a scene predicted before it runs, from
 * the packings the event logs already hold (jam_plan, `make plan`).
 *
 * Cost of one packing = steps x N x (ns per particle-step).
 *   steps: where the logs hold at least JAM_PLAN_MIN_SEEN finished packings
 *     of the same (mu, p, N), their mean ("measured"); otherwise a
 *     least-squares model of log10(steps) over every finished packing,
 *       log10 steps = b0 + b1 log10 p + b2 m + b3 m^2 [+ b4 log10 N],
 *     m = log10 max(mu, 1e-4) (mu = 0 costs like the smallest friction);
 *     the N term only when the logs hold more than one N (otherwise steps
 *     are taken as independent of N, and the output says so).  The model's
 *     mean of a lognormal scatter is used (10^fit x exp((ln 10 s)^2 / 2)).
 *     A point beyond the range of mu the logs cover is predicted at the
 *     nearest mu of that range (the quadratic in m, fitted over a few
 *     decades of mu, is no law outside them; p and N, power laws, are
 *     extrapolated); the output counts such points.
 *   ns per particle-step: the median of the logs at the same N, else the
 *     median of all (said in the output).
 * Uncertainty of the total: the parameter covariance of the model (the same
 * coefficients for every point, so their errors add coherently), the
 * standard errors of the measured means, and the scatter of the packings
 * still to run, in quadrature.  Wall = CPU / jobs, bounded below by the
 * longest single packing. */
#ifndef JAM_PLAN_H
#define JAM_PLAN_H

#include <stdio.h>

#include "scene.h"
#include "status.h"

#define JAM_PLAN_MIN_SEEN 2
#define JAM_PLAN_MU_FLOOR 1e-4
#define JAM_PLAN_NFEAT_MAX 5

/* One finished packing of the logs. */
typedef struct {
    double mu, p, n, steps, cpu, ns;
} jam_plan_run;

typedef struct {
    jam_plan_run *r;
    int n, cap;
} jam_plan_runs;

/* Append the simulator's own finish events of the log at PATH (the
 * wrapper's carry no steps; events without mu, p, n, cpu_s or with steps,
 * n, p <= 0 or mu < 0 are skipped).  A missing log is no error (a scene
 * not run yet); JAM_ERR_IO: unreadable; JAM_ERR_NOMEM. */
jam_status jam_plan_read_log(const char *path, jam_plan_runs *rs);
void jam_plan_runs_free(jam_plan_runs *rs);

/* The steps model. */
typedef struct {
    int nfeat, with_n;
    double b[JAM_PLAN_NFEAT_MAX], cov[JAM_PLAN_NFEAT_MAX][JAM_PLAN_NFEAT_MAX];
    double s;              /* residual sd of log10 steps */
    double lo[JAM_PLAN_NFEAT_MAX], hi[JAM_PLAN_NFEAT_MAX];   /* features' range in the logs */
    int n_mu;              /* distinct m in the logs */
    int nobs;
} jam_plan_model;

/* The model's features of (mu, p, n) into x; their number. */
int jam_plan_features(double mu, double p, double n, int with_n, double *x);
/* JAM_ERR_INPUT: no more runs than coefficients, all at one p, or a singular
 * design. */
jam_status jam_plan_fit_model(const jam_plan_runs *rs, jam_plan_model *md);
/* Median ns per particle-step at N (*same_n = 1), else of all runs (0). */
double jam_plan_median_ns(const jam_plan_runs *rs, double n, int *same_n);

/* One point of the scene's grid, predicted. */
typedef struct {
    double mu, p;
    int seen;              /* finished packings of this (mu, p, N) in the logs */
    double steps, cpu;     /* per packing: predicted mean                       */
    double cpu_total;      /* x realizations                                    */
    double var_own;        /* variance of cpu_total not shared with other points */
    double grad[JAM_PLAN_NFEAT_MAX];   /* d cpu_total / d b (model points)      */
    double cpu_max;        /* a likely longest packing (mean x 10^(2s))         */
    int beyond;            /* a model point beyond the logs' mu (at its edge)    */
} jam_plan_point;

typedef struct {
    jam_plan_model md;
    double ns;             /* ns per particle-step used                         */
    int ns_same_n;         /* ... the median at the scene's N (else of all)     */
    jam_plan_point *pts;   /* most expensive first                              */
    int npt, measured;     /* points, of them measured                          */
    int beyond;            /* model points beyond the logs' mu                  */
    double total, sd;      /* CPU seconds of the scene and their sd             */
    double longest;        /* a likely longest single packing                   */
} jam_plan;

/* The plan of scene SC from RS; JAM_ERR_INPUT: no finished packing in the
 * logs, all of them at one p, or the model cannot be fitted.  Free with jam_plan_free (also
 * after an error). */
jam_status jam_plan_make(const jam_scene *sc, const jam_plan_runs *rs, jam_plan *pl);
void jam_plan_free(jam_plan *pl);
/* The report, with the wall time at JOBS packings at once. */
void jam_plan_print(FILE *out, const jam_plan *pl, const char *scene_path, const jam_scene *sc,
                    long jobs);
/* The per-point table as TSV (atomic). */
jam_status jam_plan_write_tsv(const jam_plan *pl, const char *scene_path, const char *tsv);

#endif
