/* test_fits.c — the fits recover known parameters, their error bars cover
 * the truth at the nominal rate, and degenerate input is refused.
 *
 * Synthetic data use the shapes of the real problem: six pressures from
 * 5e-6 to 4e-3 with the Hertz exponents, and small-mu series like Fig. 4.
 * Every generator is GSL mt19937 with a fixed seed, so a failure repeats. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "fits.h"

static const double P[6] = {5e-6, 2e-5, 5e-5, 2e-4, 5e-4, 4e-3};
static const double MU[7] = {1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 1e-1};

#define NREP 400
/* For 400 replicates at p = 0.683 the binomial sd is 0.023: 0.60..0.76 is
 * about +-3.5 sd, so a correct fit passes and a factor-1.5 error in the
 * reported se (coverage 0.87 or 0.48) fails. */
#define COVER_LO 0.60
#define COVER_HI 0.76

static gsl_rng *new_rng(unsigned long seed)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, seed);
    return r;
}

/* ---------------------------------------------------- fixed exponent */

static void test_fixed_exact(void **state)
{
    (void)state;
    double y[6], se[6];
    for (int i = 0; i < 6; i++) {
        y[i] = 3.9751 + 2.385 * cbrt(P[i]);
        se[i] = 0.004 + 0.001 * i;
    }
    jam_fit f;
    assert_int_equal(jam_fit_power_fixed(6, P, y, se, 1.0 / 3, &f), JAM_OK);
    assert_int_equal(f.npar, 2);
    assert_int_equal(f.dof, 4);
    assert_float_equal(f.par[JAM_POW_Y0], 3.9751, 1e-10);
    assert_float_equal(f.par[JAM_POW_AMP], 2.385, 1e-8);
    assert_true(f.chi2 < 1e-16);
    assert_true(f.se[0] > 0 && f.se[1] > 0);
    /* the standard error of the intercept is of the order of the point
     * errors, not zero and not absurd */
    assert_true(f.se[0] > 0.001 && f.se[0] < 0.02);
}

static void test_fixed_coverage(void **state)
{
    (void)state;
    gsl_rng *r = new_rng(11);
    const double y0 = 0.8395, amp = 0.61, beta = 2.0 / 3;
    int cover0 = 0, cover1 = 0;
    double chi2sum = 0;
    for (int rep = 0; rep < NREP; rep++) {
        double y[6], se[6];
        for (int i = 0; i < 6; i++) {
            se[i] = 4e-4 * (1 + 0.3 * i);
            y[i] = y0 + amp * pow(P[i], beta) + gsl_ran_gaussian(r, se[i]);
        }
        jam_fit f;
        assert_int_equal(jam_fit_power_fixed(6, P, y, se, beta, &f), JAM_OK);
        cover0 += fabs(f.par[0] - y0) < f.se[0];
        cover1 += fabs(f.par[1] - amp) < f.se[1];
        chi2sum += f.chi2dof;
    }
    gsl_rng_free(r);
    double c0 = (double)cover0 / NREP, c1 = (double)cover1 / NREP;
    print_message("fixed-beta coverage: y0 %.3f amp %.3f, mean chi2/dof %.3f\n",
                  c0, c1, chi2sum / NREP);
    assert_true(c0 > COVER_LO && c0 < COVER_HI);
    assert_true(c1 > COVER_LO && c1 < COVER_HI);
    assert_true(fabs(chi2sum / NREP - 1) < 0.15);
}

/* ----------------------------------------------------- free exponent */

static void test_free_exact(void **state)
{
    (void)state;
    double y[6], se[6];
    for (int i = 0; i < 6; i++) {
        y[i] = 3.01 + 1.7 * pow(P[i], 0.37);
        se[i] = 0.003;
    }
    jam_fit f;
    assert_int_equal(jam_fit_power_free(6, P, y, se, 0.02, 5.0, &f), JAM_OK);
    assert_int_equal(f.npar, 3);
    assert_float_equal(f.par[JAM_POW_BETA], 0.37, 1e-6);
    assert_float_equal(f.par[JAM_POW_Y0], 3.01, 1e-7);
    assert_float_equal(f.par[JAM_POW_AMP], 1.7, 1e-5);
    assert_true(f.iter >= 0);
}

