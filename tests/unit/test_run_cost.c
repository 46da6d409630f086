/* test_run_cost.c — a run's cost against its plan (src/studies/run_cost.h): the
 * finished packings matched to the plan's points (same mu, p and N; others
 * not counted), their mean CPU, its standard error and the sums, computed
 * here by hand; the ratio to the prediction; the table read back; a point
 * without finished packings (NaN, 0 done). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_run_cost"
#include "test_tmpdir.h"

#include "run_cost.h"
#include "tsv.h"

/* A plan of two points, as jam_plan_make leaves it (costliest first). */
static jam_plan two_points(jam_plan_point *pts)
{
    pts[0] = (jam_plan_point){.mu = 0.001, .p = 5e-6, .steps = 4e6, .cpu = 80};
    pts[1] = (jam_plan_point){.mu = 10, .p = 2e-5, .steps = 1e6, .cpu = 20};
    return (jam_plan){.pts = pts, .npt = 2, .total = 3 * (80 + 20)};
}

static void test_matching_and_sums(void **state)
{
    (void)state;
    jam_plan_point pts[2];
    jam_plan pl = two_points(pts);
    jam_plan_run runs[] = {
        {0.001, 5e-6, 1000, 3e6, 60, 0}, {0.001, 5e-6, 1000, 5e6, 100, 0},
        {0.001, 5e-6, 500, 9e6, 999, 0},   /* another N: not this scene's */
        {0.1, 5e-6, 1000, 9e6, 999, 0},    /* a point the plan lacks */
        {10, 2e-5, 1000, 2e6, 30, 0}};
    jam_plan_runs actual = {runs, 5, 5};
    jam_run_cost rc;
    assert_int_equal(jam_run_cost_make(&pl, &actual, 1000, 3, &rc), JAM_OK);
    assert_int_equal(rc.npt, 2);
    assert_int_equal(rc.done, 3);
    assert_int_equal(rc.expected, 6);
    const jam_run_cost_point *a = &rc.pts[0], *b = &rc.pts[1];
    assert_int_equal(a->done, 2);
    assert_close(a->cpu, 80, 1e-12);
    /* sd of {60, 100} = 20 sqrt(2); se = sd / sqrt(2) = 20 */
    assert_close(a->cpu_se, 20, 1e-12);
    assert_close(a->steps, 4e6, 1e-6);
    assert_close(a->cpu_sum, 160, 1e-12);
    assert_int_equal(b->done, 1);
    assert_close(b->cpu, 30, 1e-12);
    assert_true(isnan(b->cpu_se));
    assert_close(rc.cpu_sum, 190, 1e-12);
    assert_close(rc.pred_sum, 2 * 80 + 1 * 20, 1e-12);
    assert_close(rc.pred_total, 300, 1e-12);

    char path[512];
    snprintf(path, sizeof path, "%s/cost.tsv", dir);
    assert_int_equal(jam_run_cost_write_tsv(&rc, "x.scene", path), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_OK);
    assert_int_equal(t.nrows, 2);
    int ratio = jam_tsv_table_col(&t, "ratio"), done = jam_tsv_table_col(&t, "done");
    assert_true(ratio >= 0 && done >= 0);
    assert_close(jam_tsv_table_get(&t, 0, ratio), 1.0, 1e-9);
    assert_close(jam_tsv_table_get(&t, 1, ratio), 1.5, 1e-9);
    assert_close(jam_tsv_table_get(&t, 0, done), 2, 0);
    jam_tsv_table_free(&t);
    unlink(path);

    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    jam_run_cost_print(f, &rc);
    fclose(f);
    assert_non_null(strstr(text, "actual: 3 of 6 packings finished"));
    assert_non_null(strstr(text, "actual / predicted = 1.056"));   /* 190 / 180 */
    assert_non_null(strstr(text, "at that ratio: 0.09 h"));        /* 300 x 190/180 s */
    free(text);
    jam_run_cost_free(&rc);
    assert_int_equal(count_entries(), 0);
}

static void test_nothing_done(void **state)
{
    (void)state;
    jam_plan_point pts[2];
    jam_plan pl = two_points(pts);
    jam_plan_runs none = {0};
    jam_run_cost rc;
    assert_int_equal(jam_run_cost_make(&pl, &none, 1000, 3, &rc), JAM_OK);
    assert_int_equal(rc.done, 0);
    assert_int_equal(rc.pts[0].done, 0);
    assert_true(isnan(rc.pts[0].cpu));
    assert_close(rc.cpu_sum, 0, 0);
    jam_run_cost_free(&rc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matching_and_sums),
        cmocka_unit_test(test_nothing_done),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
