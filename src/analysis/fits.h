/* fits.h — the weighted fits behind the zero-pressure extrapolation
 * (FORMATS.md §5, Fig. 3) and the friction scaling laws (§6, Fig. 4).
 *
 * Conventions shared by every fit here:
 *   - data points carry absolute standard errors se > 0; the weights are
 *     1/se^2 and the reported standard errors come from the covariance
 *     (J^T W J)^{-1}, NOT rescaled by chi2/dof.  chi2/dof is reported next
 *     to them so that a reader sees when the point errors are too small
 *     (chi2/dof >> 1) instead of having it silently folded in;
 *   - degenerate input is an error, never a number: fewer points than
 *     parameters, non-finite values, se <= 0 or non-finite -> JAM_ERR_INPUT;
 *     a singular problem, a failed or non-converged minimisation, or an
 *     undetermined parameter (non-finite or zero variance) -> JAM_ERR_NUMERIC;
 *   - chi2dof is NaN when dof = 0 (as many points as parameters);
 *   - GSL's abort-on-error handler is switched off inside each call and
 *     restored afterwards (library code must not abort the tool).
 * The message of a failure (jam_last_error()) says what was wrong but not
 * which series it was: callers prefix that context. */
#ifndef JAM_FITS_H
#define JAM_FITS_H

#include "status.h"

#define JAM_FIT_MAXPAR 4

typedef struct {
    int npar;                                   /* parameters fitted      */
    int n;                                      /* points used            */
    double par[JAM_FIT_MAXPAR];                 /* best-fit values        */
    double se[JAM_FIT_MAXPAR];                  /* sqrt(diag cov)         */
    double cov[JAM_FIT_MAXPAR][JAM_FIT_MAXPAR]; /* parameter covariance   */
    double chi2;                                /* sum of weighted resid^2 */
    int dof;                                    /* n - npar               */
    double chi2dof;                             /* chi2/dof, NaN if dof=0 */
    int iter;                                   /* solver iterations (0 = linear) */
} jam_fit;

/* Indices into jam_fit.par for the power-law fits. */
enum { JAM_POW_Y0 = 0, JAM_POW_AMP = 1, JAM_POW_BETA = 2 };

/* y = y0 + amp * x^beta with beta fixed: weighted linear least squares in
 * t = x^beta (gsl_fit_wlinear).  x >= 0; at least 2 distinct x.
 * par = {y0, amp}. */
jam_status jam_fit_power_fixed(int n, const double *x, const double *y,
                               const double *se, double beta, jam_fit *fit);

/* y = y0 + amp * x^beta with y0, amp, beta free (gsl_multifit_nlinear,
 * covariance from gsl_multifit_nlinear_covar).  The problem is linear in
 * (y0, amp) for a given beta, so the start is the best of a log grid of
 * fixed-beta fits over [beta_lo, beta_hi]; a minimum at the edge of that
 * grid, or a final beta outside it, means the data do not pick an exponent
 * and is JAM_ERR_NUMERIC.  x >= 0; at least 3 points and 2 distinct x > 0.
 * par = {y0, amp, beta}. */
jam_status jam_fit_power_free(int n, const double *x, const double *y,
                              const double *se, double beta_lo,
                              double beta_hi, jam_fit *fit);

/* A power law between two measured deviations from fitted limits:
 *   dy = C * dx^k,   dx = sign*(x0 - x_i),  dy = sign*(y0 - y_i),
 * e.g. (z00 - z) = C (phi00 - phi)^c with sign = +1, or
 * (z - zinf) = C (phi - phiinf)^e with sign = -1.
 * Both coordinates have errors (sx, sy), so the fit uses the effective
 * variance sy^2 + (dC dx^k/ddx)^2 sx^2, iterated to self-consistency, and is
 * done in linear space (logs of deviations comparable to their errors are
 * strongly biased).  Only points with dx > 0 and dy > 0 can enter a power
 * law; the others are left out (used[i] = 0; used may be NULL).  The
 * uncertainty of the limits x0, y0 (sx0, sy0 >= 0, taken as independent) is
 * propagated to (C, k) by central differences with the selection of points
 * held fixed.  At least 2 points must remain.  par = {k, C}. */
enum { JAM_OP_K = 0, JAM_OP_C = 1 };
jam_status jam_fit_offset_power(int n, const double *x, const double *sx,
                                const double *y, const double *sy, double x0,
                                double sx0, double y0, double sy0, int sign,
                                int *used, jam_fit *fit);

/* Weighted mean of n >= 1 values: par = {mean}, se = 1/sqrt(sum w),
 * chi2dof of the scatter about the mean (NaN for n = 1). */
jam_status jam_fit_wmean(int n, const double *y, const double *se,
                         jam_fit *fit);

/* A power law y0 + amp x^beta is monotonic, so a series that turns round
 * cannot be fitted by one.  With the points taken in increasing x, fails
 * (JAM_ERR_NUMERIC, naming the pair) if a step goes against `sign` (+1
 * increasing, -1 decreasing) by more than nsigma combined standard errors,
 * or if the net change from the first to the last point is not in the
 * direction `sign`.  Steps within noise are allowed. */
jam_status jam_fit_check_monotonic(int n, const double *x, const double *y,
                               const double *se, int sign, double nsigma);

#endif
