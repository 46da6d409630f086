/* test_progress.c — the progress line of a finished step
 * (src/studies/progress.h): event times, the short name of a step, the ETA
 * format, and on a log of one run — two steps ended (one failed), one with
 * a history from an earlier run, one never seen — the count, the expected
 * CPU of each step left, the rate, the ETA, and the line itself. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_progress"
#include "test_tmpdir.h"

#include "progress.h"

static void test_time(void **state)
{
    (void)state;
    assert_close(jam_progress_parse_time("1970-01-01T00:00:10.5Z"), 10.5, 0);
    /* date -u -d 2026-12-15T18:32:09 +%s = 1797359529 */
    assert_close(jam_progress_parse_time("2026-12-15T18:32:09.551Z"), 1797359529.551, 1e-6);
    assert_true(isnan(jam_progress_parse_time("yesterday")));
    assert_true(isnan(jam_progress_parse_time("2026-12-15 18:32:09Z")));
}

static void test_describe(void **state)
{
    (void)state;
    char s[128];
    jam_progress_describe("jam_simulate", "/d/points/mu_0.01/p_2e-5/r01.h5", s, sizeof s);
    assert_string_equal(s, "simulate mu=0.01 p=2e-5 r01");
    jam_progress_describe("jam_extract", "/d/points/mu_1/p_5e-6/r00.stats.h5", s, sizeof s);
    assert_string_equal(s, "extract mu=1 p=5e-6 r00");
    jam_progress_describe("jam_aggregate", "/d/points/mu_1/p_5e-6/point.tsv", s, sizeof s);
    assert_string_equal(s, "aggregate mu=1 p=5e-6");
    jam_progress_describe("jam_tsvcat", "/d/points.tsv", s, sizeof s);
    assert_string_equal(s, "table points.tsv");
    jam_progress_describe("gnuplot", "/d/figures/fig1.pdf", s, sizeof s);
    assert_string_equal(s, "figure fig1.pdf");
    jam_progress_describe("cp", "x", s, sizeof s);
    assert_string_equal(s, "cp x");
}

static void test_eta_format(void **state)
{
    (void)state;
    char s[24];
    jam_progress_format_eta(42.2, s, sizeof s);
    assert_string_equal(s, "43 s");
    jam_progress_format_eta(89.5, s, sizeof s);
    assert_string_equal(s, "90 s");
    jam_progress_format_eta(90, s, sizeof s);
    assert_string_equal(s, "2 min");
    jam_progress_format_eta(5399, s, sizeof s);
    assert_string_equal(s, "90 min");
    jam_progress_format_eta(5400, s, sizeof s);
    assert_string_equal(s, "1.5 h");
}

#define T(s) "\"time\":\"2026-12-15T10:00:" s "Z\""
#define SIM "\"tool\":\"jam_simulate\",\"target\":\"/d/points/mu_0.1/p_2e-5/"
/* An earlier run finished c (8 s); run R planned a, b, c, d, started a and
 * b at 00, a finished (10 s CPU), b failed (2 s); the simulator's own
 * events (no "exit") are ignored. */
static const char LOG[] =
    "{" T("00.000") ",\"event\":\"finish\"," SIM "r02.h5\",\"exit\":0,\"cpu_s\":8}\n"
    "{" T("00.000") ",\"event\":\"planned\"," SIM "r00.h5\",\"run\":\"R\"}\n"
    "{" T("00.000") ",\"event\":\"planned\"," SIM "r01.h5\",\"run\":\"R\"}\n"
    "{" T("00.000") ",\"event\":\"planned\"," SIM "r02.h5\",\"run\":\"R\"}\n"
    "{" T("00.000") ",\"event\":\"planned\"," SIM "r03.h5\",\"run\":\"R\"}\n"
    "{" T("00.000") ",\"event\":\"planned\"," SIM "r03.h5\",\"run\":\"R\"}\n"
    "{" T("00.000") ",\"event\":\"start\"," SIM "r00.h5\",\"run\":\"R\"}\n"
    "{" T("00.000") ",\"event\":\"start\"," SIM "r01.h5\",\"run\":\"R\"}\n"
    "{" T("05.000") ",\"event\":\"finish\"," SIM "r00.h5\",\"cpu_s\":99,\"status\":\"ok\"}\n"
    "{" T("08.000") ",\"event\":\"failure\"," SIM "r01.h5\",\"exit\":5,\"cpu_s\":2,"
        "\"run\":\"R\"}\n"
    "{" T("10.000") ",\"event\":\"finish\"," SIM "r00.h5\",\"exit\":0,\"cpu_s\":10,"
        "\"run\":\"R\"}\n";

static void read_log(const char *run, const char *target, jam_progress_ledger *lg,
                     jam_progress_view *rv)
{
    FILE *f = fmemopen((void *)LOG, strlen(LOG), "r");
    assert_non_null(f);
    assert_int_equal(jam_progress_read(f, run, target, lg, rv), JAM_OK);
    fclose(f);
}

static char *line_of(const char *run, const char *target, const jam_progress_ledger *lg,
                     const jam_progress_view *rv)
{
    char *text = NULL;
    size_t len;
    FILE *f = open_memstream(&text, &len);
    jam_progress_print(f, run, target, lg, rv);
    fclose(f);
    return text;
}

static void test_run(void **state)
{
    (void)state;
    jam_progress_ledger lg;
    jam_progress_view rv;
    const char *a = "/d/points/mu_0.1/p_2e-5/r00.h5", *b = "/d/points/mu_0.1/p_2e-5/r01.h5";
    read_log("R", a, &lg, &rv);
    assert_true(rv.found);
    assert_int_equal(rv.exit_code, 0);
    assert_close(rv.cpu, 10, 0);
    assert_string_equal(rv.tool, "jam_simulate");
    assert_int_equal(rv.planned, 4);   /* d planned twice counts once */
    assert_int_equal(rv.ended, 2);
    assert_close(rv.now - rv.began, 10, 1e-6);
    /* used: 10 + 2 CPU s in 10 s; left: c its last 8 s, d the tool's mean
     * of whole runs (8 and 10: 9 s); 17 / 1.2 = 14.17 s */
    assert_close(jam_progress_eta(&lg, &rv), 17 / 1.2, 1e-9);
    /* the name padded to 36, the CPU seconds to 7 */
    char *text = line_of("R", a, &lg, &rv);
    assert_string_equal(text, "[2/4] simulate mu=0.1 p=2e-5 r00              10.0 s   ETA 15 s\n");
    free(text);
    jam_progress_ledger_free(&lg);

    read_log("R", b, &lg, &rv);
    assert_int_equal(rv.exit_code, 5);
    text = line_of("R", b, &lg, &rv);
    assert_non_null(strstr(text, "   FAILED (exit 5)   ETA 15 s\n"));
    free(text);
    jam_progress_ledger_free(&lg);

    /* another run: no plan, so neither count nor ETA */
    read_log("S", a, &lg, &rv);
    assert_int_equal(rv.planned, 0);
    assert_true(isnan(jam_progress_eta(&lg, &rv)));
    text = line_of("S", a, &lg, &rv);
    assert_string_equal(text, "simulate mu=0.1 p=2e-5 r00              10.0 s\n");
    free(text);
    jam_progress_ledger_free(&lg);
    /* a target without an end event */
    read_log(NULL, "/d/points/mu_0.1/p_2e-5/r03.h5", &lg, &rv);
    assert_false(rv.found);
    jam_progress_ledger_free(&lg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_time),
        cmocka_unit_test(test_describe),
        cmocka_unit_test(test_eta_format),
        cmocka_unit_test(test_run),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
