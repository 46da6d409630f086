/* test_plan.c — the cost of a scene predicted from event logs
 * (src/studies/plan.h): which events count as runs, the steps model recovered
 * from runs exactly on it (with and without the N term), the median cost
 * per particle-step, measured points with their analytic mean and variance,
 * model points with the model's numbers, the totals, the order, the report
 * and the table, points beyond the logs' mu at its edge, and the
 * refusals (logs at one p among them). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_plan"
#include "test_tmpdir.h"

#include "plan.h"
#include "tsv.h"

/* The law of the synthetic logs: log10 steps = 5 - 0.5 log10 p + 0.2 m +
 * 0.1 m^2 (+ 0.3 log10 N), m = log10 max(mu, 1e-4). */
static double law(double mu, double p, double n, int with_n)
{
    double m = log10(fmax(mu, 1e-4));
    return pow(10, 5 - 0.5 * log10(p) + 0.2 * m + 0.1 * m * m +
                   (with_n ? 0.3 * log10(n) : 0));
}

static void add(jam_plan_runs *rs, double mu, double p, double n, double steps, double ns)
{
    if (rs->n == rs->cap) {
        rs->cap = rs->cap ? 2 * rs->cap : 64;
        rs->r = realloc(rs->r, (size_t)rs->cap * sizeof *rs->r);
        assert_non_null(rs->r);
    }
    jam_plan_run x = {mu, p, n, steps, steps * n * ns * 1e-9, ns};
    rs->r[rs->n++] = x;
}

static const double MU[] = {0, 0.001, 0.01, 0.1, 1, 10, 1000};
static const double P[] = {1e-3, 1e-4, 1e-5};

static void exact_runs(jam_plan_runs *rs, double n, int with_n, double ns)
{
    for (int a = 0; a < 7; a++)
        for (int b = 0; b < 3; b++) add(rs, MU[a], P[b], n, law(MU[a], P[b], n, with_n), ns);
}

static void test_read_log(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/events.jsonl", dir);
    FILE *f = fopen(path, "w");
    fputs("{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":0.1,\"p\":1e-4,\"n\":500,"
          "\"steps\":2000,\"cpu_s\":0.02}\n"
          /* the wrapper's finish: no steps */
          "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"exit\":0,\"cpu_s\":0}\n"
          "{\"event\":\"start\",\"tool\":\"jam_simulate\",\"mu\":0.1,\"p\":1e-4,\"n\":500,"
          "\"steps\":1,\"cpu_s\":1}\n"
          "{\"event\":\"finish\",\"tool\":\"jam_extract\",\"mu\":0.1,\"p\":1e-4,\"n\":500,"
          "\"steps\":1,\"cpu_s\":1}\n"
          "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":-1,\"p\":1e-4,\"n\":500,"
          "\"steps\":1,\"cpu_s\":1}\n"
          "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":0,\"p\":1e-5,\"n\":64,"
          "\"steps\":10,\"cpu_s\":3.2e-6}\n", f);
    fclose(f);
    jam_plan_runs rs = {0};
    assert_int_equal(jam_plan_read_log(path, &rs), JAM_OK);
    assert_int_equal(rs.n, 2);
    assert_close(rs.r[0].steps, 2000, 0);
    assert_close(rs.r[0].ns, 0.02 / (2000 * 500.0) * 1e9, 1e-9);
    assert_close(rs.r[1].ns, 5, 1e-9);
    /* a log that is not there yet: nothing added, no error */
    snprintf(path, sizeof path, "%s/none.jsonl", dir);
    assert_int_equal(jam_plan_read_log(path, &rs), JAM_OK);
    assert_int_equal(rs.n, 2);
    /* a folder cannot be read as a log */
    assert_int_equal(jam_plan_read_log(dir, &rs), JAM_ERR_IO);
    jam_plan_runs_free(&rs);
    snprintf(path, sizeof path, "%s/events.jsonl", dir);
    unlink(path);
}

static void test_model(void **state)
{
    (void)state;
    double x[JAM_PLAN_NFEAT_MAX];
    assert_int_equal(jam_plan_features(0, 1e-4, 500, 0, x), 4);
    assert_close(x[0], 1, 0);
    assert_close(x[1], -4, 1e-15);
    assert_close(x[2], -4, 1e-15);   /* mu = 0 costs like mu = 1e-4 */
    assert_close(x[3], 16, 1e-14);
    assert_int_equal(jam_plan_features(0.1, 1e-4, 500, 1, x), 5);
    assert_close(x[4], log10(500), 1e-15);

    jam_plan_runs rs = {0};
    jam_plan_model md;
    exact_runs(&rs, 500, 0, 20);
    assert_int_equal(jam_plan_fit_model(&rs, &md), JAM_OK);
    assert_int_equal(md.with_n, 0);
    assert_int_equal(md.nfeat, 4);
    assert_int_equal(md.nobs, 21);
    const double b[5] = {5, -0.5, 0.2, 0.1, 0.3};
    for (int k = 0; k < 4; k++) assert_close(md.b[k], b[k], 1e-9);
    assert_close(md.s, 0, 1e-9);
    /* a second N: the N term enters */
    jam_plan_runs_free(&rs);
    exact_runs(&rs, 500, 1, 20);
    exact_runs(&rs, 2000, 1, 40);
    assert_int_equal(jam_plan_fit_model(&rs, &md), JAM_OK);
    assert_int_equal(md.with_n, 1);
    for (int k = 0; k < 5; k++) assert_close(md.b[k], b[k], 1e-9);
    int same_n;
    assert_close(jam_plan_median_ns(&rs, 2000, &same_n), 40, 0);
    assert_true(same_n);
    assert_close(jam_plan_median_ns(&rs, 1000, &same_n), 30, 0);   /* of all: 20 and 40 */
    assert_false(same_n);
    /* no more runs than coefficients */
    rs.n = 4;
    assert_int_equal(jam_plan_fit_model(&rs, &md), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "needs more than 4"));
    jam_plan_runs_free(&rs);
}