static void test_free_coverage(void **state)
{
    (void)state;
    gsl_rng *r = new_rng(23);
    const double y0 = 3.975, amp = 3.2, beta = 1.0 / 3;
    int cb = 0, c0 = 0, fails = 0;
    for (int rep = 0; rep < NREP; rep++) {
        double y[6], se[6];
        for (int i = 0; i < 6; i++) {
            se[i] = 0.004;
            y[i] = y0 + amp * pow(P[i], beta) + gsl_ran_gaussian(r, se[i]);
        }
        jam_fit f;
        if (jam_fit_power_free(6, P, y, se, 0.02, 5.0, &f) != JAM_OK) {
            fails++;
            continue;
        }
        cb += fabs(f.par[2] - beta) < f.se[2];
        c0 += fabs(f.par[0] - y0) < f.se[0];
    }
    gsl_rng_free(r);
    double fb = (double)cb / (NREP - fails), f0 = (double)c0 / (NREP - fails);
    print_message("free-beta coverage: beta %.3f y0 %.3f (%d failed)\n", fb, f0,
                  fails);
    assert_int_equal(fails, 0);
    assert_true(fb > COVER_LO && fb < COVER_HI);
    assert_true(f0 > COVER_LO && f0 < COVER_HI);
}

/* The small-mu law of Fig. 4a, z = z00 - A mu^a, is the same fit with a
 * negative amplitude; mu = 0 (frictionless) is a legal abscissa. */
static void test_free_small_mu(void **state)
{
    (void)state;
    gsl_rng *r = new_rng(5);
    const double z00 = 3.975, A = 1.1, a = 0.7;
    int ca = 0, cz = 0;
    for (int rep = 0; rep < NREP; rep++) {
        double mu[8], z[8], se[8];
        mu[0] = 0;
        for (int i = 0; i < 7; i++) mu[i + 1] = MU[i];
        for (int i = 0; i < 8; i++) {
            se[i] = 0.006;
            z[i] = z00 - A * pow(mu[i], a) + gsl_ran_gaussian(r, se[i]);
        }
        jam_fit f;
        assert_int_equal(jam_fit_power_free(8, mu, z, se, 0.05, 5.0, &f), JAM_OK);
        assert_true(f.par[JAM_POW_AMP] < 0);
        ca += fabs(f.par[2] - a) < f.se[2];
        cz += fabs(f.par[0] - z00) < f.se[0];
    }
    gsl_rng_free(r);
    print_message("small-mu coverage: a %.3f z00 %.3f\n", (double)ca / NREP,
                  (double)cz / NREP);
    assert_true((double)ca / NREP > COVER_LO && (double)ca / NREP < COVER_HI);
    assert_true((double)cz / NREP > COVER_LO && (double)cz / NREP < COVER_HI);
}

/* --------------------------------------------- deviation power law */

/* z and phi both follow small-mu power laws, so (z00 - z) = C (phi00 -
 * phi)^c with c = a/b and C = A / B^c; both coordinates are noisy. */
static void make_dev_data(gsl_rng *r, double *phi, double *sphi, double *z,
                          double *sz, double noise)
{
    const double z00 = 3.975, A = 1.1, a = 0.7, phi00 = 0.8395, B = 0.09,
                 b = 0.77;
    const double mus[8] = {3e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1.0};
    for (int i = 0; i < 8; i++) {
        sz[i] = noise * 0.01;
        sphi[i] = noise * 0.0008;
        z[i] = z00 - A * pow(mus[i], a) + (r ? gsl_ran_gaussian(r, sz[i]) : 0);
        phi[i] = phi00 - B * pow(mus[i], b) +
                 (r ? gsl_ran_gaussian(r, sphi[i]) : 0);
    }
}

static void test_offset_exact(void **state)
{
    (void)state;
    double phi[8], sphi[8], z[8], sz[8];
    make_dev_data(NULL, phi, sphi, z, sz, 1.0);
    jam_fit f;
    int used[8];
    assert_int_equal(jam_fit_offset_power(8, phi, sphi, z, sz, 0.8395, 0.0,
                                          3.975, 0.0, +1, used, &f),
                     JAM_OK);
    double c = 0.7 / 0.77;
    assert_float_equal(f.par[JAM_OP_K], c, 1e-7);
    assert_float_equal(f.par[JAM_OP_C], 1.1 / pow(0.09, c), 1e-5);
    for (int i = 0; i < 8; i++) assert_int_equal(used[i], 1);

    /* The same relation read from the other side (sign = -1): deviations
     * above a lower limit, as for (z - zinf) ~ (phi - phiinf)^e. */
    double zl[8], pl[8];
    for (int i = 0; i < 8; i++) {
        zl[i] = 3.0 + 0.4 * pow(0.02 * (i + 1), 1.7);
        pl[i] = 0.758 + 0.02 * (i + 1);
    }
    assert_int_equal(jam_fit_offset_power(8, pl, sphi, zl, sz, 0.758, 0.0, 3.0,
                                          0.0, -1, NULL, &f),
                     JAM_OK);
    assert_float_equal(f.par[JAM_OP_K], 1.7, 1e-7);
    assert_float_equal(f.par[JAM_OP_C], 0.4, 1e-6);
}

