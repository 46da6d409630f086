/* p0fit.c — p -> 0 extrapolation over realizations (see p0fit.h). */
#include "p0fit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_rng.h>

#include "student_t.h"

#define Z975 JAM_STUDENT_T_Z975

jam_p0fit_params jam_p0fit_defaults(double beta)
{
    jam_p0fit_params p = {.beta = beta, .choose_range = 1,
                          .min_pressures = JAM_P0_MIN_PRESSURES,
                          .accept_p = JAM_P0_ACCEPT_P,
                          .n_boot = JAM_P0_DEFAULT_BOOT, .seed = 20070101UL};
    return p;
}

/* Weighted line through the pressure means, weights = realizations per
 * pressure: the same estimates as OLS over every realization. */
static jam_status line_of_means(int np, const double *t, const double *w,
                                const double *mean, jam_p0ols *o)
{
    double chi2;
    int rc = gsl_fit_wlinear(t, 1, w, 1, mean, 1, (size_t)np, &o->x0, &o->amp,
                             &o->c00, &o->c01, &o->c11, &chi2);
    if (rc != GSL_SUCCESS || !isfinite(o->x0) || !isfinite(o->amp) ||
        !isfinite(o->c00) || !isfinite(o->c11))
        return JAM_FAIL(JAM_ERR_NUMERIC, "p -> 0 line fit failed (%s)",
                        gsl_strerror(rc));
    o->ss_lof = chi2;
    return JAM_OK;
}

jam_status jam_p0fit_ols(int np, const double *p, const int *nr,
                         const double *const *y, double beta, jam_p0ols *o)
{
    memset(o, 0, sizeof *o);
    if (np < 2)
        return JAM_FAIL(JAM_ERR_INPUT, "%d pressure(s): a line needs 2", np);
    double *buf = malloc(3 * (size_t)np * sizeof *buf);
    if (!buf) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    double *t = buf, *w = buf + np, *mean = buf + 2 * np;
    for (int j = 0; j < np; j++) {
        double s = 0;
        for (int r = 0; r < nr[j]; r++) s += y[j][r];
        mean[j] = s / nr[j];
        double ss = 0;
        for (int r = 0; r < nr[j]; r++) ss += (y[j][r] - mean[j]) * (y[j][r] - mean[j]);
        o->ss_pe += ss;
        o->n += nr[j];
        t[j] = pow(p[j], beta);
        w[j] = nr[j];
    }
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    jam_status st = line_of_means(np, t, w, mean, o);
    gsl_set_error_handler(old);
    free(buf);
    return st;
}

/* Lack-of-fit p-value of a fit over k pressures (NaN when untestable). */
static double lof_pvalue(const jam_p0ols *o, int k)
{
    int df_lof = k - 2, df_pe = o->n - k;
    if (df_lof < 1 || df_pe < 1) return NAN;
    if (o->ss_lof == 0) return 1.0;
    if (o->ss_pe == 0) return 0.0;
    double F = (o->ss_lof / df_lof) / (o->ss_pe / df_pe);
    return gsl_cdf_fdist_Q(F, df_lof, df_pe);
}

