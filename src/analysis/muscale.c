/* muscale.c — the friction scaling laws of Fig. 4 (muscale.h). */
#include "muscale.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fits.h"
#include "mulaw.h"
#include "version.h"

#define NCOL JAM_MUSCALE_NCOL

jam_muscale_params jam_muscale_defaults(void)
{
    jam_muscale_params p = {JAM_MUSCALE_SMALL_MU_MAX, JAM_MUSCALE_C_MU_MAX,
                            JAM_MUSCALE_LARGE_MU_MIN, JAM_MUSCALE_PLATEAU_MU_MIN};
    return p;
}

/* The doc of each column, in the order of JAM_MS_* (names below). */
static const char *const col_doc[NCOL] = {
    "1, z at mu -> 0, p -> 0 (fit a)",
    "1, standard error of z00",
    "1, exponent of z00 - z = A mu^a (small mu)",
    "1, standard error of a",
    "1, chi2/dof of fit a",
    "1, phi_pR at mu -> 0, p -> 0 (fit b)",
    "1, standard error of phi00",
    "1, exponent of phi00 - phi_pR = B mu^b (small mu)",
    "1, standard error of b",
    "1, chi2/dof of fit b",
    "1, exponent of z00 - z = C (phi00 - phi_pR)^c",
    "1, standard error of c (limits' errors included)",
    "1, chi2/dof of fit c",
    "1, z at mu -> infinity, p -> 0 (plateau mean)",
    "1, standard error of zinf",
    "1, phi_pR at mu -> infinity, p -> 0 (plateau mean)",
    "1, standard error of phiinf",
    "1, exponent of z - zinf = D (phi_pR - phiinf)^e (large mu)",
    "1, standard error of e (limits' errors included)",
    "1, chi2/dof of fit e",
    "1, fits a and b use mu <= small_mu_max",
    "1, fit e uses large_mu_min <= mu < plateau_mu_min",
    "1, fit c uses mu <= c_mu_max",
    "1, zinf and phiinf average mu >= plateau_mu_min",
    "1, amplitude A of z00 - z = A mu^a",
    "1, standard error of A",
    "1, amplitude B of phi00 - phi_pR = B mu^b",
    "1, standard error of B",
    "1, amplitude C of z00 - z = C (phi00 - phi_pR)^c",
    "1, standard error of C",
    "1, amplitude D of z - zinf = D (phi_pR - phiinf)^e",
    "1, standard error of D",
    "1, points in fits a and b",
    "1, points in fit c (after dropping wrong-side deviations)",
    "1, points in fit e (after dropping wrong-side deviations)",
    "1, points averaged for zinf and phiinf",
    "1, outcome of fit a: 1 ok, 0 no data, -1 refused, -2 undetermined",
    "1, outcome of fit b (as a_fit)",
    "1, outcome of fit c (as a_fit)",
    "1, outcome of the plateau means zinf, phiinf (as a_fit)",
    "1, outcome of fit e (as a_fit)",
};
const char *const jam_muscale_col_name[NCOL] = {
    "z00", "z00_se", "a", "a_se", "a_chi2dof", "phi00", "phi00_se", "b", "b_se", "b_chi2dof",
    "c", "c_se", "c_chi2dof", "zinf", "zinf_se", "phiinf", "phiinf_se", "e", "e_se",
    "e_chi2dof", "small_mu_max", "large_mu_min", "c_mu_max", "plateau_mu_min", "a_amp",
    "a_amp_se", "b_amp", "b_amp_se", "c_amp", "c_amp_se", "e_amp", "e_amp_se", "n_small", "n_c",
    "n_large", "n_plateau", "a_fit", "b_fit", "c_fit", "inf_fit", "e_fit",
};

void jam_muscale_series_free(jam_muscale_series *s)
{
    free(s->mu);
    memset(s, 0, sizeof *s);
}

/* Row indices by their mu (qsort_r: no global for the comparison). */
static int cmp_idx(const void *a, const void *b, void *mus)
{
    const double *mu = mus;
    double x = mu[*(const int *)a], y = mu[*(const int *)b];
    return (x > y) - (x < y);
}

