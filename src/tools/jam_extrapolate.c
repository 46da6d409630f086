/* jam_extrapolate — p -> 0 extrapolation per friction coefficient
 * (pipeline/FORMATS.md §5; the lines of Fig. 3d-f and the black squares of
 * Fig. 1 of Shundyak, van Hecke & van Saarloos 2007).
 *
 * For each mu and each X in {z, n_m, phi_pR, phi_mR, dml}, with
 * dml = z - 3 - n_m the distance of a packing from the generalised
 * isostaticity (marginal) line, measured packing by packing:
 *   X(p) = X0 + amp p^beta, beta fixed by the contact law (the paper:
 *   z, phi_-R ~ p^{1/3} and phi_+R ~ p^{2/3} for Hertz; p^{1/2} for linear
 *   springs; n_m and dml follow z, 1/3), fitted over the realizations with
 *   the range rule and error bars of src/lib/p0fit.h;
 *   beta_free: the same law with the exponent free, on the same range, as a
 *   check of beta.
 * The abscissa is the point's target pressure p_target (the controller holds
 * the measured pressure to 1e-4 of it; using the target keeps the points
 * and the realizations keyed by the same value). */
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fits.h"
#include "p0fit.h"
#include "parse_num.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

/* Measured per packing (realizations.tsv columns), then derived ones. */
#define NMEAS 4
#define NX 5
enum { X_Z, X_NM, X_PHIP, X_PHIM, X_DML };
static const char *const xname[NX] = {"z", "n_m", "phi_pR", "phi_mR", "dml"};
static const char *const xmeaning[NX] = {
    "contact number of the rattler-free network",
    "fully mobilised contacts per non-rattler",
    "packing fraction, rattlers included",
    "packing fraction, rattlers excluded",
    "distance to the marginal line z - 3 - n_m, per packing"};
/* Exponents in p (paper Fig. 3d-f and text; docs/MODEL.md). */
static const double beta_hertz[NX] = {1.0 / 3, 1.0 / 3, 2.0 / 3, 1.0 / 3, 1.0 / 3};
static const double beta_linear[NX] = {0.5, 0.5, 0.5, 0.5, 0.5};

#define DEFAULT_SEED 20070101UL   /* fixed: the bootstrap is reproducible */
#define BETA_FREE_LO 0.02         /* exponent search range of the free fit */
#define BETA_FREE_HI 5.0
#define Z975 1.959963984540054

#define PERX(X)                                                                   \
    X("0", "1, p -> 0 limit of %s (%s)")                                          \
    X("0_se", "1, error of %s0: 95%% half-width / 1.96 (larger of _se_fit, _se_boot)") \
    X("0_se_fit", "1, t_{0.975,dof} x least-squares standard error of %s0, / 1.96")   \
    X("0_se_boot", "1, bootstrap standard deviation of %s0 (realizations within each pressure)") \
    X("_amp", "1/(p unit)^beta, amplitude of %s(p) - %s0 = amp p^beta")           \
    X("_amp_se", "1/(p unit)^beta, error of %s_amp (as %s0_se_fit)")               \
    X("_beta", "1, fixed exponent beta of the fit (law)")                          \
    X("_np", "1, pressures in the fit: the lowest _np of the point's pressures")   \
    X("_p_hi", "E<d> or k_n, largest pressure in the fit")                         \
    X("_dof", "1, degrees of freedom of the error: realizations - 2")              \
    X("_lof_p", "1, lack-of-fit F-test p-value of the law on the range used")      \
    X("_fit", "1, outcome: 1 ok, 2 law rejected on every range, 3 range untested, 0 no data") \
    X("_beta_free", "1, exponent with beta free, same range (check of %s_beta)")   \
    X("_beta_free_se", "1, error of %s_beta_free (as %s0_se_fit)")
#define AS_SUFFIX(s, d) s,
#define AS_DOC(s, d) d,
static const char *const suffix[] = {PERX(AS_SUFFIX)};
static const char *const suffix_doc[] = {PERX(AS_DOC)};
#define NPERX ((int)(sizeof suffix / sizeof suffix[0]))
enum { S_X0, S_SE, S_SE_FIT, S_SE_BOOT, S_AMP, S_AMP_SE, S_BETA, S_NP, S_PHI,
       S_DOF, S_LOF, S_FIT, S_BFREE, S_BFREE_SE };

