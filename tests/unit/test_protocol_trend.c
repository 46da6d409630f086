/* test_protocol_trend.c — the per-decade trend of the protocol study
 * (src/studies/protocol_trend.h) against numbers worked out by hand: the
 * weighted line through 0, sum(w x y)/sum(w x^2) with error
 * 1/sqrt(sum(w x^2)), scaled by sqrt(chi2/dof) when that exceeds 1; points
 * without a usable error left out; a table read and written end to end,
 * the reference row found by its zero differences, x in decades of the
 * reference's value; a point without a reference refused, naming the file,
 * nothing written. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "protocol_trend.h"
#include "tsv.h"

#define TOL 1e-12

static void test_fit_exact_line(void **state)
{
    (void)state;
    double x[] = {-1, 1, 2}, y[] = {-0.05, 0.05, 0.10}, e[] = {0.01, 0.02, 0.01};
    jam_protocol_trend_fit f = jam_protocol_trend_fit_points(x, y, e, 3);
    assert_int_equal(f.n, 3);
    assert_true(fabs(f.slope - 0.05) < TOL);
    /* sum w x^2 = 1e4 + 2500 + 4e4 = 52500; chi2 = 0: no scaling */
    assert_true(fabs(f.slope_se - 1 / sqrt(52500.0)) < TOL);
    assert_true(fabs(f.chi2_dof) < TOL);
}

static void test_fit_scatter_scales_error(void **state)
{
    (void)state;
    /* y = (0.3, 0.1) at x = (1, -1), equal weights 1e4: slope = sum xy / sum x^2
     * = (0.3 - 0.1) / 2 = 0.1; residuals 0.2 and 0.2: chi2 = 1e4 * 0.08 = 800,
     * dof 1; se = sqrt(1 / 2e4) * sqrt(800) = 0.2 */
    double x[] = {1, -1}, y[] = {0.3, 0.1}, e[] = {0.01, 0.01};
    jam_protocol_trend_fit f = jam_protocol_trend_fit_points(x, y, e, 2);
    assert_true(fabs(f.slope - 0.1) < TOL);
    assert_true(fabs(f.chi2_dof - 800) < 1e-9);
    assert_true(fabs(f.slope_se - 0.2) < 1e-12);
}

static void test_fit_leaves_out_unusable(void **state)
{
    (void)state;
    double x[] = {1, 2, 0, -1}, y[] = {0.2, 5, 0, NAN}, e[] = {0.1, 0, 0, 0.1};
    jam_protocol_trend_fit f = jam_protocol_trend_fit_points(x, y, e, 4);
    assert_int_equal(f.n, 1);   /* only x = 1 has an error, a value and x != 0 */
    assert_true(fabs(f.slope - 0.2) < TOL);
    assert_true(fabs(f.slope_se - 0.1) < TOL);
    assert_true(isnan(f.chi2_dof));
    double e0[] = {0, 0, 0, 0};
    f = jam_protocol_trend_fit_points(x, y, e0, 4);
    assert_int_equal(f.n, 0);
    assert_true(isnan(f.slope) && isnan(f.slope_se));
}

static char dir[256];

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

/* columns as jam_protocol_table writes them (those the trend reads, and one more) */
#define HEAD "mu\tp_target\tomega0\tn_real\tdd\tdd_se\tdz\tdz_se\tdn_m\tdn_m_se\tdphi_pR\tdphi_pR_se\n"

