/* test_quantity_added.c — a quantity added in one place reaches every
 * table.  This program is linked with the table of per-packing quantities
 * (src/analysis/quantities.c) built with one row more,
 * tests/unit/quantities_extra.inc (pipeline/tests.mk): "test_q", the mean
 * normal force over all contacts, marked for every table.  Nothing else
 * knows of it, yet it is found, with its value, in the stats row (TSV and
 * /scalars), POINT.tsv (mean, s.e., bootstrap interval), zero.tsv (its
 * p -> 0 fit), the protocol study's main and zero tables and the trend
 * table, each after the shipped table's columns. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>
#include <sys/stat.h>

#include <hdf5.h>

#define TEST_TMPDIR_NAME "test_quantity_added"
#include "test_tmpdir.h"

#include "aggregate.h"
#include "contact_stats.h"
#include "extrapolate.h"
#include "h5util.h"
#include "packing.h"
#include "point_stats.h"
#include "protocol_table.h"
#include "protocol_trend.h"
#include "quantities.h"
#include "tsv.h"

/* The table has the row, in every table, after the shipped columns. */
static void test_counted_everywhere(void **state)
{
    (void)state;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    assert_non_null(jam_quantity_find("test_q"));
    assert_int_equal(jam_contact_stats_ncols(), JAM_CS_NCOLS + 1);
    assert_string_equal(jam_contact_stats_col_name(JAM_CS_NCOLS), "test_q");
    assert_int_equal(jam_quantities(JAM_QT_POINT, q), JAM_PS_NX + 1);
    assert_string_equal(q[JAM_PS_NX]->name, "test_q");
    assert_int_equal(jam_quantities(JAM_QT_ZERO, q), JAM_EXTRAPOLATE_NX + 1);
    assert_string_equal(jam_extrapolate_x_name(JAM_EXTRAPOLATE_NX), "test_q");
    assert_int_equal(jam_protocol_table_nq(), JAM_PROTOCOL_TABLE_NQ + 1);
    assert_string_equal(jam_protocol_table_qname(JAM_PROTOCOL_TABLE_NQ), "test_q");
    assert_int_equal(jam_quantities(JAM_QT_TREND, q), JAM_PROTOCOL_TREND_NQ + 1);
}

/* ---- packings: a k x k square lattice, forces scaled by the pressure ---- */

#define K 6
static void lattice(jam_packing *pk, double p, int r)
{
    int n = K * K;
    assert_int_equal(jam_packing_alloc(pk, n, 2 * n), JAM_OK);
    pk->box = K * 0.999;
    pk->mu = 0.3;
    pk->p_target = p;
    pk->pressure = p;
    pk->converged = 1;
    for (int i = 0; i < n; i++) pk->r[i] = 0.5;
    int c = 0;
    for (int i = 0; i < K; i++)
        for (int j = 0; j < K; j++) {
            int a = i * K + j, b[2] = {i * K + (j + 1) % K, ((i + 1) % K) * K + j};
            for (int e = 0; e < 2; e++, c++) {
                pk->ci[c] = a < b[e] ? a : b[e];
                pk->cj[c] = a < b[e] ? b[e] : a;
                pk->fn[c] = p * (1 + 0.25 * cos(0.9 * c + r)) * (1 + 300 * cbrt(p));
                pk->ft[c] = (c % 3 ? 0.4 : -1.0) * pk->mu * pk->fn[c];
                pk->overlap[c] = 1e-3;
            }
        }
}

#define NP 3
#define NR 3
static const double P[NP] = {1e-5, 1e-4, 1e-3};
static double fn_all[NP][NR];   /* the quantity's value in each packing */

static void path_of(char *buf, size_t n, const char *name) { snprintf(buf, n, "%s/%s", dir, name); }

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    static char text[1 << 16];
    size_t len = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[len] = '\0';
    return strdup(text);
}

/* Append the data row of table FROM (its last line) to file TO, or all of
 * FROM where TO is new: a scene table as jam_tsvcat makes it. */
static void concat(const char *to, const char *from, int first)
{
    char *text = slurp(from);
    FILE *f = fopen(to, first ? "w" : "a");
    assert_non_null(f);
    if (first) {
        fputs(text, f);
    } else {
        text[strlen(text) - 1] = '\0';
        fprintf(f, "%s\n", strrchr(text, '\n') + 1);
    }
    fclose(f);
    free(text);
}

