/* jam_extrapolate — p -> 0 extrapolation per friction coefficient
 * (pipeline/FORMATS.md §5; the lines of Fig. 3d-f and the black squares of
 * Fig. 1 of Shundyak, van Hecke & van Saarloos 2007).
 *
 * For each mu and each X in {z, n_m, phi_pR, phi_mR}:
 *   X(p) = X0 + amp p^beta, beta fixed by the contact law (the paper:
 *   z, phi_-R ~ p^{1/3} and phi_+R ~ p^{2/3} for Hertz; p^{1/2} for linear
 *   springs; n_m follows z, 1/3), weighted by the point errors X_se;
 *   X0_bse: bootstrap over realizations within each (mu, p) point;
 *   beta_free: the same law with the exponent free, as a check of beta.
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

#include <gsl/gsl_rng.h>

#include "fits.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

#define NX 4
static const char *const xname[NX] = {"z", "n_m", "phi_pR", "phi_mR"};
static const char *const xmeaning[NX] = {
    "contact number of the rattler-free network",
    "fully mobilised contacts per non-rattler",
    "packing fraction, rattlers included",
    "packing fraction, rattlers excluded"};
/* Exponents in p (PHYSICS.md §3a; paper Fig. 3d-f and text). */
static const double beta_hertz[NX] = {1.0 / 3, 1.0 / 3, 2.0 / 3, 1.0 / 3};
static const double beta_linear[NX] = {0.5, 0.5, 0.5, 0.5};

/* Defaults, documented in --help and recorded in the output. */
#define DEFAULT_BOOT 1000
#define DEFAULT_SEED 20070101UL   /* fixed: the bootstrap is reproducible */
#define BETA_FREE_LO 0.02         /* exponent search range of the free fit */
#define BETA_FREE_HI 5.0

#define NPERX 9
static const char *const suffix[NPERX] = {
    "0", "0_se", "0_bse", "_amp", "_amp_se", "_beta", "_chi2dof",
    "_beta_free", "_beta_free_se"};

static const char *usage_text =
    "usage: jam_extrapolate --points POINTS.tsv --realizations REAL.tsv -o ZERO.tsv\n"
    "                       [--law hertz|linear] [--boot N] [--seed S]\n"
    "                       [--p-max P] [--allow-nan]\n"
    "Extrapolate z, n_m, phi_pR, phi_mR to p -> 0 for every mu of POINTS.tsv:\n"
    "X(p) = X0 + amp p^beta, weighted least squares (weights 1/X_se^2), with\n"
    "beta fixed by the law: hertz 1/3 (z, n_m, phi_mR) and 2/3 (phi_pR);\n"
    "linear 1/2 for all.  Standard errors from the covariance, not rescaled\n"
    "by chi2/dof (reported alongside).  X0_bse: standard deviation of X0 over\n"
    "bootstrap resamples of the converged realizations of each (mu, p) point\n"
    "(REAL.tsv rows), refitted with the same weights.  X_beta_free: the\n"
    "exponent fitted freely (NaN, with a warning, where the data do not\n"
    "determine it).\n"
    "  --points FILE        scene point table (FORMATS.md §3/§4)\n"
    "  --realizations FILE  scene per-packing table (FORMATS.md §2/§4)\n"
    "  -o, --output FILE    zero-pressure table (FORMATS.md §5)\n"
    "  --law hertz|linear   contact law of the scene (default hertz)\n"
    "  --boot N             bootstrap resamples (default 1000; >= 2)\n"
    "  --seed S             mt19937 base seed (default 20070101); each mu\n"
    "                       gets its own stream derived from S and mu\n"
    "  --p-max P            use only points with p_target <= P (default all)\n"
    "  --allow-nan          a fixed-exponent fit that cannot be done (e.g. zero\n"
    "                       point errors) gives NaN columns and a warning\n"
    "                       instead of failing the tool\n"
    "  -h, --help           this text\n"
    "exit: 0 ok, 2 usage, 3 bad input, 4 I/O error, 5 numerical failure,\n"
    "      8 out of memory\n";

