/* extrapolate.c — the zero-pressure table (extrapolate.h). */
#include "extrapolate.h"

#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_text.h"
#include "fits.h"
#include "p0fit.h"
#include "quantities.h"
#include "student_t.h"
#include "version.h"

/* The quantities are the zero quantities of quantities.h, in its order;
 * their number, nx, and the table's columns, 2 + nx NPERX, are the table's
 * (the JAM_EXTRAPOLATE_N* constants: the shipped table's). */
static int zero_quantities(const jam_quantity **q)
{
    return jam_quantities(JAM_QT_ZERO, q);
}

const char *jam_extrapolate_x_name(int x)
{
    const jam_quantity *q[JAM_QUANTITY_MAX];
    return x >= 0 && x < zero_quantities(q) ? q[x]->name : NULL;
}

/* A quantity measured by a column of its own that every realization table
 * has and a converged realization holds finite (z n_m phi_pR phi_mR). */
static int required(const jam_quantity *q)
{
    return !q->optional && q->kind != JAM_Q_DISTANCE;
}

/* The realization column a quantity reads: its own, or the n_m a distance
 * is measured from. */
static const char *meas_name(const jam_quantity *q)
{
    return q->kind == JAM_Q_DISTANCE ? q->of : q->name;
}

void jam_extrapolate_col_name(char *buf, size_t n, const char *x, const char *suffix)
{
    size_t len = strlen(x);
    int sep = len > 0 && isdigit((unsigned char)x[len - 1]) && isdigit((unsigned char)suffix[0]);
    snprintf(buf, n, "%s%s%s", x, sep ? "_" : "", suffix);
}

#define Z975 JAM_STUDENT_T_Z975

/* Per X, in the order of JAM_EX_S_*: the column suffix and its doc (the
 * doc names X once or twice; the meaning goes with X0). */
static const struct { const char *suffix, *doc; } perx[JAM_EX_NPERX] = {
    {"0", "1, p -> 0 limit of %s (%s)"},
    {"0_se", "1, error of %s0: 95%% half-width / 1.96 (larger of _se_fit, _se_boot)"},
    {"0_se_fit", "1, t_{0.975,dof} x least-squares standard error of %s0, / 1.96"},
    {"0_se_boot", "1, bootstrap standard deviation of %s0 (realizations within each pressure)"},
    {"_amp", "1/(p unit)^beta, amplitude of %s(p) - %s0 = amp p^beta"},
    {"_amp_se", "1/(p unit)^beta, error of %s_amp (as %s0_se_fit)"},
    {"_beta", "1, fixed exponent beta of the fit (law)"},
    {"_np", "1, pressures in the fit: the lowest _np of the point's pressures"},
    {"_p_hi", "E<d> or k_n, largest pressure in the fit"},
    {"_dof", "1, degrees of freedom of the error: realizations - 2"},
    {"_lof_p", "1, lack-of-fit F-test p-value of the law on the range used"},
    {"_fit", "1, outcome: 1 ok, 2 law rejected on every range, 3 range untested, 0 no data"},
    {"_beta_free", "1, exponent with beta free, same range (check of %s_beta)"},
    {"_beta_free_se", "1, error of %s_beta_free (as %s0_se_fit)"},
};
#define NPERX JAM_EX_NPERX
/* room for the columns of every quantity */
#define MAXCOL (2 + JAM_QUANTITY_MAX * NPERX)

const char *jam_extrapolate_suffix(int s)
{
    return s >= 0 && s < NPERX ? perx[s].suffix : NULL;
}

jam_extrapolate_params jam_extrapolate_defaults(void)
{
    jam_extrapolate_params p = {0, 0, JAM_P0_DEFAULT_BOOT, JAM_EXTRAPOLATE_DEFAULT_SEED, INFINITY};
    return p;
}

/* The two tables carry mu and p as "%.10g" of the same scene values, so
 * they compare equal after parsing; the relative slack only forgives a
 * table written with more digits. */
static int same_value(double a, double b)
{
    return fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b));
}

/* Per-mu generator seed: derived from the base seed and the bits of mu
 * (splitmix64), so a point's bootstrap does not change when other mu are
 * added to or removed from the scene. */