static const char *usage_text =
    "usage: jam_extrapolate --points POINTS.tsv --realizations REAL.tsv -o ZERO.tsv\n"
    "                       [--law hertz|linear] [--range rule|all] [--p-max P]\n"
    "                       [--boot N] [--seed S]\n"
    "Extrapolate z, n_m, phi_pR, phi_mR and dml = z - 3 - n_m to p -> 0 for every\n"
    "mu of POINTS.tsv: X(p) = X0 + amp p^beta, beta fixed by the law (hertz 1/3,\n"
    "phi_pR 2/3; linear 1/2), least squares over the converged realizations of\n"
    "REAL.tsv (src/lib/p0fit.h).  X0_se is the 95% half-width / 1.96, the larger\n"
    "of the Student-t least-squares error and the bootstrap over realizations.\n"
    "  --points FILE        scene point table (FORMATS.md §3/§4)\n"
    "  --realizations FILE  scene per-packing table (FORMATS.md §2/§4)\n"
    "  -o, --output FILE    zero-pressure table (FORMATS.md §5)\n"
    "  --law hertz|linear   contact law of the scene (default hertz)\n"
    "  --range rule|all     rule (default): the longest run of lowest pressures\n"
    "                       (>= 3) whose lack-of-fit p-value is >= 0.01; all:\n"
    "                       every pressure\n"
    "  --p-max P            only points with p_target <= P are candidates\n"
    "  --boot N             bootstrap resamples (default 1000; >= 2)\n"
    "  --seed S             mt19937 base seed (default 20070101); each mu and X\n"
    "                       gets its own stream derived from S and mu\n"
    "  -h, --help           this text\n"
    "A series that cannot be extrapolated (no data, law rejected, untested) is\n"
    "written with its outcome in X_fit and its reason as a comment, never as\n"
    "a failure of the tool.\n"
    "exit: 0 ok, 2 usage, 3 bad input, 4 I/O error, 5 numerical failure,\n"
    "      8 out of memory\n";

typedef struct {
    const char *points, *reals, *out;
    int linear, all_pressures;
    long boot;
    unsigned long seed;
    double p_max;
} options;

typedef struct {
    int ncols;
    int c_mu, c_p, c_nreal, c_x[NMEAS], c_se[NMEAS];
} point_cols;

typedef struct {
    int c_mu, c_p, c_conv, c_x[NMEAS];
} real_cols;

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
static unsigned long mu_seed(unsigned long base, double mu)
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

/* Everything about one mu: its points (sorted by p) and, for each point,
 * the row numbers of its converged realizations. */
typedef struct {
    int np;
    int *prow;        /* row in the point table          */
    double *p;        /* p_target                         */
    int *nr;          /* converged realizations per point */
    int **rrow;       /* their rows in the realization table */
} mu_group;

static void group_free(mu_group *g)
{
    if (g->rrow)
        for (int j = 0; j < g->np; j++) free(g->rrow[j]);
    free(g->rrow);
    free(g->prow);
    free(g->p);
    free(g->nr);
    memset(g, 0, sizeof *g);
}

