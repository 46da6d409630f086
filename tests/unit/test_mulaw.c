/* test_mulaw.c — the friction scaling laws with their outcomes
 * (src/analysis/mulaw.h): X00 - A mu^a and dy = C dx^k recovered exactly from
 * points generated on them (chi2 ~ 0, errors not scaled); the Birge factor
 * sqrt(chi2/dof) applied to se and covariance when above 1 and never below
 * (hand-computed for a weighted mean, recomputed from the residuals for
 * the small-mu law); and the outcomes that are not fits: too few points
 * (no data), a series that turns round or points off the limits' side
 * (refused), an exponent beyond the search range (undetermined), each with
 * its reason naming the series. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_mulaw"
#include "test_tmpdir.h"

#include "mulaw.h"

static const double MU[] = {1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3};
enum { M = sizeof MU / sizeof MU[0] };

static void small_mu_law(double x00, double amp, double a, double *y)
{
    for (int i = 0; i < M; i++) y[i] = x00 - amp * pow(MU[i], a);
}

static void test_small_mu_exact(void **state)
{
    (void)state;
    double y[M], sy[M];
    small_mu_law(0.84, 0.3, 0.6, y);
    for (int i = 0; i < M; i++) sy[i] = 1e-3;
    jam_mulaw law;
    assert_int_equal(jam_mulaw_small_mu(M, MU, y, sy, "phi0", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_OK);
    assert_close(law.fit.par[JAM_POW_Y0], 0.84, 1e-8);
    assert_close(law.fit.par[JAM_POW_AMP], -0.3, 1e-7);
    assert_close(law.fit.par[JAM_POW_BETA], 0.6, 1e-7);
    assert_true(law.fit.chi2dof < 1e-6);
    assert_true(law.birge == 1);
    for (int k = 0; k < 3; k++) assert_true(law.fit.se[k] > 0 && isfinite(law.fit.se[k]));
    assert_non_null(strstr(law.why, "phi0 vs mu: 6 points"));
    assert_null(strstr(law.why, "scaled"));
}

/* Points off the law by +-delta alternately, errors much smaller: the
 * scatter says the errors are too small, so se grows by sqrt(chi2/dof),
 * chi2 recomputed here from the fitted curve. */