unsigned long jam_extrapolate_mu_seed(unsigned long base, double mu)
{
    uint64_t bits;
    memcpy(&bits, &mu, sizeof bits);
    uint64_t z = bits ^ ((uint64_t)base * 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return (unsigned long)(z & 0xffffffffUL);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void jam_extrapolate_group_free(jam_extrapolate_group *g)
{
    if (g->rrow)
        for (int j = 0; j < g->np; j++) free(g->rrow[j]);
    free(g->rrow);
    free(g->prow);
    free(g->p);
    free(g->nr);
    memset(g, 0, sizeof *g);
}

jam_status jam_extrapolate_group_build(const jam_extrapolate_input *in, double p_max,
                                       double mu, jam_extrapolate_group *g)
{
    const jam_tsv_table *pt = &in->pt, *rt = &in->rt;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int nx = zero_quantities(q);
    memset(g, 0, sizeof *g);
    int n = 0;
    for (int r = 0; r < pt->nrows; r++)
        if (jam_tsv_table_get(pt, r, in->p_mu) == mu &&
            jam_tsv_table_get(pt, r, in->p_p) <= p_max)
            n++;
    g->prow = malloc((size_t)(n ? n : 1) * sizeof *g->prow);
    g->p = malloc((size_t)(n ? n : 1) * sizeof *g->p);
    g->nr = calloc((size_t)(n ? n : 1), sizeof *g->nr);
    g->rrow = calloc((size_t)(n ? n : 1), sizeof *g->rrow);
    if (!g->prow || !g->p || !g->nr || !g->rrow)
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    /* Insertion in p order (a handful of pressures per mu). */
    for (int r = 0; r < pt->nrows; r++) {
        if (jam_tsv_table_get(pt, r, in->p_mu) != mu) continue;
        double p = jam_tsv_table_get(pt, r, in->p_p);
        if (!(p <= p_max)) continue;
        if (!(p > 0))
            return JAM_FAIL(JAM_ERR_INPUT, "%s: mu = %g: p_target = %g (must be > 0)",
                            in->points_path, mu, p);
        int k = g->np++;
        while (k > 0 && g->p[k - 1] > p) {
            g->p[k] = g->p[k - 1];
            g->prow[k] = g->prow[k - 1];
            k--;
        }
        if (k > 0 && g->p[k - 1] == p)
            return JAM_FAIL(JAM_ERR_INPUT, "%s: two rows for mu = %g, p_target = %g",
                            in->points_path, mu, p);
        g->p[k] = p;
        g->prow[k] = r;
    }
    for (int j = 0; j < g->np; j++) {
        int cnt = 0;
        for (int r = 0; r < rt->nrows; r++)
            if (same_value(jam_tsv_table_get(rt, r, in->r_mu), mu) &&
                same_value(jam_tsv_table_get(rt, r, in->r_p), g->p[j]) &&
                jam_tsv_table_get(rt, r, in->r_conv) != 0)
                cnt++;
        double nreal = jam_tsv_table_get(pt, g->prow[j], in->p_nreal);
        if (cnt == 0)
            return JAM_FAIL(JAM_ERR_INPUT,
                            "%s: no converged realization for mu = %g, p_target = %g",
                            in->reals_path, mu, g->p[j]);
        if (nreal != cnt)
            return JAM_FAIL(JAM_ERR_INPUT,
                            "mu = %g, p_target = %g: %s says n_real = %g but %s has "
                            "%d converged realizations: the tables are not from the "
                            "same run",
                            mu, g->p[j], in->points_path, nreal, in->reals_path, cnt);
        g->rrow[j] = malloc((size_t)cnt * sizeof *g->rrow[j]);
        if (!g->rrow[j]) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        g->nr[j] = 0;
        for (int r = 0; r < rt->nrows; r++)
            if (same_value(jam_tsv_table_get(rt, r, in->r_mu), mu) &&
                same_value(jam_tsv_table_get(rt, r, in->r_p), g->p[j]) &&
                jam_tsv_table_get(rt, r, in->r_conv) != 0) {
                /* the rules may be NaN (jam_extrapolate_mu says why) */
                for (int x = 0; x < nx; x++)
                    if (required(q[x]) && !isfinite(jam_tsv_table_get(rt, r, in->r_x[x])))
                        return JAM_FAIL(JAM_ERR_INPUT,
                                        "%s: data row %d (mu = %g, p_target = %g, "
                                        "converged): %s is %g",
                                        in->reals_path, r + 1, mu, g->p[j], q[x]->name,
                                        jam_tsv_table_get(rt, r, in->r_x[x]));
                g->rrow[j][g->nr[j]++] = r;
            }
    }
    return JAM_OK;
}

/* Value of quantity Q (the table's X-th) for one realization row. */
static double real_value(const jam_extrapolate_input *in, int r, int x, const jam_quantity *q)
{
    const jam_tsv_table *rt = &in->rt;
    double v = jam_tsv_table_get(rt, r, in->r_x[x]);
    return q->kind != JAM_Q_DISTANCE ? v : jam_tsv_table_get(rt, r, in->r_z) - 3.0 - v;
}

/* Why an optional quantity (a counting rule) cannot be extrapolated at
 * this mu (NULL: it can): its column is absent, or a converged realization
 * has no value. */
static const char *rule_missing(const jam_extrapolate_input *in, const jam_extrapolate_group *g,
                                int x, const jam_quantity *q, char *buf, size_t n)
{
    if (in->r_x[x] < 0) {
        snprintf(buf, n, "%s has no column %s (made before the counting rules)",
                 in->reals_path, meas_name(q));
        return buf;
    }
    for (int j = 0; j < g->np; j++)
        for (int k = 0; k < g->nr[j]; k++)
            if (!isfinite(real_value(in, g->rrow[j][k], x, q))) {
                snprintf(buf, n, "%s is nan in a converged realization at p = %.10g "
                         "(jam_extract says why)", meas_name(q), g->p[j]);
                return buf;
            }
    return NULL;
}

/* The exponent fitted freely on the range the rule chose: means with errors
 * sigma/sqrt(n_j), sigma the pooled residual sd of the fixed-exponent fit
 * (the same estimates as least squares over every realization); the error
 * gets the same Student-t factor as X0.  No exponent (NaN) comes with its
 * reason in WHY (N bytes), so that the table says it and a verdict can;
 * only running out of memory is an error. */
static jam_status free_exponent(const jam_p0fit *f, const jam_extrapolate_group *g,
                                double *const *y, double *out_beta, double *out_se,
                                char *why, size_t n)
{
    *out_beta = *out_se = NAN;
    why[0] = '\0';
    int k = f->np;
    if (f->status == JAM_P0_NO_DATA) return JAM_OK;   /* X_fit's comment says why */
    if (f->exact) {
        snprintf(why, n, "every realization equal: no exponent to fit");
        return JAM_OK;
    }
    if (k < 3) {
        snprintf(why, n, "%d pressures in the range: a free exponent needs 3", k);
        return JAM_OK;
    }
    if (!(f->sigma > 0)) {
        snprintf(why, n, "no scatter about the fixed-exponent fit: no error bar");
        return JAM_OK;
    }
    if (f->n - 3 < 1) {
        snprintf(why, n, "%d realizations: a free exponent needs 4 for an error bar", f->n);
        return JAM_OK;
    }
    double *mean = malloc(2 * (size_t)k * sizeof *mean), *se = mean ? mean + k : NULL;
    if (!mean) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int j = 0; j < k; j++) {
        double s = 0;
        for (int r = 0; r < g->nr[j]; r++) s += y[j][r];
        mean[j] = s / g->nr[j];
        se[j] = f->sigma / sqrt((double)g->nr[j]);
    }
    jam_fit ff;
    jam_status st = jam_fit_power_free(k, g->p, mean, se, JAM_EXTRAPOLATE_BETA_FREE_LO,
                                       JAM_EXTRAPOLATE_BETA_FREE_HI, &ff);
    free(mean);
    if (st == JAM_ERR_NOMEM) return st;
    if (st) {
        /* (the message without its locations: it lands in a table) */
        snprintf(why, n, "lowest %d pressures: %s", k, jam_last_error_text());
        return JAM_OK;
    }
    *out_beta = ff.par[JAM_POW_BETA];
    *out_se = jam_student_t_975(f->n - 3) * ff.se[JAM_POW_BETA] / Z975;
    return JAM_OK;
}

jam_status jam_extrapolate_mu(const jam_extrapolate_input *in, const jam_extrapolate_params *o,
                              double mu, jam_tsv_writer *w, double *row)
{
    jam_extrapolate_group g;
    jam_status st = jam_extrapolate_group_build(in, o->p_max, mu, &g);
    double *vals = NULL, **y = NULL;
    if (st) goto done;
    const int np = g.np;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    const int nx = zero_quantities(q);
    row[0] = mu;
    row[1] = np;
    for (int k = 2; k < 2 + nx * NPERX; k++) row[k] = NAN;
    int ntot = 0;
    for (int j = 0; j < np; j++) ntot += g.nr[j];
    vals = malloc((size_t)(ntot ? ntot : 1) * sizeof *vals);
    y = malloc((size_t)(np ? np : 1) * sizeof *y);
    if (!vals || !y) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int x = 0; x < nx; x++) {
        double *out = row + 2 + x * NPERX;
        /* linear springs: every quantity goes as p^(1/2) */
        const double beta = o->linear ? 0.5 : q[x]->beta_hertz;
        const char *xname = q[x]->name;
        char why[400];
        if (q[x]->optional && rule_missing(in, &g, x, q[x], why, sizeof why)) {
            out[JAM_EX_S_BETA] = beta;
            out[JAM_EX_S_FIT] = JAM_P0_NO_DATA;
            out[JAM_EX_S_NP] = 0;
            jam_tsv_comment(w, "%s_fit mu=%.10g: no data: %s", xname, mu, why);
            continue;
        }
        double *v = vals;
        for (int j = 0; j < np; j++) {
            y[j] = v;
            for (int k = 0; k < g.nr[j]; k++) *v++ = real_value(in, g.rrow[j][k], x, q[x]);
        }
        jam_p0fit_params par = jam_p0fit_defaults(beta);
        par.choose_range = !o->all_pressures;
        par.n_boot = o->boot;
        par.seed = jam_extrapolate_mu_seed(o->seed ^ (unsigned long)(x * 0x51ED27UL), mu);
        jam_p0fit f;
        if ((st = jam_p0fit_run(np, g.p, g.nr, (const double *const *)y, &par, &f))) {
            st = JAM_FAIL(st, "mu = %g, %s: %s", mu, xname, jam_last_error());
            goto done;
        }
        out[JAM_EX_S_BETA] = beta;
        out[JAM_EX_S_FIT] = f.status;
        out[JAM_EX_S_NP] = f.np;
        out[JAM_EX_S_PHI] = f.p_hi;
        out[JAM_EX_S_DOF] = f.dof;
        out[JAM_EX_S_LOF] = f.lof_p;
        jam_tsv_comment(w, "%s_fit mu=%.10g: %s", xname, mu, f.why);
        if (f.status == JAM_P0_NO_DATA) continue;
        out[JAM_EX_S_X0] = f.x0;
        out[JAM_EX_S_SE] = f.x0_se;
        out[JAM_EX_S_SE_FIT] = f.x0_se_fit;
        out[JAM_EX_S_SE_BOOT] = f.x0_se_boot;
        out[JAM_EX_S_AMP] = f.amp;
        out[JAM_EX_S_AMP_SE] = f.amp_se;
        if ((st = free_exponent(&f, &g, y, &out[JAM_EX_S_BFREE], &out[JAM_EX_S_BFREE_SE], why,
                                sizeof why)))
            goto done;
        if (why[0]) jam_tsv_comment(w, "%s_beta_free mu=%.10g: %s", xname, mu, why);
    }
done:
    free(vals);
    free(y);
    jam_extrapolate_group_free(&g);
    return st;
}

