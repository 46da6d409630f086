/* test_protocol_table.c — a row of the protocol study's table
 * (src/studies/protocol_table.h) from hand-made points, against numbers worked
 * out by hand: d = z - 3 - n_m per packing, means and standard errors over
 * the converged realizations, the paired differences (realization by
 * realization, converged in both), the unpaired ones (difference of means,
 * errors in quadrature), no reference (NaN), the realizations needed for a
 * target s.e.(d), the mean CPU of the packings with a cost. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "protocol_table.h"

enum { NFIX = JAM_PROTOCOL_TABLE_NFIX, NQ = JAM_PROTOCOL_TABLE_NQ };
/* the row's columns (protocol_table.h) */
#define MEAN(q) JAM_PROTOCOL_TABLE_COL_MEAN(q)
#define SE(q) JAM_PROTOCOL_TABLE_COL_SE(q)
#define NPAIRS JAM_PROTOCOL_TABLE_COL_N_PAIRS
#define DIFF(q) JAM_PROTOCOL_TABLE_COL_DIFF(q)
#define DIFF_SE(q) JAM_PROTOCOL_TABLE_COL_DIFF_SE(q)
#define NEEDED JAM_PROTOCOL_TABLE_COL_NEEDED
#define CPU JAM_PROTOCOL_TABLE_COL_CPU

#define TOL 1e-12

/* z, n_m, phi_pR, then n_m by the counting rules e1e-8 ... e3e-2, jump
 * (JAM_PROTOCOL_TABLE_NV values) of three realizations each; realization 2
 * of the variant did not converge (its values must not count) */
enum { NV = JAM_PROTOCOL_TABLE_NV };
static double var_v[3][NV] = {{4.0, 0.5, 0.84, 0.5, 0.5, 0.5, 0.53, 0.56, 0.55},
                              {4.2, 0.6, 0.85, 0.6, 0.6, 0.61, 0.62, 0.66, 0.75},
                              {9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0}};
static double ref_v[2][NV] = {{3.9, 0.5, 0.83, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5},
                              {4.0, 0.7, 0.86, 0.7, 0.7, 0.7, 0.7, 0.7, NAN}};
static jam_study_realization var_r[3] = {
    {.r = 0, .converged = 1, .v = var_v[0], .has_cost = 1, .cpu_s = 2},
    {.r = 1, .converged = 1, .v = var_v[1], .has_cost = 1, .cpu_s = 4},
    {.r = 2, .converged = 0, .v = var_v[2]}};
/* the reference's realizations in the other order: pairs go by index */
static jam_study_realization ref_r[2] = {{.r = 1, .converged = 1, .v = ref_v[1]},
                                          {.r = 0, .converged = 1, .v = ref_v[0]}};
static const jam_protocol_table_scene scene = {.n = 500, .omega0 = 0.06, .damp_initial = 0.1,
                                               .damp_final = 0.3};

static jam_study_point point(jam_study_realization *r, int n)
{
    return (jam_study_point){.mu = 0.1, .p_target = 1e-4, .n = n, .real = r};
}

static void test_quantity(void **state)
{
    (void)state;
    /* d = z - 3 - n_m = 4 - 3 - 0.5 */
    assert_true(fabs(jam_protocol_table_quantity(&var_r[0], 0) - 0.5) < TOL);
    assert_true(jam_protocol_table_quantity(&var_r[1], 1) == 4.2);
    assert_true(jam_protocol_table_quantity(&var_r[1], 2) == 0.6);
    assert_true(jam_protocol_table_quantity(&var_r[1], 3) == 0.85);
    /* d by each counting rule: z - 3 - n_m_<rule> */
    for (int q = 4; q < NQ; q++)
        assert_true(fabs(jam_protocol_table_quantity(&var_r[1], q) -
                         (4.2 - 3 - var_v[1][3 + q - 4])) < TOL);
}

