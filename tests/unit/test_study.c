/* test_study.c — study.c: the mean and standard error against hand values,
 * the point order (mu, then p, numerically: 1e3 after 10), and one scene
 * read from a fixture folder: realizations matched with the last
 * jam_simulate finish event of each packing (an earlier run and
 * run_step.sh's own line ignored, JSON written 0.10000000000000001 matched
 * with the table's 0.1), a packing without an event, stamp values (a word
 * as NaN), the versions line; a ledger's events read before the folder's;
 * and the errors: a missing column, a missing
 * event log, a realization listed twice, no stamps. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "status.h"
#include "study.h"

static char root[512];

static void put(const char *rel, const char *text)
{
    char p[1024];
    snprintf(p, sizeof p, "%s/%s", root, rel);
    for (char *s = strchr(p + strlen(root) + 1, '/'); s; s = strchr(s + 1, '/')) {
        *s = '\0';
        mkdir(p, 0755);
        *s = '/';
    }
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static const char *const table =
    "# tool: jam_tsvcat\n# input_code_version: src-1111\n# code_version: src-2222\n"
    "mu\tp_target\trealization\tconverged\tz\tn_m\n"
    "0.1\t2e-05\t0\t1\t3.8\t0.5\n"
    "1000\t2e-05\t0\t1\t4.0\t0\n"
    "10\t2e-05\t0\t1\t3.9\t0.1\n"
    "0.1\t2e-05\t1\t0\tnan\tnan\n"
    "0.1\t2e-05\t2\t1\t3.9\t0.4\n";
static const char *const events =
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":0.10000000000000001,\"p\":2.0000000000000002e-05,"
    "\"realization\":0,\"steps\":99,\"wall_s\":9,\"cpu_s\":9}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":0.10000000000000001,\"p\":2.0000000000000002e-05,"
    "\"realization\":0,\"steps\":1000,\"wall_s\":4,\"cpu_s\":2.5}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"target\":\"x/r00.h5\",\"exit\":0,\"wall_s\":99,\"cpu_s\":0}\n"
    "{\"event\":\"start\",\"tool\":\"jam_simulate\",\"mu\":0.1,\"p\":2e-05,\"realization\":2,\"steps\":5}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_extract\",\"mu\":0.1,\"p\":2e-05,\"realization\":2,\"steps\":5}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"cpu_s\":3.5,\"mu\":0.1,\"p\":2e-05,"
    "\"realization\":1,\"steps\":2000}\n";

static void fixture(void)
{
    put("s/realizations.tsv", table);
    put("s/events.jsonl", events);
    put("s/points/mu_0.1/p_2e-5/stamp.txt",
        "n = 500\nnormal_law = hertz\ndamp_initial = 0.01\nmu = 0.10000000000000001\n"
        "p_target = 2.0000000000000002e-05\n");
    put("s/points/mu_10/p_2e-5/stamp.txt", "damp_initial = 0.5\nmu = 10\np_target = 2e-05\n");
}

static int rm_entry(const char *p, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb, (void)flag, (void)ftw;
    return remove(p);
}

static int setup(void **state)
{
    (void)state;
    const char *tmp = getenv("TMPDIR");
    snprintf(root, sizeof root, "%s/test_study.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(root)) return -1;
    fixture();
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    return nftw(root, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

static const char *const cols[] = {"z", "n_m"};

static void test_mean_se(void **state)
{
    (void)state;
    double v[] = {3.8, 3.9, 4.0}, m, se;
    jam_study_mean_se(v, 3, &m, &se);
    assert_true(fabs(m - 3.9) < 1e-14);
    assert_true(fabs(se - 0.1 / sqrt(3.0)) < 1e-14);   /* sd 0.1 of three */
    jam_study_mean_se(v, 1, &m, &se);
    assert_true(m == 3.8 && isnan(se));
    jam_study_mean_se(v, 0, &m, &se);
    assert_true(isnan(m) && isnan(se));
}

static void test_key_order(void **state)
{
    (void)state;
    assert_true(jam_study_key_cmp("10|2e-05", "1000|2e-05") < 0);   /* not as text */
    assert_true(jam_study_key_cmp("0.1|1e-05", "0.1|2e-05") < 0);
    assert_true(jam_study_key_cmp("0.1|2e-05", "0.001|2e-05") > 0);
    assert_int_equal(jam_study_key_cmp("1|2e-05", "1|2e-05"), 0);
}

static void test_read(void **state)
{
    (void)state;
    jam_study_scene s;
    assert_int_equal(jam_study_scene_read(root, "s", 2, cols, &s), JAM_OK);
    assert_string_equal(s.versions, " input_code_version: src-1111 code_version: src-2222");
    assert_int_equal(s.npoints, 3);
    assert_string_equal(s.point[0].key, "0.1|2e-05");
    assert_string_equal(s.point[1].key, "10|2e-05");
    assert_string_equal(s.point[2].key, "1000|2e-05");
    const jam_study_point *pt = jam_study_point_find(&s, "0.1|2e-05");
    assert_non_null(pt);
    assert_int_equal(pt->n, 3);
    assert_int_equal(pt->real[1].r, 1);            /* table order kept */
    assert_false(pt->real[1].converged);
    const jam_study_realization *r0 = jam_study_realization_find(pt, 0);
    assert_true(r0->has_cost && r0->steps == 1000 && r0->cpu_s == 2.5 && r0->wall_s == 4);
    assert_true(r0->v[0] == 3.8 && r0->v[1] == 0.5);
    const jam_study_realization *r1 = jam_study_realization_find(pt, 1);
    assert_true(r1->has_cost && r1->cpu_s == 3.5 && r1->wall_s == 0);   /* no wall_s: 0 */
    assert_false(jam_study_realization_find(pt, 2)->has_cost);         /* a start, not a finish */
    assert_null(jam_study_realization_find(pt, 7));
    assert_true(jam_study_param(pt, "damp_initial") == 0.01);
    assert_true(jam_study_param(pt, "n") == 500);
    assert_true(isnan(jam_study_param(pt, "normal_law")));
    assert_true(isnan(jam_study_param(pt, "tol_force")));
    assert_true(jam_study_param(&s.point[1], "damp_initial") == 0.5);
    assert_true(isnan(jam_study_param(&s.point[2], "damp_initial")));   /* no stamp */
    assert_null(jam_study_point_find(&s, "0.2|2e-05"));
    jam_study_scene_free(&s);
}

