/* jam_plan — predict the CPU and wall time of a scene before running it,
 * from the packings the event logs already hold (`make plan SCENE=name`).
 *
 * Cost of one packing = steps x N x (ns per particle-step).
 *   steps: where the logs hold at least MIN_SEEN finished packings of the
 *     same (mu, p, N), their mean ("measured"); otherwise a least-squares
 *     model of log10(steps) over every finished packing of the logs,
 *       log10 steps = b0 + b1 log10 p + b2 m + b3 m^2 [+ b4 log10 N],
 *     m = log10 max(mu, 1e-4) (mu = 0 costs like the smallest friction);
 *     the N term only when the logs hold more than one N (otherwise steps
 *     are taken as independent of N, and the output says so).  The model's
 *     mean of a lognormal scatter is used (10^fit x exp((ln 10 s)^2 / 2)).
 *   ns per particle-step: the median of the logs at the same N, else the
 *     median of all (said in the output).
 * Uncertainty of the total: the parameter covariance of the model (the same
 * coefficients for every point, so their errors add coherently), the
 * standard errors of the measured means, and the scatter of the packings
 * still to run, in quadrature.  Wall = CPU / jobs (make -j JOBS), bounded
 * below by the longest single packing.
 * Exit: 0 ok, 2 usage, 3 bad input (scene, no usable event), 4 unreadable
 * log, 8 out of memory. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_statistics_double.h>
#include <gsl/gsl_sort.h>

#include "jsonl.h"
#include "parse_num.h"
#include "scene.h"
#include "status.h"
#include "tsv.h"

#define MIN_SEEN 2
#define MU_FLOOR 1e-4
#define NFEAT_MAX 5

static const char *usage_text =
    "usage: jam_plan --scene SCENE --events LOG [--events LOG ...] [-j JOBS]\n"
    "                [--tsv OUT.tsv]\n"
    "Predict the CPU and wall time of every packing of SCENE from the finished\n"
    "jam_simulate runs of the event logs (any scenes): measured means where the\n"
    "logs hold the same (mu, p, N), else a least-squares model of log10(steps)\n"
    "in log10 p, log10 mu (and log10 N when the logs hold several N).\n"
    "Most expensive points first; totals with their uncertainty.\n"
    "  --scene FILE     the scene to plan (pipeline/scenes/NAME.scene)\n"
    "  --events LOG     an events.jsonl (repeatable; missing files are skipped)\n"
    "  -j, --jobs J     packings run at once (default 1)\n"
    "  --tsv FILE       the per-point table as TSV too\n"
    "exit: 0 ok, 2 usage, 3 bad input or no finished packing in the logs,\n"
    "      4 a log cannot be read, 8 out of memory\n";

typedef struct {
    double mu, p, n, steps, cpu, ns;
} run;

typedef struct {
    run *r;
    int n, cap;
} runs;

static jam_status read_log(const char *path, runs *rs)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        if (errno == ENOENT) return JAM_OK;   /* a scene not run yet */
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot read: %s", path, strerror(errno));
    }
    char line[16384], ev[32], tool[64];
    while (fgets(line, sizeof line, f)) {
        if (!jam_jsonl_field(line, "event", ev, sizeof ev) || strcmp(ev, "finish") ||
            !jam_jsonl_field(line, "tool", tool, sizeof tool) || strcmp(tool, "jam_simulate"))
            continue;
        run x;
        /* the simulator's own finish event carries steps; the wrapper's not */
        if (!jam_jsonl_number(line, "steps", &x.steps) || !jam_jsonl_number(line, "mu", &x.mu) ||
            !jam_jsonl_number(line, "p", &x.p) || !jam_jsonl_number(line, "n", &x.n) ||
            !jam_jsonl_number(line, "cpu_s", &x.cpu) || !(x.steps > 0) || !(x.n > 0) ||
            !(x.p > 0) || !(x.mu >= 0))
            continue;
        x.ns = x.cpu / (x.steps * x.n) * 1e9;
        if (rs->n == rs->cap) {
            rs->cap = rs->cap ? 2 * rs->cap : 1024;
            run *nr = realloc(rs->r, (size_t)rs->cap * sizeof *nr);
            if (!nr) {
                fclose(f);
                return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
            }
            rs->r = nr;
        }
        rs->r[rs->n++] = x;
    }
    int bad = ferror(f);
    fclose(f);
    return bad ? JAM_FAIL(JAM_ERR_IO, "%s: read error", path) : JAM_OK;
}

