/* plan.c — the cost of a scene predicted from the event logs (plan.h). */
#include "plan.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "jsonl.h"
#include "scene.h"
#include "tsv.h"

#define MIN_SEEN JAM_PLAN_MIN_SEEN
#define MU_FLOOR JAM_PLAN_MU_FLOOR
#define NFEAT_MAX JAM_PLAN_NFEAT_MAX

jam_status jam_plan_read_log(const char *path, jam_plan_runs *rs)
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
        jam_plan_run x;
        /* the simulator's own finish event carries steps; the wrapper's not */
        if (!jam_jsonl_number(line, "steps", &x.steps) || !jam_jsonl_number(line, "mu", &x.mu) ||
            !jam_jsonl_number(line, "p", &x.p) || !jam_jsonl_number(line, "n", &x.n) ||
            !jam_jsonl_number(line, "cpu_s", &x.cpu) || !(x.steps > 0) || !(x.n > 0) ||
            !(x.p > 0) || !(x.mu >= 0))
            continue;
        x.ns = x.cpu / (x.steps * x.n) * 1e9;
        if (rs->n == rs->cap) {
            rs->cap = rs->cap ? 2 * rs->cap : 1024;
            jam_plan_run *nr = realloc(rs->r, (size_t)rs->cap * sizeof *nr);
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

static int same(double a, double b)
{
    return fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b));
}

int jam_plan_features(double mu, double p, double n, int with_n, double *x)
{
    double m = log10(fmax(mu, MU_FLOOR));
    x[0] = 1;
    x[1] = log10(p);
    x[2] = m;
    x[3] = m * m;
    if (with_n) x[4] = log10(n);
    return with_n ? 5 : 4;
}

/* The distinct values of column K of X (to a relative 1e-9). */
static int distinct(const gsl_matrix *X, size_t k)
{
    size_t n = X->size1;
    double *v = malloc(n * sizeof *v);
    if (!v) return 0;
    for (size_t i = 0; i < n; i++) v[i] = gsl_matrix_get(X, i, k);
    gsl_sort(v, 1, n);
    int d = n > 0;
    for (size_t i = 1; i < n; i++) d += !same(v[i], v[i - 1]);
    free(v);
    return d;
}