static jam_status build_group(const options *o, const jam_tsv_table *pt,
                              const point_cols *pc, const jam_tsv_table *rt,
                              const real_cols *rc, double mu, mu_group *g)
{
    memset(g, 0, sizeof *g);
    int n = 0;
    for (int r = 0; r < pt->nrows; r++)
        if (jam_tsv_table_get(pt, r, pc->c_mu) == mu &&
            jam_tsv_table_get(pt, r, pc->c_p) <= o->p_max)
            n++;
    g->prow = malloc((size_t)(n ? n : 1) * sizeof *g->prow);
    g->p = malloc((size_t)(n ? n : 1) * sizeof *g->p);
    g->nr = calloc((size_t)(n ? n : 1), sizeof *g->nr);
    g->rrow = calloc((size_t)(n ? n : 1), sizeof *g->rrow);
    if (!g->prow || !g->p || !g->nr || !g->rrow)
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    /* Insertion in p order (a handful of pressures per mu). */
    for (int r = 0; r < pt->nrows; r++) {
        if (jam_tsv_table_get(pt, r, pc->c_mu) != mu) continue;
        double p = jam_tsv_table_get(pt, r, pc->c_p);
        if (!(p <= o->p_max)) continue;
        if (!(p > 0))
            return JAM_FAIL(JAM_ERR_INPUT, "%s: mu = %g: p_target = %g (must be > 0)",
                            o->points, mu, p);
        int k = g->np++;
        while (k > 0 && g->p[k - 1] > p) {
            g->p[k] = g->p[k - 1];
            g->prow[k] = g->prow[k - 1];
            k--;
        }
        if (k > 0 && g->p[k - 1] == p)
            return JAM_FAIL(JAM_ERR_INPUT, "%s: two rows for mu = %g, p_target = %g",
                            o->points, mu, p);
        g->p[k] = p;
        g->prow[k] = r;
    }
    for (int j = 0; j < g->np; j++) {
        int cnt = 0;
        for (int r = 0; r < rt->nrows; r++)
            if (same_value(jam_tsv_table_get(rt, r, rc->c_mu), mu) &&
                same_value(jam_tsv_table_get(rt, r, rc->c_p), g->p[j]) &&
                jam_tsv_table_get(rt, r, rc->c_conv) != 0)
                cnt++;
        double nreal = jam_tsv_table_get(pt, g->prow[j], pc->c_nreal);
        if (cnt == 0)
            return JAM_FAIL(JAM_ERR_INPUT,
                            "%s: no converged realization for mu = %g, p_target = %g",
                            o->reals, mu, g->p[j]);
        if (nreal != cnt)
            return JAM_FAIL(JAM_ERR_INPUT,
                            "mu = %g, p_target = %g: %s says n_real = %g but %s has "
                            "%d converged realizations: the tables are not from the "
                            "same run",
                            mu, g->p[j], o->points, nreal, o->reals, cnt);
        g->rrow[j] = malloc((size_t)cnt * sizeof *g->rrow[j]);
        if (!g->rrow[j]) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        g->nr[j] = 0;
        for (int r = 0; r < rt->nrows; r++)
            if (same_value(jam_tsv_table_get(rt, r, rc->c_mu), mu) &&
                same_value(jam_tsv_table_get(rt, r, rc->c_p), g->p[j]) &&
                jam_tsv_table_get(rt, r, rc->c_conv) != 0) {
                for (int x = 0; x < NMEAS; x++)
                    if (!isfinite(jam_tsv_table_get(rt, r, rc->c_x[x])))
                        return JAM_FAIL(JAM_ERR_INPUT,
                                        "%s: data row %d (mu = %g, p_target = %g, "
                                        "converged): %s is %g",
                                        o->reals, r + 1, mu, g->p[j], xname[x],
                                        jam_tsv_table_get(rt, r, rc->c_x[x]));
                g->rrow[j][g->nr[j]++] = r;
            }
    }
    return JAM_OK;
}

/* Output row layout: mu, n_p, then NPERX columns per X. */
#define NCOL (2 + NX * NPERX)

/* Value of X for one realization row. */
static double real_value(const jam_tsv_table *rt, const real_cols *rc, int r, int x)
{
    if (x < NMEAS) return jam_tsv_table_get(rt, r, rc->c_x[x]);
    return jam_tsv_table_get(rt, r, rc->c_x[X_Z]) - 3.0 - jam_tsv_table_get(rt, r, rc->c_x[X_NM]);
}

/* The exponent fitted freely on the range the rule chose: means with errors
 * sigma/sqrt(n_j), sigma the pooled residual sd of the fixed-exponent fit
 * (the same estimates as least squares over every realization); the error
 * gets the same Student-t factor as X0. */