static void test_small_mu_birge(void **state)
{
    (void)state;
    double y[M], sy[M];
    small_mu_law(0.84, 0.3, 0.6, y);
    for (int i = 0; i < M; i++) {
        y[i] += (i % 2 ? 1 : -1) * 2e-3 * (1 + 0.3 * i);
        sy[i] = 1e-4;
    }
    jam_mulaw law;
    assert_int_equal(jam_mulaw_small_mu(M, MU, y, sy, "z0", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_OK);
    const double *par = law.fit.par;
    double chi2 = 0;
    for (int i = 0; i < M; i++) {
        double r = (y[i] - (par[0] + par[1] * pow(MU[i], par[2]))) / sy[i];
        chi2 += r * r;
    }
    double birge = sqrt(chi2 / (M - 3));
    assert_true(birge > 3);
    assert_close(law.birge, birge, 1e-6 * birge);
    /* the unscaled errors, from the fit the law is made of */
    jam_fit raw;
    assert_int_equal(jam_fit_power_free(M, MU, y, sy, JAM_LAW_EXP_LO, JAM_LAW_EXP_HI, &raw),
                     JAM_OK);
    for (int k = 0; k < 3; k++) {
        assert_close(law.fit.se[k], birge * raw.se[k], 1e-6 * birge * raw.se[k]);
        assert_close(law.fit.cov[k][k], birge * birge * raw.cov[k][k],
                     1e-6 * birge * birge * raw.cov[k][k]);
    }
    assert_non_null(strstr(law.why, "errors scaled by its root"));
}

static void test_plateau_birge_by_hand(void **state)
{
    (void)state;
    jam_mulaw law;
    /* 1, 2, 3 +- 0.1: mean 2, se 0.1/sqrt 3, chi2 = (1 + 0 + 1)/0.01 = 200
     * on 2 dof, chi2/dof 100, factor 10 */
    const double y[] = {1, 2, 3}, sy[] = {0.1, 0.1, 0.1};
    assert_int_equal(jam_mulaw_plateau(3, y, sy, "z_inf", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_OK);
    assert_close(law.fit.par[0], 2.0, 1e-12);
    assert_close(law.birge, 10.0, 1e-9);
    assert_close(law.fit.se[0], 10.0 * 0.1 / sqrt(3.0), 1e-9);
    assert_close(law.fit.cov[0][0], 100.0 * 0.01 / 3.0, 1e-9);
    /* 1, 1.01 +- 0.1: chi2/dof = 2 (0.005/0.1)^2 = 0.005 < 1, not shrunk */
    const double y2[] = {1.0, 1.01}, sy2[] = {0.1, 0.1};
    assert_int_equal(jam_mulaw_plateau(2, y2, sy2, "z_inf", &law), JAM_OK);
    assert_close(law.fit.chi2dof, 0.005, 1e-12);
    assert_true(law.birge == 1);
    assert_close(law.fit.se[0], 0.1 / sqrt(2.0), 1e-12);
    assert_null(strstr(law.why, "scaled"));
    /* weights 1/se^2: 1 +- 0.1 and 4 +- 0.2 -> (100 + 4 * 25) / 125 = 1.6 */
    const double y3[] = {1, 4}, sy3[] = {0.1, 0.2};
    assert_int_equal(jam_mulaw_plateau(2, y3, sy3, "z_inf", &law), JAM_OK);
    assert_close(law.fit.par[0], 1.6, 1e-12);
    /* one point: no dof, the point's own error */
    assert_int_equal(jam_mulaw_plateau(1, y3, sy3, "z_inf", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_OK);
    assert_true(law.birge == 1);
    assert_close(law.fit.se[0], 0.1, 1e-15);
    assert_int_equal(jam_mulaw_plateau(0, y3, sy3, "z_inf", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_NO_DATA);
    assert_non_null(strstr(law.why, "z_inf: no point"));
}

static void test_offset_exact(void **state)
{
    (void)state;
    /* (z00 - z) = 2 (phi00 - phi)^0.5 */
    const double x0 = 0.84, y0 = 4.0, dx[] = {0.01, 0.02, 0.04, 0.08, 0.16};
    enum { K = 5 };
    double t[K], x[K], sx[K], y[K], sy[K];
    for (int i = 0; i < K; i++) {
        t[i] = i;
        x[i] = x0 - dx[i];
        y[i] = y0 - 2.0 * sqrt(dx[i]);
        sx[i] = sy[i] = 1e-5;
    }
    int used[K];
    jam_mulaw law;
    assert_int_equal(jam_mulaw_offset(K, t, x, sx, y, sy, x0, 0, y0, 0, +1, -1, "z vs phi",
                                      used, &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_OK);
    assert_close(law.fit.par[JAM_OP_K], 0.5, 1e-7);
    assert_close(law.fit.par[JAM_OP_C], 2.0, 1e-6);
    assert_true(law.birge == 1);
    for (int i = 0; i < K; i++) assert_int_equal(used[i], 1);
    assert_non_null(strstr(law.why, "z vs phi: 5 of 5 points"));

    /* limits moved so that only dx = 0.16 lies below them: refused, none used */
    assert_int_equal(jam_mulaw_offset(K, t, x, sx, y, sy, x0 - 0.1, 0, y0, 0, +1, 0, "z vs phi",
                                      used, &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_REFUSED);
    assert_non_null(strstr(law.why, "z vs phi: only 1 of 5 points lie below both limits"));
    for (int i = 0; i < K; i++) assert_int_equal(used[i], 0);
    /* the deviations must grow with t: asked for a decrease, refused */
    assert_int_equal(jam_mulaw_offset(K, t, x, sx, y, sy, x0, 0, y0, 0, +1, +1, "z vs phi",
                                      used, &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_REFUSED);
    assert_non_null(strstr(law.why, "z vs phi"));
    /* too few points, undetermined limits */
    assert_int_equal(jam_mulaw_offset(1, t, x, sx, y, sy, x0, 0, y0, 0, +1, 0, "z vs phi",
                                      used, &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_NO_DATA);
    assert_non_null(strstr(law.why, "1 point in the range"));
    assert_int_equal(jam_mulaw_offset(K, t, x, sx, y, sy, NAN, 0, y0, 0, +1, 0, "z vs phi",
                                      used, &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_NO_DATA);
    assert_non_null(strstr(law.why, "limits are not determined"));
}

static void test_small_mu_outcomes(void **state)
{
    (void)state;
    double y[M], sy[M];
    for (int i = 0; i < M; i++) sy[i] = 1e-3;
    jam_mulaw law;
    small_mu_law(0.84, 0.3, 0.6, y);
    assert_int_equal(jam_mulaw_small_mu(2, MU, y, sy, "phi0", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_NO_DATA);
    assert_non_null(strstr(law.why, "phi0 vs mu: 2 points in the range"));
    assert_true(isnan(law.fit.par[0]));
    /* a series that turns round by 10 sigma */
    y[M - 1] = y[M - 2] + 1e-2;
    assert_int_equal(jam_mulaw_small_mu(M, MU, y, sy, "phi0", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_REFUSED);
    assert_non_null(strstr(law.why, "phi0 vs mu"));
    /* the fit's message, which the outcome quotes, without its source
     * location: the reason lands in muscale.tsv */
    assert_non_null(strstr(jam_last_error(), ".c:"));
    assert_null(strstr(law.why, ".c:"));
    /* increasing with mu: not the law's form */
    for (int i = 0; i < M; i++) y[i] = 0.8 + 0.3 * pow(MU[i], 0.6);
    assert_int_equal(jam_mulaw_small_mu(M, MU, y, sy, "phi0", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_REFUSED);
    /* an exponent of 8, beyond the search range [0.05, 5]: undetermined */
    small_mu_law(0.84, 1e3, 8.0, y);
    assert_int_equal(jam_mulaw_small_mu(M, MU, y, sy, "phi0", &law), JAM_OK);
    assert_int_equal(law.status, JAM_LAW_UNDETERMINED);
    assert_non_null(strstr(law.why, "phi0 vs mu"));
}

static void test_status_names(void **state)
{
    (void)state;
    assert_string_equal(jam_mulaw_status_name(JAM_LAW_OK), "OK");
    assert_string_equal(jam_mulaw_status_name(JAM_LAW_NO_DATA), "no data");
    assert_string_equal(jam_mulaw_status_name(JAM_LAW_REFUSED), "refused");
    assert_string_equal(jam_mulaw_status_name(JAM_LAW_UNDETERMINED), "undetermined");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_small_mu_exact),
        cmocka_unit_test(test_small_mu_birge),
        cmocka_unit_test(test_plateau_birge_by_hand),
        cmocka_unit_test(test_offset_exact),
        cmocka_unit_test(test_small_mu_outcomes),
        cmocka_unit_test(test_status_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
