/* test_aggregate.c — the tables of one point (src/analysis/aggregate.h) from
 * statistics built by hand: the point row (every summary in its column,
 * names and provenance: sorted inputs, dropped ones, analysis parameters,
 * bootstrap), C(m) and P(m) from a pooled histogram with a known answer,
 * the scatter rows, and a run that fails leaving no output. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include <gsl/gsl_histogram.h>

#define TEST_TMPDIR_NAME "test_aggregate"
#include "test_tmpdir.h"

#include "aggregate.h"
#include "contact_stats.h"

static char *in[2] = {(char *)"/data/p/r00.stats.h5", (char *)"/data/p/r01.stats.h5"};

static jam_point_stats point(void)
{
    jam_point_stats pt;
    memset(&pt, 0, sizeof pt);
    pt.mu = 0.1;
    pt.p_target = 2e-5;
    pt.weak_cut = 0.5;
    pt.nm_eps = 1e-6;
    pt.z_min = 2;
    pt.n_inputs = 2;
    pt.n_real = 1;
    pt.n_dropped = 1;
    static char *dropped[1] = {(char *)"/data/p/r01.stats.h5"};
    pt.dropped = dropped;
    pt.mobilisation_defined = 1;
    pt.nx = JAM_PS_NX;
    for (int j = 0; j < JAM_PS_NX; j++) {
        pt.x[j].mean = 10 + j;
        pt.x[j].se = 0.1 * (j + 1);
        pt.x[j].lo = 9 + j;
        pt.x[j].hi = 11 + j;
    }
    return pt;
}

/* Write with FN into PATH and read the table back. */
static void written(const char *name, int kind, const jam_point_stats *pt, jam_tsv_table *t)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    jam_tsv_writer w;
    assert_int_equal(jam_tsv_open(&w, path), JAM_OK);
    jam_point_stats_params par = jam_point_stats_defaults();
    if (kind == 0) jam_aggregate_write_point(&w, 2, in, pt, &par);
    if (kind == 1) jam_aggregate_write_cm(&w, 2, in, pt);
    if (kind == 2) jam_aggregate_write_scatter(&w, 2, in, pt);
    assert_int_equal(jam_tsv_commit(&w), JAM_OK);
    assert_int_equal(jam_tsv_table_read(path, t), JAM_OK);
    unlink(path);
}

static int has_comment(const jam_tsv_table *t, const char *text)
{
    for (int k = 0; k < t->ncomments; k++)
        if (strstr(t->comment[k], text)) return 1;
    return 0;
}

static void test_point_row(void **state)
{
    (void)state;
    jam_point_stats pt = point();
    jam_tsv_table t;
    written("point.tsv", 0, &pt, &t);
    assert_int_equal(t.ncols, JAM_AGGREGATE_NPOINT);
    assert_int_equal(t.nrows, 1);
    assert_string_equal(t.name[0], "mu");
    assert_string_equal(t.name[3], "n_dropped");
    assert_close(jam_tsv_table_get(&t, 0, 0), 0.1, 0);
    assert_close(jam_tsv_table_get(&t, 0, 1), 2e-5, 0);
    assert_close(jam_tsv_table_get(&t, 0, 2), 1, 0);
    assert_close(jam_tsv_table_get(&t, 0, 3), 1, 0);
    const jam_quantity *q[JAM_QUANTITY_MAX];
    assert_int_equal(jam_quantities(JAM_QT_POINT, q), JAM_PS_NX);
    for (int j = 0; j < JAM_PS_NX; j++) {
        char name[64];
        snprintf(name, sizeof name, "%s_hi", q[j]->name);
        int c = jam_tsv_table_col(&t, name);
        assert_int_equal(c, 7 + 4 * j);
        assert_close(jam_tsv_table_get(&t, 0, c - 3), 10 + j, 0);
        assert_close(jam_tsv_table_get(&t, 0, c - 2), 0.1 * (j + 1), 1e-12);
        assert_close(jam_tsv_table_get(&t, 0, c - 1), 9 + j, 0);
        assert_close(jam_tsv_table_get(&t, 0, c), 11 + j, 0);
    }
    assert_true(has_comment(&t, "tool: jam_aggregate"));
    assert_true(has_comment(&t, "dropped: ") && has_comment(&t, "r01.stats.h5 (not converged)"));
    assert_true(has_comment(&t, "analysis: weak_cut 0.5, z_min 2, nm_eps 1e-06"));
    assert_true(has_comment(&t, "bootstrap: 2000 replicates"));
    jam_tsv_table_free(&t);
}

