/* jam_muscale — the friction scaling laws of Fig. 4 of Shundyak, van Hecke
 * & van Saarloos 2007 from the zero-pressure table (pipeline/FORMATS.md §6).
 *
 *   (a) small mu:  z(mu)      = z00   - A mu^a     (z00, A, a free)
 *   (b) small mu:  phi_pR(mu) = phi00 - B mu^b     (phi00, B, b free)
 *   (c)            z00 - z    = C (phi00 - phi)^c  (phi00, z00 from a, b)
 *   (d) large mu:  z - zinf   = D (phi - phiinf)^e
 * where z, phi are the p -> 0 values z0, phi_pR0 of jam_extrapolate.
 *
 * Each law has an outcome (src/lib/mulaw.h): ok, no data, refused (the data
 * contradict its form) or undetermined, written as the column <law>_fit
 * with its reason as the comment "<law>_fit: ..."; jam_verify turns them
 * into verdicts.  The tool itself fails only on bad input.
 *
 * Choices (all recorded in the output):
 *  - point errors: X0_se of zero.tsv (95% half-width / 1.96, p0fit.h); a
 *    mu whose p -> 0 value has no error (no data) is left out, said in a
 *    comment;
 *  - errors of every law scaled by sqrt(chi2/dof) when that exceeds 1;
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
#include "mulaw.h"
#include "parse_num.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

#define DEF_SMALL_MU_MAX 0.1
#define DEF_C_MU_MAX 1.0
#define DEF_LARGE_MU_MIN 1.0
#define DEF_PLATEAU_MU_MIN 100.0

static const char *usage_text =
    "usage: jam_muscale --zero ZERO.tsv -o MUSCALE.tsv [--small-mu-max M]\n"
    "                   [--large-mu-min M] [--c-mu-max M] [--plateau-mu-min M]\n"
    "Fit the friction scaling laws of Fig. 4 to the p -> 0 values z0 and\n"
    "phi_pR0 of ZERO.tsv (one row per mu, from jam_extrapolate):\n"
    "  z = z00 - A mu^a, phi = phi00 - B mu^b      for mu <= small-mu-max\n"
    "  z00 - z = C (phi00 - phi)^c                 for mu <= c-mu-max\n"
    "  z - zinf = D (phi - phiinf)^e               for large-mu-min <= mu < plateau-mu-min\n"
    "  zinf, phiinf = weighted means over mu >= plateau-mu-min (error scaled\n"
    "  by sqrt(chi2/dof) if that exceeds 1)\n"
    "Point errors z0_se, phi_pR0_se; standard errors from the covariance,\n"
    "scaled by sqrt(chi2/dof) when that exceeds 1; the errors of z00, phi00,\n"
    "zinf, phiinf are propagated into c and e.  Points with a deviation on the\n"
    "wrong side of the limit cannot lie on a power law and are left out of (c)\n"
    "and (d) (counts recorded).  Each law's outcome is the column a_fit, b_fit,\n"
    "c_fit, inf_fit, e_fit: 1 ok, 0 no data, -1 refused (the data contradict\n"
    "its form), -2 undetermined; the reason is the comment '<law>_fit: ...'.\n"
    "  --zero FILE            zero-pressure table (FORMATS.md §5)\n"
    "  -o, --output FILE      mu-scaling table (FORMATS.md §6)\n"
    "  --small-mu-max M       default 0.1\n"
    "  --c-mu-max M           default 1\n"
    "  --large-mu-min M       default 1\n"
    "  --plateau-mu-min M     default 100\n"

    "  -h, --help             this text\n"
    "exit: 0 ok, 2 usage, 3 bad input, 4 I/O error, 5 numerical failure,\n"
    "      8 out of memory\n";

typedef struct {
    const char *zero, *out;
    double small_mu_max, c_mu_max, large_mu_min, plateau_mu_min;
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
    X(n_plateau, "1, points averaged for zinf and phiinf")                    \
    X(a_fit, "1, outcome of fit a: 1 ok, 0 no data, -1 refused, -2 undetermined") \
    X(b_fit, "1, outcome of fit b (as a_fit)")                                  \
    X(c_fit, "1, outcome of fit c (as a_fit)")                                  \
    X(inf_fit, "1, outcome of the plateau means zinf, phiinf (as a_fit)")       \
    X(e_fit, "1, outcome of fit e (as a_fit)")

#define AS_ENUM(n, d) C_##n,
enum { COLS(AS_ENUM) NCOL };
#define AS_NAME(n, d) #n,
static const char *const col_name[NCOL] = {COLS(AS_NAME)};
#define AS_DOC(n, d) d,
static const char *const col_doc[NCOL] = {COLS(AS_DOC)};

/* The zero-pressure series sorted by mu: the rows whose z0 and phi_pR0
 * both have a value and an error (the others are left out, in comments). */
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