static void free_exponent(const jam_p0fit *f, const mu_group *g, double *const *y,
                          double *out_beta, double *out_se)
{
    *out_beta = *out_se = NAN;
    int k = f->np;
    if (f->status == JAM_P0_NO_DATA || f->exact || k < 3 || !(f->sigma > 0) ||
        f->n - 3 < 1)
        return;
    double *mean = malloc(2 * (size_t)k * sizeof *mean), *se = mean ? mean + k : NULL;
    if (!mean) return;   /* NaN: the check is not made (said by the NaN) */
    for (int j = 0; j < k; j++) {
        double s = 0;
        for (int r = 0; r < g->nr[j]; r++) s += y[j][r];
        mean[j] = s / g->nr[j];
        se[j] = f->sigma / sqrt((double)g->nr[j]);
    }
    jam_fit ff;
    if (jam_fit_power_free(k, g->p, mean, se, BETA_FREE_LO, BETA_FREE_HI, &ff) == JAM_OK) {
        *out_beta = ff.par[JAM_POW_BETA];
        *out_se = jam_t975(f->n - 3) * ff.se[JAM_POW_BETA] / Z975;
    }
    free(mean);
}

static jam_status do_mu(const options *o, const jam_tsv_table *pt, const point_cols *pc,
                        const jam_tsv_table *rt, const real_cols *rc, double mu,
                        jam_tsv_writer *w, double *row)
{
    mu_group g;
    jam_status st = build_group(o, pt, pc, rt, rc, mu, &g);
    double *vals = NULL, **y = NULL;
    if (st) goto done;
    const int np = g.np;
    const double *beta = o->linear ? beta_linear : beta_hertz;
    row[0] = mu;
    row[1] = np;
    for (int k = 2; k < NCOL; k++) row[k] = NAN;
    int ntot = 0;
    for (int j = 0; j < np; j++) ntot += g.nr[j];
    vals = malloc((size_t)(ntot ? ntot : 1) * sizeof *vals);
    y = malloc((size_t)(np ? np : 1) * sizeof *y);
    if (!vals || !y) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int x = 0; x < NX; x++) {
        double *out = row + 2 + x * NPERX;
        double *v = vals;
        for (int j = 0; j < np; j++) {
            y[j] = v;
            for (int k = 0; k < g.nr[j]; k++) *v++ = real_value(rt, rc, g.rrow[j][k], x);
        }
        jam_p0fit_params par = jam_p0fit_defaults(beta[x]);
        par.choose_range = !o->all_pressures;
        par.n_boot = o->boot;
        par.seed = mu_seed(o->seed ^ (unsigned long)(x * 0x51ED27UL), mu);
        jam_p0fit f;
        if ((st = jam_p0fit_run(np, g.p, g.nr, (const double *const *)y, &par, &f))) {
            st = JAM_FAIL(st, "mu = %g, %s: %s", mu, xname[x], jam_last_error());
            goto done;
        }
        out[S_BETA] = beta[x];
        out[S_FIT] = f.status;
        out[S_NP] = f.np;
        out[S_PHI] = f.p_hi;
        out[S_DOF] = f.dof;
        out[S_LOF] = f.lof_p;
        jam_tsv_comment(w, "%s_fit mu=%.10g: %s", xname[x], mu, f.why);
        if (f.status == JAM_P0_NO_DATA) continue;
        out[S_X0] = f.x0;
        out[S_SE] = f.x0_se;
        out[S_SE_FIT] = f.x0_se_fit;
        out[S_SE_BOOT] = f.x0_se_boot;
        out[S_AMP] = f.amp;
        out[S_AMP_SE] = f.amp_se;
        free_exponent(&f, &g, y, &out[S_BFREE], &out[S_BFREE_SE]);
    }
done:
    free(vals);
    free(y);
    group_free(&g);
    return st;
}