jam_status jam_extrapolate_input_read(const char *points, const char *reals,
                                      jam_extrapolate_input *in)
{
    memset(in, 0, sizeof *in);
    in->points_path = points;
    in->reals_path = reals;
    jam_tsv_table *pt = &in->pt, *rt = &in->rt;
    jam_status st = jam_tsv_table_read(points, pt);
    if (!st) st = jam_tsv_table_read(reals, rt);
    if (st) goto done;
    if ((st = jam_tsv_table_require_col(pt, points, "mu", &in->p_mu)) ||
        (st = jam_tsv_table_require_col(pt, points, "p_target", &in->p_p)) ||
        (st = jam_tsv_table_require_col(pt, points, "n_real", &in->p_nreal)) ||
        (st = jam_tsv_table_require_col(rt, reals, "mu", &in->r_mu)) ||
        (st = jam_tsv_table_require_col(rt, reals, "p_target", &in->r_p)) ||
        (st = jam_tsv_table_require_col(rt, reals, "converged", &in->r_conv)))
        goto done;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int nx = zero_quantities(q);
    for (int x = 0; x < nx; x++) {
        if (!required(q[x]))
            continue;
        /* X_se is not used, but a point table without it is not one */
        char se_name[64];
        int c_se;
        snprintf(se_name, sizeof se_name, "%s_se", q[x]->name);
        if ((st = jam_tsv_table_require_col(pt, points, q[x]->name, &c_se)) ||
            (st = jam_tsv_table_require_col(pt, points, se_name, &c_se)) ||
            (st = jam_tsv_table_require_col(rt, reals, q[x]->name, &in->r_x[x])))
            goto done;
    }
    /* the distances read z and their n_m; the optional columns may be
     * absent (-1): their fits say so */
    if ((st = jam_tsv_table_require_col(rt, reals, "z", &in->r_z)))
        goto done;
    for (int x = 0; x < nx; x++)
        if (!required(q[x]))
            in->r_x[x] = jam_tsv_table_col(rt, meas_name(q[x]));
    if (pt->nrows == 0) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no points", points);
        goto done;
    }
    for (int r = 0; r < pt->nrows; r++)
        if (!isfinite(jam_tsv_table_get(pt, r, in->p_mu)) ||
            jam_tsv_table_get(pt, r, in->p_mu) < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: data row %d: mu = %g", points,
                          r + 1, jam_tsv_table_get(pt, r, in->p_mu));
            goto done;
        }