/* 4 contacts: m = 0.25, 0.25, 0.75 and one fully mobilised, on 2 regular
 * bins [0, 0.5), [0.5, 1 - eps) and [1 - eps, 1]: C = 1/2, 3/4, 1 and
 * P = (2/4) / 0.5, (1/4) / (0.5 - eps), (1/4) / eps. */
static void test_cm(void **state)
{
    (void)state;
    jam_point_stats pt = point();
    assert_int_equal(jam_contact_stats_mhist_alloc(2, pt.nm_eps, &pt.mhist), JAM_OK);
    const double m[4] = {0.25, 0.25, 0.75, 1.0};
    for (int k = 0; k < 4; k++) gsl_histogram_increment(pt.mhist, m[k]);
    pt.n_pooled = 4;
    pt.n_m_pooled = 1;
    jam_tsv_table t;
    written("cm.tsv", 1, &pt, &t);
    assert_int_equal(t.nrows, 3);
    const double want_c[3] = {0.5, 0.75, 1};
    const double want_p[3] = {1, 0.25 / (0.5 - 1e-6), 0.25 / 1e-6};
    for (int r = 0; r < 3; r++) {
        assert_close(jam_tsv_table_get(&t, r, 1), want_c[r], 1e-12);
        assert_close(jam_tsv_table_get(&t, r, 2), want_p[r], 1e-9 * want_p[r]);
    }
    assert_close(jam_tsv_table_get(&t, 1, 0), 1 - 1e-6, 1e-15);
    assert_close(jam_tsv_table_get(&t, 2, 0), 1, 0);
    assert_true(has_comment(&t, "pooled: 4 network contacts of 1 used realizations, 1 with"));
    assert_true(has_comment(&t, "grid: 2 regular bins"));
    jam_tsv_table_free(&t);
    gsl_histogram_free(pt.mhist);
}

static void test_scatter(void **state)
{
    (void)state;
    jam_point_stats pt = point();
    double fn[3] = {0.5, 1.0, 1.5}, ft[3] = {-0.5, 0.25, 1.5};
    pt.sc_fn = fn;
    pt.sc_ft = ft;
    pt.n_scatter = 3;
    pt.scatter_total = 6;
    jam_tsv_table t;
    written("sc.tsv", 2, &pt, &t);
    assert_int_equal(t.nrows, 3);
    assert_string_equal(t.name[1], "ft_mu");
    for (int r = 0; r < 3; r++) {
        assert_close(jam_tsv_table_get(&t, r, 0), fn[r], 0);
        assert_close(jam_tsv_table_get(&t, r, 1), ft[r], 0);
    }
    assert_true(has_comment(&t, "samples: 3 of 6 network contacts (evenly strided)"));
    jam_tsv_table_free(&t);
}

/* Inputs that are not stats files: the error, and no output at all. */
static void test_run_refused(void **state)
{
    (void)state;
    char bad[512], out[512], cm[512];
    snprintf(bad, sizeof bad, "%s/r00.stats.h5", dir);
    FILE *f = fopen(bad, "w");
    fputs("not hdf5\n", f);
    fclose(f);
    snprintf(out, sizeof out, "%s/point.tsv", dir);
    snprintf(cm, sizeof cm, "%s/cm.tsv", dir);
    char *inputs[1] = {bad};
    jam_point_stats_params par = jam_point_stats_defaults();
    jam_point_stats pt;
    assert_int_equal(jam_aggregate_run(out, cm, NULL, 1, inputs, &par, &pt), JAM_ERR_INPUT);
    assert_int_equal(count_entries(), 1);
    unlink(bad);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_point_row),
        cmocka_unit_test(test_cm),
        cmocka_unit_test(test_scatter),
        cmocka_unit_test(test_run_refused),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