jam_status jam_muscale_series_read(const char *zero, jam_tsv_writer *w, jam_muscale_series *s)
{
    jam_tsv_table t;
    memset(s, 0, sizeof *s);
    jam_status st = jam_tsv_table_read(zero, &t);
    if (st) return st;
    int cmu, cz, czs, czf, cp, cps, cpf;
    int *idx = NULL;
    double *mu_raw = NULL;
    if ((st = jam_tsv_table_require_col(&t, zero, "mu", &cmu)) ||
        (st = jam_tsv_table_require_col(&t, zero, "z0", &cz)) ||
        (st = jam_tsv_table_require_col(&t, zero, "z0_se", &czs)) ||
        (st = jam_tsv_table_require_col(&t, zero, "z_fit", &czf)) ||
        (st = jam_tsv_table_require_col(&t, zero, "phi_pR0", &cp)) ||
        (st = jam_tsv_table_require_col(&t, zero, "phi_pR0_se", &cps)) ||
        (st = jam_tsv_table_require_col(&t, zero, "phi_pR_fit", &cpf)))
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
    qsort_r(idx, (size_t)n, sizeof *idx, cmp_idx, mu_raw);
    for (int k = 0; k < n; k++) {
        int r = idx[k];
        double mu = mu_raw[r];
        if (!isfinite(mu) || mu < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: data row %d: mu = %g", zero, r + 1, mu);
            goto done;
        }
        if (k > 0 && mu == mu_raw[idx[k - 1]]) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: two rows for mu = %g", zero, mu);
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
    if (st) jam_muscale_series_free(s);
    return st;
}

/* Copy the points with lo <= mu <= hi (hi_open: mu < hi). */
static int select_range(const jam_muscale_series *s, double lo, double hi, int hi_open,
                        double *mu, double *z, double *sz, double *phi, double *sphi)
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
_Static_assert(JAM_MS_A_CHI2DOF == JAM_MS_Z00 + 4 && JAM_MS_B_CHI2DOF == JAM_MS_PHI00 + 4 &&
               JAM_MS_A_AMP_SE == JAM_MS_A_AMP + 1 && JAM_MS_B_AMP_SE == JAM_MS_B_AMP + 1,
               "put_small_mu: column order of JAM_MS_*");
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
_Static_assert(JAM_MS_C_CHI2DOF == JAM_MS_C + 2 && JAM_MS_E_CHI2DOF == JAM_MS_E + 2 &&
               JAM_MS_C_AMP_SE == JAM_MS_C_AMP + 1 && JAM_MS_E_AMP_SE == JAM_MS_E_AMP + 1,
               "put_relation: column order of JAM_MS_*");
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

/* The series' points of one mu range (select_range), and which of them a
 * relation fit used. */
typedef struct {
    double *mu, *z, *sz, *phi, *sphi;
    int *used;
} picked;

static int pick(const jam_muscale_series *s, double lo, double hi, int hi_open, picked *b)
{
    return select_range(s, lo, hi, hi_open, b->mu, b->z, b->sz, b->phi, b->sphi);
}

/* Fit c or e: z0 against phi_pR0 as deviations from a pair of limits. */
typedef struct {
    const char *name;          /* "c", "e" */
    int phi_lim, z_lim;        /* the limits' columns, each followed by its se */
    int sign, mono_sign;       /* jam_mulaw_offset's */
    int col, col_amp, col_n;   /* put_relation's */
    const char *side;          /* where a point it uses lies: below or above both limits */
} relation;
_Static_assert(JAM_MS_PHI00_SE == JAM_MS_PHI00 + 1 && JAM_MS_Z00_SE == JAM_MS_Z00 + 1 &&
               JAM_MS_PHIINF_SE == JAM_MS_PHIINF + 1 && JAM_MS_ZINF_SE == JAM_MS_ZINF + 1,
               "relation: a limit's se follows it in JAM_MS_*");
static const relation fit_c = {"c", JAM_MS_PHI00, JAM_MS_Z00, +1, 0,
                               JAM_MS_C, JAM_MS_C_AMP, JAM_MS_N_C, "below"};
static const relation fit_e = {"e", JAM_MS_PHIINF, JAM_MS_ZINF, -1, -1,
                               JAM_MS_E, JAM_MS_E_AMP, JAM_MS_N_LARGE, "above"};

/* The relation R on the M points of B into ROW, every point it left out
 * named in W. */
static jam_status fit_relation(const relation *r, const char *what, int m, const picked *b,
                               jam_tsv_writer *w, double *row, jam_mulaw *law)
{
    jam_status st = jam_mulaw_offset(m, b->mu, b->phi, b->sphi, b->z, b->sz, row[r->phi_lim],
                                     row[r->phi_lim + 1], row[r->z_lim], row[r->z_lim + 1],
                                     r->sign, r->mono_sign, what, b->used, law);
    if (st) return st;
    if (put_relation(row, law, r->col, r->col_amp, r->col_n)) {
        for (int k = 0; k < m; k++)
            if (!b->used[k])
                jam_tsv_comment(w, "fit %s: mu = %g left out (z0 = %.6g, phi_pR0 "
                                "= %.6g not %s both limits)", r->name, b->mu[k], b->z[k],
                                b->phi[k], r->side);
    }
    return JAM_OK;
}

/* The plateau means zinf, phiinf into ROW; the law whose outcome counts
 * (z's unless z's is fitted) into *LINF. */
static jam_status fit_plateau(const jam_muscale_series *s, const jam_muscale_params *o,
                              picked *b, jam_tsv_writer *w, double *row, jam_mulaw *linf)
{
    jam_mulaw linf_z, linf_p;
    int m = pick(s, o->plateau_mu_min, INFINITY, 0, b);
    row[JAM_MS_N_PLATEAU] = m;
    jam_status st;
    if ((st = jam_mulaw_plateau(m, b->z, b->sz, "zinf: z0 at mu >= plateau_mu_min", &linf_z)) ||
        (st = jam_mulaw_plateau(m, b->phi, b->sphi, "phiinf: phi_pR0 at mu >= plateau_mu_min",
                                &linf_p)))
        return st;
    *linf = linf_z.status != JAM_LAW_OK ? linf_z : linf_p;
    record(w, row, JAM_MS_INF_FIT, "inf_fit", linf);
    if (linf_z.status == JAM_LAW_OK && linf_p.status == JAM_LAW_OK) {
        row[JAM_MS_ZINF] = linf_z.fit.par[0];
        row[JAM_MS_ZINF_SE] = linf_z.fit.se[0];
        row[JAM_MS_PHIINF] = linf_p.fit.par[0];
        row[JAM_MS_PHIINF_SE] = linf_p.fit.se[0];
    }
    return JAM_OK;
}

jam_status jam_muscale_fit(const jam_muscale_series *s, const jam_muscale_params *o,
                           jam_tsv_writer *w, double *row)
{
    double *buf = NULL;
    int *used = NULL;
    jam_status st = JAM_OK;
    for (int k = 0; k < NCOL; k++) row[k] = NAN;
    row[JAM_MS_SMALL_MU_MAX] = o->small_mu_max;
    row[JAM_MS_LARGE_MU_MIN] = o->large_mu_min;
    row[JAM_MS_C_MU_MAX] = o->c_mu_max;
    row[JAM_MS_PLATEAU_MU_MIN] = o->plateau_mu_min;

    const int n = s->n ? s->n : 1;
    buf = malloc(5 * (size_t)n * sizeof *buf);
    used = malloc((size_t)n * sizeof *used);
    if (!buf || !used) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        goto done;
    }
    picked b = {buf, buf + n, buf + 2 * n, buf + 3 * n, buf + 4 * n, used};
    jam_mulaw la, lb, lc, linf, le;
    int m;
    char what[96];

    /* (a), (b): small mu. */
    m = pick(s, 0, o->small_mu_max, 0, &b);
    row[JAM_MS_N_SMALL] = m;
    if ((st = jam_mulaw_small_mu(m, b.mu, b.z, b.sz, "z0", &la)) ||
        (st = jam_mulaw_small_mu(m, b.mu, b.phi, b.sphi, "phi_pR0", &lb)))
        goto done;
    record(w, row, JAM_MS_A_FIT, "a_fit", &la);
    record(w, row, JAM_MS_B_FIT, "b_fit", &lb);
    put_small_mu(row, &la, JAM_MS_Z00, JAM_MS_A_AMP);
    put_small_mu(row, &lb, JAM_MS_PHI00, JAM_MS_B_AMP);

    /* (c): z-phi relation against the small-mu limits. */
    if (la.status == JAM_LAW_OK && lb.status == JAM_LAW_OK) {
        m = pick(s, 0, o->c_mu_max, 0, &b);
        snprintf(what, sizeof what, "z00 - z0 vs phi00 - phi_pR0 (mu <= %g)", o->c_mu_max);
        if ((st = fit_relation(&fit_c, what, m, &b, w, row, &lc)))
            goto done;
    } else if (la.status == JAM_LAW_REFUSED || lb.status == JAM_LAW_REFUSED) {
        memset(&lc, 0, sizeof lc);
        lc.status = JAM_LAW_REFUSED;
        snprintf(lc.why, sizeof lc.why, "its limits come from fits a and b, refused");
    } else {
        need(&lc, "fit c", "the limits z00, phi00 of fits a and b");
    }
    record(w, row, JAM_MS_C_FIT, "c_fit", &lc);

    if ((st = fit_plateau(s, o, &b, w, row, &linf)))
        goto done;

    /* (e): large-mu relation against the plateau limits; z0 and phi_pR0 must
     * fall with mu there (3 sigma). */
    if (linf.status == JAM_LAW_OK) {
        m = pick(s, o->large_mu_min, o->plateau_mu_min, 1, &b);
        snprintf(what, sizeof what, "z0 - zinf vs phi_pR0 - phiinf (%g <= mu < %g)",
                 o->large_mu_min, o->plateau_mu_min);
        if ((st = fit_relation(&fit_e, what, m, &b, w, row, &le)))
            goto done;
    } else {
        need(&le, "fit e", "the plateau limits zinf, phiinf");
    }
    record(w, row, JAM_MS_E_FIT, "e_fit", &le);

done:
    free(buf);
    free(used);
    return st;
}

