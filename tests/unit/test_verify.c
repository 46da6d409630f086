/* test_verify.c — targets evaluated on tables built in memory
 * (src/analysis/verify.h): the value (a column, A - B), the error (quadrature,
 * larger of two, Student-t factor), the fit's outcome and its recorded
 * reason, each select rule (row, extreme mu and p, all, weighted mean with
 * the Birge ratio), a value missing where there are data (one row, some rows
 * of "all", rows left out of a weighted mean), the NOT CHECKED cases, the
 * errors of bad input, the --alt argument and the TSV table. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_verify"
#include "test_tmpdir.h"

#include "verify.h"

#define Z975 1.959963984540054

/* A table of NC columns and NR rows (values row-major), comments optional. */
static jam_tsv_table table(int nc, const char **names, int nr, double *v, int ncom,
                           char **com)
{
    jam_tsv_table t = {nc, nr, (char **)names, v, ncom, com};
    return t;
}

/* A target on table TAB (only the fields evaluation reads). */
static jam_target target(const char *column, const char *error, const char *status,
                         const char *select, double value, double tol)
{
    jam_target t;
    memset(&t, 0, sizeof t);
    t.f[JAM_TF_NAME] = (char *)"t";
    t.f[JAM_TF_COLUMN] = (char *)column;
    t.f[JAM_TF_ERROR] = (char *)error;
    t.f[JAM_TF_STATUS] = (char *)status;
    t.f[JAM_TF_SELECT] = (char *)select;
    t.f[JAM_TF_VALUE] = (char *)"v";
    t.f[JAM_TF_TOL] = (char *)"t";
    t.f[JAM_TF_TOL_BY] = (char *)"ours";
    t.f[JAM_TF_HINT] = (char *)"look";
    t.value = value;
    t.tol = tol;
    t.table = JAM_TABLE_ZERO;
    assert_true(jam_targets_parse_select(select, &t));
    return t;
}

static void test_value_and_error(void **state)
{
    (void)state;
    const char *names[] = {"a", "b", "s1", "s2", "s3", "n"};
    double v[] = {1.5, 0.5, 0.03, 0.04, 0.12, 3};
    jam_tsv_table tb = table(6, names, 1, v, 0, NULL);
    jam_verify_result r;
    /* A - B = 1; error sqrt(max(0.03, 0.04)^2 + 0.12^2) = sqrt(0.016) */
    jam_target t = target("a-b", "s1|s2,s3", "-", "row", 1.0, 0.2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_close(r.j.x, 1.0, 0);
    assert_close(r.j.e, sqrt(0.016), 1e-15);
    assert_int_equal(r.j.v, JAM_V_PASS);
    /* the Student-t factor of n = 3: t_{0.975,2} = 4.302652729911275 */
    t = target("a", "s1*t:n", "-", "row", 1.5, 0.5);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    /* (GSL's quantile is good to ~1e-11 relative) */
    assert_close(r.j.e, 0.03 * 4.302652729911275 / Z975, 1e-9);
    /* '-': no error bar, cannot tell */
    t = target("a", "-", "-", "row", 1.5, 0.5);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    /* a miss by more than 2 sigma: sigma = sqrt(0.01^2 + 0.03^2) */
    t = target("a", "s1", "-", "row", 1.5 + 2.01 * sqrt(0.001), 0.01);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_FAIL);
    assert_close(r.j.dz, 2.01, 1e-12);
}

/* The fit's outcome decides first; its reason comes from the comment
 * "<status col> mu=<mu>: ..." (zero) or "<status col>: ..." (muscale). */
static void test_outcome(void **state)
{
    (void)state;
    const char *names[] = {"mu", "x", "x_se", "x_fit"};
    double v[] = {0.1, 1.0, 0.01, JAM_OUTCOME_REFUSED};
    char *com[] = {(char *)"x_fit mu=0.2: other row", (char *)"x_fit mu=0.1: turns round"};
    jam_tsv_table tb = table(4, names, 1, v, 2, com);
    jam_verify_result r;
    jam_target t = target("x", "x_se", "x_fit", "row", 1.0, 0.1);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_FAIL);
    assert_non_null(strstr(r.j.reason, "turns round"));
    v[3] = JAM_OUTCOME_NO_DATA;
    char *com2[] = {(char *)"x_fit: too few"};
    tb = table(4, names, 1, v, 1, com2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
    assert_non_null(strstr(r.j.reason, "too few"));
    /* not an outcome code: bad input naming the column */
    v[3] = 7;
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "x_fit = 7 is not an outcome code"));
}