static int same(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b)); }

static int features(double mu, double p, double n, int with_n, double *x)
{
    double m = log10(fmax(mu, MU_FLOOR));
    x[0] = 1;
    x[1] = log10(p);
    x[2] = m;
    x[3] = m * m;
    if (with_n) x[4] = log10(n);
    return with_n ? 5 : 4;
}

typedef struct {
    int nfeat, with_n;
    double b[NFEAT_MAX], cov[NFEAT_MAX][NFEAT_MAX], s;   /* s: residual sd of log10 */
    int nobs;
} model;

static jam_status fit_model(const runs *rs, model *md)
{
    md->with_n = 0;
    for (int i = 1; i < rs->n; i++)
        if (!same(rs->r[i].n, rs->r[0].n)) md->with_n = 1;
    double xf[NFEAT_MAX];
    md->nfeat = features(1, 1, 1, md->with_n, xf);
    md->nobs = rs->n;
    if (rs->n <= md->nfeat)
        return JAM_FAIL(JAM_ERR_INPUT, "%d finished packings in the logs: the steps model "
                        "needs more than %d", rs->n, md->nfeat);
    gsl_matrix *X = gsl_matrix_alloc((size_t)rs->n, (size_t)md->nfeat);
    gsl_vector *y = gsl_vector_alloc((size_t)rs->n), *c = gsl_vector_alloc((size_t)md->nfeat);
    gsl_matrix *C = gsl_matrix_alloc((size_t)md->nfeat, (size_t)md->nfeat);
    gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc((size_t)rs->n,
                                                                 (size_t)md->nfeat);
    jam_status st = JAM_OK;
    if (!X || !y || !c || !C || !w) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int i = 0; i < rs->n; i++) {
        features(rs->r[i].mu, rs->r[i].p, rs->r[i].n, md->with_n, xf);
        for (int k = 0; k < md->nfeat; k++) gsl_matrix_set(X, (size_t)i, (size_t)k, xf[k]);
        gsl_vector_set(y, (size_t)i, log10(rs->r[i].steps));
    }
    double chi2;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int rc = gsl_multifit_linear(X, y, c, C, &chi2, w);
    gsl_set_error_handler(old);
    if (rc != GSL_SUCCESS) {
        st = JAM_FAIL(JAM_ERR_INPUT, "the steps model cannot be fitted (%s): the logs "
                      "need packings at several p and mu", gsl_strerror(rc));
        goto done;
    }
    /* GSL's C is (X^T X)^{-1} scaled by chi2/dof: the parameter covariance */
    md->s = sqrt(chi2 / (rs->n - md->nfeat));
    for (int k = 0; k < md->nfeat; k++) {
        md->b[k] = gsl_vector_get(c, (size_t)k);
        for (int l = 0; l < md->nfeat; l++)
            md->cov[k][l] = gsl_matrix_get(C, (size_t)k, (size_t)l);
    }
done:
    if (w) gsl_multifit_linear_free(w);
    if (C) gsl_matrix_free(C);
    if (c) gsl_vector_free(c);
    if (y) gsl_vector_free(y);
    if (X) gsl_matrix_free(X);
    return st;
}

static double median_ns(const runs *rs, double n, int *same_n)
{
    double *v = malloc((size_t)rs->n * sizeof *v);
    if (!v) return NAN;
    int k = 0;
    for (int i = 0; i < rs->n; i++)
        if (same(rs->r[i].n, n)) v[k++] = rs->r[i].ns;
    *same_n = k > 0;
    if (k == 0)
        for (int i = 0; i < rs->n; i++) v[k++] = rs->r[i].ns;
    gsl_sort(v, 1, (size_t)k);
    double m = gsl_stats_median_from_sorted_data(v, 1, (size_t)k);
    free(v);
    return m;
}

typedef struct {
    double mu, p;
    int seen;              /* finished packings of this (mu, p, N) in the logs */
    double steps, cpu;     /* per packing: predicted mean                       */
    double cpu_total;      /* x realizations                                    */
    double var_own;        /* variance of cpu_total not shared with other points */
    double grad[NFEAT_MAX];/* d cpu_total / d b (model points)                  */
    double cpu_max;        /* a likely longest packing (mean x 10^(2s))         */
} plan_point;