static jam_status run(const options *o)
{
    jam_tsv_table pt = {0}, rt = {0};
    jam_tsv_writer w = {0};
    double *mus = NULL, *rows = NULL;
    char *names[NCOL] = {0}, *docs[NCOL] = {0};
    jam_status st = jam_tsv_table_read(o->points, &pt);
    if (st) goto done;
    st = jam_tsv_table_read(o->reals, &rt);
    if (st) goto done;

    point_cols pc;
    real_cols rc;
    if ((st = jam_tsv_table_require_col(&pt, o->points, "mu", &pc.c_mu)) ||
        (st = jam_tsv_table_require_col(&pt, o->points, "p_target", &pc.c_p)) ||
        (st = jam_tsv_table_require_col(&pt, o->points, "n_real", &pc.c_nreal)) ||
        (st = jam_tsv_table_require_col(&rt, o->reals, "mu", &rc.c_mu)) ||
        (st = jam_tsv_table_require_col(&rt, o->reals, "p_target", &rc.c_p)) ||
        (st = jam_tsv_table_require_col(&rt, o->reals, "converged", &rc.c_conv)))
        goto done;
    for (int x = 0; x < NMEAS; x++) {
        char se_name[64];
        snprintf(se_name, sizeof se_name, "%s_se", xname[x]);
        if ((st = jam_tsv_table_require_col(&pt, o->points, xname[x], &pc.c_x[x])) ||
            (st = jam_tsv_table_require_col(&pt, o->points, se_name, &pc.c_se[x])) ||
            (st = jam_tsv_table_require_col(&rt, o->reals, xname[x], &rc.c_x[x])))
            goto done;
    }
    if (pt.nrows == 0) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no points", o->points);
        goto done;
    }
    for (int r = 0; r < pt.nrows; r++)
        if (!isfinite(jam_tsv_table_get(&pt, r, pc.c_mu)) ||
            jam_tsv_table_get(&pt, r, pc.c_mu) < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: data row %d: mu = %g", o->points,
                          r + 1, jam_tsv_table_get(&pt, r, pc.c_mu));
            goto done;
        }

    /* Distinct mu, ascending. */
    mus = malloc((size_t)pt.nrows * sizeof *mus);
    if (!mus) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int r = 0; r < pt.nrows; r++) mus[r] = jam_tsv_table_get(&pt, r, pc.c_mu);
    qsort(mus, (size_t)pt.nrows, sizeof *mus, cmp_double);
    int nmu = 0;
    for (int r = 0; r < pt.nrows; r++)
        if (nmu == 0 || mus[r] != mus[nmu - 1]) mus[nmu++] = mus[r];

    st = jam_tsv_open(&w, o->out);
    if (st) goto done;
    jam_tsv_comment(&w, "tool: jam_extrapolate");
    jam_tsv_comment(&w, "code_version: %s", jam_code_version());
    jam_tsv_input(&w, "inputs", o->points, "");
    jam_tsv_input(&w, "inputs", o->reals, "");
    jam_tsv_comment(&w, "law: %s", o->linear ? "linear" : "hertz");
    jam_tsv_comment(&w, "model: X(p) = X0 + amp * p^beta, p = p_target, least squares "
                    "over the converged realizations, beta fixed by the law (X_beta)");
    jam_tsv_comment(&w, "errors: X0_se = max(t_{0.975, N-2} se_ls, sd_boot) (95%% "
                    "half-width / 1.96); bootstrap %ld resamples of the realizations "
                    "within each pressure, gsl_rng_mt19937, base seed %lu, one stream "
                    "per mu and X", o->boot, o->seed);
    if (o->all_pressures)
        jam_tsv_comment(&w, "range: all pressures");
    else
        jam_tsv_comment(&w, "range: rule: the longest run of lowest pressures (>= %d) "
                        "whose lack-of-fit F-test p-value is >= %g", JAM_P0_MIN_PRESSURES,
                        JAM_P0_ACCEPT_P);
    if (isfinite(o->p_max)) jam_tsv_comment(&w, "p_max: %.10g", o->p_max);
    else jam_tsv_comment(&w, "p_max: inf (all pressures are candidates)");
    jam_tsv_comment(&w, "beta_free: exponent fitted freely on the range used, searched "
                    "in [%g, %g]", BETA_FREE_LO, BETA_FREE_HI);

    names[0] = strdup("mu");
    docs[0] = strdup("1, friction coefficient");
    names[1] = strdup("n_p");
    docs[1] = strdup("1, pressures available (p_target <= p_max)");
    for (int x = 0; x < NX; x++)
        for (int k = 0; k < NPERX; k++) {
            int c = 2 + x * NPERX + k;
            if (asprintf(&names[c], "%s%s", xname[x], suffix[k]) < 0) names[c] = NULL;
            char fmt[400];
            snprintf(fmt, sizeof fmt, "%s", suffix_doc[k]);
            /* each doc names X once or twice; the meaning goes with X0 */
            if (asprintf(&docs[c], fmt, xname[x], k == S_X0 ? xmeaning[x] : xname[x]) < 0)
                docs[c] = NULL;
        }
    for (int c = 0; c < NCOL; c++)
        if (!names[c] || !docs[c]) {
            st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
            goto done;
        }

    /* Fit first, write after: the reasons (comments) precede the header. */
    rows = malloc((size_t)nmu * NCOL * sizeof *rows);
    if (!rows) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int m = 0; m < nmu && !st; m++)
        st = do_mu(o, &pt, &pc, &rt, &rc, mus[m], &w, rows + (size_t)m * NCOL);
    if (!st) {
        jam_tsv_columns(&w, NCOL, (const char *const *)names, (const char *const *)docs);
        for (int m = 0; m < nmu; m++) jam_tsv_row(&w, rows + (size_t)m * NCOL);
        st = jam_tsv_commit(&w);
    }