static void test_paired_row(void **state)
{
    (void)state;
    jam_study_point pt = point(var_r, 3), rp = point(ref_r, 2);
    double v[3], dv[3], row[JAM_PROTOCOL_TABLE_NCOLS];
    jam_protocol_table_point_row(&scene, &pt, &rp, 0, 0.03, v, dv, row);
    assert_true(row[0] == 500 && fabs(row[1] - 0.002) < TOL);
    assert_true(row[2] == 0.06 && row[3] == 0.1 && row[4] == 0.3 && row[5] == 0.1 && row[6] == 1e-4);
    assert_true(row[7] == 2 && row[8] == 1);   /* n_real, n_dropped */
    /* d: 0.5, 0.6: mean 0.55, sd 0.1/sqrt 2, s.e. 0.05 */
    assert_true(fabs(row[MEAN(0)] - 0.55) < TOL && fabs(row[SE(0)] - 0.05) < TOL);
    assert_true(fabs(row[MEAN(1)] - 4.1) < TOL && fabs(row[SE(1)] - 0.1) < TOL);
    /* paired d differences 0.5 - 0.4, 0.6 - 0.3: mean 0.2, s.e. 0.1 */
    assert_true(row[NPAIRS] == 2);
    assert_true(fabs(row[DIFF(0)] - 0.2) < TOL && fabs(row[DIFF_SE(0)] - 0.1) < TOL);
    /* z: 0.1, 0.2: mean 0.15, s.e. 0.05; phi_pR: 0.01, -0.01: mean 0, s.e. 0.01 */
    assert_true(fabs(row[DIFF(1)] - 0.15) < TOL && fabs(row[DIFF_SE(1)] - 0.05) < TOL);
    assert_true(fabs(row[DIFF(3)]) < TOL && fabs(row[DIFF_SE(3)] - 0.01) < TOL);
    /* d_jump: 1 - 0.55 = 0.45 and 1.2 - 0.75 = 0.45: mean 0.45, s.e. 0; paired
     * with the reference's 0.4 and NaN (its jump undefined): NaN, said so */
    assert_true(fabs(row[MEAN(9)] - 0.45) < TOL && fabs(row[SE(9)]) < TOL);
    assert_true(isnan(row[DIFF(9)]));
    /* d_e1e-2: 0.47, 0.58 against 0.4, 0.3: differences 0.07, 0.28 */
    assert_true(fabs(row[DIFF(7)] - 0.175) < TOL && fabs(row[DIFF_SE(7)] - 0.105) < TOL);
    /* s.e.(d) 0.05 at 2 realizations: 2 (0.05 / 0.03)^2 = 5.56, so 6 for 0.03 */
    assert_true(row[NEEDED] == 6);
    assert_true(row[CPU] == 3);   /* (2 + 4) / 2; the unconverged one has no cost */
    /* a target already met: n_real itself */
    jam_protocol_table_point_row(&scene, &pt, &rp, 0, 0.1, v, dv, row);
    assert_true(row[NEEDED] == 2);
}

static void test_unpaired_and_no_reference(void **state)
{
    (void)state;
    jam_study_point pt = point(var_r, 3), rp = point(ref_r, 2);
    double v[3], dv[3], row[JAM_PROTOCOL_TABLE_NCOLS];
    jam_protocol_table_point_row(&scene, &pt, &rp, 1, 0.025, v, dv, row);
    /* d means 0.55 and 0.35, s.e. 0.05 each: 0.2, 0.05 sqrt 2 */
    assert_true(row[NPAIRS] == 0);
    assert_true(fabs(row[DIFF(0)] - 0.2) < TOL && fabs(row[DIFF_SE(0)] - 0.05 * sqrt(2)) < TOL);
    /* n_m means 0.55 and 0.6, s.e. 0.05 and 0.1 */
    assert_true(fabs(row[DIFF(2)] + 0.05) < TOL && fabs(row[DIFF_SE(2)] - hypot(0.05, 0.1)) < TOL);
    jam_protocol_table_point_row(&scene, &pt, NULL, 0, 0.025, v, dv, row);
    assert_true(row[NPAIRS] == 0);
    for (int q = 0; q < NQ; q++) assert_true(isnan(row[DIFF(q)]) && isnan(row[DIFF_SE(q)]));
    assert_true(fabs(row[MEAN(0)] - 0.55) < TOL);   /* the scene's own values stay */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quantity),
        cmocka_unit_test(test_paired_row),
        cmocka_unit_test(test_unpaired_and_no_reference),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