static void test_offset_coverage(void **state)
{
    (void)state;
    gsl_rng *r = new_rng(77);
    const double c = 0.7 / 0.77;
    int cover = 0;
    for (int rep = 0; rep < NREP; rep++) {
        double phi[8], sphi[8], z[8], sz[8];
        make_dev_data(r, phi, sphi, z, sz, 0.5);
        /* The limits carry their own errors and are themselves noisy, as
         * fitted limits are: the propagated error must cover that too. */
        double sz0 = 0.004, sp0 = 0.0003;
        double z0 = 3.975 + gsl_ran_gaussian(r, sz0);
        double p0 = 0.8395 + gsl_ran_gaussian(r, sp0);
        jam_fit f;
        assert_int_equal(jam_fit_offset_power(8, phi, sphi, z, sz, p0, sp0, z0,
                                              sz0, +1, NULL, &f),
                         JAM_OK);
        cover += fabs(f.par[JAM_OP_K] - c) < f.se[JAM_OP_K];
    }
    gsl_rng_free(r);
    double fc = (double)cover / NREP;
    print_message("deviation power-law coverage (noisy limits): c %.3f\n", fc);
    assert_true(fc > COVER_LO && fc < COVER_HI);
}

/* Without propagating the limits' errors the same data would be
 * over-confident; the propagated error must be larger. */
static void test_offset_propagation_grows(void **state)
{
    (void)state;
    double phi[8], sphi[8], z[8], sz[8];
    make_dev_data(NULL, phi, sphi, z, sz, 0.5);
    jam_fit a, b;
    assert_int_equal(jam_fit_offset_power(8, phi, sphi, z, sz, 0.8395, 0, 3.975,
                                          0, +1, NULL, &a), JAM_OK);
    assert_int_equal(jam_fit_offset_power(8, phi, sphi, z, sz, 0.8395, 3e-4,
                                          3.975, 4e-3, +1, NULL, &b), JAM_OK);
    assert_true(b.se[0] > 1.1 * a.se[0]);
    assert_float_equal(a.par[0], b.par[0], 1e-12);
}

/* ---------------------------------------------------- weighted mean */

static void test_wmean(void **state)
{
    (void)state;
    double y[3] = {3.01, 2.99, 3.02}, se[3] = {0.01, 0.02, 0.01};
    jam_fit f;
    assert_int_equal(jam_fit_wmean(3, y, se, &f), JAM_OK);
    double w[3] = {1e4, 2.5e3, 1e4}, sw = w[0] + w[1] + w[2];
    assert_float_equal(f.par[0], (w[0] * y[0] + w[1] * y[1] + w[2] * y[2]) / sw,
                       1e-12);
    assert_float_equal(f.se[0], 1 / sqrt(sw), 1e-12);
    assert_int_equal(f.dof, 2);
    assert_int_equal(jam_fit_wmean(1, y, se, &f), JAM_OK);
    assert_true(isnan(f.chi2dof));
}

/* ------------------------------------------------------ degenerate */

