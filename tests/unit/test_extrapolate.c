/* test_extrapolate.c — the zero-pressure table (src/analysis/extrapolate.h):
 * grouping of the realizations by point (sorted by p, unconverged ones
 * left out, p_max), data on the law recovered exactly (X0, amp, the free
 * exponent, dml = z - 3 - n_m, the exponents of each law), the bootstrap
 * streams, the whole table, the reason of a free exponent not found, and
 * every refusal of inconsistent tables. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_extrapolate"
#define TEST_TMPDIR_OWN_SETUP
#include "test_tmpdir.h"

#include "extrapolate.h"
#include "p0fit.h"

static char points[512], reals[512];

static const char point_head[] =
    "mu\tp_target\tn_real\tz\tz_se\tn_m\tn_m_se\tphi_pR\tphi_pR_se\tphi_mR\tphi_mR_se\n";
static const char real_head[] = "mu\tp_target\tconverged\tz\tn_m\tphi_pR\tphi_mR\n";

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

/* The law of every quantity in the synthetic scene: X(p) = X0 + amp p^beta
 * with the Hertz exponents (z, n_m, phi_mR 1/3, phi_pR 2/3). */
static const double X0[4] = {4.0, 0.5, 0.84, 0.80}, AMP[4] = {30.0, 2.0, 5.0, 3.0};
static const double BETA[4] = {1.0 / 3, 1.0 / 3, 2.0 / 3, 1.0 / 3};
static double law(int x, double p) { return X0[x] + AMP[x] * pow(p, BETA[x]); }

/* 1: z at mu = 0.1 is no power law but a step, 4 below the highest
 * pressure and 5 there: a free exponent runs to the top of its range. */
static int z_step;
static double value(int x, double mu, int j, int np, const double *p)
{
    if (x == 0 && z_step && mu == 0.1) return j == np - 1 ? 5.0 : 4.0;
    return law(x, p[j]);
}

/* The counting rules' n_m: rule k is n_m + RULE_STEP k (the jump the last). */
#define NRULE JAM_EXTRAPOLATE_NRULE
#define RULE_STEP 0.0125
static const char rule_head[] =
    "\tn_m_e1e-8\tn_m_e1e-6\tn_m_e1e-4\tn_m_e1e-2\tn_m_e3e-2\tn_m_jump";

/* NP pressures at each of two mu (0.1 and 1), two converged realizations
 * at law +- d each, and one unconverged realization far off the law.
 * RULES: 0 no rule columns (a table made before them), 1 the rule columns,
 * 2 the same with n_m_jump NaN at mu = 1 (the jump undefined there). */
static void write_scene_rules(int np, const double *p, int rules)
{
    char pt[4096] = "", rt[16384] = "", line[1024];
    strcat(pt, point_head);
    strcat(rt, real_head);
    if (rules) {
        rt[strlen(rt) - 1] = '\0';   /* the rule columns go before the newline */
        strcat(rt, rule_head);
        strcat(rt, "\n");
    }
    const double mus[2] = {1.0, 0.1};   /* not sorted: the tool sorts */
    for (int m = 0; m < 2; m++)
        for (int j = np - 1; j >= 0; j--) {
            double v[4];
            for (int x = 0; x < 4; x++) v[x] = value(x, mus[m], j, np, p);
            snprintf(line, sizeof line, "%g\t%g\t2\t%g\t0.1\t%g\t0.1\t%g\t0.1\t%g\t0.1\n",
                     mus[m], p[j], v[0], v[1], v[2], v[3]);
            strcat(pt, line);
            for (int r = 0; r < 3; r++) {
                double d = r == 0 ? 0.01 : r == 1 ? -0.01 : 5.0;
                snprintf(line, sizeof line, "%g\t%g\t%d\t%.17g\t%.17g\t%.17g\t%.17g", mus[m],
                         p[j], r < 2, v[0] + d, v[1] + d, v[2] + d / 100, v[3] + d / 100);
                strcat(rt, line);
                for (int k = 0; rules && k < NRULE; k++) {
                    if (rules == 2 && k == NRULE - 1 && mus[m] == 1.0)
                        snprintf(line, sizeof line, "\tnan");
                    else
                        snprintf(line, sizeof line, "\t%.17g", law(1, p[j]) + RULE_STEP * k + d);
                    strcat(rt, line);
                }
                strcat(rt, "\n");
            }
        }
    write_text(points, pt);
    write_text(reals, rt);
}

static void write_scene(int np, const double *p) { write_scene_rules(np, p, 0); }