/* The table's provenance and the choices its laws were fitted with. */
static void write_comments(jam_tsv_writer *w, const char *zero, const jam_muscale_params *o)
{
    jam_tsv_comment(w, "tool: jam_muscale");
    jam_tsv_comment(w, "code_version: %s", jam_code_version());
    jam_tsv_input(w, "inputs", zero, "");
    jam_tsv_comment(w, "point errors: z0_se, phi_pR0_se (95%% half-width / 1.96)");
    jam_tsv_comment(w, "fit a: z0 = z00 - A mu^a, fit b: phi_pR0 = phi00 - B mu^b, "
                    "mu <= %g, z00 A a free (exponent searched in [%g, %g])",
                    o->small_mu_max, JAM_LAW_EXP_LO, JAM_LAW_EXP_HI);
    jam_tsv_comment(w, "fit c: z00 - z0 = C (phi00 - phi_pR0)^c, mu <= %g, "
                    "effective variance (errors in both), errors of z00 and phi00 "
                    "propagated", o->c_mu_max);
    jam_tsv_comment(w, "zinf, phiinf: weighted means of z0, phi_pR0 over mu >= %g",
                    o->plateau_mu_min);
    jam_tsv_comment(w, "fit e: z0 - zinf = D (phi_pR0 - phiinf)^e, %g <= mu < %g, "
                    "effective variance, errors of zinf and phiinf propagated",
                    o->large_mu_min, o->plateau_mu_min);
    jam_tsv_comment(w, "standard errors from the covariance, scaled by sqrt(chi2/dof) "
                    "when that exceeds 1");
}

jam_status jam_muscale_write(const char *zero, const jam_muscale_params *o, const char *out)
{
    if (!(o->large_mu_min < o->plateau_mu_min))
        return JAM_FAIL(JAM_ERR_USAGE, "--large-mu-min (%g) must be below --plateau-mu-min "
                        "(%g)", o->large_mu_min, o->plateau_mu_min);
    jam_muscale_series s = {0};
    jam_tsv_writer w = {0};
    double row[NCOL];
    jam_status st = jam_tsv_open(&w, out);
    if (st) return st;
    write_comments(&w, zero, o);
    if ((st = jam_muscale_series_read(zero, &w, &s)) || (st = jam_muscale_fit(&s, o, &w, row)))
        goto done;
    jam_tsv_columns(&w, NCOL, jam_muscale_col_name, col_doc);
    jam_tsv_row(&w, row);
    st = jam_tsv_commit(&w);
done:
    if (st && w.tmp) jam_tsv_abort(&w);
    jam_muscale_series_free(&s);
    return st;
}