static void test_extreme(void **state)
{
    (void)state;
    const char *names[] = {"mu", "p_target", "x", "x_se"};
    double v[] = {0.01, 2e-5, 1.0, 0.1,
                  0.01, 5e-6, 2.0, 0.1,
                  0.001, 2e-5, 3.0, 0.1,
                  0.001, 5e-6, 4.0, 0.1,
                  10, 5e-6, 5.0, 0.1};
    jam_tsv_table tb = table(4, names, 5, v, 0, NULL);
    jam_verify_result r;
    jam_target t = target("x", "x_se", "-", "min_mu<=0.01,min_p<=5e-5", 4.0, 0.2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "p.tsv", &r), JAM_OK);
    assert_close(r.j.x, 4.0, 0);
    assert_string_equal(r.rows, "mu = 0.001, p = 5e-06");
    t = target("x", "x_se", "-", "max_mu>=10", 5.0, 0.2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "p.tsv", &r), JAM_OK);
    assert_close(r.j.x, 5.0, 0);
    /* the scene lacks the mu asked for, or the p */
    t = target("x", "x_se", "-", "min_mu<=0.0001", 4.0, 0.2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "p.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
    assert_non_null(strstr(r.j.reason, "no mu <= 0.0001 (smallest mu = 0.001)"));
    t = target("x", "x_se", "-", "max_mu>=10,min_p<=1e-6", 4.0, 0.2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "p.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
    assert_non_null(strstr(r.j.reason, "no p <= 1e-06 at mu = 10"));
    /* two rows at the smallest mu, no p choice: bad input */
    t = target("x", "x_se", "-", "min_mu<=0.01", 4.0, 0.2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "p.tsv", &r), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "2 rows of p.tsv match"));
    /* 'row' on a table of several rows */
    t = target("x", "x_se", "-", "row", 4.0, 0.2);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "p.tsv", &r), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "needs a one-row table"));
}

static void test_all_rows(void **state)
{
    (void)state;
    const char *names[] = {"mu", "x", "x_se"};
    /* v = 0 +- 0.05: PASS (0.01), UNRESOLVED (e > t), FAIL (1), left out (mu > 0.1) */
    double v[] = {0.001, 0.01, 0.01,
                  0.01, 0.02, 0.1,
                  0.1, 1.0, 0.01,
                  1.0, 9.0, 0.01};
    jam_tsv_table tb = table(3, names, 4, v, 0, NULL);
    jam_verify_result r;
    jam_target t = target("x", "x_se", "-", "all,mu<=0.1", 0, 0.05);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_FAIL);
    assert_close(r.j.x, 1.0, 0);
    assert_string_equal(r.rows, "worst of 3 rows at mu = 0.1; 1 pass, 1 fail, "
                                "1 unresolved, 0 not checked");
    v[7] = 0.03;   /* the failing row now passes: the unresolved one decides */
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    t = target("x", "x_se", "-", "all,mu>100", 0, 0.05);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
}

/* Every row is judged: 4 of 5 rows without a value and the fifth passing
 * once gave PASS. */
static void test_all_rows_missing(void **state)
{
    (void)state;
    const char *names[] = {"mu", "x", "x_se", "x_fit"};
    double v[] = {0.001, NAN, 0.01, JAM_OUTCOME_OK,
                  0.00316, NAN, 0.01, JAM_OUTCOME_OK,
                  0.01, NAN, 0.01, JAM_OUTCOME_OK,
                  0.0316, NAN, 0.01, JAM_OUTCOME_OK,
                  0.1, 0.01, 0.01, JAM_OUTCOME_OK};
    char *com[] = {(char *)"x_fit mu=0.001: lowest 6 of 6 pressures"};
    jam_tsv_table tb = table(4, names, 5, v, 1, com);
    jam_verify_result r;
    jam_target t = target("x", "x_se", "x_fit", "all,mu>0,mu<=0.1", 0, 0.05);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    assert_close(r.j.x, 0.01, 0);    /* the row with a value is shown */
    assert_string_equal(r.j.reason, "4 of 5 rows without a value (mu = 0.001, 0.00316, 0.01, "
                                    "0.0316); the first: no value: lowest 6 of 6 pressures");
    assert_string_equal(r.rows, "worst of 5 rows at mu = 0.1; 1 pass, 0 fail, 4 unresolved, "
                                "0 not checked; 4 without a value");
    /* the same rows with fits that had no data: still unresolved */
    for (int k = 0; k < 4; k++) v[4 * k + 3] = JAM_OUTCOME_NO_DATA;
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    assert_non_null(strstr(r.rows, "1 pass, 0 fail, 0 unresolved, 4 not checked; 4 without"));
    /* no row with data: NOT CHECKED (the scene's) */
    v[17] = NAN;
    v[19] = JAM_OUTCOME_NO_DATA;
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
    /* a failing row still fails the target, whatever the others lack */
    v[17] = 1.0;
    v[19] = JAM_OUTCOME_OK;
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_FAIL);
    assert_close(r.j.x, 1.0, 0);
    /* a refused fit is a failing row without a value */
    v[17] = 0.01;
    v[3] = JAM_OUTCOME_REFUSED;
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_FAIL);
    assert_non_null(strstr(r.rows, "worst of 5 rows at mu = 0.001; 1 pass, 1 fail"));
}