static int setup_files(void **state)
{
    (void)state;
    if (tmpdir_make()) return -1;
    snprintf(points, sizeof points, "%s/points.tsv", dir);
    snprintf(reals, sizeof reals, "%s/realizations.tsv", dir);
    return 0;
}

static int teardown_files(void **state)
{
    (void)state;
    tmpdir_remove();
    return 0;
}

static const double P4[4] = {5e-6, 2e-5, 5e-5, 2e-4};

static void test_grouping(void **state)
{
    (void)state;
    write_scene(4, P4);
    jam_extrapolate_input in;
    assert_int_equal(jam_extrapolate_input_read(points, reals, &in), JAM_OK);
    double *mus;
    int nmu;
    assert_int_equal(jam_extrapolate_mus(&in, &mus, &nmu), JAM_OK);
    assert_int_equal(nmu, 2);
    assert_close(mus[0], 0.1, 0);
    assert_close(mus[1], 1.0, 0);
    free(mus);
    jam_extrapolate_group g;
    assert_int_equal(jam_extrapolate_group_build(&in, INFINITY, 0.1, &g), JAM_OK);
    assert_int_equal(g.np, 4);
    for (int j = 0; j < 4; j++) {
        assert_close(g.p[j], P4[j], 0);   /* ascending, whatever the row order */
        assert_int_equal(g.nr[j], 2);     /* the unconverged one left out */
        for (int k = 0; k < 2; k++) {
            int r = g.rrow[j][k];
            assert_close(jam_tsv_table_get(&in.rt, r, in.r_mu), 0.1, 0);
            assert_close(jam_tsv_table_get(&in.rt, r, in.r_p), P4[j], 0);
            assert_true(jam_tsv_table_get(&in.rt, r, in.r_conv) != 0);
        }
        assert_close(jam_tsv_table_get(&in.pt, g.prow[j], in.p_p), P4[j], 0);
    }
    jam_extrapolate_group_free(&g);
    assert_int_equal(jam_extrapolate_group_build(&in, 5e-5, 1.0, &g), JAM_OK);
    assert_int_equal(g.np, 3);
    assert_close(g.p[2], 5e-5, 0);
    jam_extrapolate_group_free(&g);
    jam_extrapolate_input_free(&in);
}

/* Means exactly on the law: the fit returns it to rounding. */
static void test_exact_law(void **state)
{
    (void)state;
    write_scene(4, P4);
    jam_extrapolate_input in;
    assert_int_equal(jam_extrapolate_input_read(points, reals, &in), JAM_OK);
    jam_extrapolate_params par = jam_extrapolate_defaults();
    par.all_pressures = 1;
    par.boot = 50;
    double row[JAM_EXTRAPOLATE_NCOL];
    jam_tsv_writer none = {0};   /* not opened: the reasons are not written */
    assert_int_equal(jam_extrapolate_mu(&in, &par, 0.1, &none, row), JAM_OK);
    assert_close(row[0], 0.1, 0);
    assert_close(row[1], 4, 0);
    for (int x = 0; x < 4; x++) {
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_X0)], X0[x], 1e-9);
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_AMP)], AMP[x], 1e-6 * AMP[x]);
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_BETA)], BETA[x], 0);
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_NP)], 4, 0);
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_DOF)], 6, 0);
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_FIT)], JAM_P0_OK, 0);
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_PHI)], 2e-4, 0);
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_BFREE)], BETA[x], 1e-5);
        assert_true(row[jam_extrapolate_col(x, JAM_EX_S_SE)] > 0);
    }
    /* dml = z - 3 - n_m per packing: its own law, limit 4 - 3 - 0.5 */
    assert_close(row[jam_extrapolate_col(JAM_EX_DML, JAM_EX_S_X0)], 0.5, 1e-9);
    assert_close(row[jam_extrapolate_col(JAM_EX_DML, JAM_EX_S_AMP)], 28.0, 1e-5);
    /* the linear law: every exponent 1/2, written as such */
    par.linear = 1;
    assert_int_equal(jam_extrapolate_mu(&in, &par, 1.0, &none, row), JAM_OK);
    for (int x = 0; x < JAM_EXTRAPOLATE_NX; x++)
        assert_close(row[jam_extrapolate_col(x, JAM_EX_S_BETA)], 0.5, 0);
    jam_extrapolate_input_free(&in);
}

