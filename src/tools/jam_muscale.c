/* jam_muscale — the friction scaling laws of Fig. 4 of Shundyak, van Hecke
 * & van Saarloos 2007 from the zero-pressure table (pipeline/FORMATS.md §6).
 *
 *   (a) small mu:  z(mu)      = z00   - A mu^a     (z00, A, a free)
 *   (b) small mu:  phi_pR(mu) = phi00 - B mu^b     (phi00, B, b free)
 *   (c)            z00 - z    = C (phi00 - phi)^c  (phi00, z00 from a, b)
 *   (d) large mu:  z - zinf   = D (phi - phiinf)^e
 * where z, phi are the p -> 0 values z0, phi_pR0 of jam_extrapolate.
 *
 * Choices (all recorded in the output):
 *  - point errors: by default the larger of the fit error X0_se and the
 *    bootstrap error X0_bse (both estimate the same spread; taking the
 *    larger keeps a too-small one from driving the weights);
 *  - small-mu range mu <= 0.1: the paper's Fig. 4a-b power laws hold for
 *    mu << 1 and it says the data deviate "when mu approaches one";
 *  - the z-phi relation (c) is fitted up to mu <= 1: the paper's point is
 *    that z and phi deviate from (a), (b) in the same way, so the relation
 *    holds beyond the small-mu range;
 *  - zinf, phiinf: the limits mu -> infinity cannot be fitted from the
 *    z-phi curve itself (an end point of a curve is not determined by its
 *    shape), so they are the weighted means of the plateau points
 *    mu >= 100 (the paper's largest friction is 1e3, where sliding is
 *    essentially absent), with the error scaled up by sqrt(chi2/dof) when
 *    the plateau scatters more than its errors (Birge ratio);
 *  - (d) is fitted on 1 <= mu < plateau: plateau points define the limits
 *    and would enter the fit with deviations ~ 0 (double counting);
 *  - the limits in (c), (d) carry their errors into c and e (fits.h),
 *    treated as independent of the points (they come from other fits or
 *    other points; the small residual correlation in (c) is neglected). */
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fits.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

#define DEF_SMALL_MU_MAX 0.1
#define DEF_C_MU_MAX 1.0
#define DEF_LARGE_MU_MIN 1.0
#define DEF_PLATEAU_MU_MIN 100.0
#define EXP_LO 0.05      /* exponent search range of the small-mu fits */
#define EXP_HI 5.0
#define MONO_NSIGMA 3.0  /* a step against the trend beyond this is a turn */

enum { ERR_SE, ERR_BSE, ERR_MAX };

static const char *usage_text =
    "usage: jam_muscale --zero ZERO.tsv -o MUSCALE.tsv [--small-mu-max M]\n"
    "                   [--large-mu-min M] [--c-mu-max M] [--plateau-mu-min M]\n"
    "                   [--errors se|bse|max] [--allow-nan]\n"
    "Fit the friction scaling laws of Fig. 4 to the p -> 0 values z0 and\n"
    "phi_pR0 of ZERO.tsv (one row per mu, from jam_extrapolate):\n"
    "  z = z00 - A mu^a, phi = phi00 - B mu^b      for mu <= small-mu-max\n"
    "  z00 - z = C (phi00 - phi)^c                 for mu <= c-mu-max\n"
    "  z - zinf = D (phi - phiinf)^e               for large-mu-min <= mu < plateau-mu-min\n"
    "  zinf, phiinf = weighted means over mu >= plateau-mu-min (error scaled\n"
    "  by sqrt(chi2/dof) if that exceeds 1)\n"
    "Standard errors from the covariance (not rescaled by chi2/dof, which is\n"
    "reported); the errors of z00, phi00, zinf, phiinf are propagated into c\n"
    "and e.  Points with a deviation on the wrong side of the limit cannot\n"
    "lie on a power law and are left out of (c) and (d) (counts recorded).\n"
    "  --zero FILE            zero-pressure table (FORMATS.md §5)\n"
    "  -o, --output FILE      mu-scaling table (FORMATS.md §6)\n"
    "  --small-mu-max M       default 0.1\n"
    "  --c-mu-max M           default 1\n"
    "  --large-mu-min M       default 1\n"
    "  --plateau-mu-min M     default 100\n"
    "  --errors se|bse|max    point errors: X0_se, X0_bse or the larger (default)\n"
    "  --allow-nan            a law that cannot be fitted gives NaN columns and\n"
    "                         a warning instead of failing the tool\n"
    "  -h, --help             this text\n"
    "exit: 0 ok, 2 usage, 3 bad input, 4 I/O error, 5 numerical failure,\n"
    "      8 out of memory\n";