static jam_status bootstrap_sd(int np, const double *p, const int *nr,
                               const double *const *y, const jam_p0fit_params *par,
                               double *sd)
{
    double *buf = malloc(((size_t)3 * np + (size_t)par->n_boot) * sizeof *buf);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!buf || !rng) {
        free(buf);
        if (rng) gsl_rng_free(rng);
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    }
    double *t = buf, *w = buf + np, *mean = buf + 2 * np, *x0 = buf + 3 * np;
    /* Resampled deviations from a pressure's mean are scaled by
     * sqrt(n / (n - 1)): the plain bootstrap variance of a mean is
     * (n - 1)/n of the unbiased one (4% low at 30 realizations). */
    double *mean0 = malloc((size_t)np * 2 * sizeof *mean0);
    if (!mean0) {
        free(buf);
        gsl_rng_free(rng);
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    }
    double *inflate = mean0 + np;
    for (int j = 0; j < np; j++) {
        t[j] = pow(p[j], par->beta);
        w[j] = nr[j];
        double s = 0;
        for (int r = 0; r < nr[j]; r++) s += y[j][r];
        mean0[j] = s / nr[j];
        inflate[j] = nr[j] > 1 ? sqrt((double)nr[j] / (nr[j] - 1)) : 0;
    }
    gsl_rng_set(rng, par->seed);
    jam_status st = JAM_OK;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    for (long b = 0; b < par->n_boot && !st; b++) {
        for (int j = 0; j < np; j++) {
            double s = 0;
            for (int r = 0; r < nr[j]; r++)
                s += y[j][gsl_rng_uniform_int(rng, (unsigned long)nr[j])];
            mean[j] = mean0[j] + inflate[j] * (s / nr[j] - mean0[j]);
        }
        jam_p0ols o;
        st = line_of_means(np, t, w, mean, &o);
        x0[b] = o.x0;
    }
    gsl_set_error_handler(old);
    if (!st) {
        double m = 0, s2 = 0;
        for (long b = 0; b < par->n_boot; b++) m += x0[b];
        m /= par->n_boot;
        for (long b = 0; b < par->n_boot; b++) s2 += (x0[b] - m) * (x0[b] - m);
        *sd = sqrt(s2 / (par->n_boot - 1));
    }
    gsl_rng_free(rng);
    free(mean0);
    free(buf);
    return st;
}

static void no_data(jam_p0fit *out, const char *why)
{
    out->status = JAM_P0_NO_DATA;
    snprintf(out->why, sizeof out->why, "%s", why);
}

/* The parameters and the data are usable: pressures > 0 and increasing,
 * every one with a realization, every value finite. */
static jam_status check_input(int np, const double *p, const int *nr,
                              const double *const *y, const jam_p0fit_params *par)
{
    if (!(par->beta > 0) || !isfinite(par->beta) || par->n_boot < 2 ||
        (par->choose_range && par->min_pressures < 3))
        return JAM_FAIL(JAM_ERR_INPUT, "p0fit: bad parameters (beta %g, boot %ld, "
                        "min pressures %d)", par->beta, par->n_boot, par->min_pressures);
    for (int j = 0; j < np; j++) {
        if (!(p[j] > 0) || !isfinite(p[j]) || (j > 0 && !(p[j] > p[j - 1])))
            return JAM_FAIL(JAM_ERR_INPUT, "p0fit: pressures must be > 0 and strictly "
                            "increasing (p[%d] = %g)", j, p[j]);
        if (nr[j] < 1)
            return JAM_FAIL(JAM_ERR_INPUT, "p0fit: p = %g has no realization", p[j]);
        for (int r = 0; r < nr[j]; r++)
            if (!isfinite(y[j][r]))
                return JAM_FAIL(JAM_ERR_INPUT, "p0fit: p = %g, realization %d: value %g",
                                p[j], r, y[j][r]);
    }
    return JAM_OK;
}

/* The range: the longest run of lowest pressures the law fits (or all of
 * them, where the rule is off or cannot be applied), with its status and
 * why into OUT.  *HAVE_O: O is already the fit on the *K_OUT chosen. */