typedef struct {
    const char *points, *reals, *out;
    int linear;
    long boot;
    unsigned long seed;
    double p_max;
    int allow_nan;
} options;

typedef struct {
    int ncols;
    int c_mu, c_p, c_nreal, c_x[NX], c_se[NX];
} point_cols;

typedef struct {
    int c_mu, c_p, c_conv, c_x[NX];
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

static jam_status build_group(const options *o, const jam_table *pt,
                              const point_cols *pc, const jam_table *rt,
                              const real_cols *rc, double mu, mu_group *g)
{
    memset(g, 0, sizeof *g);
    int n = 0;
    for (int r = 0; r < pt->nrows; r++)
        if (jam_table_get(pt, r, pc->c_mu) == mu &&
            jam_table_get(pt, r, pc->c_p) <= o->p_max)
            n++;
    g->prow = malloc((size_t)(n ? n : 1) * sizeof *g->prow);
    g->p = malloc((size_t)(n ? n : 1) * sizeof *g->p);
    g->nr = calloc((size_t)(n ? n : 1), sizeof *g->nr);
    g->rrow = calloc((size_t)(n ? n : 1), sizeof *g->rrow);
    if (!g->prow || !g->p || !g->nr || !g->rrow)
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    /* Insertion in p order (a handful of pressures per mu). */
    for (int r = 0; r < pt->nrows; r++) {
        if (jam_table_get(pt, r, pc->c_mu) != mu) continue;
        double p = jam_table_get(pt, r, pc->c_p);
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
            if (same_value(jam_table_get(rt, r, rc->c_mu), mu) &&
                same_value(jam_table_get(rt, r, rc->c_p), g->p[j]) &&
                jam_table_get(rt, r, rc->c_conv) != 0)
                cnt++;
        double nreal = jam_table_get(pt, g->prow[j], pc->c_nreal);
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
            if (same_value(jam_table_get(rt, r, rc->c_mu), mu) &&
                same_value(jam_table_get(rt, r, rc->c_p), g->p[j]) &&
                jam_table_get(rt, r, rc->c_conv) != 0) {
                for (int x = 0; x < NX; x++)
                    if (!isfinite(jam_table_get(rt, r, rc->c_x[x])))
                        return JAM_FAIL(JAM_ERR_INPUT,
                                        "%s: data row %d (mu = %g, p_target = %g, "
                                        "converged): %s is %g",
                                        o->reals, r + 1, mu, g->p[j], xname[x],
                                        jam_table_get(rt, r, rc->c_x[x]));
                g->rrow[j][g->nr[j]++] = r;
            }
    }
    return JAM_OK;
}

/* Output row layout: mu, n_p, then NPERX columns per X. */
#define NCOL (2 + NX * NPERX)

/* Warnings go to stderr and, so that they travel with the data, into the
 * output's comments (jam_tsv_warn). */
typedef struct {
    jam_tsv_writer *w;
} warn_sink;
#define warn(ws, ...) jam_tsv_warn((ws)->w, "jam_extrapolate", __VA_ARGS__)

static jam_status do_mu(const options *o, const jam_table *pt,
                        const point_cols *pc, const jam_table *rt,
                        const real_cols *rc, double mu, warn_sink *ws,
                        double *row)
{
    mu_group g;
    jam_status st = build_group(o, pt, pc, rt, rc, mu, &g);
    double *buf = NULL;
    gsl_rng *rng = NULL;
    if (st) goto done;
    const int np = g.np;
    const double *beta = o->linear ? beta_linear : beta_hertz;

    row[0] = mu;
    row[1] = np;
    for (int k = 2; k < NCOL; k++) row[k] = NAN;

    /* y, se per X; bootstrap means; X0 of each replicate. */
    buf = malloc(((size_t)3 * NX * np + (size_t)NX * o->boot) * sizeof *buf);
    if (!buf) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    double *y = buf, *se = y + NX * np, *yb = se + NX * np,
           *x0b = yb + NX * np;
    int ok[NX];
    for (int x = 0; x < NX; x++) {
        double *yx = y + x * np, *sx = se + x * np;
        double *out = row + 2 + x * NPERX;
        for (int j = 0; j < np; j++) {
            yx[j] = jam_table_get(pt, g.prow[j], pc->c_x[x]);
            sx[j] = jam_table_get(pt, g.prow[j], pc->c_se[x]);
        }
        /* The full-sample mean of the realizations must be the point value,
         * or the bootstrap would describe a different estimator. */
        for (int j = 0; j < np; j++) {
            double s = 0;
            for (int k = 0; k < g.nr[j]; k++)
                s += jam_table_get(rt, g.rrow[j][k], rc->c_x[x]);
            double m = s / g.nr[j];
            if (!(fabs(m - yx[j]) <= 1e-8 * fmax(1.0, fabs(yx[j])) + 1e-6 * sx[j]))
                warn(ws, "mu = %g, p = %g, %s: mean of the realizations %.10g "
                     "differs from the point value %.10g",
                     mu, g.p[j], xname[x], m, yx[j]);
        }
        out[5] = beta[x];
        ok[x] = 0;

        /* A series that is exactly constant with zero errors (n_m = 0 at
         * every pressure, e.g. mu = 0 or no mobilised contacts at all) has
         * an exact answer: X0 = that constant, amp = 0, no spread. */
        int constant = 1;
        for (int j = 0; j < np; j++)
            if (sx[j] != 0 || yx[j] != yx[0] || !isfinite(yx[j])) constant = 0;
        if (constant && np >= 1) {
            out[0] = yx[0];
            out[1] = out[2] = out[3] = out[4] = 0;
            warn(ws, "mu = %g, %s: exactly %g with zero error at all %d "
                 "pressures: X0 = %g, amp = 0 (no fit)",
                 mu, xname[x], yx[0], np, yx[0]);
            continue;
        }

        /* Name the pressure of a bad point (the fit only knows indices). */
        st = JAM_OK;
        for (int j = 0; j < np && !st; j++)
            if (!isfinite(yx[j]) || !isfinite(sx[j]) || !(sx[j] > 0))
                st = JAM_FAIL(JAM_ERR_INPUT, "p_target = %g: %s = %g, %s_se = %g "
                              "(need a finite value and an error > 0)",
                              g.p[j], xname[x], yx[j], xname[x], sx[j]);
        jam_fit f;
        if (!st) st = jam_fit_power_fixed(np, g.p, yx, sx, beta[x], &f);
        if (st) {
            if (!o->allow_nan) {
                st = JAM_FAIL(st, "mu = %g, %s: p -> 0 fit: %s%s", mu, xname[x],
                              jam_last_error(),
                              st == JAM_ERR_INPUT || st == JAM_ERR_NUMERIC
                                  ? " (--allow-nan writes NaN instead)" : "");
                goto done;
            }
            if (st == JAM_ERR_NOMEM) goto done;
            warn(ws, "mu = %g, %s: p -> 0 fit not done, NaN written: %s", mu,
                 xname[x], jam_last_error());
            st = JAM_OK;
            continue;
        }
        ok[x] = 1;
        out[0] = f.par[JAM_POW_Y0];
        out[1] = f.se[JAM_POW_Y0];
        out[3] = f.par[JAM_POW_AMP];
        out[4] = f.se[JAM_POW_AMP];
        out[6] = f.chi2dof;

        /* Three parameters need three pressures; with fewer the column is
         * NaN by construction, not worth a warning per mu. */
        jam_fit ff;
        if (np < 3) continue;
        if (jam_fit_power_free(np, g.p, yx, sx, BETA_FREE_LO, BETA_FREE_HI,
                               &ff) == JAM_OK) {
            out[7] = ff.par[JAM_POW_BETA];
            out[8] = ff.se[JAM_POW_BETA];
        } else {
            warn(ws, "mu = %g, %s: free-exponent fit not possible, NaN "
                 "written: %s", mu, xname[x], jam_last_error());
        }
    }

    /* Bootstrap: one resample of realizations per point, shared by the four
     * X (they are measured on the same packings), refitted with the point
     * errors as weights so that only the sampling of X0 varies. */
    rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!rng) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    gsl_rng_set(rng, mu_seed(o->seed, mu));
    for (long b = 0; b < o->boot; b++) {
        for (int j = 0; j < np; j++) {
            double s[NX] = {0};
            for (int k = 0; k < g.nr[j]; k++) {
                int r = g.rrow[j][gsl_rng_uniform_int(rng, (unsigned long)g.nr[j])];
                for (int x = 0; x < NX; x++) s[x] += jam_table_get(rt, r, rc->c_x[x]);
            }
            for (int x = 0; x < NX; x++) yb[x * np + j] = s[x] / g.nr[j];
        }
        for (int x = 0; x < NX; x++) {
            if (!ok[x]) continue;
            jam_fit f;
            st = jam_fit_power_fixed(np, g.p, yb + x * np, se + x * np, beta[x], &f);
            if (st) {
                st = JAM_FAIL(st, "mu = %g, %s: bootstrap refit failed: %s", mu,
                              xname[x], jam_last_error());
                goto done;
            }
            x0b[x * o->boot + b] = f.par[JAM_POW_Y0];
        }
    }
    for (int x = 0; x < NX; x++) {
        if (!ok[x]) continue;
        const double *v = x0b + x * o->boot;
        double m = 0, s2 = 0;
        for (long b = 0; b < o->boot; b++) m += v[b];
        m /= o->boot;
        for (long b = 0; b < o->boot; b++) s2 += (v[b] - m) * (v[b] - m);
        row[2 + x * NPERX + 2] = sqrt(s2 / (o->boot - 1));
    }

done:
    if (rng) gsl_rng_free(rng);
    free(buf);
    group_free(&g);
    return st;
}