jam_status jam_plan_fit_model(const jam_plan_runs *rs, jam_plan_model *md)
{
    md->with_n = 0;
    for (int i = 1; i < rs->n; i++)
        if (!same(rs->r[i].n, rs->r[0].n)) md->with_n = 1;
    double xf[NFEAT_MAX];
    md->nfeat = jam_plan_features(1, 1, 1, md->with_n, xf);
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
        jam_plan_features(rs->r[i].mu, rs->r[i].p, rs->r[i].n, md->with_n, xf);
        for (int k = 0; k < md->nfeat; k++) {
            gsl_matrix_set(X, (size_t)i, (size_t)k, xf[k]);
            md->lo[k] = i ? fmin(md->lo[k], xf[k]) : xf[k];
            md->hi[k] = i ? fmax(md->hi[k], xf[k]) : xf[k];
        }
        gsl_vector_set(y, (size_t)i, log10(rs->r[i].steps));
    }
    /* one p in the logs leaves the steps' p-dependence unmeasured (the fit
     * would still return a minimum-norm slope) */
    md->n_mu = distinct(X, 2);
    if (distinct(X, 1) < 2) {
        st = JAM_FAIL(JAM_ERR_INPUT, "the %d finished packings in the logs are all at one p "
                      "(%g): the steps' dependence on p is not measured (make tables "
                      "SCENE=tiny is enough for a rough plan)", rs->n,
                      pow(10, gsl_matrix_get(X, 0, 1)));
        goto done;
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

double jam_plan_median_ns(const jam_plan_runs *rs, double n, int *same_n)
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

/* Features X of a model point brought into the range of mu the logs cover:
 * m clamped to its observed extremes (x[3] = m^2 follows it).  log10 p and
 * log10 N enter linearly, as power laws, and are extrapolated; the
 * quadratic in m is no law beyond the decades it was fitted on.  Whether m
 * moved. */
static int clamp_to_logs(const jam_plan_model *md, double *x)
{
    double m = fmin(fmax(x[2], md->lo[2]), md->hi[2]);
    int moved = m != x[2];
    x[2] = m;
    x[3] = m * m;
    return moved;
}

static int by_cost(const void *a, const void *b)
{
    double x = ((const jam_plan_point *)a)->cpu_total, y = ((const jam_plan_point *)b)->cpu_total;
    return (x < y) - (x > y);
}

static const char *hms(double s, char *buf, size_t n)
{
    if (s < 120) snprintf(buf, n, "%.0f s", s);
    else if (s < 7200) snprintf(buf, n, "%.1f min", s / 60);
    else snprintf(buf, n, "%.2f h", s / 3600);
    return buf;
}

jam_status jam_plan_make(const jam_scene *sc, const jam_plan_runs *rs, jam_plan *pl)
{
    memset(pl, 0, sizeof *pl);
    if (rs->n == 0)
        return JAM_FAIL(JAM_ERR_INPUT, "no finished jam_simulate packing in the event "
                        "logs given: run a scene first (make tables SCENE=tiny is enough "
                        "for a rough plan)");
    jam_status st = jam_plan_fit_model(rs, &pl->md);
    if (st) return st;
    const jam_plan_model md = pl->md;
    double ns = pl->ns = jam_plan_median_ns(rs, sc->n, &pl->ns_same_n);
    const double ln10 = log(10.0);
    int npt = pl->npt = sc->n_mu * sc->n_p;
    jam_plan_point *pts = pl->pts = calloc((size_t)(npt ? npt : 1), sizeof *pts);
    if (!pts) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    int k = 0;
    for (int a = 0; a < sc->n_mu; a++)
        for (int b = 0; b < sc->n_p; b++, k++) {
            jam_plan_point *q = &pts[k];
            q->mu = sc->mu_list[a];
            q->p = sc->p_list[b];
            double s1 = 0, s2 = 0;
            for (int i = 0; i < rs->n; i++)
                if (same(rs->r[i].mu, q->mu) && same(rs->r[i].p, q->p) &&
                    same(rs->r[i].n, sc->n)) {
                    q->seen++;
                    s1 += rs->r[i].steps;
                    s2 += rs->r[i].steps * rs->r[i].steps;
                }
            double R = sc->realizations, var_pack;
            if (q->seen >= MIN_SEEN) {
                q->steps = s1 / q->seen;
                double sd = sqrt(fmax(0, (s2 - q->seen * q->steps * q->steps) /
                                         (q->seen - 1)));
                var_pack = sd * sd;
                /* the measured mean's own error, and the packings to come */
                q->var_own = R * R * var_pack / q->seen + R * var_pack;
                q->cpu_max = q->steps + 2 * sd;
            } else {
                double x[NFEAT_MAX], m = 0;
                jam_plan_features(q->mu, q->p, sc->n, md.with_n, x);
                q->beyond = clamp_to_logs(&md, x);
                for (int i = 0; i < md.nfeat; i++) m += md.b[i] * x[i];
                double lns = ln10 * md.s;
                q->steps = pow(10, m) * exp(lns * lns / 2);
                var_pack = q->steps * q->steps * (exp(lns * lns) - 1);
                q->var_own = R * var_pack;
                for (int i = 0; i < md.nfeat; i++) q->grad[i] = R * q->steps * ln10 * x[i];
                q->cpu_max = pow(10, m + 2 * md.s);
            }
            double per_step = sc->n * ns * 1e-9;
            q->cpu = q->steps * per_step;
            q->cpu_total = R * q->cpu;
            q->var_own *= per_step * per_step;
            for (int i = 0; i < md.nfeat; i++) q->grad[i] *= per_step;
            q->cpu_max *= per_step;
        }
    double var = 0, g[NFEAT_MAX] = {0};
    for (k = 0; k < npt; k++) {
        pl->total += pts[k].cpu_total;
        var += pts[k].var_own;
        pl->longest = fmax(pl->longest, pts[k].cpu_max);
        pl->measured += pts[k].seen >= MIN_SEEN;
        pl->beyond += pts[k].beyond;
        for (int i = 0; i < md.nfeat; i++) g[i] += pts[k].grad[i];
    }
    /* the model's coefficients are shared by all its points: g^T C g */
    for (int i = 0; i < md.nfeat; i++)
        for (int j = 0; j < md.nfeat; j++) var += g[i] * md.cov[i][j] * g[j];
    pl->sd = sqrt(var);
    qsort(pts, (size_t)npt, sizeof *pts, by_cost);

    return JAM_OK;
}

void jam_plan_free(jam_plan *pl)
{
    free(pl->pts);
    pl->pts = NULL;
}

void jam_plan_print(FILE *out, const jam_plan *pl, const char *scene_path, const jam_scene *sc,
                    long jobs)
{
    const jam_plan_model *md = &pl->md;
    const jam_plan_point *pts = pl->pts;
    int npt = pl->npt;
    char b1[32], b2[32], b3[32], b4[32];
    fprintf(out, "plan for %s: N = %d, %d mu x %d p x %d realizations = %d packings\n",
            scene_path, sc->n, sc->n_mu, sc->n_p, sc->realizations, npt * sc->realizations);
    fprintf(out, "model: %d finished packings in the logs; log10 steps = %.3f %+.3f log10 p "
            "%+.3f m %+.3f m^2", md->nobs, md->b[0], md->b[1], md->b[2], md->b[3]);
    if (md->with_n) fprintf(out, " %+.3f log10 N", md->b[4]);
    fprintf(out, " (m = log10 mu), scatter %.2f dex\n", md->s);
    if (!md->with_n)
        fprintf(out, "note: the logs hold one N only: steps are taken as independent of N "
                "(only the cost per step scales with N)\n");
    if (md->n_mu < 3)
        fprintf(out, "note: the logs hold %d mu only: the quadratic in m is not determined "
                "between them, and beyond them each point is priced at the nearest\n",
                md->n_mu);
    fprintf(out, "ns per particle-step: %.1f (median of the logs%s)\n", pl->ns,
            pl->ns_same_n ? " at this N" : ", no packing at this N");
    fprintf(out, "%-10s %-10s %5s %12s %10s %12s\n", "mu", "p", "seen", "steps", "cpu_s",
            "cpu_s_all");
    for (int k = 0; k < npt; k++)
        fprintf(out, "%-10g %-10g %5d %12.3g %10.1f %12.0f\n", pts[k].mu, pts[k].p,
                pts[k].seen, pts[k].steps, pts[k].cpu, pts[k].cpu_total);
    double wall = fmax(pl->total / (double)jobs, pl->longest);
    fprintf(out, "%d of %d points measured, %d from the model\n", pl->measured, npt,
            npt - pl->measured);
    if (pl->beyond)
        fprintf(out, "note: %d of the model's points lie beyond the logs' range of mu: "
                "each is predicted at the nearest mu of that range\n", pl->beyond);
    fprintf(out, "plan: CPU %s +- %s; wall %s at -j%ld (longest packing ~%s)\n",
            hms(pl->total, b1, sizeof b1), hms(pl->sd, b2, sizeof b2),
            hms(wall, b3, sizeof b3), jobs, hms(pl->longest, b4, sizeof b4));
}

jam_status jam_plan_write_tsv(const jam_plan *pl, const char *scene_path, const char *tsv)
{
    static const char *const names[] = {"mu", "p_target", "seen", "steps", "cpu_s",
                                        "cpu_s_all"};
    static const char *const docs[] = {
        "1, friction coefficient", "E<d>, target pressure",
        "1, finished packings of this point in the logs",
        "steps, predicted per packing", "s, predicted CPU per packing",
        "s, predicted CPU of all its realizations"};
    jam_tsv_writer w;
    jam_status st = jam_tsv_open(&w, tsv);
    if (st) return st;
    jam_tsv_comment(&w, "tool: jam_plan");
    jam_tsv_comment(&w, "scene: %s", scene_path);
    jam_tsv_comment(&w, "cpu_total_s: %.6g", pl->total);
    jam_tsv_comment(&w, "cpu_sd_s: %.6g", pl->sd);
    if (pl->beyond)
        jam_tsv_comment(&w, "beyond_logs: %d model points predicted at the nearest mu "
                        "of the logs' range", pl->beyond);
    jam_tsv_columns(&w, 6, names, docs);
    for (int k = 0; k < pl->npt; k++) {
        const jam_plan_point *q = &pl->pts[k];
        double row[6] = {q->mu, q->p, q->seen, q->steps, q->cpu, q->cpu_total};
        jam_tsv_row(&w, row);
    }
    return jam_tsv_commit(&w);
}

void jam_plan_runs_free(jam_plan_runs *rs)
{
    free(rs->r);
    rs->r = NULL;
    rs->n = rs->cap = 0;
}