typedef struct {
    const char *zero, *out;
    double small_mu_max, c_mu_max, large_mu_min, plateau_mu_min;
    int errors, allow_nan;
} options;

/* Output columns: FORMATS.md §6 first, in its order, then additions. */
#define COLS(X)                                                                 \
    X(z00, "1, z at mu -> 0, p -> 0 (fit a)")                                   \
    X(z00_se, "1, standard error of z00")                                       \
    X(a, "1, exponent of z00 - z = A mu^a (small mu)")                          \
    X(a_se, "1, standard error of a")                                           \
    X(a_chi2dof, "1, chi2/dof of fit a")                                        \
    X(phi00, "1, phi_pR at mu -> 0, p -> 0 (fit b)")                            \
    X(phi00_se, "1, standard error of phi00")                                   \
    X(b, "1, exponent of phi00 - phi_pR = B mu^b (small mu)")                   \
    X(b_se, "1, standard error of b")                                           \
    X(b_chi2dof, "1, chi2/dof of fit b")                                        \
    X(c, "1, exponent of z00 - z = C (phi00 - phi_pR)^c")                       \
    X(c_se, "1, standard error of c (limits' errors included)")                 \
    X(c_chi2dof, "1, chi2/dof of fit c")                                        \
    X(zinf, "1, z at mu -> infinity, p -> 0 (plateau mean)")                    \
    X(zinf_se, "1, standard error of zinf")                                     \
    X(phiinf, "1, phi_pR at mu -> infinity, p -> 0 (plateau mean)")             \
    X(phiinf_se, "1, standard error of phiinf")                                 \
    X(e, "1, exponent of z - zinf = D (phi_pR - phiinf)^e (large mu)")          \
    X(e_se, "1, standard error of e (limits' errors included)")                 \
    X(e_chi2dof, "1, chi2/dof of fit e")                                        \
    X(small_mu_max, "1, fits a and b use mu <= small_mu_max")                   \
    X(large_mu_min, "1, fit e uses large_mu_min <= mu < plateau_mu_min")        \
    X(c_mu_max, "1, fit c uses mu <= c_mu_max")                                 \
    X(plateau_mu_min, "1, zinf and phiinf average mu >= plateau_mu_min")        \
    X(a_amp, "1, amplitude A of z00 - z = A mu^a")                              \
    X(a_amp_se, "1, standard error of A")                                       \
    X(b_amp, "1, amplitude B of phi00 - phi_pR = B mu^b")                       \
    X(b_amp_se, "1, standard error of B")                                       \
    X(c_amp, "1, amplitude C of z00 - z = C (phi00 - phi_pR)^c")                \
    X(c_amp_se, "1, standard error of C")                                       \
    X(e_amp, "1, amplitude D of z - zinf = D (phi_pR - phiinf)^e")              \
    X(e_amp_se, "1, standard error of D")                                       \
    X(n_small, "1, points in fits a and b")                                     \
    X(n_c, "1, points in fit c (after dropping wrong-side deviations)")         \
    X(n_large, "1, points in fit e (after dropping wrong-side deviations)")     \
    X(n_plateau, "1, points averaged for zinf and phiinf")

#define AS_ENUM(n, d) C_##n,
enum { COLS(AS_ENUM) NCOL };
#define AS_NAME(n, d) #n,
static const char *const col_name[NCOL] = {COLS(AS_NAME)};
#define AS_DOC(n, d) d,
static const char *const col_doc[NCOL] = {COLS(AS_DOC)};