/* A value missing where its fit is ok: UNRESOLVED with the reason its
 * column records, else its fit's; NOT CHECKED only for no data. */
static void test_no_value(void **state)
{
    (void)state;
    const char *names[] = {"mu", "x", "x_se", "x_fit"};
    double v[] = {0.1, NAN, 0.01, JAM_OUTCOME_OK};
    char *com[] = {(char *)"x_fit mu=0.1: lowest 6 of 6 pressures",
                   (char *)"x mu=0.1: chi2 keeps falling towards the edge"};
    jam_tsv_table tb = table(4, names, 1, v, 2, com);
    jam_verify_result r;
    jam_target t = target("x", "x_se", "x_fit", "row", 1.0, 0.1);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    assert_string_equal(r.j.reason, "no value: chi2 keeps falling towards the edge");
    tb = table(4, names, 1, v, 1, com);   /* the column says nothing: the fit's */
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_string_equal(r.j.reason, "no value: lowest 6 of 6 pressures");
    /* A - B with B missing: B's reason */
    const char *n2[] = {"mu", "a", "b", "x_se", "x_fit"};
    double v2[] = {0.1, 1.0, NAN, 0.01, JAM_OUTCOME_OK};
    char *com2[] = {(char *)"a mu=0.1: not this", (char *)"b mu=0.1: this one"};
    tb = table(5, n2, 1, v2, 2, com2);
    t = target("a-b", "x_se", "x_fit", "row", 1.0, 0.1);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_string_equal(r.j.reason, "no value: this one");
    /* no outcome column (points.tsv) */
    tb = table(4, names, 1, v, 0, NULL);
    t = target("x", "x_se", "-", "row", 1.0, 0.1);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    assert_string_equal(r.j.reason, "no value: no reason recorded");
}

/* Weighted mean of 1 +- 0.1 and 2 +- 0.1: 1.5 +- 0.1/sqrt(2); chi2 =
 * 2 (0.5/0.1)^2 = 50 on 1 dof, so the error is scaled by sqrt(50): 0.5. */
static void test_weighted_mean(void **state)
{
    (void)state;
    const char *names[] = {"mu", "x", "x_se"};
    double v[] = {0.1, 1.0, 0.1, 1.0, 2.0, 0.1, 10, NAN, 0.1, 100, 5.0, 0};
    jam_tsv_table tb = table(3, names, 4, v, 0, NULL);
    jam_verify_result r;
    jam_target t = target("x", "x_se", "-", "wmean", 1.5, 1.0);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_close(r.j.x, 1.5, 1e-15);
    assert_close(r.j.e, 0.5, 1e-14);
    assert_non_null(strstr(r.rows, "weighted mean of 2 of 4 rows, chi2/dof 50"));
    /* rows that agree within their errors: no scaling */
    v[4] = 1.1;
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_close(r.j.e, 0.1 / sqrt(2), 1e-15);
    assert_non_null(strstr(r.rows, "; left out mu = 10, 100"));
    /* rows with data but no usable value: unresolved, not "no data" */
    t = target("x", "x_se", "-", "wmean,mu>=10", 1.5, 1.0);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    assert_string_equal(r.j.reason, "none of the 2 rows with data has a value and an error "
                                    "> 0, the first: mu = 10: no value: no reason recorded");
}

/* A zero table of N rows (mu, x, x_se, x_fit), row k at mu = 0.001 10^(k/2):
 * x = 0.33 + 0.01 (k mod 2) +- 0.02, fit ok; MISSING rows get x = NaN,
 * with the reason the free-exponent fit records. */
