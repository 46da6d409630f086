/* test_muscale.c — the friction scaling laws of Fig. 4 on a zero-pressure
 * table (src/analysis/muscale.h): a series built exactly on the four laws gives
 * their parameters back (the exponent c of the z-phi relation is a/b, its
 * amplitude A / B^c), the plateau gives the limits; rows without an error
 * are left out and said; too few points are "no data" rows, not errors;
 * bad tables and options are refused with nothing written. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_muscale"
#include "test_tmpdir.h"

#include "mulaw.h"
#include "muscale.h"

static const char head[] = "mu\tz0\tz0_se\tz_fit\tphi_pR0\tphi_pR0_se\tphi_pR_fit\n";

/* The laws of the synthetic scene. */
#define Z00 4.0
#define A 2.0
#define EA 0.7
#define PHI00 0.84
#define B 0.3
#define EB 0.77
#define ZINF 3.0
#define PHIINF 0.76
#define D 5.0
#define EE 1.7

static const double MUS[] = {0.001, 0.00316, 0.01, 0.0316, 0.1, 0.316,      /* small, c */
                             1, 3.16, 10, 31.6,                           /* large */
                             100, 316, 1000};                             /* plateau */
#define NMU ((int)(sizeof MUS / sizeof MUS[0]))

static void point(double mu, double *z, double *phi)
{
    if (mu < 0.5) {
        *z = Z00 - A * pow(mu, EA);
        *phi = PHI00 - B * pow(mu, EB);
    } else if (mu < 100) {
        *phi = PHIINF + 0.05 / mu;
        *z = ZINF + D * pow(*phi - PHIINF, EE);
    } else {
        *z = ZINF;
        *phi = PHIINF;
    }
}

/* The table of the scene, rows in reverse mu order, plus EXTRA rows. */
static const char *write_zero(const char *extra)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/zero.tsv", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(head, f);
    for (int k = NMU - 1; k >= 0; k--) {
        double z, phi;
        point(MUS[k], &z, &phi);
        fprintf(f, "%g\t%.17g\t1e-4\t1\t%.17g\t1e-5\t1\n", MUS[k], z, phi);
    }
    fputs(extra, f);
    fclose(f);
    return path;
}

static jam_muscale_params params(void)
{
    jam_muscale_params p = jam_muscale_defaults();
    p.c_mu_max = 0.5;   /* the synthetic z-phi relation holds up to mu = 0.316 */
    return p;
}

static void test_exact_laws(void **state)
{
    (void)state;
    const char *zero = write_zero("");
    jam_muscale_series s;
    jam_tsv_writer none = {0};
    assert_int_equal(jam_muscale_series_read(zero, &none, &s), JAM_OK);
    assert_int_equal(s.n, NMU);
    for (int k = 0; k < NMU; k++) assert_close(s.mu[k], MUS[k], 0);   /* sorted */
    double row[JAM_MUSCALE_NCOL];
    jam_muscale_params par = params();
    assert_int_equal(jam_muscale_fit(&s, &par, &none, row), JAM_OK);
    assert_close(row[JAM_MS_A_FIT], JAM_LAW_OK, 0);
    assert_close(row[JAM_MS_B_FIT], JAM_LAW_OK, 0);
    assert_close(row[JAM_MS_C_FIT], JAM_LAW_OK, 0);
    assert_close(row[JAM_MS_INF_FIT], JAM_LAW_OK, 0);
    assert_close(row[JAM_MS_E_FIT], JAM_LAW_OK, 0);
    assert_close(row[JAM_MS_Z00], Z00, 1e-7);
    assert_close(row[JAM_MS_A], EA, 1e-6);
    assert_close(row[JAM_MS_A_AMP], A, 1e-5);
    assert_close(row[JAM_MS_PHI00], PHI00, 1e-8);
    assert_close(row[JAM_MS_B], EB, 1e-6);
    assert_close(row[JAM_MS_B_AMP], B, 1e-6);
    /* z00 - z = A mu^a, phi00 - phi = B mu^b: z00 - z = A (dphi / B)^(a/b) */
    assert_close(row[JAM_MS_C], EA / EB, 1e-5);
    assert_close(row[JAM_MS_C_AMP], A / pow(B, EA / EB), 1e-4);
    assert_close(row[JAM_MS_N_SMALL], 5, 0);
    assert_close(row[JAM_MS_N_C], 6, 0);
    assert_close(row[JAM_MS_ZINF], ZINF, 1e-12);
    assert_close(row[JAM_MS_PHIINF], PHIINF, 1e-12);
    assert_close(row[JAM_MS_ZINF_SE], 1e-4 / sqrt(3), 1e-12);
    assert_close(row[JAM_MS_N_PLATEAU], 3, 0);
    assert_close(row[JAM_MS_E], EE, 1e-5);
    assert_close(row[JAM_MS_E_AMP], D, 1e-4);
    assert_close(row[JAM_MS_N_LARGE], 4, 0);
    assert_close(row[JAM_MS_C_MU_MAX], 0.5, 0);
    assert_close(row[JAM_MS_PLATEAU_MU_MIN], 100, 0);
    jam_muscale_series_free(&s);
    assert_null(s.mu);
}