done:
    if (st && w.tmp) jam_tsv_abort(&w);
    for (int c = 0; c < NCOL; c++) {
        free(names[c]);
        free(docs[c]);
    }
    free(rows);
    free(mus);
    jam_tsv_table_free(&pt);
    jam_tsv_table_free(&rt);
    return st;
}

int main(int argc, char **argv)
{
    enum { O_POINTS = 256, O_REALS, O_LAW, O_RANGE, O_BOOT, O_SEED, O_PMAX };
    static const struct option opts[] = {
        {"points", required_argument, NULL, O_POINTS},
        {"realizations", required_argument, NULL, O_REALS},
        {"output", required_argument, NULL, 'o'},
        {"law", required_argument, NULL, O_LAW},
        {"range", required_argument, NULL, O_RANGE},
        {"boot", required_argument, NULL, O_BOOT},
        {"seed", required_argument, NULL, O_SEED},
        {"p-max", required_argument, NULL, O_PMAX},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    options o = {NULL, NULL, NULL, 0, 0, JAM_P0_DEFAULT_BOOT, DEFAULT_SEED, INFINITY};
    jam_status st = JAM_OK;
    long lv;
    int c;
    while (!st && (c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case O_POINTS: o.points = optarg; break;
        case O_REALS: o.reals = optarg; break;
        case 'o': o.out = optarg; break;
        case O_LAW:
            if (strcmp(optarg, "hertz") == 0) o.linear = 0;
            else if (strcmp(optarg, "linear") == 0) o.linear = 1;
            else st = JAM_FAIL(JAM_ERR_USAGE, "--law must be hertz or linear, not '%s'",
                               optarg);
            break;
        case O_RANGE:
            if (strcmp(optarg, "rule") == 0) o.all_pressures = 0;
            else if (strcmp(optarg, "all") == 0) o.all_pressures = 1;
            else st = JAM_FAIL(JAM_ERR_USAGE, "--range must be rule or all, not '%s'",
                               optarg);
            break;
        case O_BOOT: st = jam_parse_option_long("--boot", optarg, 2, 100000000, &o.boot); break;
        case O_SEED:
            st = jam_parse_option_long("--seed", optarg, 0, 4294967295L, &lv);
            o.seed = (unsigned long)lv;
            break;
        case O_PMAX:
            st = jam_parse_option_double("--p-max", optarg, 1e-300, HUGE_VAL, &o.p_max);
            break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!st && (!o.points || !o.reals || !o.out || optind < argc)) {
        fprintf(stderr, "jam_extrapolate: error: %s\n",
                optind < argc ? "unexpected argument"
                              : "--points, --realizations and -o are required");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!st) st = run(&o);
    if (st) {
        fprintf(stderr, "jam_extrapolate: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