enum { NW = 11 };
static double wv[NW * 4];
static char wcom_text[NW][96], *wcom[NW];
static jam_tsv_table wmean_table(int missing, int no_data)
{
    static const char *names[] = {"mu", "x", "x_se", "x_fit"};
    int nc = 0;
    for (int k = 0; k < NW; k++) {
        double *row = wv + 4 * k;
        row[0] = 0.001 * pow(10, k / 2.0);
        row[1] = 0.33 + 0.01 * (k % 2);
        row[2] = 0.02;
        row[3] = JAM_OUTCOME_OK;
        if (k < missing) {
            row[1] = NAN;
            snprintf(wcom_text[nc], sizeof wcom_text[nc], "x mu=%.10g: runs to the edge "
                     "beta = 0.02", row[0]);
            wcom[nc] = wcom_text[nc];
            nc++;
        } else if (k < missing + no_data) {
            row[1] = row[2] = NAN;
            row[3] = JAM_OUTCOME_NO_DATA;
        }
    }
    return table(4, names, NW, wv, nc, wcom);
}

/* The weighted mean names the rows it leaves out, and below half the rows
 * with data it does not judge: 10 of 11 refused once judged 1 row. */
static void test_weighted_mean_left_out(void **state)
{
    (void)state;
    jam_verify_result r;
    jam_target t = target("x", "x_se", "x_fit", "wmean", 1.0 / 3, 0.075);
    jam_tsv_table tb = wmean_table(10, 0);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    assert_close(r.j.x, 0.33, 1e-15);   /* shown, not judged */
    assert_string_equal(r.j.reason, "only 1 of 11 rows with data have a value (fewer than "
                                    "half), the first left out: mu = 0.001: no value: "
                                    "runs to the edge beta = 0.02");
    assert_non_null(strstr(r.rows, "weighted mean of 1 of 11 rows"));
    /* 6 of 11 left out: still below half */
    tb = wmean_table(6, 0);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_UNRESOLVED);
    assert_non_null(strstr(r.j.reason, "only 5 of 11 rows"));
    /* 5 of 11 left out: judged on the 6, and the 5 named */
    tb = wmean_table(5, 0);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_PASS);
    assert_non_null(strstr(r.j.reason, "e <= t; 5 of 11 rows left out, the first: mu = "
                                       "0.001: no value: runs to the edge"));
    assert_non_null(strstr(r.rows, "weighted mean of 6 of 11 rows, chi2/dof "));
    assert_non_null(strstr(r.rows, "; left out mu = 0.001, 0.00316228, 0.01, 0.0316228, "
                                   "0.1"));
    /* rows whose fit had no data do not count: 1 of 1 is a whole mean */
    tb = wmean_table(0, 10);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_PASS);
    assert_non_null(strstr(r.rows, "weighted mean of 1 of 1 rows"));
    /* no row with data at all: the scene's, NOT CHECKED */
    tb = wmean_table(0, NW);
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
    /* a value with an error of 0 cannot be weighted: left out, said */
    tb = wmean_table(0, 0);
    wv[2] = 0;
    assert_int_equal(jam_verify_evaluate(&t, &tb, "z.tsv", &r), JAM_OK);
    assert_non_null(strstr(r.j.reason, "1 of 11 rows left out, the first: mu = 0.001: "
                                       "error <= 0: no weight"));
}