/* Warnings go to stderr and, so that they travel with the data, into the
 * output's comments (jam_tsv_warn). */
typedef struct {
    jam_tsv_writer *w;
} warn_sink;
#define warn(ws, ...) jam_tsv_warn((ws)->w, "jam_muscale", __VA_ARGS__)

/* The zero-pressure series sorted by mu. */
typedef struct {
    int n;
    double *mu, *z, *sz, *phi, *sphi;
} series;

static void series_free(series *s)
{
    free(s->mu);
    memset(s, 0, sizeof *s);
}

static const double *g_mu;
static int cmp_idx(const void *a, const void *b)
{
    double x = g_mu[*(const int *)a], y = g_mu[*(const int *)b];
    return (x > y) - (x < y);
}

static jam_status read_series(const options *o, series *s)
{
    jam_table t;
    memset(s, 0, sizeof *s);
    jam_status st = jam_table_read(o->zero, &t);
    if (st) return st;
    int cmu, cz, czs, czb, cp, cps, cpb;
    int *idx = NULL;
    if ((st = jam_table_require_col(&t, o->zero, "mu", &cmu)) ||
        (st = jam_table_require_col(&t, o->zero, "z0", &cz)) ||
        (st = jam_table_require_col(&t, o->zero, "z0_se", &czs)) ||
        (st = jam_table_require_col(&t, o->zero, "z0_bse", &czb)) ||
        (st = jam_table_require_col(&t, o->zero, "phi_pR0", &cp)) ||
        (st = jam_table_require_col(&t, o->zero, "phi_pR0_se", &cps)) ||
        (st = jam_table_require_col(&t, o->zero, "phi_pR0_bse", &cpb)))
        goto done;
    int n = t.nrows;
    if (n == 0) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no rows", o->zero);
        goto done;
    }
    s->mu = malloc(5 * (size_t)n * sizeof *s->mu);
    idx = malloc((size_t)n * sizeof *idx);
    if (!s->mu || !idx) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    s->z = s->mu + n;
    s->sz = s->mu + 2 * n;
    s->phi = s->mu + 3 * n;
    s->sphi = s->mu + 4 * n;
    s->n = n;
    double *mu_raw = s->sphi;   /* scratch for sorting, overwritten below */
    for (int r = 0; r < n; r++) mu_raw[r] = jam_table_get(&t, r, cmu);
    for (int r = 0; r < n; r++) idx[r] = r;
    g_mu = mu_raw;
    qsort(idx, (size_t)n, sizeof *idx, cmp_idx);
    for (int k = 0; k < n; k++) s->mu[k] = mu_raw[idx[k]];
    for (int k = 0; k < n; k++) {
        int r = idx[k];
        double mu = s->mu[k];
        if (!isfinite(mu) || mu < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: data row %d: mu = %g", o->zero,
                          r + 1, mu);
            goto done;
        }
        if (k > 0 && mu == s->mu[k - 1]) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: two rows for mu = %g", o->zero, mu);
            goto done;
        }
        double se1 = jam_table_get(&t, r, czs), se2 = jam_table_get(&t, r, czb);
        double pe1 = jam_table_get(&t, r, cps), pe2 = jam_table_get(&t, r, cpb);
        s->z[k] = jam_table_get(&t, r, cz);
        s->phi[k] = jam_table_get(&t, r, cp);
        /* fmax would hide a NaN; an undefined error must stay undefined
         * so that the fit refuses it. */
        switch (o->errors) {
        case ERR_SE: s->sz[k] = se1; s->sphi[k] = pe1; break;
        case ERR_BSE: s->sz[k] = se2; s->sphi[k] = pe2; break;
        default:
            s->sz[k] = (isnan(se1) || isnan(se2)) ? NAN : fmax(se1, se2);
            s->sphi[k] = (isnan(pe1) || isnan(pe2)) ? NAN : fmax(pe1, pe2);
        }
    }
done:
    free(idx);
    jam_table_free(&t);
    if (st) series_free(s);
    return st;
}