/* A scene with a results ledger: a packing restored from it has its cost
 * from ledger_events.jsonl; one run here too has this folder's (read last,
 * it wins). */
static void test_ledger_events(void **state)
{
    (void)state;
    put("l/realizations.tsv", table);
    put("l/points/mu_0.1/p_2e-5/stamp.txt", "mu = 0.1\np_target = 2e-05\n");
    put("l/events.jsonl",
        "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":0.1,\"p\":2e-05,"
        "\"realization\":2,\"steps\":300,\"cpu_s\":30}\n");
    put("l/ledger_events.jsonl",
        "{\"time\":\"ledger\",\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":0.10000000000000001,"
        "\"p\":2.0000000000000002e-05,\"realization\":0,\"steps\":100,\"cpu_s\":10}\n"
        "{\"time\":\"ledger\",\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":0.1,"
        "\"p\":2e-05,\"realization\":2,\"steps\":200,\"cpu_s\":20}\n");
    jam_study_scene s;
    assert_int_equal(jam_study_scene_read(root, "l", 2, cols, &s), JAM_OK);
    const jam_study_point *pt = jam_study_point_find(&s, "0.1|2e-05");
    const jam_study_realization *r0 = jam_study_realization_find(pt, 0);
    const jam_study_realization *r1 = jam_study_realization_find(pt, 1);
    const jam_study_realization *r2 = jam_study_realization_find(pt, 2);
    assert_true(r0->has_cost && r0->cpu_s == 10 && r0->steps == 100);   /* the ledger's */
    assert_false(r1->has_cost);                                         /* in neither */
    assert_true(r2->has_cost && r2->cpu_s == 30 && r2->steps == 300);   /* this folder's wins */
    jam_study_scene_free(&s);
    /* without a ledger file the folder's events alone, as before */
    put("l2/realizations.tsv", table);
    put("l2/points/mu_0.1/p_2e-5/stamp.txt", "mu = 0.1\np_target = 2e-05\n");
    put("l2/events.jsonl", "");
    assert_int_equal(jam_study_scene_read(root, "l2", 2, cols, &s), JAM_OK);
    assert_false(jam_study_realization_find(jam_study_point_find(&s, "0.1|2e-05"), 0)->has_cost);
    jam_study_scene_free(&s);
}

/* "?NAME": an optional column, NaN where the table has none; one it has is
 * read as a required one. */
static void test_optional_column(void **state)
{
    (void)state;
    jam_study_scene s;
    const char *const opt[] = {"z", "?n_m_jump", "?n_m"};
    assert_int_equal(jam_study_scene_read(root, "s", 3, opt, &s), JAM_OK);
    const jam_study_realization *r0 = jam_study_realization_find(jam_study_point_find(&s, "0.1|2e-05"), 0);
    assert_true(r0->v[0] == 3.8 && isnan(r0->v[1]) && r0->v[2] == 0.5);
    jam_study_scene_free(&s);
}

static void expect_error(const char *scene, const char *msg)
{
    jam_study_scene s;
    const char *const want[] = {"z", "phi_pR"};
    assert_int_equal(jam_study_scene_read(root, scene, 2, want, &s), JAM_ERR_INPUT);
    if (!strstr(jam_last_error(), msg)) fail_msg("error '%s' lacks '%s'", jam_last_error(), msg);
}

static void test_errors(void **state)
{
    (void)state;
    expect_error("s", "s/realizations.tsv: required column 'phi_pR' is missing");
    expect_error("none", "none/realizations.tsv: missing or empty (run: make SCENE=none tables)");
    put("noev/realizations.tsv", "mu\tp_target\trealization\tconverged\tz\tphi_pR\n0.1\t2e-05\t0\t1\t4\t0.8\n");
    expect_error("noev", "noev/events.jsonl: missing");
    put("noev/events.jsonl", "");
    expect_error("noev", "noev/points/*/*/stamp.txt: none");
    put("twice/realizations.tsv",
        "mu\tp_target\trealization\tconverged\tz\tphi_pR\n0.1\t2e-05\t3\t1\t4\t0.8\n0.1\t2e-05\t3\t1\t4\t0.8\n");
    expect_error("twice", "twice/realizations.tsv: realization 3 listed twice at mu = 0.1, p = 2e-05");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mean_se),
        cmocka_unit_test(test_key_order),
        cmocka_unit_test(test_read),
        cmocka_unit_test(test_ledger_events),
        cmocka_unit_test(test_optional_column),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