static double cell(const char *path, int row, const char *col)
{
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_OK);
    int c = jam_tsv_table_col(&t, col);
    if (c < 0) fail_msg("%s: no column %s", path, col);
    double v = jam_tsv_table_get(&t, row, c);
    jam_tsv_table_free(&t);
    return v;
}

/* Its stats column, /scalars dataset, POINT.tsv and zero.tsv columns. */
static void test_stats_points_zero(void **state)
{
    (void)state;
    char stats[NP][NR][512], pts[512], reals[512], zero[512];
    path_of(pts, sizeof pts, "points.tsv");
    path_of(reals, sizeof reals, "realizations.tsv");
    path_of(zero, sizeof zero, "zero.tsv");
    for (int j = 0; j < NP; j++) {
        char *in[NR];
        for (int r = 0; r < NR; r++) {
            jam_packing pk;
            lattice(&pk, P[j], r);
            jam_contact_stats st;
            jam_contact_stats_params par = jam_contact_stats_defaults();
            assert_int_equal(jam_contact_stats_analyse(&pk, &par, r, "lattice", &st), JAM_OK);
            fn_all[j][r] = st.mean_fn_all;
            char name[64], tsv[512];
            snprintf(name, sizeof name, "p%d_r%d.stats.h5", j, r);
            path_of(stats[j][r], sizeof stats[j][r], name);
            snprintf(name, sizeof name, "p%d_r%d.stats.tsv", j, r);
            path_of(tsv, sizeof tsv, name);
            assert_int_equal(jam_contact_stats_write(stats[j][r], &st, "lattice"), JAM_OK);
            assert_int_equal(jam_contact_stats_write_tsv(tsv, "lattice", "test", &st), JAM_OK);
            /* the stats row: its last column */
            jam_tsv_table t;
            assert_int_equal(jam_tsv_table_read(tsv, &t), JAM_OK);
            assert_int_equal(jam_tsv_table_col(&t, "test_q"), JAM_CS_NCOLS);
            assert_close(jam_tsv_table_get(&t, 0, JAM_CS_NCOLS), st.mean_fn_all, 1e-9 * st.mean_fn_all);
            jam_tsv_table_free(&t);
            concat(reals, tsv, j == 0 && r == 0);
            /* /scalars/test_q */
            hid_t f = jam_h5_open_read(stats[j][r]);
            assert_true(f >= 0);
            double v = NAN;
            assert_int_equal(jam_h5_read_dbl(f, "scalars/test_q", &v, 1, 1), JAM_OK);
            H5Fclose(f);
            assert_true(v == st.mean_fn_all);
            jam_contact_stats_free(&st);
            jam_packing_free(&pk);
            in[r] = stats[j][r];
        }
        /* POINT.tsv: mean, s.e., interval, after the shipped columns */
        char point[512], name[64];
        snprintf(name, sizeof name, "point%d.tsv", j);
        path_of(point, sizeof point, name);
        jam_point_stats_params par = jam_point_stats_defaults();
        jam_point_stats pt;
        assert_int_equal(jam_aggregate_run(point, NULL, NULL, NR, in, &par, &pt), JAM_OK);
        jam_point_stats_free(&pt);
        jam_tsv_table t;
        assert_int_equal(jam_tsv_table_read(point, &t), JAM_OK);
        assert_int_equal(t.ncols, JAM_AGGREGATE_NPOINT + 4);
        assert_int_equal(jam_tsv_table_col(&t, "test_q"), JAM_AGGREGATE_NPOINT);
        assert_int_equal(jam_tsv_table_col(&t, "test_q_hi"), JAM_AGGREGATE_NPOINT + 3);
        double mean = (fn_all[j][0] + fn_all[j][1] + fn_all[j][2]) / 3;
        assert_close(jam_tsv_table_get(&t, 0, JAM_AGGREGATE_NPOINT), mean, 1e-9 * mean);
        assert_true(jam_tsv_table_get(&t, 0, JAM_AGGREGATE_NPOINT + 1) > 0);
        jam_tsv_table_free(&t);
        concat(pts, point, j == 0);
    }
    /* zero.tsv: the fit of test_q, after the shipped columns */
    jam_extrapolate_params par = jam_extrapolate_defaults();
    par.all_pressures = 1;
    assert_int_equal(jam_extrapolate_write(pts, reals, &par, zero), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(zero, &t), JAM_OK);
    assert_int_equal(t.ncols, JAM_EXTRAPOLATE_NCOL + JAM_EX_NPERX);
    assert_int_equal(jam_tsv_table_col(&t, "test_q0"), JAM_EXTRAPOLATE_NCOL);
    assert_int_equal(jam_tsv_table_col(&t, "test_q_beta_free_se"), t.ncols - 1);
    assert_true(isfinite(jam_tsv_table_get(&t, 0, JAM_EXTRAPOLATE_NCOL)));
    assert_close(cell(zero, 0, "test_q_beta"), 1.0 / 3, 1e-10);   /* as printed */
    assert_true(cell(zero, 0, "test_q_fit") != 0);   /* fitted: data */
    jam_tsv_table_free(&t);
}