static jam_status read_series(const options *o, jam_tsv_writer *w, series *s)
{
    jam_tsv_table t;
    memset(s, 0, sizeof *s);
    jam_status st = jam_tsv_table_read(o->zero, &t);
    if (st) return st;
    int cmu, cz, czs, czf, cp, cps, cpf;
    int *idx = NULL;
    double *mu_raw = NULL;
    if ((st = jam_tsv_table_require_col(&t, o->zero, "mu", &cmu)) ||
        (st = jam_tsv_table_require_col(&t, o->zero, "z0", &cz)) ||
        (st = jam_tsv_table_require_col(&t, o->zero, "z0_se", &czs)) ||
        (st = jam_tsv_table_require_col(&t, o->zero, "z_fit", &czf)) ||
        (st = jam_tsv_table_require_col(&t, o->zero, "phi_pR0", &cp)) ||
        (st = jam_tsv_table_require_col(&t, o->zero, "phi_pR0_se", &cps)) ||
        (st = jam_tsv_table_require_col(&t, o->zero, "phi_pR_fit", &cpf)))
        goto done;
    int n = t.nrows;
    s->mu = malloc(5 * (size_t)(n ? n : 1) * sizeof *s->mu);
    idx = malloc((size_t)(n ? n : 1) * sizeof *idx);
    mu_raw = malloc((size_t)(n ? n : 1) * sizeof *mu_raw);
    if (!s->mu || !idx || !mu_raw) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    s->z = s->mu + n;
    s->sz = s->mu + 2 * n;
    s->phi = s->mu + 3 * n;
    s->sphi = s->mu + 4 * n;
    for (int r = 0; r < n; r++) mu_raw[r] = jam_tsv_table_get(&t, r, cmu);
    for (int r = 0; r < n; r++) idx[r] = r;
    g_mu = mu_raw;
    qsort(idx, (size_t)n, sizeof *idx, cmp_idx);
    for (int k = 0; k < n; k++) {
        int r = idx[k];
        double mu = mu_raw[r];
        if (!isfinite(mu) || mu < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: data row %d: mu = %g", o->zero, r + 1, mu);
            goto done;
        }
        if (k > 0 && mu == mu_raw[idx[k - 1]]) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: two rows for mu = %g", o->zero, mu);
            goto done;
        }
        double z = jam_tsv_table_get(&t, r, cz), sz = jam_tsv_table_get(&t, r, czs);
        double phi = jam_tsv_table_get(&t, r, cp), sphi = jam_tsv_table_get(&t, r, cps);
        int usable = jam_tsv_table_get(&t, r, czf) != 0 && jam_tsv_table_get(&t, r, cpf) != 0 &&
                     isfinite(z) && isfinite(phi) && sz > 0 && sphi > 0 &&
                     isfinite(sz) && isfinite(sphi);
        if (!usable) {
            jam_tsv_comment(w, "left out: mu = %g has no p -> 0 value with an error "
                            "(z0 = %g +- %g, phi_pR0 = %g +- %g)", mu, z, sz, phi, sphi);
            continue;
        }
        s->mu[s->n] = mu;
        s->z[s->n] = z;
        s->sz[s->n] = sz;
        s->phi[s->n] = phi;
        s->sphi[s->n] = sphi;
        s->n++;
    }
done:
    free(idx);
    free(mu_raw);
    jam_tsv_table_free(&t);
    if (st) series_free(s);
    return st;
}