static jam_status choose_range(int np, const double *p, const int *nr,
                               const double *const *y, const jam_p0fit_params *par, int exact,
                               jam_p0fit *out, int *k_out, jam_p0ols *o, int *have_o)
{
    int k = np;
    jam_status st;
    out->status = JAM_P0_OK;
    if (exact) {
        snprintf(out->why, sizeof out->why, "every realization at all %d pressures is "
                 "exactly %g", np, y[0][0]);
    } else if (!par->choose_range) {
        snprintf(out->why, sizeof out->why, "all %d pressures (no range rule)", np);
    } else if (np < par->min_pressures) {
        out->status = JAM_P0_UNTESTED;
        snprintf(out->why, sizeof out->why, "%d pressures, fewer than the %d the range "
                 "rule needs: all used, the law untested", np, par->min_pressures);
    } else {
        double first_p = NAN;
        for (k = np; k >= par->min_pressures; k--) {
            if ((st = jam_p0fit_ols(k, p, nr, y, par->beta, o))) return st;
            double q = lof_pvalue(o, k);
            if (k == np) first_p = q;
            if (isnan(q)) {
                k = np;
                out->status = JAM_P0_UNTESTED;
                snprintf(out->why, sizeof out->why, "no replicate realizations: the "
                         "law cannot be tested, all %d pressures used", np);
                break;
            }
            if (q >= par->accept_p) {
                *have_o = 1;
                snprintf(out->why, sizeof out->why, "lowest %d of %d pressures (p <= %g): "
                         "lack-of-fit p = %.3g%s", k, np, p[k - 1], q,
                         k < np ? "" : " with every pressure");
                break;
            }
        }
        if (k < par->min_pressures) {
            k = par->min_pressures;
            out->status = JAM_P0_LAW_REJECTED;
            snprintf(out->why, sizeof out->why, "the p^%.4g law is rejected on every run "
                     "of >= %d lowest pressures (lack-of-fit p = %.3g on all %d); the "
                     "lowest %d used", par->beta, par->min_pressures, first_p, np, k);
        }
    }
    *k_out = k;
    return JAM_OK;
}

jam_status jam_p0fit_run(int np, const double *p, const int *nr,
                         const double *const *y, const jam_p0fit_params *par,
                         jam_p0fit *out)
{
    memset(out, 0, sizeof *out);
    out->x0 = out->x0_se = out->x0_se_fit = out->x0_se_boot = NAN;
    out->amp = out->amp_se = out->lof_p = out->sigma = out->p_hi = NAN;
    jam_status st = check_input(np, p, nr, y, par);
    if (st) return st;
    if (np < 2) {
        no_data(out, np == 1 ? "one pressure: no extrapolation" : "no pressure");
        return JAM_OK;
    }

    /* Every realization equal (n_m = 0 at mu -> infinity, say): exact. */
    int exact = 1;
    for (int j = 0; j < np && exact; j++)
        for (int r = 0; r < nr[j]; r++)
            if (y[j][r] != y[0][0]) exact = 0;

    int k = np;
    jam_p0ols o;
    int have_o = 0;        /* o already fitted on the k chosen */
    st = choose_range(np, p, nr, y, par, exact, out, &k, &o, &have_o);
    if (st) return st;
    if (!have_o && (st = jam_p0fit_ols(k, p, nr, y, par->beta, &o))) return st;
    out->np = k;
    out->n = o.n;
    out->p_hi = p[k - 1];
    out->dof = o.n - 2;
    out->lof_p = lof_pvalue(&o, k);
    out->exact = exact;
    out->x0 = o.x0;
    out->amp = o.amp;
    if (exact) {
        out->amp = 0;
        out->x0_se = out->x0_se_fit = out->x0_se_boot = out->amp_se = out->sigma = 0;
        return JAM_OK;
    }
    if (out->dof < 1) {
        no_data(out, "one realization at each of two pressures: no error bar");
        return JAM_OK;
    }
    double s2 = (o.ss_pe + o.ss_lof) / out->dof;
    double tq = jam_student_t_975(out->dof);
    out->sigma = sqrt(s2);
    out->x0_se_fit = tq * sqrt(s2 * o.c00) / Z975;
    out->amp_se = tq * sqrt(s2 * o.c11) / Z975;
    double sd_boot = 0;
    if ((st = bootstrap_sd(k, p, nr, y, par, &sd_boot))) return st;
    /* No t factor here: the bootstrap guards against a scatter that differs
     * between pressures, which matters at many realizations; at 2-3 it is
     * too coarse to be the estimate (h_fit, with its t, is). */
    out->x0_se_boot = sd_boot;
    out->x0_se = fmax(out->x0_se_fit, out->x0_se_boot);
    return JAM_OK;
}