/* ---- the protocol study: two scenes of one point ------------------------ */

/* the realization columns the protocol quantities read: the shipped
 * table's (JAM_PROTOCOL_TABLE_NV: z n_m phi_pR, the rules' n_m), then test_q */
enum { NV = JAM_PROTOCOL_TABLE_NV + 1 };
static double ref_v[2][NV] = {{4.0, 0.5, 0.84, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 2.0},
                              {4.1, 0.6, 0.85, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 3.0}};
static double var_v[2][NV] = {{4.0, 0.5, 0.84, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 2.5},
                              {4.1, 0.6, 0.85, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 3.75}};

static void scene(jam_protocol_table_scene *s, jam_study_point *pt, jam_study_realization *re,
                  double (*v)[NV], const char *sub, double omega0)
{
    for (int r = 0; r < 2; r++)
        re[r] = (jam_study_realization){.r = r, .converged = 1, .v = v[r]};
    *pt = (jam_study_point){.key = "0.1|0.0001", .mu = 0.1, .p_target = 1e-4, .n = 2, .real = re};
    char *d = malloc(512);
    assert_non_null(d);
    snprintf(d, 512, "%s/%s", dir, sub);
    assert_int_equal(mkdir(d, 0755), 0);
    *s = (jam_protocol_table_scene){.dir = d, .st = {.npoints = 1, .point = pt}, .n = 500,
                                    .omega0 = omega0, .damp_initial = 0.1, .damp_final = 0.3};
}

static void test_protocol_tables(void **state)
{
    (void)state;
    jam_protocol_table_scene sc[2];
    jam_study_point pt[2];
    jam_study_realization re[2][2];
    scene(&sc[0], &pt[0], re[0], ref_v, "ref", 0.06);
    scene(&sc[1], &pt[1], re[1], var_v, "var", 0.6);   /* a decade up */
    char main_t[512], trend[512], zero_t[512];
    path_of(main_t, sizeof main_t, "protocol.tsv");
    path_of(trend, sizeof trend, "trend.tsv");
    path_of(zero_t, sizeof zero_t, "protocol_zero.tsv");
    assert_int_equal(jam_protocol_table_write(main_t, sc, 2, 0, 0.01), JAM_OK);
    /* rows: the reference, then the variant (ascending omega0) */
    assert_close(cell(main_t, 0, "test_q"), 2.5, 1e-12);
    assert_close(cell(main_t, 1, "test_q"), 3.125, 1e-12);
    assert_close(cell(main_t, 1, "dtest_q"), 0.625, 1e-12);   /* (0.5 + 0.75) / 2 */
    assert_true(cell(main_t, 1, "dtest_q_se") > 0);
    /* the trend: one variant a decade up, so the slope is its difference */
    assert_int_equal(jam_protocol_trend_write(main_t, "omega0", trend), JAM_OK);
    assert_close(cell(trend, 0, "test_q_slope"), 0.625, 1e-12);
    /* the zero table: test_q0 of each scene's zero.tsv, differences */
    char zero[512], copy[600];
    path_of(zero, sizeof zero, "zero.tsv");
    for (int i = 0; i < 2; i++) {
        snprintf(copy, sizeof copy, "%s/zero.tsv", sc[i].dir);
        concat(copy, zero, 1);
    }
    assert_int_equal(jam_protocol_table_write_zero(zero_t, sc, 2), JAM_OK);
    assert_close(cell(zero_t, 0, "test_q0"), cell(zero, 0, "test_q0"), 0);
    assert_close(cell(zero_t, 0, "dtest_q0"), 0, 0);
    for (int i = 0; i < 2; i++) {
        snprintf(copy, sizeof copy, "%s/zero.tsv", sc[i].dir);
        unlink(copy);
        rmdir(sc[i].dir);
        free((char *)sc[i].dir);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_counted_everywhere),
        cmocka_unit_test(test_stats_points_zero),
        cmocka_unit_test(test_protocol_tables),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