/* Copy the points with lo <= mu <= hi (hi_open: mu < hi) into the arrays,
 * refusing NaN values or errors with the mu that has them. */
static jam_status select_range(const options *o, const series *s, double lo,
                               double hi, int hi_open, const char *law,
                               double *mu, double *z, double *sz, double *phi,
                               double *sphi, int *m)
{
    *m = 0;
    for (int k = 0; k < s->n; k++) {
        double x = s->mu[k];
        if (x < lo || (hi_open ? !(x < hi) : !(x <= hi))) continue;
        int bad = !isfinite(s->z[k]) || !isfinite(s->phi[k]) || !(s->sz[k] > 0) ||
                  !(s->sphi[k] > 0) || !isfinite(s->sz[k]) || !isfinite(s->sphi[k]);
        if (bad && o->allow_nan) {
            /* --allow-nan: a mu whose p -> 0 value is undetermined is left
             * out of this law (said on stderr), not a reason to fail it. */
            fprintf(stderr, "jam_muscale: warning: %s: mu = %g left out (z0 = %g +- %g, "
                    "phi_pR0 = %g +- %g)\n", law, x, s->z[k], s->sz[k], s->phi[k], s->sphi[k]);
            continue;
        }
        if (bad)
            return JAM_FAIL(JAM_ERR_INPUT,
                            "%s: mu = %g is needed for %s but has z0 = %g +- %g, "
                            "phi_pR0 = %g +- %g (values must be finite, errors > 0)",
                            o->zero, x, law, s->z[k], s->sz[k], s->phi[k],
                            s->sphi[k]);
        mu[*m] = x;
        z[*m] = s->z[k];
        sz[*m] = s->sz[k];
        phi[*m] = s->phi[k];
        sphi[*m] = s->sphi[k];
        (*m)++;
    }
    return JAM_OK;
}

/* A law that cannot be fitted fails the tool, or with --allow-nan leaves
 * its columns NaN and says why. */
static jam_status soft_fail(const options *o, warn_sink *ws, jam_status st,
                            const char *law)
{
    if (st == JAM_ERR_NOMEM || !o->allow_nan)
        return JAM_FAIL(st, "%s: %s%s", law, jam_last_error(),
                        st == JAM_ERR_NOMEM ? "" : " (--allow-nan writes NaN instead)");
    warn(ws, "%s not fitted, NaN written: %s", law, jam_last_error());
    return JAM_OK;
}

/* Small-mu law X = X00 - A mu^a: a monotonic decreasing series, then the
 * free-exponent fit, then the sign of the amplitude. */
static jam_status small_mu_law(int m, const double *mu, const double *y,
                               const double *sy, const char *what, jam_fit *f)
{
    jam_status st = jam_check_monotonic(m, mu, y, sy, -1, MONO_NSIGMA);
    if (st) return JAM_FAIL(st, "%s vs mu: %s", what, jam_last_error());
    st = jam_fit_power_free(m, mu, y, sy, EXP_LO, EXP_HI, f);
    if (st) return JAM_FAIL(st, "%s vs mu: %s", what, jam_last_error());
    if (!(f->par[JAM_POW_AMP] < 0))
        return JAM_FAIL(JAM_ERR_NUMERIC, "%s vs mu: fitted amplitude %g: %s does "
                        "not decrease with mu", what, -f->par[JAM_POW_AMP], what);
    return JAM_OK;
}

