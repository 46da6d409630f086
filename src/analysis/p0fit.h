/* p0fit.h — the p -> 0 extrapolation of one quantity at one friction
 * coefficient, from its realizations (docs/FORMATS.md §5; the black
 * squares of Fig. 1 and the p = 0 points of Fig. 3 of Shundyak, van Hecke &
 * van Saarloos 2007).
 *
 * Model: X(p) = X0 + amp p^beta, beta fixed by the contact law.
 *
 * Estimator (chosen so that its error bar covers: tests/unit/test_coverage.c):
 *   - ordinary least squares over the individual realizations (every packing
 *     one datum, equal weights): at 2-3 realizations per point the per-point
 *     standard errors are estimates with 1-2 degrees of freedom, and using
 *     them as weights makes the fit's error bar far too small;
 *   - the residual variance is pooled over the whole fit (within-pressure
 *     scatter and lack of fit together), with nu = N - 2 degrees of freedom,
 *     so a law that does not fit inflates its own error bar;
 *   - 95% half-width h_fit = t_{0.975, nu} se_fit (Student-t for the number of
 *     realizations actually used);
 *   - bootstrap over realizations within each pressure (refit the same way,
 *     resampled deviations scaled by sqrt(n/(n-1)) so that the bootstrap
 *     variance of a mean is unbiased): h_boot = 1.96 sd_boot, robust to a
 *     scatter that differs between pressures; the reported half-width is
 *     the larger of the two;
 *   - X0_se = h / 1.96: a "Gaussian-equivalent" standard error, so that
 *     X0 +- 1.96 X0_se is the 95% interval and a reader may combine it as a
 *     standard error.
 *
 * Fit range, fixed in advance and the same for every scene: with the
 * pressures p_1 < p_2 < ... of the series, the fit uses the longest run of
 * lowest pressures p_1..p_k, k >= min_pressures (3), whose lack-of-fit test
 * accepts the law (p-value >= accept_p, 0.01).  The test is the classical
 * lack-of-fit F test of a regression with replicates:
 *   F = [SS_lof / (k - 2)] / [SS_pe / (N - k)],
 * SS_pe the scatter of realizations about their pressure's mean, SS_lof the
 * weighted scatter of the means about the law.  When no k is accepted the
 * lowest min_pressures are used and the result is flagged (status
 * JAM_P0_LAW_REJECTED): its error bar already carries the misfit.
 * Why 0.01 and not 0.05: when the law holds, a range shortened by a chance
 * rejection covers the truth in only ~50% of cases (the fluctuation that
 * failed the long range sits in the short one); at 0.05 that happens in 5%
 * of series and costs 1% of coverage, at 0.01 in 0.5% (test_coverage.c). */
#ifndef JAM_P0FIT_H
#define JAM_P0FIT_H

#include "status.h"

#define JAM_P0_MIN_PRESSURES 3
#define JAM_P0_ACCEPT_P 0.01
#define JAM_P0_DEFAULT_BOOT 1000

/* What the result may be used for; written as the X_fit column. */
typedef enum {
    JAM_P0_NO_DATA = 0,        /* too few pressures/realizations: no X0      */
    JAM_P0_OK = 1,             /* the law accepted on the range used          */
    JAM_P0_LAW_REJECTED = 2,   /* no range accepted the law; X0 from the
                                  lowest pressures, misfit in its error bar   */
    JAM_P0_UNTESTED = 3        /* fewer pressures than the rule needs: X0
                                  from all of them, the law not tested        */
} jam_p0fit_status;

typedef struct {
    double beta;           /* fixed exponent of the law (> 0)                 */
    int choose_range;      /* 1: the rule above; 0: every pressure given      */
    int min_pressures;     /* shortest range the rule may use (>= 3)          */
    double accept_p;       /* lack-of-fit p-value a range needs               */
    long n_boot;           /* bootstrap replicates (>= 2)                     */
    unsigned long seed;    /* gsl mt19937 seed of the bootstrap               */
} jam_p0fit_params;

jam_p0fit_params jam_p0fit_defaults(double beta);

typedef struct {
    jam_p0fit_status status;
    char why[256];         /* one line: the range chosen and why             */
    int np;                /* pressures used: the lowest np of the series     */
    int n;                 /* realizations used                               */
    double p_hi;           /* largest pressure used                           */
    double x0, x0_se;      /* X0 and its Gaussian-equivalent standard error   */
    double x0_se_fit;      /* h_fit / 1.96                                    */
    double x0_se_boot;     /* sd of the bootstrap X0                          */
    double amp, amp_se;    /* amplitude, Gaussian-equivalent error            */
    int dof;               /* N - 2                                           */
    double lof_p;          /* lack-of-fit p-value on the range used (NaN when
                              no replicate or no lack-of-fit dof)             */
    double sigma;          /* pooled residual sd of one realization           */
    int exact;             /* every realization exactly equal: X0 exact       */
} jam_p0fit;

/* np pressures p[0] < p[1] < ... (strictly increasing, > 0), nr[j] >= 1
 * realizations y[j][0..nr[j]-1] each (finite).  Degenerate data give
 * status JAM_P0_NO_DATA with the reason in why (not an error); bad
 * arguments are JAM_ERR_INPUT. */
jam_status jam_p0fit_run(int np, const double *p, const int *nr,
                         const double *const *y, const jam_p0fit_params *par,
                         jam_p0fit *out);

/* The same OLS fit on a given set of pressures, without range choice or
 * bootstrap: x0, amp, their covariance scale and the sums of squares.  For
 * callers that resample (the bootstrap, the free-exponent check). */
typedef struct {
    double x0, amp;
    double c00, c01, c11;  /* (X^T X)^{-1}: multiply by sigma^2              */
    double ss_pe, ss_lof;  /* pure-error and lack-of-fit sums of squares     */
    int n;                 /* realizations                                    */
} jam_p0ols;
jam_status jam_p0fit_ols(int np, const double *p, const int *nr,
                         const double *const *y, double beta, jam_p0ols *o);

#endif