static jam_status run(const options *o)
{
    jam_table pt = {0}, rt = {0};
    jam_tsv_writer w = {0};
    double *mus = NULL;
    char *names[NCOL] = {0}, *docs[NCOL] = {0};
    jam_status st = jam_table_read(o->points, &pt);
    if (st) goto done;
    st = jam_table_read(o->reals, &rt);
    if (st) goto done;

    point_cols pc;
    real_cols rc;
    if ((st = jam_table_require_col(&pt, o->points, "mu", &pc.c_mu)) ||
        (st = jam_table_require_col(&pt, o->points, "p_target", &pc.c_p)) ||
        (st = jam_table_require_col(&pt, o->points, "n_real", &pc.c_nreal)) ||
        (st = jam_table_require_col(&rt, o->reals, "mu", &rc.c_mu)) ||
        (st = jam_table_require_col(&rt, o->reals, "p_target", &rc.c_p)) ||
        (st = jam_table_require_col(&rt, o->reals, "converged", &rc.c_conv)))
        goto done;
    for (int x = 0; x < NX; x++) {
        char se_name[64];
        snprintf(se_name, sizeof se_name, "%s_se", xname[x]);
        if ((st = jam_table_require_col(&pt, o->points, xname[x], &pc.c_x[x])) ||
            (st = jam_table_require_col(&pt, o->points, se_name, &pc.c_se[x])) ||
            (st = jam_table_require_col(&rt, o->reals, xname[x], &rc.c_x[x])))
            goto done;
    }
    if (pt.nrows == 0) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no points", o->points);
        goto done;
    }
    for (int r = 0; r < pt.nrows; r++)
        if (!isfinite(jam_table_get(&pt, r, pc.c_mu)) ||
            jam_table_get(&pt, r, pc.c_mu) < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: data row %d: mu = %g", o->points,
                          r + 1, jam_table_get(&pt, r, pc.c_mu));
            goto done;
        }

    /* Distinct mu, ascending. */
    mus = malloc((size_t)pt.nrows * sizeof *mus);
    if (!mus) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int r = 0; r < pt.nrows; r++) mus[r] = jam_table_get(&pt, r, pc.c_mu);
    qsort(mus, (size_t)pt.nrows, sizeof *mus, cmp_double);
    int nmu = 0;
    for (int r = 0; r < pt.nrows; r++)
        if (nmu == 0 || mus[r] != mus[nmu - 1]) mus[nmu++] = mus[r];

    st = jam_tsv_open(&w, o->out);
    if (st) goto done;
    jam_tsv_comment(&w, "tool: jam_extrapolate");
    jam_tsv_comment(&w, "code_version: %s", jam_code_version());
    jam_tsv_comment(&w, "inputs: %s %s", o->points, o->reals);
    jam_tsv_comment(&w, "law: %s", o->linear ? "linear" : "hertz");
    jam_tsv_comment(&w, "model: X(p) = X0 + amp * p^beta, p = p_target, weights "
                    "1/X_se^2, beta fixed by the law (X_beta); standard errors from "
                    "the covariance, not rescaled by chi2/dof");
    jam_tsv_comment(&w, "bootstrap: %ld resamples of the converged realizations "
                    "within each (mu, p_target), refit with the point weights; "
                    "gsl_rng_mt19937, base seed %lu, one stream per mu "
                    "(splitmix64 of the seed and the bits of mu)", o->boot, o->seed);
    jam_tsv_comment(&w, "beta_free: exponent fitted freely, searched in [%g, %g]",
                    BETA_FREE_LO, BETA_FREE_HI);
    if (isfinite(o->p_max)) jam_tsv_comment(&w, "p_max: %.10g", o->p_max);
    else jam_tsv_comment(&w, "p_max: inf (all pressures)");

    names[0] = strdup("mu");
    docs[0] = strdup("1, friction coefficient");
    names[1] = strdup("n_p");
    docs[1] = strdup("1, number of pressures in the fit");
    const char *punit = o->linear ? "k_n" : "E<d>";
    for (int x = 0; x < NX; x++)
        for (int k = 0; k < NPERX; k++) {
            int c = 2 + x * NPERX + k;
            char buf[400];
            if (asprintf(&names[c], "%s%s", xname[x], suffix[k]) < 0) names[c] = NULL;
            switch (k) {
            case 0: snprintf(buf, sizeof buf, "1, p -> 0 limit of %s (%s)", xname[x], xmeaning[x]); break;
            case 1: snprintf(buf, sizeof buf, "1, standard error of %s0 from the fit", xname[x]); break;
            case 2: snprintf(buf, sizeof buf, "1, bootstrap standard deviation of %s0 (resampled realizations)", xname[x]); break;
            case 3: snprintf(buf, sizeof buf, "1/(%s)^beta, amplitude of %s(p) - %s0 = amp p^beta", punit, xname[x], xname[x]); break;
            case 4: snprintf(buf, sizeof buf, "1/(%s)^beta, standard error of %s_amp", punit, xname[x]); break;
            case 5: snprintf(buf, sizeof buf, "1, fixed exponent beta of the fit (law)"); break;
            case 6: snprintf(buf, sizeof buf, "1, chi2/dof of the fixed-exponent fit (NaN if dof = 0)"); break;
            case 7: snprintf(buf, sizeof buf, "1, exponent with beta free (check of %s_beta)", xname[x]); break;
            default: snprintf(buf, sizeof buf, "1, standard error of %s_beta_free", xname[x]); break;
            }
            docs[c] = strdup(buf);
        }
    for (int c = 0; c < NCOL; c++)
        if (!names[c] || !docs[c]) {
            st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
            goto done;
        }

    /* Fit first, write after: warnings (as comments) must precede the
     * header row. */
    double *rows = malloc((size_t)nmu * NCOL * sizeof *rows);
    if (!rows) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    warn_sink ws = {&w};
    for (int m = 0; m < nmu && !st; m++)
        st = do_mu(o, &pt, &pc, &rt, &rc, mus[m], &ws, rows + (size_t)m * NCOL);
    if (!st) {
        jam_tsv_columns(&w, NCOL, (const char *const *)names,
                        (const char *const *)docs);
        for (int m = 0; m < nmu; m++) jam_tsv_row(&w, rows + (size_t)m * NCOL);
        st = jam_tsv_commit(&w);
    }
    free(rows);