static void test_not_checked_and_bad_columns(void **state)
{
    (void)state;
    jam_verify_result r;
    jam_target t = target("x", "x_se", "-", "row", 1, 1);
    assert_int_equal(jam_verify_evaluate(&t, NULL, NULL, &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
    assert_string_equal(r.j.reason, "no zero table given (--zero)");
    const char *names[] = {"x", "x_se"};
    jam_tsv_table empty = table(2, names, 0, NULL, 0, NULL);
    assert_int_equal(jam_verify_evaluate(&t, &empty, "z.tsv", &r), JAM_OK);
    assert_int_equal(r.j.v, JAM_V_NOT_CHECKED);
    assert_string_equal(r.j.reason, "z.tsv has no rows");
    const char *bad_cols[][3] = {{"y", "x_se", "-"}, {"x", "y_se", "-"},
                                 {"x", "x_se", "y_fit"}, {"x-y", "x_se", "-"},
                                 {"x", "x_se*t:n", "-"}, {"x", "x_se|y", "-"}};
    for (size_t k = 0; k < sizeof bad_cols / sizeof bad_cols[0]; k++) {
        t = target(bad_cols[k][0], bad_cols[k][1], bad_cols[k][2], "row", 1, 1);
        assert_int_equal(jam_verify_evaluate(&t, &empty, "z.tsv", &r), JAM_ERR_INPUT);
        assert_non_null(strstr(jam_last_error(), "z.tsv has no column"));
    }
    /* a mu condition needs a mu column */
    double v[] = {1, 0.1};
    jam_tsv_table one = table(2, names, 1, v, 0, NULL);
    t = target("x", "x_se", "-", "all,mu>1", 1, 1);
    assert_int_equal(jam_verify_evaluate(&t, &one, "z.tsv", &r), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "no column 'mu'"));
}

static void test_alt_argument(void **state)
{
    (void)state;
    jam_verify_tables s;
    assert_int_equal(jam_verify_tables_parse_alt("all=z.tsv,m.tsv", &s), JAM_OK);
    assert_string_equal(s.label, "all");
    assert_string_equal(s.path[JAM_TABLE_ZERO], "z.tsv");
    assert_string_equal(s.path[JAM_TABLE_MUSCALE], "m.tsv");
    assert_null(s.path[JAM_TABLE_POINTS]);
    jam_verify_tables_free(&s);
    const char *bad[] = {"all", "=z,m", "all=z", "all=,m", "all=z,"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        assert_int_equal(jam_verify_tables_parse_alt(bad[k], &s), JAM_ERR_USAGE);
        jam_verify_tables_free(&s);
    }
    /* a named table that cannot be read */
    assert_int_equal(jam_verify_tables_parse_alt("x=/nonexistent/z,/nonexistent/m", &s),
                     JAM_OK);
    assert_int_equal(jam_verify_tables_load(&s), JAM_ERR_IO);
    jam_verify_tables_free(&s);
}

/* The verdict table as TSV and printed, with one other range. */
static void test_table(void **state)
{
    (void)state;
    jam_target tg[2] = {target("x", "x_se", "-", "row", 1.0, 0.1),
                        target("x", "x_se", "-", "row", 1.0, 0.1)};
    tg[0].f[JAM_TF_NAME] = (char *)"first";
    tg[1].f[JAM_TF_NAME] = (char *)"second";
    tg[1].table = JAM_TABLE_POINTS;
    jam_target_list tl = {tg, 2};
    jam_verify_result res[2], alt_res[2];
    memset(res, 0, sizeof res);
    memset(alt_res, 0, sizeof alt_res);
    jam_verdict_judge(1.0, 0.1, 1.05, 0.02, &res[0].j);
    jam_verdict_judge(1.0, 0.1, 2.0, 0.02, &res[1].j);
    jam_verdict_judge(1.0, 0.1, 1.5, 0.3, &alt_res[0].j);
    jam_verdict_judge(1.0, 0.1, 1.5, 0.3, &alt_res[1].j);
    snprintf(res[0].rows, sizeof res[0].rows, "mu = 1");
    res[1].rows[0] = alt_res[0].rows[0] = alt_res[1].rows[0] = '\0';
    jam_verify_tables alt = {.label = "all"};
    const jam_verify_result *ares[1] = {alt_res};
    char path[512], line[1024];
    snprintf(path, sizeof path, "%s/verify.tsv", dir);
    assert_int_equal(jam_verify_write_tsv(path, &tl, res, 1, &alt, ares), JAM_OK);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    int row = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#') continue;
        if (row == 0)
            assert_string_equal(line, "name\tvalue\ttol\ttol_by\tx\te\tdelta_over_sigma\t"
                                      "verdict\treason\trows\tcounted\tall_x\tall_e\tall_verdict\n");
        if (row == 1)
            assert_non_null(strstr(line, "first\tv\tt\tours\t1.05\t0.02\t"));
        if (row == 1)
            assert_non_null(strstr(line, "\tPASS\t|x - v| = 0.05 <= 2 sigma = 0.204, e <= t"
                                         "\tmu = 1\tyes\t1.5\t0.3\tUNRESOLVED\n"));
        if (row == 2)   /* a points target: no other range */
            assert_non_null(strstr(line, "\tFAIL\t") && strstr(line, "\tnan\tnan\t-\n"));
        row++;
    }
    fclose(f);
    assert_int_equal(row, 3);
    assert_int_equal(count_entries(), 1);   /* no temporary left */

    snprintf(path, sizeof path, "%s/verify.out", dir);
    f = fopen(path, "w+");
    jam_verify_print(f, &tl, res, 1, &alt, ares);
    rewind(f);
    assert_non_null(fgets(line, sizeof line, f));      /* header */
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "first ") && strstr(line, " PASS ") && strstr(line, "[mu = 1]"));
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "  range all: 1.5 ± 0.3 UNRESOLVED  (shown, not counted)"));
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "second ") && strstr(line, " FAIL ") &&
                    strstr(line, "hint: look"));
    assert_null(fgets(line, sizeof line, f));           /* points target: no range line */
    fclose(f);
    unlink(path);
    int count[4];
    jam_verify_count(2, res, count);
    assert_int_equal(count[JAM_V_PASS], 1);
    assert_int_equal(count[JAM_V_FAIL], 1);
    assert_int_equal(count[JAM_V_UNRESOLVED] + count[JAM_V_NOT_CHECKED], 0);
}