/* Copy the points with lo <= mu <= hi (hi_open: mu < hi). */
static int select_range(const series *s, double lo, double hi, int hi_open, double *mu,
                        double *z, double *sz, double *phi, double *sphi)
{
    int m = 0;
    for (int k = 0; k < s->n; k++) {
        double x = s->mu[k];
        if (x < lo || (hi_open ? !(x < hi) : !(x <= hi))) continue;
        mu[m] = x;
        z[m] = s->z[k];
        sz[m] = s->sz[k];
        phi[m] = s->phi[k];
        sphi[m] = s->sphi[k];
        m++;
    }
    return m;
}

/* The outcome of a law: its column, and its reason as the comment
 * "<name>: <why>" that jam_verify quotes. */
static void record(jam_tsv_writer *w, double *row, int col, const char *name,
                   const jam_mulaw *law)
{
    row[col] = law->status;
    jam_tsv_comment(w, "%s: %s", name, law->why);
}

/* A fitted small-mu law into its columns: limit, its se, exponent, its se,
 * chi2/dof from `lim` on (z00 z00_se a a_se a_chi2dof; phi00 ... b_chi2dof),
 * amplitude and its se from `amp` on. */
_Static_assert(C_a_chi2dof == C_z00 + 4 && C_b_chi2dof == C_phi00 + 4 &&
               C_a_amp_se == C_a_amp + 1 && C_b_amp_se == C_b_amp + 1,
               "put_small_mu: column order of COLS");
static void put_small_mu(double *row, const jam_mulaw *l, int lim, int amp)
{
    if (l->status != JAM_LAW_OK) return;
    row[lim] = l->fit.par[JAM_POW_Y0];
    row[lim + 1] = l->fit.se[JAM_POW_Y0];
    row[lim + 2] = l->fit.par[JAM_POW_BETA];
    row[lim + 3] = l->fit.se[JAM_POW_BETA];
    row[lim + 4] = l->fit.chi2dof;
    row[amp] = -l->fit.par[JAM_POW_AMP];
    row[amp + 1] = l->fit.se[JAM_POW_AMP];
}

/* A fitted relation dy = C dx^k: exponent, its se, chi2/dof from `k` on
 * (c c_se c_chi2dof; e e_se e_chi2dof), C and its se from `amp` on, the
 * points used at `n`.  Returns 1 if it was fitted. */
_Static_assert(C_c_chi2dof == C_c + 2 && C_e_chi2dof == C_e + 2 &&
               C_c_amp_se == C_c_amp + 1 && C_e_amp_se == C_e_amp + 1,
               "put_relation: column order of COLS");
static int put_relation(double *row, const jam_mulaw *l, int k, int amp, int n)
{
    if (l->status != JAM_LAW_OK) return 0;
    row[k] = l->fit.par[JAM_OP_K];
    row[k + 1] = l->fit.se[JAM_OP_K];
    row[k + 2] = l->fit.chi2dof;
    row[amp] = l->fit.par[JAM_OP_C];
    row[amp + 1] = l->fit.se[JAM_OP_C];
    row[n] = l->fit.n;
    return 1;
}

static void need(jam_mulaw *law, const char *what, const char *needs)
{
    memset(law, 0, sizeof *law);
    law->status = JAM_LAW_NO_DATA;
    snprintf(law->why, sizeof law->why, "%s: needs %s", what, needs);
}