/* Two points only: every law lacks data; the row says so. */
static void test_too_few_points(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/few.tsv", dir);
    FILE *f = fopen(path, "w");
    fprintf(f, "%s0.01\t3.9\t0.01\t1\t0.83\t0.001\t1\n0.1\t3.5\t0.01\t1\t0.82\t0.001\t1\n", head);
    fclose(f);
    jam_muscale_series s;
    jam_tsv_writer none = {0};
    assert_int_equal(jam_muscale_series_read(path, &none, &s), JAM_OK);
    double row[JAM_MUSCALE_NCOL];
    jam_muscale_params par = jam_muscale_defaults();
    assert_int_equal(jam_muscale_fit(&s, &par, &none, row), JAM_OK);
    assert_close(row[JAM_MS_A_FIT], JAM_LAW_NO_DATA, 0);
    assert_close(row[JAM_MS_C_FIT], JAM_LAW_NO_DATA, 0);
    assert_close(row[JAM_MS_INF_FIT], JAM_LAW_NO_DATA, 0);
    assert_close(row[JAM_MS_E_FIT], JAM_LAW_NO_DATA, 0);
    assert_true(isnan(row[JAM_MS_Z00]) && isnan(row[JAM_MS_ZINF]) && isnan(row[JAM_MS_E]));
    jam_muscale_series_free(&s);
    unlink(path);
}

/* The whole table; a row without an error is left out and said. */
static void test_table(void **state)
{
    (void)state;
    const char *zero = write_zero("2000\tnan\tnan\t0\tnan\tnan\t0\n");
    char out[512];
    snprintf(out, sizeof out, "%s/muscale.tsv", dir);
    jam_muscale_params par = params();
    assert_int_equal(jam_muscale_write(zero, &par, out), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(out, &t), JAM_OK);
    assert_int_equal(t.ncols, JAM_MUSCALE_NCOL);
    assert_int_equal(t.nrows, 1);
    assert_int_equal(jam_tsv_table_col(&t, "e_fit"), JAM_MS_E_FIT);
    assert_int_equal(jam_tsv_table_col(&t, "plateau_mu_min"), JAM_MS_PLATEAU_MU_MIN);
    assert_close(jam_tsv_table_get(&t, 0, JAM_MS_N_PLATEAU), 3, 0);
    int left_out = 0, reasons = 0;
    for (int k = 0; k < t.ncomments; k++) {
        left_out += strncmp(t.comment[k], "left out: mu = 2000 ", 20) == 0;
        reasons += strncmp(t.comment[k], "c_fit: ", 7) == 0;
    }
    assert_int_equal(left_out, 1);
    assert_int_equal(reasons, 1);
    jam_tsv_table_free(&t);
    unlink(out);
    unlink(zero);
}

static void refused_read(const char *body, jam_status want, const char *msg)
{
    char path[512];
    snprintf(path, sizeof path, "%s/bad.tsv", dir);
    FILE *f = fopen(path, "w");
    fputs(body, f);
    fclose(f);
    jam_muscale_series s = {(int)7, NULL, NULL, NULL, NULL, NULL};
    jam_tsv_writer none = {0};
    assert_int_equal(jam_muscale_series_read(path, &none, &s), want);
    if (!strstr(jam_last_error(), msg))
        fail_msg("message '%s' lacks '%s'", jam_last_error(), msg);
    assert_null(s.mu);
    assert_int_equal(s.n, 0);
    unlink(path);
}

static void test_refused(void **state)
{
    (void)state;
    refused_read("mu\tz0\tz0_se\n0.1\t4\t0.1\n", JAM_ERR_INPUT, "'z_fit'");
    char body[512];
    snprintf(body, sizeof body, "%s-0.1\t4\t0.1\t1\t0.8\t0.01\t1\n", head);
    refused_read(body, JAM_ERR_INPUT, "data row 1: mu = -0.1");
    snprintf(body, sizeof body, "%s0.1\t4\t0.1\t1\t0.8\t0.01\t1\n0.1\t4\t0.1\t1\t0.8\t0.01\t1\n",
             head);
    refused_read(body, JAM_ERR_INPUT, "two rows for mu = 0.1");
    /* options out of order, a table that is not there: no output */
    const char *zero = write_zero("");
    char out[512];
    snprintf(out, sizeof out, "%s/m.tsv", dir);
    int before = count_entries();
    jam_muscale_params par = jam_muscale_defaults();
    par.large_mu_min = 200;
    assert_int_equal(jam_muscale_write(zero, &par, out), JAM_ERR_USAGE);
    par = jam_muscale_defaults();
    char none[512];
    snprintf(none, sizeof none, "%s/none.tsv", dir);
    assert_int_equal(jam_muscale_write(none, &par, out), JAM_ERR_IO);
    assert_int_equal(count_entries(), before);
    unlink(zero);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_laws),
        cmocka_unit_test(test_too_few_points),
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
