/* test_p0fit.c — the p -> 0 extrapolation over realizations
 * (src/analysis/p0fit.h): the least-squares numbers against a hand computation,
 * the range rule (keeps every pressure when the law holds, drops the
 * pressures where it does not, flags a law that fits nowhere, refuses to
 * test with too few pressures), the exact case, and the outcomes of data
 * that cannot be extrapolated. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "p0fit.h"
#include "student_t.h"

#define Z975 1.959963984540054
static const double P6[6] = {5e-6, 2e-5, 5e-5, 2e-4, 5e-4, 4e-3};

/* Two realizations at three pressures, beta = 1 so that t = p: the line
 * through (1, 1.0 | 1.2), (2, 2.1 | 1.9), (3, 2.9 | 3.1) by hand: means
 * 1.1, 2.0, 3.0 -> slope 0.95, intercept 0.1333..; SS_pe = 0.02 + 0.02 +
 * 0.02 = 0.06, SS_lof = 2 (0.0167^2 + 0.0333^2 + 0.0167^2) = 0.003333;
 * s^2 = 0.063333 / 4; c00 = (sum t^2)/(n det) with n = 6 realizations:
 * sum t = 12, sum t^2 = 28, det = 6*28 - 144 = 24 -> c00 = 28/24. */
static void test_hand_computation(void **state)
{
    (void)state;
    const double p[3] = {1, 2, 3};
    const double r0[2] = {1.0, 1.2}, r1[2] = {2.1, 1.9}, r2[2] = {2.9, 3.1};
    const double *y[3] = {r0, r1, r2};
    const int nr[3] = {2, 2, 2};
    jam_p0fit_params par = jam_p0fit_defaults(1.0);
    par.choose_range = 0;
    jam_p0fit f;
    assert_int_equal(jam_p0fit_run(3, p, nr, y, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_OK);
    assert_float_equal(f.x0, 0.1 + 0.1 / 3, 1e-12);
    assert_float_equal(f.amp, 0.95, 1e-12);
    assert_int_equal(f.dof, 4);
    double s2 = (0.06 + 2 * (1.0 / 3600 + 4.0 / 3600 + 1.0 / 3600)) / 4;
    assert_float_equal(f.sigma, sqrt(s2), 1e-12);
    assert_float_equal(f.x0_se_fit, jam_student_t_975(4) * sqrt(s2 * 28.0 / 24.0) / Z975, 1e-12);
    assert_float_equal(jam_student_t_975(4), 2.776445105, 1e-8);
    assert_true(f.x0_se == fmax(f.x0_se_fit, f.x0_se_boot));
}

/* Realizations of X0 + amp p^(1/3) (+ a bend above p_bend) with noise. */
static void make(gsl_rng *r, int nreal, double bend_above, double y[6][30])
{
    for (int j = 0; j < 6; j++)
        for (int k = 0; k < nreal; k++) {
            double v = 3.9 + 3.0 * cbrt(P6[j]) + gsl_ran_gaussian(r, 0.01);
            if (P6[j] > bend_above) v -= 0.3;
            y[j][k] = v;
        }
}

static void test_range_rule(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 5);
    double y[6][30];
    const double *yp[6];
    int nr[6];
    for (int j = 0; j < 6; j++) {
        yp[j] = y[j];
        nr[j] = 30;
    }
    jam_p0fit_params par = jam_p0fit_defaults(1.0 / 3);
    jam_p0fit f;
    /* the law holds everywhere: all six pressures */
    make(r, 30, 1, y);
    assert_int_equal(jam_p0fit_run(6, P6, nr, yp, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_OK);
    assert_int_equal(f.np, 6);
    assert_true(f.lof_p >= 0.01);
    assert_true(fabs(f.x0 - 3.9) < 4 * f.x0_se);
    /* the law fails above 5e-4: the rule drops the highest pressure and
     * finds the truth; all six pressures would be far off */
    make(r, 30, 5e-4, y);
    assert_int_equal(jam_p0fit_run(6, P6, nr, yp, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_OK);
    assert_int_equal(f.np, 5);
    assert_float_equal(f.p_hi, 5e-4, 0);
    assert_true(fabs(f.x0 - 3.9) < 4 * f.x0_se);
    jam_p0fit all;
    jam_p0fit_params pall = par;
    pall.choose_range = 0;
    assert_int_equal(jam_p0fit_run(6, P6, nr, yp, &pall, &all), JAM_OK);
    assert_int_equal(all.np, 6);
    assert_true(fabs(all.x0 - 3.9) > 4 * all.x0_se);
    /* the law fails above 5e-6: no run of >= 3 lowest pressures fits; the
     * lowest three are used, flagged, and the misfit widens the error */
    make(r, 30, 5e-6, y);
    assert_int_equal(jam_p0fit_run(6, P6, nr, yp, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_LAW_REJECTED);
    assert_int_equal(f.np, 3);
    assert_true(f.lof_p < 0.01);
    assert_true(f.sigma > 0.03);
    /* two pressures: the rule cannot test the law */
    assert_int_equal(jam_p0fit_run(2, P6, nr, yp, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_UNTESTED);
    assert_int_equal(f.np, 2);
    /* one realization per pressure: no pure error, the law untested */
    int one[6] = {1, 1, 1, 1, 1, 1};
    assert_int_equal(jam_p0fit_run(6, P6, one, yp, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_UNTESTED);
    assert_true(f.x0_se > 0);
    gsl_rng_free(r);
}

static void test_degenerate(void **state)
{
    (void)state;
    const double zero[3] = {0, 0, 0};
    const double *y[3] = {zero, zero, zero};
    const int nr[3] = {3, 3, 3};
    jam_p0fit_params par = jam_p0fit_defaults(1.0 / 3);
    jam_p0fit f;
    /* n_m = 0 in every packing: exactly 0, no error */
    assert_int_equal(jam_p0fit_run(3, P6, nr, y, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_OK);
    assert_true(f.exact);
    assert_float_equal(f.x0, 0, 0);
    assert_float_equal(f.x0_se, 0, 0);
    /* one pressure: no extrapolation */
    assert_int_equal(jam_p0fit_run(1, P6, nr, y, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_NO_DATA);
    assert_true(isnan(f.x0));
    /* two pressures, one realization each: a line, but no error bar */
    const double a[1] = {1}, b[1] = {2};
    const double *y2[2] = {a, b};
    const int n1[2] = {1, 1};
    assert_int_equal(jam_p0fit_run(2, P6, n1, y2, &par, &f), JAM_OK);
    assert_int_equal(f.status, JAM_P0_NO_DATA);
    /* bad arguments */
    const double pbad[3] = {2e-5, 5e-6, 5e-5};
    assert_int_equal(jam_p0fit_run(3, pbad, nr, y, &par, &f), JAM_ERR_INPUT);
    const double nanv[3] = {0, NAN, 0};
    const double *y3[3] = {zero, nanv, zero};
    assert_int_equal(jam_p0fit_run(3, P6, nr, y3, &par, &f), JAM_ERR_INPUT);
    par.n_boot = 1;
    assert_int_equal(jam_p0fit_run(3, P6, nr, y, &par, &f), JAM_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_computation),
        cmocka_unit_test(test_range_rule),
        cmocka_unit_test(test_degenerate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