/* The report of PL (scene path x.scene, -j 2) as text, to be freed. */
static char *report(const jam_plan *pl, const jam_scene *sc)
{
    char *text = NULL;
    size_t len;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    jam_plan_print(f, pl, "x.scene", sc, 2);
    fclose(f);
    return text;
}

static jam_scene scene(void)
{
    jam_scene sc;
    jam_scene_defaults(&sc);
    sc.n = 100;
    sc.realizations = 3;
    sc.n_mu = 2;
    sc.mu_list[0] = 0.1;
    sc.mu_list[1] = 1;
    sc.n_p = 2;
    sc.p_list[0] = 1e-4;
    sc.p_list[1] = 1e-5;
    return sc;
}

/* Points the logs hold twice: their mean, and its variance
 * R^2 var / seen + R var (the mean's error and the packings to come). */
static void test_measured_points(void **state)
{
    (void)state;
    jam_scene sc = scene();
    jam_plan_runs rs = {0};
    exact_runs(&rs, 700, 0, 10);   /* the model's runs, at another N */
    const double base[4] = {1000, 4000, 2000, 3000};
    for (int k = 0; k < 4; k++) {
        add(&rs, sc.mu_list[k / 2], sc.p_list[k % 2], 100, base[k], 10);
        add(&rs, sc.mu_list[k / 2], sc.p_list[k % 2], 100, 3 * base[k], 10);
    }
    jam_plan pl;
    assert_int_equal(jam_plan_make(&sc, &rs, &pl), JAM_OK);
    assert_int_equal(pl.npt, 4);
    assert_int_equal(pl.measured, 4);
    assert_true(pl.ns_same_n);
    const double per_step = 100 * 10 * 1e-9, R = 3;
    double total = 0, var = 0;
    for (int k = 0; k < 4; k++) {
        double mean = 2 * base[k], v = 2 * base[k] * base[k];   /* sd of {b, 3b} */
        total += R * mean * per_step;
        var += (R * R * v / 2 + R * v) * per_step * per_step;
    }
    assert_close(pl.total, total, 1e-12);
    assert_close(pl.sd, sqrt(var), 1e-12);
    /* most expensive first: mu 0.1 p 1e-5 (mean 8000), then 1e-5 at mu 1 */
    assert_close(pl.pts[0].steps, 8000, 1e-9);
    assert_close(pl.pts[0].mu, 0.1, 0);
    assert_close(pl.pts[0].p, 1e-5, 0);
    assert_int_equal(pl.pts[0].seen, 2);
    assert_close(pl.pts[1].steps, 6000, 1e-9);
    assert_close(pl.pts[3].steps, 2000, 1e-9);
    assert_close(pl.longest, (8000 + 2 * sqrt(2) * 4000) * per_step, 1e-12);

    char *text = report(&pl, &sc);
    assert_non_null(strstr(text, "plan for x.scene: N = 100, 2 mu x 2 p x 3 realizations = "
                                 "12 packings\n"));
    assert_non_null(strstr(text, "4 of 4 points measured, 0 from the model\n"));
    assert_non_null(strstr(text, "ns per particle-step: 10.0 (median of the logs at this N)"));
    free(text);

    char path[512];
    snprintf(path, sizeof path, "%s/plan.tsv", dir);
    assert_int_equal(jam_plan_write_tsv(&pl, "x.scene", path), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_OK);
    assert_int_equal(t.nrows, 4);
    assert_int_equal(t.ncols, 6);
    assert_close(jam_tsv_table_get(&t, 0, 3), 8000, 1e-6);
    assert_close(jam_tsv_table_get(&t, 0, 5), R * 8000 * per_step, 1e-12);
    jam_tsv_table_free(&t);
    unlink(path);
    jam_plan_free(&pl);
    jam_plan_runs_free(&rs);
}

/* Points the logs do not hold, runs exactly on the law: the law's steps,
 * no scatter, so no uncertainty. */