/* Too few pressures for the rule: the row says so, it is no error. */
static void test_no_data_row(void **state)
{
    (void)state;
    write_scene(1, P4);
    jam_extrapolate_input in;
    assert_int_equal(jam_extrapolate_input_read(points, reals, &in), JAM_OK);
    jam_extrapolate_params par = jam_extrapolate_defaults();
    double row[JAM_EXTRAPOLATE_NCOL];
    jam_tsv_writer none = {0};
    assert_int_equal(jam_extrapolate_mu(&in, &par, 0.1, &none, row), JAM_OK);
    assert_close(row[jam_extrapolate_col(JAM_EX_Z, JAM_EX_S_FIT)], JAM_P0_NO_DATA, 0);
    assert_true(isnan(row[jam_extrapolate_col(JAM_EX_Z, JAM_EX_S_X0)]));
    jam_extrapolate_input_free(&in);
}

static void test_seed_streams(void **state)
{
    (void)state;
    unsigned long a = jam_extrapolate_mu_seed(20070101UL, 0.1);
    assert_true(a <= 0xffffffffUL);
    assert_int_equal(a, jam_extrapolate_mu_seed(20070101UL, 0.1));
    assert_true(a != jam_extrapolate_mu_seed(20070101UL, 0.316));
    assert_true(a != jam_extrapolate_mu_seed(20070102UL, 0.1));
    /* mu = 0 and -0 are other bit patterns: other streams */
    assert_true(jam_extrapolate_mu_seed(1, 0.0) != jam_extrapolate_mu_seed(1, -0.0));
}

static void test_whole_table(void **state)
{
    (void)state;
    write_scene(4, P4);
    char out[512];
    snprintf(out, sizeof out, "%s/zero.tsv", dir);
    jam_extrapolate_params par = jam_extrapolate_defaults();
    par.boot = 20;
    assert_int_equal(jam_extrapolate_write(points, reals, &par, out), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(out, &t), JAM_OK);
    assert_int_equal(t.ncols, JAM_EXTRAPOLATE_NCOL);
    assert_int_equal(t.nrows, 2);
    assert_int_equal(jam_tsv_table_col(&t, "dml_jump_beta_free_se"), JAM_EXTRAPOLATE_NCOL - 1);
    int c = jam_tsv_table_col(&t, "z0");
    assert_close(jam_tsv_table_get(&t, 1, c), X0[0], 1e-8);
    int reasons = 0, no_exponent = 0;
    for (int k = 0; k < t.ncomments; k++) {
        reasons += strncmp(t.comment[k], "dml_fit mu=", 11) == 0;
        no_exponent += strstr(t.comment[k], "_beta_free mu=") != NULL;
    }
    assert_int_equal(reasons, 2);
    assert_int_equal(no_exponent, 0);   /* every free exponent found */
    jam_tsv_table_free(&t);
    unlink(out);
    /* an input that cannot be read: nothing written */
    int before = count_entries();
    snprintf(reals, sizeof reals, "%s/none.tsv", dir);
    assert_int_equal(jam_extrapolate_write(points, reals, &par, out), JAM_ERR_IO);
    assert_int_equal(count_entries(), before);
    snprintf(reals, sizeof reals, "%s/realizations.tsv", dir);
}

/* X0 is X_0 where X ends in a digit: n_m_e1e-2_0, never n_m_e1e-20. */
static void test_col_names(void **state)
{
    (void)state;
    char b[64];
    jam_extrapolate_col_name(b, sizeof b, "n_m_e1e-2", "0");
    assert_string_equal(b, "n_m_e1e-2_0");
    jam_extrapolate_col_name(b, sizeof b, "dml_e3e-2", "0_se");
    assert_string_equal(b, "dml_e3e-2_0_se");
    jam_extrapolate_col_name(b, sizeof b, "dml_e3e-2", "_fit");
    assert_string_equal(b, "dml_e3e-2_fit");
    jam_extrapolate_col_name(b, sizeof b, "n_m_jump", "0");
    assert_string_equal(b, "n_m_jump0");
    jam_extrapolate_col_name(b, sizeof b, "z", "0_se");
    assert_string_equal(b, "z0_se");
}

/* Every counting rule through the p -> 0 table, read back by header name:
 * n_m_<rule>0 on its law (n_m's plus RULE_STEP k) and dml_<rule>0 = z0 - 3 -
 * n_m_<rule>0; a rule that is NaN at one mu (the jump) is "no data" there
 * with its reason, and so is every rule of a table without the columns. */