static int by_cost(const void *a, const void *b)
{
    double x = ((const plan_point *)a)->cpu_total, y = ((const plan_point *)b)->cpu_total;
    return (x < y) - (x > y);
}

static const char *hms(double s, char *buf, size_t n)
{
    if (s < 120) snprintf(buf, n, "%.0f s", s);
    else if (s < 7200) snprintf(buf, n, "%.1f min", s / 60);
    else snprintf(buf, n, "%.2f h", s / 3600);
    return buf;
}

static jam_status plan(const char *scene_path, const runs *rs, long jobs, const char *tsv)
{
    jam_scene sc;
    jam_status st = jam_scene_load(scene_path, &sc, NULL, NULL);
    if (st) return st;
    if (rs->n == 0)
        return JAM_FAIL(JAM_ERR_INPUT, "no finished jam_simulate packing in the event "
                        "logs given: run a scene first (make tables SCENE=tiny is enough "
                        "for a rough plan)");
    model md = {0};
    if ((st = fit_model(rs, &md))) return st;
    int ns_same_n = 0;
    double ns = median_ns(rs, sc.n, &ns_same_n);
    const double ln10 = log(10.0);
    int npt = sc.n_mu * sc.n_p;
    plan_point *pts = calloc((size_t)(npt ? npt : 1), sizeof *pts);
    if (!pts) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    int k = 0;
    for (int a = 0; a < sc.n_mu; a++)
        for (int b = 0; b < sc.n_p; b++, k++) {
            plan_point *q = &pts[k];
            q->mu = sc.mu_list[a];
            q->p = sc.p_list[b];
            double s1 = 0, s2 = 0;
            for (int i = 0; i < rs->n; i++)
                if (same(rs->r[i].mu, q->mu) && same(rs->r[i].p, q->p) &&
                    same(rs->r[i].n, sc.n)) {
                    q->seen++;
                    s1 += rs->r[i].steps;
                    s2 += rs->r[i].steps * rs->r[i].steps;
                }
            double R = sc.realizations, var_pack;
            if (q->seen >= MIN_SEEN) {
                q->steps = s1 / q->seen;
                double sd = sqrt(fmax(0, (s2 - q->seen * q->steps * q->steps) / (q->seen - 1)));
                var_pack = sd * sd;
                /* the measured mean's own error, and the packings to come */
                q->var_own = R * R * var_pack / q->seen + R * var_pack;
                q->cpu_max = q->steps + 2 * sd;
            } else {
                double x[NFEAT_MAX], m = 0;
                features(q->mu, q->p, sc.n, md.with_n, x);
                for (int i = 0; i < md.nfeat; i++) m += md.b[i] * x[i];
                double lns = ln10 * md.s;
                q->steps = pow(10, m) * exp(lns * lns / 2);
                var_pack = q->steps * q->steps * (exp(lns * lns) - 1);
                q->var_own = R * var_pack;
                for (int i = 0; i < md.nfeat; i++) q->grad[i] = R * q->steps * ln10 * x[i];
                q->cpu_max = pow(10, m + 2 * md.s);
            }
            double per_step = sc.n * ns * 1e-9;
            q->cpu = q->steps * per_step;
            q->cpu_total = R * q->cpu;
            q->var_own *= per_step * per_step;
            for (int i = 0; i < md.nfeat; i++) q->grad[i] *= per_step;
            q->cpu_max *= per_step;
        }
    double total = 0, var = 0, longest = 0, g[NFEAT_MAX] = {0};
    int measured = 0;
    for (k = 0; k < npt; k++) {
        total += pts[k].cpu_total;
        var += pts[k].var_own;
        longest = fmax(longest, pts[k].cpu_max);
        measured += pts[k].seen >= MIN_SEEN;
        for (int i = 0; i < md.nfeat; i++) g[i] += pts[k].grad[i];
    }
    /* the model's coefficients are shared by all its points: g^T C g */
    for (int i = 0; i < md.nfeat; i++)
        for (int j = 0; j < md.nfeat; j++) var += g[i] * md.cov[i][j] * g[j];
    qsort(pts, (size_t)npt, sizeof *pts, by_cost);

    char b1[32], b2[32], b3[32];
    printf("plan for %s: N = %d, %d mu x %d p x %d realizations = %d packings\n",
           scene_path, sc.n, sc.n_mu, sc.n_p, sc.realizations, npt * sc.realizations);
    printf("model: %d finished packings in the logs; log10 steps = %.3f %+.3f log10 p "
           "%+.3f m %+.3f m^2", md.nobs, md.b[0], md.b[1], md.b[2], md.b[3]);
    if (md.with_n) printf(" %+.3f log10 N", md.b[4]);
    printf(" (m = log10 mu), scatter %.2f dex\n", md.s);
    if (!md.with_n)
        printf("note: the logs hold one N only: steps are taken as independent of N "
               "(only the cost per step scales with N)\n");
    printf("ns per particle-step: %.1f (median of the logs%s)\n", ns,
           ns_same_n ? " at this N" : ", no packing at this N");
    printf("%-10s %-10s %5s %12s %10s %12s\n", "mu", "p", "seen", "steps", "cpu_s", "cpu_s_all");
    for (k = 0; k < npt; k++)
        printf("%-10g %-10g %5d %12.3g %10.1f %12.0f\n", pts[k].mu, pts[k].p, pts[k].seen,
               pts[k].steps, pts[k].cpu, pts[k].cpu_total);
    double wall = fmax(total / (double)jobs, longest);
    printf("%d of %d points measured, %d from the model\n", measured, npt, npt - measured);
    printf("plan: CPU %s +- %s; wall %s at -j%ld (longest packing ~%s)\n",
           hms(total, b1, sizeof b1), hms(sqrt(var), b2, sizeof b2),
           hms(wall, b3, sizeof b3), jobs, hms(longest, (char[32]){0}, 32));
    if (tsv) {
        static const char *const names[] = {"mu", "p_target", "seen", "steps", "cpu_s",
                                            "cpu_s_all"};
        static const char *const docs[] = {
            "1, friction coefficient", "E<d>, target pressure",
            "1, finished packings of this point in the logs",
            "steps, predicted per packing", "s, predicted CPU per packing",
            "s, predicted CPU of all its realizations"};
        jam_tsv_writer w;
        if ((st = jam_tsv_open(&w, tsv))) {
            free(pts);
            return st;
        }
        jam_tsv_comment(&w, "tool: jam_plan");
        jam_tsv_comment(&w, "scene: %s", scene_path);
        jam_tsv_comment(&w, "cpu_total_s: %.6g", total);
        jam_tsv_comment(&w, "cpu_sd_s: %.6g", sqrt(var));
        jam_tsv_columns(&w, 6, names, docs);
        for (k = 0; k < npt; k++) {
            double row[6] = {pts[k].mu, pts[k].p, pts[k].seen, pts[k].steps, pts[k].cpu,
                             pts[k].cpu_total};
            jam_tsv_row(&w, row);
        }
        st = jam_tsv_commit(&w);
    }
    free(pts);
    return st;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"scene", required_argument, NULL, 's'},
        {"events", required_argument, NULL, 'e'},
        {"jobs", required_argument, NULL, 'j'},
        {"tsv", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *scene = NULL, *tsv = NULL;
    long jobs = 1;
    runs rs = {0};
    int nlogs = 0, c;
    jam_status st = JAM_OK;
    while (!st && (c = getopt_long(argc, argv, "s:e:j:o:h", opts, NULL)) != -1) {
        switch (c) {
        case 's': scene = optarg; break;
        case 'e': nlogs++; st = read_log(optarg, &rs); break;
        case 'j': st = jam_parse_option_long("--jobs", optarg, 1, 100000, &jobs); break;
        case 'o': tsv = optarg; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!st && (!scene || !nlogs || optind < argc)) {
        fprintf(stderr, "jam_plan: error: %s\n", optind < argc ? "unexpected argument"
                                                               : "--scene and --events are required");
        fputs(usage_text, stderr);
        free(rs.r);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!st) st = plan(scene, &rs, jobs, tsv);
    free(rs.r);
    if (st) {
        fprintf(stderr, "jam_plan: error (%s): %s\n", jam_status_name(st), jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