done:
    if (st) jam_extrapolate_input_free(in);
    return st;
}

void jam_extrapolate_input_free(jam_extrapolate_input *in)
{
    jam_tsv_table_free(&in->pt);
    jam_tsv_table_free(&in->rt);
}

jam_status jam_extrapolate_mus(const jam_extrapolate_input *in, double **mus, int *nmu)
{
    const jam_tsv_table *pt = &in->pt;
    double *m = malloc((size_t)(pt->nrows ? pt->nrows : 1) * sizeof *m);
    *mus = m;
    *nmu = 0;
    if (!m)
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int r = 0; r < pt->nrows; r++) m[r] = jam_tsv_table_get(pt, r, in->p_mu);
    qsort(m, (size_t)pt->nrows, sizeof *m, cmp_double);
    for (int r = 0; r < pt->nrows; r++)
        if (*nmu == 0 || m[r] != m[*nmu - 1]) m[(*nmu)++] = m[r];
    return JAM_OK;
}

/* The table's provenance and the choices it was made with. */
static void write_comments(jam_tsv_writer *w, const jam_extrapolate_input *in,
                           const jam_extrapolate_params *o)
{
    jam_tsv_comment(w, "tool: jam_extrapolate");
    jam_tsv_comment(w, "code_version: %s", jam_code_version());
    jam_tsv_input(w, "inputs", in->points_path, "");
    jam_tsv_input(w, "inputs", in->reals_path, "");
    jam_tsv_comment(w, "law: %s", o->linear ? "linear" : "hertz");
    jam_tsv_comment(w, "model: X(p) = X0 + amp * p^beta, p = p_target, least squares "
                    "over the converged realizations, beta fixed by the law (X_beta)");
    jam_tsv_comment(w, "errors: X0_se = max(t_{0.975, N-2} se_ls, sd_boot) (95%% "
                    "half-width / 1.96); bootstrap %ld resamples of the realizations "
                    "within each pressure, gsl_rng_mt19937, base seed %lu, one stream "
                    "per mu and X", o->boot, o->seed);
    if (o->all_pressures)
        jam_tsv_comment(w, "range: all pressures");
    else
        jam_tsv_comment(w, "range: rule: the longest run of lowest pressures (>= %d) "
                        "whose lack-of-fit F-test p-value is >= %g", JAM_P0_MIN_PRESSURES,
                        JAM_P0_ACCEPT_P);
    if (isfinite(o->p_max)) jam_tsv_comment(w, "p_max: %.10g", o->p_max);
    else jam_tsv_comment(w, "p_max: inf (all pressures are candidates)");
    jam_tsv_comment(w, "counting rules: n_m_<rule> and dml_<rule> = z - 3 - n_m_<rule> per "
                    "packing, rule e<eps> (m >= 1 - eps) or jump (docs/MODEL.md, 'Definitions'); "
                    "X0 is written X_0 where X ends in a digit (n_m_e1e-2_0)");
    jam_tsv_comment(w, "beta_free: exponent fitted freely on the range used, searched "
                    "in [%g, %g]", JAM_EXTRAPOLATE_BETA_FREE_LO, JAM_EXTRAPOLATE_BETA_FREE_HI);
}