static void test_counting_rules(void **state)
{
    (void)state;
    write_scene_rules(4, P4, 2);
    char out[512];
    snprintf(out, sizeof out, "%s/zero.tsv", dir);
    jam_extrapolate_params par = jam_extrapolate_defaults();
    par.boot = 20;
    assert_int_equal(jam_extrapolate_write(points, reals, &par, out), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(out, &t), JAM_OK);
    assert_int_equal(t.nrows, 2);   /* mu = 0.1, 1 */
    for (int k = 0; k < NRULE; k++) {
        const char *x = jam_extrapolate_x_name(JAM_EX_RULE_NM + k);
        const char *d = jam_extrapolate_x_name(JAM_EX_RULE_DML + k);
        char c0[64], cd[64], cf[64];
        jam_extrapolate_col_name(c0, sizeof c0, x, "0");
        jam_extrapolate_col_name(cd, sizeof cd, d, "0");
        snprintf(cf, sizeof cf, "%s_fit", d);
        int a = jam_tsv_table_col(&t, c0), b = jam_tsv_table_col(&t, cd), f = jam_tsv_table_col(&t, cf);
        assert_true(a >= 0 && b >= 0 && f >= 0);
        assert_close(jam_tsv_table_get(&t, 0, a), X0[1] + RULE_STEP * k, 1e-8);
        assert_close(jam_tsv_table_get(&t, 0, b), X0[0] - 3 - X0[1] - RULE_STEP * k, 1e-8);
        int jump_at_1 = k == NRULE - 1;
        assert_close(jam_tsv_table_get(&t, 1, f), jump_at_1 ? JAM_P0_NO_DATA : JAM_P0_OK, 0);
        assert_true(jump_at_1 ? isnan(jam_tsv_table_get(&t, 1, b))
                              : fabs(jam_tsv_table_get(&t, 1, b) - (X0[0] - 3 - X0[1] -
                                                                    RULE_STEP * k)) < 1e-8);
    }
    /* the counted dml is untouched by the rules */
    assert_close(jam_tsv_table_get(&t, 1, jam_tsv_table_col(&t, "dml0")), X0[0] - 3 - X0[1], 1e-8);
    int said = 0;
    for (int k = 0; k < t.ncomments; k++)
        said += strstr(t.comment[k], "dml_jump_fit mu=1: no data: n_m_jump is nan") != NULL;
    assert_int_equal(said, 1);
    jam_tsv_table_free(&t);

    write_scene_rules(4, P4, 0);
    assert_int_equal(jam_extrapolate_write(points, reals, &par, out), JAM_OK);
    assert_int_equal(jam_tsv_table_read(out, &t), JAM_OK);
    int f = jam_tsv_table_col(&t, "dml_e1e-2_fit");
    assert_close(jam_tsv_table_get(&t, 0, f), JAM_P0_NO_DATA, 0);
    assert_true(isnan(jam_tsv_table_get(&t, 0, jam_tsv_table_col(&t, "dml_e1e-2_0"))));
    said = 0;
    for (int k = 0; k < t.ncomments; k++)
        said += strstr(t.comment[k], "no column n_m_e1e-2 (made before the counting rules)") != NULL;
    assert_int_equal(said, 4);   /* n_m_e1e-2 and dml_e1e-2 at two mu */
    assert_close(jam_tsv_table_get(&t, 0, jam_tsv_table_col(&t, "dml0")), X0[0] - 3 - X0[1], 1e-8);
    jam_tsv_table_free(&t);
    unlink(out);
}

/* A free exponent that runs to the edge of its range is NaN with its
 * reason in the table, "z_beta_free mu=0.1: ...", while the fixed-exponent
 * fit stays ok: a verdict on it then says why (verify.h). */
static void test_free_exponent_reason(void **state)
{
    (void)state;
    z_step = 1;
    write_scene(4, P4);
    z_step = 0;
    char out[512];
    snprintf(out, sizeof out, "%s/zero.tsv", dir);
    jam_extrapolate_params par = jam_extrapolate_defaults();
    par.all_pressures = 1;
    par.boot = 20;
    assert_int_equal(jam_extrapolate_write(points, reals, &par, out), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(out, &t), JAM_OK);
    int r = jam_tsv_table_get(&t, 0, 0) == 0.1 ? 0 : 1;
    assert_close(jam_tsv_table_get(&t, r, 0), 0.1, 0);
    assert_close(jam_tsv_table_get(&t, r, jam_tsv_table_col(&t, "z_fit")), JAM_P0_OK, 0);
    assert_true(isnan(jam_tsv_table_get(&t, r, jam_tsv_table_col(&t, "z_beta_free"))));
    assert_true(isnan(jam_tsv_table_get(&t, r, jam_tsv_table_col(&t, "z_beta_free_se"))));
    assert_close(jam_tsv_table_get(&t, 1 - r, jam_tsv_table_col(&t, "z_beta_free")),
                 BETA[0], 1e-5);
    const char *why = NULL;
    int others = 0;
    for (int k = 0; k < t.ncomments; k++) {
        if (strncmp(t.comment[k], "z_beta_free mu=0.1: ", 20) == 0) why = t.comment[k] + 20;
        else
            others += strstr(t.comment[k], "_beta_free mu=") != NULL &&
                      strncmp(t.comment[k], "dml", 3) != 0;   /* dml = z - 3 - n_m steps too */
    }
    assert_non_null(why);
    assert_string_equal(why, "lowest 4 pressures: free-exponent fit: chi2 keeps falling "
                             "towards the edge beta = 5 of [0.02, 5]: the data do not "
                             "select an exponent");
    assert_int_equal(others, 0);
    jam_tsv_table_free(&t);
    unlink(out);
}