static jam_status run(const options *o)
{
    series s;
    jam_tsv_writer w = {0};
    jam_status st = read_series(o, &s);
    if (st) return st;
    double row[NCOL];
    for (int k = 0; k < NCOL; k++) row[k] = NAN;
    row[C_small_mu_max] = o->small_mu_max;
    row[C_large_mu_min] = o->large_mu_min;
    row[C_c_mu_max] = o->c_mu_max;
    row[C_plateau_mu_min] = o->plateau_mu_min;

    const int n = s.n;
    double *buf = malloc(5 * (size_t)n * sizeof *buf);
    int *used = malloc((size_t)n * sizeof *used);
    if (!buf || !used) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    double *mu = buf, *z = buf + n, *sz = buf + 2 * n, *phi = buf + 3 * n,
           *sphi = buf + 4 * n;

    st = jam_tsv_open(&w, o->out);
    if (st) goto done;
    jam_tsv_comment(&w, "tool: jam_muscale");
    jam_tsv_comment(&w, "code_version: %s", jam_code_version());
    jam_tsv_comment(&w, "inputs: %s", o->zero);
    jam_tsv_comment(&w, "point errors: %s",
                    o->errors == ERR_SE ? "X0_se (fit)" :
                    o->errors == ERR_BSE ? "X0_bse (bootstrap)" :
                    "max(X0_se, X0_bse)");
    jam_tsv_comment(&w, "fit a: z0 = z00 - A mu^a, fit b: phi_pR0 = phi00 - B mu^b, "
                    "mu <= %g, z00 A a free (exponent searched in [%g, %g])",
                    o->small_mu_max, EXP_LO, EXP_HI);
    jam_tsv_comment(&w, "fit c: z00 - z0 = C (phi00 - phi_pR0)^c, mu <= %g, "
                    "effective variance (errors in both), errors of z00 and phi00 "
                    "propagated", o->c_mu_max);
    jam_tsv_comment(&w, "zinf, phiinf: weighted means of z0, phi_pR0 over mu >= %g, "
                    "error x sqrt(chi2/dof) if > 1", o->plateau_mu_min);
    jam_tsv_comment(&w, "fit e: z0 - zinf = D (phi_pR0 - phiinf)^e, %g <= mu < %g, "
                    "effective variance, errors of zinf and phiinf propagated",
                    o->large_mu_min, o->plateau_mu_min);
    jam_tsv_comment(&w, "standard errors from the covariance, not rescaled by chi2/dof");
    warn_sink ws = {&w};
    jam_fit fz, fp, f;
    int m;

    /* (a), (b): small mu. */
    st = select_range(o, &s, 0, o->small_mu_max, 0, "fits a, b", mu, z, sz, phi,
                      sphi, &m);
    if (st) goto done;
    row[C_n_small] = m;
    int have_a = 0, have_b = 0;
    st = small_mu_law(m, mu, z, sz, "z0", &fz);
    if (st) {
        if ((st = soft_fail(o, &ws, st, "fit a"))) goto done;
    } else {
        have_a = 1;
        row[C_z00] = fz.par[JAM_POW_Y0];
        row[C_z00_se] = fz.se[JAM_POW_Y0];
        row[C_a] = fz.par[JAM_POW_BETA];
        row[C_a_se] = fz.se[JAM_POW_BETA];
        row[C_a_chi2dof] = fz.chi2dof;
        row[C_a_amp] = -fz.par[JAM_POW_AMP];
        row[C_a_amp_se] = fz.se[JAM_POW_AMP];
    }
    st = small_mu_law(m, mu, phi, sphi, "phi_pR0", &fp);
    if (st) {
        if ((st = soft_fail(o, &ws, st, "fit b"))) goto done;
    } else {
        have_b = 1;
        row[C_phi00] = fp.par[JAM_POW_Y0];
        row[C_phi00_se] = fp.se[JAM_POW_Y0];
        row[C_b] = fp.par[JAM_POW_BETA];
        row[C_b_se] = fp.se[JAM_POW_BETA];
        row[C_b_chi2dof] = fp.chi2dof;
        row[C_b_amp] = -fp.par[JAM_POW_AMP];
        row[C_b_amp_se] = fp.se[JAM_POW_AMP];
    }

    /* (c): z-phi relation against the small-mu limits. */
    if (have_a && have_b) {
        st = select_range(o, &s, 0, o->c_mu_max, 0, "fit c", mu, z, sz, phi, sphi, &m);
        if (st) goto done;
        st = jam_fit_offset_power(m, phi, sphi, z, sz, row[C_phi00], row[C_phi00_se],
                                  row[C_z00], row[C_z00_se], +1, used, &f);
        if (st) {
            char law[160];
            snprintf(law, sizeof law, "fit c (z00 - z vs phi00 - phi_pR, %d points "
                     "with mu <= %g)", m, o->c_mu_max);
            if ((st = soft_fail(o, &ws, st, law))) goto done;
        } else {
            row[C_c] = f.par[JAM_OP_K];
            row[C_c_se] = f.se[JAM_OP_K];
            row[C_c_chi2dof] = f.chi2dof;
            row[C_c_amp] = f.par[JAM_OP_C];
            row[C_c_amp_se] = f.se[JAM_OP_C];
            row[C_n_c] = f.n;
            for (int k = 0; k < m; k++)
                if (!used[k])
                    jam_tsv_comment(&w, "fit c: mu = %g left out (z0 = %.6g, phi_pR0 "
                                    "= %.6g not below both limits)", mu[k], z[k], phi[k]);
        }
    } else if ((st = soft_fail(o, &ws, JAM_FAIL(JAM_ERR_NUMERIC, "needs fits a and b"),
                               "fit c")))
        goto done;

    /* Plateau: zinf, phiinf. */
    st = select_range(o, &s, o->plateau_mu_min, INFINITY, 0, "zinf, phiinf", mu, z,
                      sz, phi, sphi, &m);
    if (st) goto done;
    row[C_n_plateau] = m;
    int have_inf = 0;
    if (m == 0) {
        st = JAM_FAIL(JAM_ERR_INPUT, "no point with mu >= %g (largest mu is %g; "
                      "see --plateau-mu-min)", o->plateau_mu_min, s.mu[s.n - 1]);
        if ((st = soft_fail(o, &ws, st, "plateau zinf, phiinf"))) goto done;
    } else {
        jam_fit wz, wp;
        if ((st = jam_fit_wmean(m, z, sz, &wz)) || (st = jam_fit_wmean(m, phi, sphi, &wp))) {
            if ((st = soft_fail(o, &ws, st, "zinf, phiinf"))) goto done;
        } else {
            double bz = wz.chi2dof > 1 ? sqrt(wz.chi2dof) : 1;
            double bp = wp.chi2dof > 1 ? sqrt(wp.chi2dof) : 1;
            row[C_zinf] = wz.par[0];
            row[C_zinf_se] = wz.se[0] * bz;
            row[C_phiinf] = wp.par[0];
            row[C_phiinf_se] = wp.se[0] * bp;
            jam_tsv_comment(&w, "plateau: %d points, chi2/dof %.4g (z0), %.4g (phi_pR0)",
                            m, wz.chi2dof, wp.chi2dof);
            if (wz.chi2dof > 3 || wp.chi2dof > 3)
                warn(&ws, "plateau mu >= %g is not flat within errors (chi2/dof "
                     "%.3g for z0, %.3g for phi_pR0): zinf, phiinf errors scaled up",
                     o->plateau_mu_min, wz.chi2dof, wp.chi2dof);
            have_inf = 1;
        }
    }

    /* (d): large-mu relation against the plateau limits. */
    if (have_inf) {
        st = select_range(o, &s, o->large_mu_min, o->plateau_mu_min, 1, "fit e", mu,
                          z, sz, phi, sphi, &m);
        if (st) goto done;
        if ((st = jam_check_monotonic(m, mu, z, sz, -1, MONO_NSIGMA)) ||
            (st = jam_check_monotonic(m, mu, phi, sphi, -1, MONO_NSIGMA)) ||
            (st = jam_fit_offset_power(m, phi, sphi, z, sz, row[C_phiinf],
                                       row[C_phiinf_se], row[C_zinf], row[C_zinf_se],
                                       -1, used, &f))) {
            char law[160];
            snprintf(law, sizeof law, "fit e (z - zinf vs phi_pR - phiinf, %d points "
                     "with %g <= mu < %g)", m, o->large_mu_min, o->plateau_mu_min);
            if ((st = soft_fail(o, &ws, st, law))) goto done;
        } else {
            row[C_e] = f.par[JAM_OP_K];
            row[C_e_se] = f.se[JAM_OP_K];
            row[C_e_chi2dof] = f.chi2dof;
            row[C_e_amp] = f.par[JAM_OP_C];
            row[C_e_amp_se] = f.se[JAM_OP_C];
            row[C_n_large] = f.n;
            for (int k = 0; k < m; k++)
                if (!used[k])
                    jam_tsv_comment(&w, "fit e: mu = %g left out (z0 = %.6g, phi_pR0 "
                                    "= %.6g not above both limits)", mu[k], z[k], phi[k]);
        }
    } else if ((st = soft_fail(o, &ws, JAM_FAIL(JAM_ERR_NUMERIC, "needs zinf, phiinf"),
                               "fit e")))
        goto done;

    jam_tsv_columns(&w, NCOL, col_name, col_doc);
    jam_tsv_row(&w, row);
    st = jam_tsv_commit(&w);

done:
    if (st && w.tmp) jam_tsv_abort(&w);
    free(buf);
    free(used);
    series_free(&s);
    return st;
}