jam_status jam_extrapolate_write(const char *points, const char *reals,
                                 const jam_extrapolate_params *o, const char *out)
{
    jam_extrapolate_input in;
    jam_tsv_writer w = {0};
    double *mus = NULL, *rows = NULL;
    char *names[MAXCOL] = {0}, *docs[MAXCOL] = {0};
    const jam_quantity *q[JAM_QUANTITY_MAX];
    const int nx = zero_quantities(q), ncol = 2 + nx * NPERX;
    int nmu = 0;
    jam_status st = jam_extrapolate_input_read(points, reals, &in);
    if (st) return st;
    if ((st = jam_extrapolate_mus(&in, &mus, &nmu))) goto done;
    if ((st = jam_tsv_open(&w, out))) goto done;
    write_comments(&w, &in, o);
    names[0] = strdup("mu");
    docs[0] = strdup("1, friction coefficient");
    names[1] = strdup("n_p");
    docs[1] = strdup("1, pressures available (p_target <= p_max)");
    for (int x = 0; x < nx; x++)
        for (int k = 0; k < NPERX; k++) {
            int c = jam_extrapolate_col(x, k);
            const char *xname = q[x]->name;
            char cname[128];
            jam_extrapolate_col_name(cname, sizeof cname, xname, perx[k].suffix);
            names[c] = strdup(cname);
            char fmt[400];
            snprintf(fmt, sizeof fmt, "%s", perx[k].doc);
            /* each doc names X once or twice; the meaning goes with X0 */
            if (asprintf(&docs[c], fmt, xname, k == JAM_EX_S_X0 ? q[x]->zero_doc : xname) < 0)
                docs[c] = NULL;
        }
    for (int c = 0; c < ncol; c++)
        if (!names[c] || !docs[c]) {
            st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
            goto done;
        }

    /* Fit first, write after: the reasons (comments) precede the header. */
    rows = malloc((size_t)nmu * (size_t)ncol * sizeof *rows);
    if (!rows) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int m = 0; m < nmu && !st; m++)
        st = jam_extrapolate_mu(&in, o, mus[m], &w, rows + (size_t)m * ncol);
    if (!st) {
        jam_tsv_columns(&w, ncol, (const char *const *)names, (const char *const *)docs);
        for (int m = 0; m < nmu; m++) jam_tsv_row(&w, rows + (size_t)m * ncol);
        st = jam_tsv_commit(&w);
    }

done:
    if (st && w.tmp) jam_tsv_abort(&w);
    for (int c = 0; c < ncol; c++) {
        free(names[c]);
        free(docs[c]);
    }
    free(rows);
    free(mus);
    jam_extrapolate_input_free(&in);
    return st;
}