static void test_table_end_to_end(void **state)
{
    (void)state;
    char in[400], out[400];
    snprintf(in, sizeof in, "%s/rate.tsv", dir);
    snprintf(out, sizeof out, "%s/trend.tsv", dir);
    /* mu 0.1: reference at 0.06, variants at 0.6 (+1 decade) and 0.006 (-1);
     * mu 1: reference and one variant at 0.2 */
    write_file(in, "# tool: test\n" HEAD
               "0.1\t5e-6\t0.006\t8\t-0.1\t0.05\t0.02\t0.01\t0\t0\t0.001\t0.001\n"
               "0.1\t5e-6\t0.06\t8\t0\t0\t0\t0\t0\t0\t0\t0\n"
               "0.1\t5e-6\t0.6\t8\t0.1\t0.05\t0.04\t0.01\t0\t0\t0.003\t0.001\n"
               "1\t5e-6\t0.06\t8\t0\t0\t0\t0\t0\t0\t0\t0\n"
               "1\t5e-6\t0.2\t8\t0.03\t0.01\t0\t0.02\t0.01\t0.01\t0\t0.001\n");
    assert_int_equal(jam_protocol_trend_write(in, "omega0", out), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(out, &t), JAM_OK);
    assert_int_equal(t.nrows, 2);
    int cmu = jam_tsv_table_col(&t, "mu"), cref = jam_tsv_table_col(&t, "x_ref"),
        cn = jam_tsv_table_col(&t, "n_levels"), cd = jam_tsv_table_col(&t, "d_slope"),
        cde = jam_tsv_table_col(&t, "d_slope_se"), cz = jam_tsv_table_col(&t, "z_slope"),
        cz2 = jam_tsv_table_col(&t, "z_chi2_dof"), cm = jam_tsv_table_col(&t, "n_m_slope");
    assert_true(cmu >= 0 && cref >= 0 && cn >= 0 && cd >= 0 && cde >= 0 && cz >= 0 && cz2 >= 0 && cm >= 0);
    assert_true(fabs(jam_tsv_table_get(&t, 0, cmu) - 0.1) < TOL);
    assert_true(fabs(jam_tsv_table_get(&t, 0, cref) - 0.06) < TOL);
    assert_int_equal((int)jam_tsv_table_get(&t, 0, cn), 2);
    /* d: x = -1, +1, y = -0.1, +0.1: slope 0.1 exactly, chi2 0, se 0.05/sqrt(2) */
    assert_true(fabs(jam_tsv_table_get(&t, 0, cd) - 0.1) < 1e-9);
    assert_true(fabs(jam_tsv_table_get(&t, 0, cde) - 0.05 / sqrt(2)) < 1e-9);
    /* z: y = 0.02 at -1, 0.04 at +1: slope (−0.02 + 0.04)/2 = 0.01; residuals
     * 0.03, 0.03 over 0.01: chi2 = 18, dof 1 */
    assert_true(fabs(jam_tsv_table_get(&t, 0, cz) - 0.01) < 1e-9);
    assert_true(fabs(jam_tsv_table_get(&t, 0, cz2) - 18) < 1e-6);
    /* n_m never varies: no usable error, NaN */
    assert_true(isnan(jam_tsv_table_get(&t, 0, cm)));
    /* mu 1: one variant at log10(0.2/0.06) decades */
    double x1 = log10(0.2 / 0.06);
    assert_true(fabs(jam_tsv_table_get(&t, 1, cd) - 0.03 / x1) < 1e-9);
    assert_true(fabs(jam_tsv_table_get(&t, 1, cde) - 0.01 / x1) < 1e-9);
    jam_tsv_table_free(&t);
    unlink(out);
    unlink(in);
}

static void test_no_reference_refused(void **state)
{
    (void)state;
    char in[400], out[400];
    snprintf(in, sizeof in, "%s/bad.tsv", dir);
    snprintf(out, sizeof out, "%s/bad_out.tsv", dir);
    write_file(in, HEAD "0.1\t5e-6\t0.006\t8\t-0.1\t0.05\t0.02\t0.01\t0\t0\t0.001\t0.001\n");
    assert_int_equal(jam_protocol_trend_write(in, "omega0", out), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), in));
    assert_int_equal(access(out, F_OK), -1);
    assert_int_equal(jam_protocol_trend_write(in, "no_such", out), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "no_such"));
    assert_int_equal(access(out, F_OK), -1);
    unlink(in);
}

static int setup(void **state)
{
    (void)state;
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/trend.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    return rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fit_exact_line),
        cmocka_unit_test(test_fit_scatter_scales_error),
        cmocka_unit_test(test_fit_leaves_out_unusable),
        cmocka_unit_test(test_table_end_to_end),
        cmocka_unit_test(test_no_reference_refused),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