/* The marginal line under another counting rule: a target shown, not
 * counted, is judged and printed like any other, marked, without a hint,
 * written with counted = no, and in no count. */
static void test_shown_only(void **state)
{
    (void)state;
    const char *names[] = {"mu", "x", "x_se", "y", "y_se"};
    double v[] = {0.01, 0.01, 0.01, 0.5, 0.01,
                  0.1, 0.02, 0.01, 0.6, 0.01};
    jam_tsv_table tb = table(5, names, 2, v, 0, NULL);
    jam_target tg[2] = {target("x", "x_se", "-", "all,mu<=0.1", 0, 0.05),
                        target("y", "y_se", "-", "all,mu<=0.1", 0, 0.05)};
    tg[0].f[JAM_TF_NAME] = (char *)"line";
    tg[1].f[JAM_TF_NAME] = (char *)"line_jump";
    tg[1].shown_only = 1;
    jam_target_list tl = {tg, 2};
    jam_verify_result res[2];
    for (int i = 0; i < 2; i++)
        assert_int_equal(jam_verify_evaluate(&tg[i], &tb, "z.tsv", &res[i]), JAM_OK);
    assert_int_equal(res[0].j.v, JAM_V_PASS);
    assert_int_equal(res[1].j.v, JAM_V_FAIL);   /* judged all the same */
    int count[4];
    jam_verify_count(2, res, count);
    assert_int_equal(count[JAM_V_PASS], 1);
    assert_int_equal(count[JAM_V_FAIL] + count[JAM_V_UNRESOLVED] + count[JAM_V_NOT_CHECKED], 0);

    char path[512], line[1024];
    snprintf(path, sizeof path, "%s/shown.out", dir);
    FILE *f = fopen(path, "w+");
    assert_non_null(f);
    jam_verify_print(f, &tl, res, 0, NULL, NULL);
    rewind(f);
    assert_non_null(fgets(line, sizeof line, f));      /* header */
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "line ") && strstr(line, " PASS "));
    assert_null(strstr(line, "not counted"));
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "line_jump ") && strstr(line, " FAIL "));
    assert_non_null(strstr(line, "]  (shown, not counted)\n"));
    assert_null(strstr(line, "hint:"));
    fclose(f);
    unlink(path);

    snprintf(path, sizeof path, "%s/shown.tsv", dir);
    assert_int_equal(jam_verify_write_tsv(path, &tl, res, 0, NULL, NULL), JAM_OK);
    f = fopen(path, "r");
    assert_non_null(f);
    int row = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#') continue;
        if (row == 1) assert_non_null(strstr(line, "\tPASS\t") && strstr(line, "\tyes\n"));
        if (row == 2) assert_non_null(strstr(line, "\tFAIL\t") && strstr(line, "\tno\n"));
        row++;
    }
    fclose(f);
    assert_int_equal(row, 3);
    unlink(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_value_and_error),
        cmocka_unit_test(test_outcome),
        cmocka_unit_test(test_extreme),
        cmocka_unit_test(test_all_rows),
        cmocka_unit_test(test_all_rows_missing),
        cmocka_unit_test(test_no_value),
        cmocka_unit_test(test_weighted_mean),
        cmocka_unit_test(test_weighted_mean_left_out),
        cmocka_unit_test(test_not_checked_and_bad_columns),
        cmocka_unit_test(test_alt_argument),
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_shown_only),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