static void test_model_points(void **state)
{
    (void)state;
    jam_scene sc = scene();
    jam_plan_runs rs = {0};
    exact_runs(&rs, 700, 0, 10);
    jam_plan pl;
    assert_int_equal(jam_plan_make(&sc, &rs, &pl), JAM_OK);
    assert_int_equal(pl.measured, 0);
    assert_false(pl.ns_same_n);
    const double per_step = 100 * 10 * 1e-9;
    double total = 0;
    for (int k = 0; k < 4; k++) total += 3 * law(sc.mu_list[k / 2], sc.p_list[k % 2], 0, 0);
    assert_close(pl.total, total * per_step, 1e-9 * total * per_step);
    assert_close(pl.sd, 0, 1e-6 * pl.total);
    /* the costliest: m = 0 beats m = -1 (0.2 m + 0.1 m^2 = -0.1) */
    assert_close(pl.pts[0].mu, 1, 0);
    assert_close(pl.pts[0].steps, law(1, 1e-5, 0, 0), 1e-6 * law(1, 1e-5, 0, 0));
    jam_plan_free(&pl);
    /* no run at all */
    rs.n = 0;
    assert_int_equal(jam_plan_make(&sc, &rs, &pl), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "no finished jam_simulate packing"));
    jam_plan_free(&pl);
    jam_plan_runs_free(&rs);
}

/* A point beyond the logs' mu is predicted at the nearest mu they hold:
 * logs at mu = 0.01, 0.1, 1 and p = 1e-3, 1e-4 (the law exactly); the
 * scene's (1000, p) costs like (1, p), where the quadratic in m, extended,
 * would give 10^(0.2 x 3 + 0.1 x 9) = 10^1.5 times that; p = 1e-5, beyond
 * the logs' p, is extrapolated by the power law (the law's own steps); the
 * report and the table say how many points moved. */
static void test_beyond_range(void **state)
{
    (void)state;
    jam_scene sc = scene();
    sc.mu_list[1] = 1000;
    jam_plan_runs rs = {0};
    const double mu[] = {0.01, 0.1, 1}, p[] = {1e-3, 1e-4};
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 2; b++) add(&rs, mu[a], p[b], 100, law(mu[a], p[b], 0, 0), 10);
    jam_plan pl;
    assert_int_equal(jam_plan_make(&sc, &rs, &pl), JAM_OK);
    assert_int_equal(pl.measured, 0);
    assert_int_equal(pl.beyond, 2);   /* (1000, 1e-4), (1000, 1e-5) */
    for (int k = 0; k < pl.npt; k++) {
        const jam_plan_point *q = &pl.pts[k];
        double edge = law(q->mu > 1 ? 1 : q->mu, q->p, 0, 0);
        assert_close(q->steps, edge, 1e-6 * edge);
        assert_int_equal(q->beyond, q->mu > 1);
    }
    char *text = report(&pl, &sc);
    assert_non_null(strstr(text, "note: 2 of the model's points lie beyond the logs' range of mu: "
                                 "each is predicted at the nearest mu of that range\n"));
    free(text);
    char path[512];
    snprintf(path, sizeof path, "%s/beyond.tsv", dir);
    assert_int_equal(jam_plan_write_tsv(&pl, "s.scene", path), JAM_OK);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_OK);
    int have = 0;
    for (int i = 0; i < t.ncomments; i++)
        have += !strcmp(t.comment[i], "beyond_logs: 2 model points predicted at the nearest mu of "
                                      "the logs' range");
    assert_int_equal(have, 1);
    jam_tsv_table_free(&t);
    unlink(path);
    jam_plan_free(&pl);
    /* inside the range of mu (p beyond it): none moved, no note */
    sc.mu_list[1] = 1;
    assert_int_equal(jam_plan_make(&sc, &rs, &pl), JAM_OK);
    assert_int_equal(pl.beyond, 0);
    jam_plan_free(&pl);
    jam_plan_runs_free(&rs);
}

/* Logs at one p leave the p-dependence unmeasured: refused, naming it.  Logs
 * at two mu: the plan says the quadratic in m is not determined. */
static void test_too_few_values(void **state)
{
    (void)state;
    jam_scene sc = scene();
    jam_plan_runs rs = {0};
    for (int a = 0; a < 7; a++) add(&rs, MU[a], 2e-5, 100, law(MU[a], 2e-5, 0, 0), 10);
    jam_plan pl;
    assert_int_equal(jam_plan_make(&sc, &rs, &pl), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "the 7 finished packings in the logs are all at "
                                             "one p (2e-05)"));
    jam_plan_free(&pl);
    rs.n = 0;
    for (int b = 0; b < 3; b++)
        for (int a = 0; a < 2; a++) add(&rs, 0.1 * (a + 1), P[b], 100, law(0.1, P[b], 0, 0), 10);
    assert_int_equal(jam_plan_make(&sc, &rs, &pl), JAM_OK);
    assert_int_equal(pl.md.n_mu, 2);
    char *text = report(&pl, &sc);
    assert_non_null(strstr(text, "note: the logs hold 2 mu only: the quadratic in m is not "
                                 "determined between them"));
    free(text);
    jam_plan_free(&pl);
    jam_plan_runs_free(&rs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_read_log),
        cmocka_unit_test(test_model),
        cmocka_unit_test(test_measured_points),
        cmocka_unit_test(test_model_points),
        cmocka_unit_test(test_beyond_range),
        cmocka_unit_test(test_too_few_values),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
