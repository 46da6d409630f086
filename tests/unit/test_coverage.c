/* test_coverage.c — the error bars of the p -> 0 extrapolation (z0) and of
 * the small-mu exponent a cover the truth at their nominal rate, at the
 * realization counts the scenes use: 2 (default), 3 (paper_small) and 30
 * (the paper).
 *
 * Synthetic packing tables with a known truth and the noise of the real
 * data: z(mu, p) = 3.975 - 1.75 mu^0.7 + 4 p^{1/3} at the default scene's
 * four pressures and the five mu <= 0.1 of the small-mu fits, each
 * realization with Gaussian noise of sd 0.02 (the pooled per-realization sd
 * of z at N = 500 is 0.016-0.026, default scene) made 1.5 times larger at
 * the lowest pressure than at the highest, so that the scatter differs
 * between pressures as it may in real data.  Each trial runs the shipped
 * estimators: jam_p0fit_run with its range rule and 1000 bootstrap
 * resamples, then jam_mulaw_small_mu on the five z0 +- z0_se.
 *
 * Pass: the nominal 95% interval (x +- 1.96 e) covers the truth in 92-98%
 * of cases.  Trials: 2000 at 2 and 3 realizations, 1000 at 30 (the costly
 * one): 10000 / 5000 z0 intervals (binomial sd 0.2% / 0.3%) and 2000 / 1000
 * exponents (0.5% / 0.7%), so the Monte Carlo error is below 1%.
 *
 * A negative control shows the test can fail: the estimator this project
 * used before (weighted fit of the point means with weights 1/se^2, errors
 * from the covariance) covers far less than 92% at 2 realizations. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "fits.h"
#include "mulaw.h"
#include "p0fit.h"

#define Z975 1.959963984540054
#define NP 4
#define NMU 5
#define NREAL_MAX 30
static const double P[NP] = {5e-6, 2e-5, 5e-5, 2e-4};
static const double MU[NMU] = {1e-3, 3.16e-3, 1e-2, 3.16e-2, 1e-1};
static const double Z00 = 3.975, A = 1.75, EXP_A = 0.7, AMP_P = 4.0, SIGMA = 0.02;
static const double HETERO = 1.5;   /* noise at the lowest p / at the highest */

typedef struct {
    long z0_n, z0_cover, z0_naive_n, z0_naive_cover;
    long a_trials, a_n, a_cover;
} coverage;

static double noise_sd(int j)
{
    return SIGMA * (1 + (HETERO - 1) * (NP - 1 - j) / (NP - 1.0));
}

static void run_trials(int nreal, int ntrials, unsigned long seed, coverage *c)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, seed);
    double y[NP][NREAL_MAX];
    const double *yp[NP];
    int nr[NP];
    for (int j = 0; j < NP; j++) {
        yp[j] = y[j];
        nr[j] = nreal;
    }
    *c = (coverage){0};
    for (int t = 0; t < ntrials; t++) {
        double z0[NMU], e0[NMU];
        for (int m = 0; m < NMU; m++) {
            double truth = Z00 - A * pow(MU[m], EXP_A);
            double mean[NP], se[NP];
            for (int j = 0; j < NP; j++) {
                double s = 0, s2 = 0;
                for (int k = 0; k < nreal; k++) {
                    y[j][k] = truth + AMP_P * cbrt(P[j]) + gsl_ran_gaussian(r, noise_sd(j));
                    s += y[j][k];
                    s2 += y[j][k] * y[j][k];
                }
                mean[j] = s / nreal;
                se[j] = sqrt((s2 - nreal * mean[j] * mean[j]) / (nreal - 1) / nreal);
            }
            jam_p0fit_params par = jam_p0fit_defaults(1.0 / 3);
            par.seed = seed + 7919UL * (unsigned long)(t * NMU + m);
            jam_p0fit f;
            assert_int_equal(jam_p0fit_run(NP, P, nr, yp, &par, &f), JAM_OK);
            assert_true(f.status == JAM_P0_OK || f.status == JAM_P0_LAW_REJECTED);
            c->z0_n++;
            c->z0_cover += fabs(f.x0 - truth) <= Z975 * f.x0_se;
            z0[m] = f.x0;
            e0[m] = f.x0_se;
            /* negative control: the old estimator */
            jam_fit old;
            if (jam_fit_power_fixed(NP, P, mean, se, 1.0 / 3, &old) == JAM_OK) {
                c->z0_naive_n++;
                c->z0_naive_cover += fabs(old.par[JAM_POW_Y0] - truth) <=
                                     Z975 * old.se[JAM_POW_Y0];
            }
        }
        jam_mulaw law;
        assert_int_equal(jam_mulaw_small_mu(NMU, MU, z0, e0, "z0", &law), JAM_OK);
        c->a_trials++;
        if (law.status != JAM_LAW_OK) continue;
        c->a_n++;
        c->a_cover += fabs(law.fit.par[JAM_POW_BETA] - EXP_A) <=
                      Z975 * law.fit.se[JAM_POW_BETA];
    }
    gsl_rng_free(r);
}

static void check(int nreal, int ntrials, unsigned long seed)
{
    coverage c;
    run_trials(nreal, ntrials, seed, &c);
    double cz = (double)c.z0_cover / c.z0_n, ca = (double)c.a_cover / c.a_n;
    double naive = (double)c.z0_naive_cover / c.z0_naive_n;
    double fitted = (double)c.a_n / c.a_trials;
    print_message("%2d realizations, %d trials: z0 covered %.3f of %ld, a covered %.3f "
                  "of %ld (fitted in %.3f of trials); old estimator z0 %.3f\n",
                  nreal, ntrials, cz, c.z0_n, ca, c.a_n, fitted, naive);
    assert_true(cz >= 0.92 && cz <= 0.98);
    assert_true(ca >= 0.92 && ca <= 0.98);
    /* an exponent that cannot be fitted in many trials would make its
     * coverage meaningless */
    assert_true(fitted >= 0.98);
    if (nreal == 2) assert_true(naive < 0.85);
}

static void test_two_realizations(void **state)
{
    (void)state;
    check(2, 2000, 101);
}

static void test_three_realizations(void **state)
{
    (void)state;
    check(3, 2000, 202);
}

static void test_thirty_realizations(void **state)
{
    (void)state;
    check(30, 1000, 303);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_realizations),
        cmocka_unit_test(test_three_realizations),
        cmocka_unit_test(test_thirty_realizations),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