done:
    if (st && w.tmp) jam_tsv_abort(&w);
    for (int c = 0; c < NCOL; c++) {
        free(names[c]);
        free(docs[c]);
    }
    free(mus);
    jam_table_free(&pt);
    jam_table_free(&rt);
    return st;
}

int main(int argc, char **argv)
{
    enum { O_POINTS = 256, O_REALS, O_LAW, O_BOOT, O_SEED, O_PMAX, O_NAN };
    static const struct option opts[] = {
        {"points", required_argument, NULL, O_POINTS},
        {"realizations", required_argument, NULL, O_REALS},
        {"output", required_argument, NULL, 'o'},
        {"law", required_argument, NULL, O_LAW},
        {"boot", required_argument, NULL, O_BOOT},
        {"seed", required_argument, NULL, O_SEED},
        {"p-max", required_argument, NULL, O_PMAX},
        {"allow-nan", no_argument, NULL, O_NAN},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    options o = {NULL, NULL, NULL, 0, DEFAULT_BOOT, DEFAULT_SEED, INFINITY, 0};
    int c;
    char *end;
    while ((c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case O_POINTS: o.points = optarg; break;
        case O_REALS: o.reals = optarg; break;
        case 'o': o.out = optarg; break;
        case O_LAW:
            if (strcmp(optarg, "hertz") == 0) o.linear = 0;
            else if (strcmp(optarg, "linear") == 0) o.linear = 1;
            else {
                fprintf(stderr, "jam_extrapolate: error: --law must be hertz or "
                        "linear, not '%s'\n", optarg);
                return jam_exit_code(JAM_ERR_USAGE);
            }
            break;
        case O_BOOT:
            o.boot = strtol(optarg, &end, 10);
            if (*end || o.boot < 2 || o.boot > 100000000) {
                fprintf(stderr, "jam_extrapolate: error: --boot needs an integer "
                        ">= 2, not '%s'\n", optarg);
                return jam_exit_code(JAM_ERR_USAGE);
            }
            break;
        case O_SEED:
            o.seed = strtoul(optarg, &end, 10);
            if (*end || !*optarg) {
                fprintf(stderr, "jam_extrapolate: error: --seed needs an "
                        "integer, not '%s'\n", optarg);
                return jam_exit_code(JAM_ERR_USAGE);
            }
            break;
        case O_PMAX:
            o.p_max = strtod(optarg, &end);
            if (*end || !(o.p_max > 0)) {
                fprintf(stderr, "jam_extrapolate: error: --p-max needs a number "
                        "> 0, not '%s'\n", optarg);
                return jam_exit_code(JAM_ERR_USAGE);
            }
            break;
        case O_NAN: o.allow_nan = 1; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!o.points || !o.reals || !o.out || optind < argc) {
        fprintf(stderr, "jam_extrapolate: error: %s\n",
                optind < argc ? "unexpected argument"
                              : "--points, --realizations and -o are required");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    jam_status st = run(&o);
    if (st) {
        fprintf(stderr, "jam_extrapolate: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