static void test_degenerate(void **state)
{
    (void)state;
    double y[6], se[6];
    for (int i = 0; i < 6; i++) {
        y[i] = 3.9 + cbrt(P[i]);
        se[i] = 0.01;
    }
    jam_fit f;
    /* fewer points than parameters */
    assert_int_equal(jam_fit_power_fixed(1, P, y, se, 1.0 / 3, &f), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "fewer"));
    assert_true(isnan(f.par[0]));
    assert_int_equal(jam_fit_power_free(2, P, y, se, 0.02, 5, &f), JAM_ERR_INPUT);
    assert_int_equal(jam_fit_wmean(0, y, se, &f), JAM_ERR_INPUT);

    /* zero, negative, NaN errors; NaN values; negative abscissa */
    double bad[6];
    memcpy(bad, se, sizeof bad);
    bad[3] = 0;
    assert_int_equal(jam_fit_power_fixed(6, P, y, bad, 1.0 / 3, &f), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "standard error"));
    bad[3] = -0.01;
    assert_int_equal(jam_fit_power_free(6, P, y, bad, 0.02, 5, &f), JAM_ERR_INPUT);
    bad[3] = NAN;
    assert_int_equal(jam_fit_wmean(6, y, bad, &f), JAM_ERR_INPUT);
    memcpy(bad, y, sizeof bad);
    bad[2] = NAN;
    assert_int_equal(jam_fit_power_fixed(6, P, bad, se, 1.0 / 3, &f), JAM_ERR_INPUT);
    assert_int_equal(jam_fit_power_free(6, P, bad, se, 0.02, 5, &f), JAM_ERR_INPUT);
    double px[6];
    memcpy(px, P, sizeof px);
    px[0] = -1e-6;
    assert_int_equal(jam_fit_power_fixed(6, px, y, se, 1.0 / 3, &f), JAM_ERR_INPUT);
    assert_int_equal(jam_fit_power_fixed(6, P, y, se, 0.0, &f), JAM_ERR_INPUT);

    /* all abscissae equal: slope undetermined */
    double same[6] = {1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4};
    assert_int_equal(jam_fit_power_fixed(6, same, y, se, 1.0 / 3, &f),
                     JAM_ERR_NUMERIC);
    assert_int_equal(jam_fit_power_free(6, same, y, se, 0.02, 5, &f),
                     JAM_ERR_INPUT);

    /* a constant series does not select an exponent */
    double flat[6] = {3, 3, 3, 3, 3, 3};
    assert_int_equal(jam_fit_power_free(6, P, flat, se, 0.02, 5, &f),
                     JAM_ERR_NUMERIC);
    assert_non_null(strstr(jam_last_error(), "exponent"));

    /* a power law cannot pass through a straight-line-in-log data set
     * whose best exponent lies outside the allowed range */
    double steep[6];
    for (int i = 0; i < 6; i++) steep[i] = 1 + 1e6 * pow(P[i], 8.0);
    assert_int_equal(jam_fit_power_free(6, P, steep, se, 0.02, 5, &f),
                     JAM_ERR_NUMERIC);

    /* deviations on the wrong side of the limits */
    double phi[8], sphi[8], z[8], sz[8];
    make_dev_data(NULL, phi, sphi, z, sz, 1.0);
    assert_int_equal(jam_fit_offset_power(8, phi, sphi, z, sz, 0.5, 0, 3.975, 0,
                                          +1, NULL, &f), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "deviate"));
    assert_int_equal(jam_fit_offset_power(8, phi, sphi, z, sz, 0.8395, 0,
                                          3.975, 0, 0, NULL, &f), JAM_ERR_INPUT);
    assert_int_equal(jam_fit_offset_power(8, phi, sphi, z, sz, NAN, 0, 3.975, 0,
                                          +1, NULL, &f), JAM_ERR_INPUT);
}

static void test_monotonic(void **state)
{
    (void)state;
    double x[5] = {0.1, 0.01, 0.05, 0.001, 0.02};   /* unsorted on purpose */
    double y[5], se[5];
    for (int i = 0; i < 5; i++) {
        y[i] = 3.975 - 1.1 * pow(x[i], 0.7);
        se[i] = 0.01;
    }
    assert_int_equal(jam_fit_check_monotonic(5, x, y, se, -1, 3.0), JAM_OK);
    assert_int_equal(jam_fit_check_monotonic(5, x, y, se, +1, 3.0), JAM_ERR_NUMERIC);
    /* a wiggle within noise passes, a real turn-round does not */
    y[1] += 0.02;   /* x = 0.01 up by 2 sigma-ish */
    assert_int_equal(jam_fit_check_monotonic(5, x, y, se, -1, 3.0), JAM_OK);
    y[0] = 4.2;     /* the largest x jumps far above the rest */
    assert_int_equal(jam_fit_check_monotonic(5, x, y, se, -1, 3.0), JAM_ERR_NUMERIC);
    assert_non_null(strstr(jam_last_error(), "monotonic"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fixed_exact),
        cmocka_unit_test(test_fixed_coverage),
        cmocka_unit_test(test_free_exact),
        cmocka_unit_test(test_free_coverage),
        cmocka_unit_test(test_free_small_mu),
        cmocka_unit_test(test_offset_exact),
        cmocka_unit_test(test_offset_coverage),
        cmocka_unit_test(test_offset_propagation_grows),
        cmocka_unit_test(test_wmean),
        cmocka_unit_test(test_degenerate),
        cmocka_unit_test(test_monotonic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