static jam_status run(const options *o)
{
    series s = {0};
    jam_tsv_writer w = {0};
    double *buf = NULL;
    int *used = NULL;
    double row[NCOL];
    for (int k = 0; k < NCOL; k++) row[k] = NAN;
    row[C_small_mu_max] = o->small_mu_max;
    row[C_large_mu_min] = o->large_mu_min;
    row[C_c_mu_max] = o->c_mu_max;
    row[C_plateau_mu_min] = o->plateau_mu_min;

    jam_status st = jam_tsv_open(&w, o->out);
    if (st) return st;
    jam_tsv_comment(&w, "tool: jam_muscale");
    jam_tsv_comment(&w, "code_version: %s", jam_code_version());
    jam_tsv_input(&w, "inputs", o->zero, "");
    jam_tsv_comment(&w, "point errors: z0_se, phi_pR0_se (95%% half-width / 1.96)");
    jam_tsv_comment(&w, "fit a: z0 = z00 - A mu^a, fit b: phi_pR0 = phi00 - B mu^b, "
                    "mu <= %g, z00 A a free (exponent searched in [%g, %g])",
                    o->small_mu_max, JAM_LAW_EXP_LO, JAM_LAW_EXP_HI);
    jam_tsv_comment(&w, "fit c: z00 - z0 = C (phi00 - phi_pR0)^c, mu <= %g, "
                    "effective variance (errors in both), errors of z00 and phi00 "
                    "propagated", o->c_mu_max);
    jam_tsv_comment(&w, "zinf, phiinf: weighted means of z0, phi_pR0 over mu >= %g",
                    o->plateau_mu_min);
    jam_tsv_comment(&w, "fit e: z0 - zinf = D (phi_pR0 - phiinf)^e, %g <= mu < %g, "
                    "effective variance, errors of zinf and phiinf propagated",
                    o->large_mu_min, o->plateau_mu_min);
    jam_tsv_comment(&w, "standard errors from the covariance, scaled by sqrt(chi2/dof) "
                    "when that exceeds 1");
    if ((st = read_series(o, &w, &s))) goto done;

    const int n = s.n ? s.n : 1;
    buf = malloc(5 * (size_t)n * sizeof *buf);
    used = malloc((size_t)n * sizeof *used);
    if (!buf || !used) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    double *mu = buf, *z = buf + n, *sz = buf + 2 * n, *phi = buf + 3 * n,
           *sphi = buf + 4 * n;
    jam_mulaw la, lb, lc, linf_z, linf_p, le;
    int m;

    /* (a), (b): small mu. */
    m = select_range(&s, 0, o->small_mu_max, 0, mu, z, sz, phi, sphi);
    row[C_n_small] = m;
    if ((st = jam_mulaw_small_mu(m, mu, z, sz, "z0", &la)) ||
        (st = jam_mulaw_small_mu(m, mu, phi, sphi, "phi_pR0", &lb)))
        goto done;
    record(&w, row, C_a_fit, "a_fit", &la);
    record(&w, row, C_b_fit, "b_fit", &lb);
    put_small_mu(row, &la, C_z00, C_a_amp);
    put_small_mu(row, &lb, C_phi00, C_b_amp);

    /* (c): z-phi relation against the small-mu limits. */
    if (la.status == JAM_LAW_OK && lb.status == JAM_LAW_OK) {
        m = select_range(&s, 0, o->c_mu_max, 0, mu, z, sz, phi, sphi);
        char what[96];
        snprintf(what, sizeof what, "z00 - z0 vs phi00 - phi_pR0 (mu <= %g)", o->c_mu_max);
        if ((st = jam_mulaw_offset(m, mu, phi, sphi, z, sz, row[C_phi00], row[C_phi00_se],
                                 row[C_z00], row[C_z00_se], +1, 0, what, used, &lc)))
            goto done;
        if (put_relation(row, &lc, C_c, C_c_amp, C_n_c)) {
            for (int k = 0; k < m; k++)
                if (!used[k])
                    jam_tsv_comment(&w, "fit c: mu = %g left out (z0 = %.6g, phi_pR0 "
                                    "= %.6g not below both limits)", mu[k], z[k], phi[k]);
        }
    } else if (la.status == JAM_LAW_REFUSED || lb.status == JAM_LAW_REFUSED) {
        memset(&lc, 0, sizeof lc);
        lc.status = JAM_LAW_REFUSED;
        snprintf(lc.why, sizeof lc.why, "its limits come from fits a and b, refused");
    } else {
        need(&lc, "fit c", "the limits z00, phi00 of fits a and b");
    }
    record(&w, row, C_c_fit, "c_fit", &lc);

    /* Plateau: zinf, phiinf. */
    m = select_range(&s, o->plateau_mu_min, INFINITY, 0, mu, z, sz, phi, sphi);
    row[C_n_plateau] = m;
    if ((st = jam_mulaw_plateau(m, z, sz, "zinf: z0 at mu >= plateau_mu_min", &linf_z)) ||
        (st = jam_mulaw_plateau(m, phi, sphi, "phiinf: phi_pR0 at mu >= plateau_mu_min",
                              &linf_p)))
        goto done;
    jam_mulaw *linf = linf_z.status != JAM_LAW_OK ? &linf_z : &linf_p;
    record(&w, row, C_inf_fit, "inf_fit", linf);
    if (linf_z.status == JAM_LAW_OK && linf_p.status == JAM_LAW_OK) {
        row[C_zinf] = linf_z.fit.par[0];
        row[C_zinf_se] = linf_z.fit.se[0];
        row[C_phiinf] = linf_p.fit.par[0];
        row[C_phiinf_se] = linf_p.fit.se[0];
    }

    /* (d): large-mu relation against the plateau limits; z0 and phi_pR0 must
     * fall with mu there (3 sigma). */
    if (linf->status == JAM_LAW_OK) {
        m = select_range(&s, o->large_mu_min, o->plateau_mu_min, 1, mu, z, sz, phi, sphi);
        char what[96];
        snprintf(what, sizeof what, "z0 - zinf vs phi_pR0 - phiinf (%g <= mu < %g)",
                 o->large_mu_min, o->plateau_mu_min);
        if ((st = jam_mulaw_offset(m, mu, phi, sphi, z, sz, row[C_phiinf], row[C_phiinf_se],
                                 row[C_zinf], row[C_zinf_se], -1, -1, what, used, &le)))
            goto done;
        if (put_relation(row, &le, C_e, C_e_amp, C_n_large)) {
            for (int k = 0; k < m; k++)
                if (!used[k])
                    jam_tsv_comment(&w, "fit e: mu = %g left out (z0 = %.6g, phi_pR0 "
                                    "= %.6g not above both limits)", mu[k], z[k], phi[k]);
        }
    } else {
        need(&le, "fit e", "the plateau limits zinf, phiinf");
    }
    record(&w, row, C_e_fit, "e_fit", &le);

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

int main(int argc, char **argv)
{
    enum { O_ZERO = 256, O_SMALL, O_LARGE, O_CMAX, O_PLAT };
    static const struct option opts[] = {
        {"zero", required_argument, NULL, O_ZERO},
        {"output", required_argument, NULL, 'o'},
        {"small-mu-max", required_argument, NULL, O_SMALL},
        {"large-mu-min", required_argument, NULL, O_LARGE},
        {"c-mu-max", required_argument, NULL, O_CMAX},
        {"plateau-mu-min", required_argument, NULL, O_PLAT},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    options o = {NULL, NULL, DEF_SMALL_MU_MAX, DEF_C_MU_MAX, DEF_LARGE_MU_MIN,
                 DEF_PLATEAU_MU_MIN};
    jam_status st = JAM_OK;
    int c;
    while (!st && (c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case O_ZERO: o.zero = optarg; break;
        case 'o': o.out = optarg; break;
        case O_SMALL:
            st = jam_parse_option_double("--small-mu-max", optarg, 1e-300, HUGE_VAL, &o.small_mu_max);
            break;
        case O_LARGE:
            st = jam_parse_option_double("--large-mu-min", optarg, 1e-300, HUGE_VAL, &o.large_mu_min);
            break;
        case O_CMAX:
            st = jam_parse_option_double("--c-mu-max", optarg, 1e-300, HUGE_VAL, &o.c_mu_max);
            break;
        case O_PLAT:
            st = jam_parse_option_double("--plateau-mu-min", optarg, 1e-300, HUGE_VAL,
                                   &o.plateau_mu_min);
            break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!st && (!o.zero || !o.out || optind < argc)) {
        fprintf(stderr, "jam_muscale: error: %s\n",
                optind < argc ? "unexpected argument" : "--zero and -o are required");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!st && !(o.large_mu_min < o.plateau_mu_min))
        st = JAM_FAIL(JAM_ERR_USAGE, "--large-mu-min (%g) must be below --plateau-mu-min "
                      "(%g)", o.large_mu_min, o.plateau_mu_min);
    if (!st) st = run(&o);
    if (st) {
        fprintf(stderr, "jam_muscale: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