static int parse_pos(const char *arg, const char *opt, double *v)
{
    char *end;
    *v = strtod(arg, &end);
    if (*end || !*arg || !(*v > 0) || !isfinite(*v)) {
        fprintf(stderr, "jam_muscale: error: %s needs a number > 0, not '%s'\n",
                opt, arg);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    enum { O_ZERO = 256, O_SMALL, O_LARGE, O_CMAX, O_PLAT, O_ERR, O_NAN };
    static const struct option opts[] = {
        {"zero", required_argument, NULL, O_ZERO},
        {"output", required_argument, NULL, 'o'},
        {"small-mu-max", required_argument, NULL, O_SMALL},
        {"large-mu-min", required_argument, NULL, O_LARGE},
        {"c-mu-max", required_argument, NULL, O_CMAX},
        {"plateau-mu-min", required_argument, NULL, O_PLAT},
        {"errors", required_argument, NULL, O_ERR},
        {"allow-nan", no_argument, NULL, O_NAN},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    options o = {NULL, NULL, DEF_SMALL_MU_MAX, DEF_C_MU_MAX, DEF_LARGE_MU_MIN,
                 DEF_PLATEAU_MU_MIN, ERR_MAX, 0};
    int c, bad = 0;
    while ((c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case O_ZERO: o.zero = optarg; break;
        case 'o': o.out = optarg; break;
        case O_SMALL: bad |= parse_pos(optarg, "--small-mu-max", &o.small_mu_max); break;
        case O_LARGE: bad |= parse_pos(optarg, "--large-mu-min", &o.large_mu_min); break;
        case O_CMAX: bad |= parse_pos(optarg, "--c-mu-max", &o.c_mu_max); break;
        case O_PLAT: bad |= parse_pos(optarg, "--plateau-mu-min", &o.plateau_mu_min); break;
        case O_ERR:
            if (strcmp(optarg, "se") == 0) o.errors = ERR_SE;
            else if (strcmp(optarg, "bse") == 0) o.errors = ERR_BSE;
            else if (strcmp(optarg, "max") == 0) o.errors = ERR_MAX;
            else {
                fprintf(stderr, "jam_muscale: error: --errors must be se, bse or "
                        "max, not '%s'\n", optarg);
                bad = 1;
            }
            break;
        case O_NAN: o.allow_nan = 1; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (bad) return jam_exit_code(JAM_ERR_USAGE);
    if (!o.zero || !o.out || optind < argc) {
        fprintf(stderr, "jam_muscale: error: %s\n",
                optind < argc ? "unexpected argument" : "--zero and -o are required");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!(o.large_mu_min < o.plateau_mu_min)) {
        fprintf(stderr, "jam_muscale: error: --large-mu-min (%g) must be below "
                "--plateau-mu-min (%g)\n", o.large_mu_min, o.plateau_mu_min);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    jam_status st = run(&o);
    if (st) {
        fprintf(stderr, "jam_muscale: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