/* Tables that cannot be from one run, refused with a message. */
static void refused_group(const char *pt, const char *rt, double mu, const char *want)
{
    write_text(points, pt);
    write_text(reals, rt);
    jam_extrapolate_input in;
    assert_int_equal(jam_extrapolate_input_read(points, reals, &in), JAM_OK);
    jam_extrapolate_group g;
    assert_int_equal(jam_extrapolate_group_build(&in, INFINITY, mu, &g), JAM_ERR_INPUT);
    if (!strstr(jam_last_error(), want))
        fail_msg("message '%s' lacks '%s'", jam_last_error(), want);
    jam_extrapolate_group_free(&g);
    jam_extrapolate_input_free(&in);
}

static void refused_input(const char *pt, const char *rt, const char *want)
{
    write_text(points, pt);
    write_text(reals, rt);
    jam_extrapolate_input in;
    assert_int_equal(jam_extrapolate_input_read(points, reals, &in), JAM_ERR_INPUT);
    if (!strstr(jam_last_error(), want))
        fail_msg("message '%s' lacks '%s'", jam_last_error(), want);
}

static void test_refused(void **state)
{
    (void)state;
    char pt[1024], rt[1024];
    const char *prow = "0.1\t1e-5\t1\t4\t0\t1\t0\t0.8\t0\t0.8\t0\n";
    const char *rrow = "0.1\t1e-5\t1\t4\t1\t0.8\t0.8\n";
    snprintf(pt, sizeof pt, "%s%s%s", point_head, prow, prow);
    snprintf(rt, sizeof rt, "%s%s", real_head, rrow);
    refused_group(pt, rt, 0.1, "two rows for mu = 0.1, p_target = 1e-05");
    snprintf(pt, sizeof pt, "%s0.1\t0\t1\t4\t0\t1\t0\t0.8\t0\t0.8\t0\n", point_head);
    refused_group(pt, rt, 0.1, "p_target = 0 (must be > 0)");
    snprintf(pt, sizeof pt, "%s0.1\t1e-5\t2\t4\t0\t1\t0\t0.8\t0\t0.8\t0\n", point_head);
    refused_group(pt, rt, 0.1, "n_real = 2 but");
    snprintf(pt, sizeof pt, "%s%s", point_head, prow);
    snprintf(rt, sizeof rt, "%s0.1\t1e-5\t0\t4\t1\t0.8\t0.8\n", real_head);
    refused_group(pt, rt, 0.1, "no converged realization for mu = 0.1");
    snprintf(rt, sizeof rt, "%s0.1\t1e-5\t1\t4\tnan\t0.8\t0.8\n", real_head);
    refused_group(pt, rt, 0.1, "n_m is nan");
    snprintf(rt, sizeof rt, "%s%s", real_head, rrow);
    refused_input(point_head, rt, "no points");
    snprintf(pt, sizeof pt, "%s-1\t1e-5\t1\t4\t0\t1\t0\t0.8\t0\t0.8\t0\n", point_head);
    refused_input(pt, rt, "data row 1: mu = -1");
    refused_input("mu\tp_target\tn_real\n0.1\t1e-5\t1\n", rt, "'z'");
    snprintf(pt, sizeof pt, "%s%s", point_head, prow);
    refused_input(pt, "mu\tp_target\n0.1\t1e-5\n", "'converged'");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grouping),
        cmocka_unit_test(test_exact_law),
        cmocka_unit_test(test_no_data_row),
        cmocka_unit_test(test_seed_streams),
        cmocka_unit_test(test_whole_table),
        cmocka_unit_test(test_free_exponent_reason),
        cmocka_unit_test(test_col_names),
        cmocka_unit_test(test_counting_rules),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, setup_files, teardown_files);
}
