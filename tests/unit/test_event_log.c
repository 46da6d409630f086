/* test_event_log.c — the JSON Lines writer (src/base/event_log.h): one
 * object per line, "time" (UTC, ISO 8601 with milliseconds, the time of the
 * call) then "event" then the fields in the order given; strings escaped
 * (quote, backslash, control characters as \u00XX), numbers as %.9g,
 * non-finite numbers as null, integers exact; appends keep what was there;
 * concurrent writers never interleave; an empty path writes nothing; a line
 * too long and a log that cannot be opened are refused, naming the problem
 * and the file, with nothing written; the clocks advance. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>

#define TEST_TMPDIR_NAME "test_event_log"
#include "test_tmpdir.h"

#include "event_log.h"

static char text[1 << 16];

static int slurp(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    return (int)n;
}

/* "{"time":"YYYY-MM-DDTHH:MM:SS.mmmZ"," : the time as seconds since the epoch, or -1. */
static double line_time(const char *line)
{
    struct tm tm = {0};
    int ms = -1, used = 0;
    if (sscanf(line, "{\"time\":\"%4d-%2d-%2dT%2d:%2d:%2d.%3dZ\",%n", &tm.tm_year, &tm.tm_mon,
               &tm.tm_mday, &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &ms, &used) != 7 ||
        used != (int)strlen("{\"time\":\"2026-12-15T22:00:00.000Z\","))
        return -1;
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    return (double)timegm(&tm) + ms / 1000.0;
}

static void test_line(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/events.jsonl", dir);
    time_t before = time(NULL);
    jam_event ev;
    jam_event_begin(&ev, "finish");
    jam_event_str(&ev, "tool", "jam_simulate");
    jam_event_num(&ev, "wall_s", 1.5);
    jam_event_num(&ev, "p", 1.0 / 3.0);
    jam_event_num(&ev, "bad", NAN);
    jam_event_num(&ev, "big", -INFINITY);
    jam_event_int(&ev, "steps", 9007199254740993L);   /* not a double */
    jam_event_str(&ev, "message", "a \"quoted\" C:\\path\nnext\tline");
    jam_event_str(&ev, "none", NULL);
    assert_int_equal(jam_event_append(&ev, path), JAM_OK);
    time_t after = time(NULL);

    assert_true(slurp(path) > 0);
    double t = line_time(text);
    assert_true(t >= (double)before && t < (double)after + 1);
    const char *rest = strstr(text, "Z\",") + 3;
    assert_string_equal(rest, "\"event\":\"finish\",\"tool\":\"jam_simulate\",\"wall_s\":1.5,"
                              "\"p\":0.333333333,\"bad\":null,\"big\":null,"
                              "\"steps\":9007199254740993,"
                              "\"message\":\"a \\\"quoted\\\" C:\\\\path\\u000anext\\u0009line\","
                              "\"none\":\"\"}\n");
}

static void test_appends(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/events.jsonl", dir);
    FILE *f = fopen(path, "w");
    fputs("{\"event\":\"earlier\"}\n", f);
    fclose(f);
    jam_event ev;
    for (int k = 0; k < 2; k++) {
        jam_event_begin(&ev, "start");
        jam_event_int(&ev, "k", k);
        assert_int_equal(jam_event_append(&ev, path), JAM_OK);
    }
    assert_true(slurp(path) > 0);
    assert_memory_equal(text, "{\"event\":\"earlier\"}\n", 20);
    const char *l1 = text + 20, *l2 = strchr(l1, '\n') + 1;
    assert_true(line_time(l1) > 0 && line_time(l2) > 0);
    assert_non_null(strstr(l1, "\"event\":\"start\",\"k\":0}\n"));
    assert_non_null(strstr(l2, "\"event\":\"start\",\"k\":1}\n"));
    assert_int_equal(strchr(l2, '\n')[1], '\0');
    /* no path: nothing written, nothing created */
    assert_int_equal(jam_event_append(&ev, NULL), JAM_OK);
    assert_int_equal(jam_event_append(&ev, ""), JAM_OK);
    assert_int_equal(count_entries(), 1);
}

static void test_concurrent_writers(void **state)
{
    (void)state;
    enum { WRITERS = 4, LINES = 200 };
    char path[512];
    snprintf(path, sizeof path, "%s/events.jsonl", dir);
    /* long lines, so that a torn write would show */
    char pad[2000];
    memset(pad, 'z', sizeof pad - 1);
    pad[sizeof pad - 1] = '\0';
    for (int w = 0; w < WRITERS; w++) {
        pid_t pid = fork();
        assert_true(pid >= 0);
        if (pid == 0) {
            jam_event ev;
            for (int k = 0; k < LINES; k++) {
                jam_event_begin(&ev, "tick");
                jam_event_int(&ev, "writer", w);
                jam_event_str(&ev, "pad", pad);
                if (jam_event_append(&ev, path))
                    _exit(1);
            }
            _exit(0);
        }
    }
    for (int w = 0; w < WRITERS; w++) {
        int status;
        assert_true(wait(&status) > 0);
        assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    static char big[WRITERS * LINES * 2100];
    FILE *f = fopen(path, "r");
    size_t n = fread(big, 1, sizeof big - 1, f);
    fclose(f);
    big[n] = '\0';
    int lines = 0, per[WRITERS] = {0};
    for (char *l = big; *l; lines++) {
        char *end = strchr(l, '\n');
        assert_non_null(end);
        *end = '\0';
        int w = -1, used = 0;
        const char *at = strstr(l, "\"writer\":");
        assert_non_null(at);
        assert_int_equal(sscanf(at, "\"writer\":%d,\"pad\":\"%n", &w, &used), 1);
        assert_true(w >= 0 && w < WRITERS);
        per[w]++;
        assert_int_equal(strlen(at + used), strlen(pad) + 2);   /* pad, quote, brace */
        assert_string_equal(end - 2, "\"}");
        l = end + 1;
    }
    assert_int_equal(lines, WRITERS * LINES);
    for (int w = 0; w < WRITERS; w++) assert_int_equal(per[w], LINES);
}

static void test_refusals(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/events.jsonl", dir);
    jam_event ev;
    jam_event_begin(&ev, "finish");
    char huge[9000];
    memset(huge, 'q', sizeof huge - 1);
    huge[sizeof huge - 1] = '\0';
    jam_event_str(&ev, "message", huge);
    assert_int_equal(jam_event_append(&ev, path), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "event line longer than"));
    assert_int_equal(count_entries(), 0);   /* nothing half-written */

    snprintf(path, sizeof path, "%s/no/such/events.jsonl", dir);
    jam_event_begin(&ev, "finish");
    assert_int_equal(jam_event_append(&ev, path), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), path));
    assert_int_equal(count_entries(), 0);
}

static void test_clocks(void **state)
{
    (void)state;
    double w0 = jam_wall_seconds(), c0 = jam_cpu_seconds();
    volatile double s = 0;
    while (jam_cpu_seconds() - c0 < 0.02)
        for (int i = 0; i < 10000; i++) s += sqrt((double)i);
    double w1 = jam_wall_seconds(), c1 = jam_cpu_seconds();
    assert_true(c1 - c0 >= 0.02 && c1 - c0 < 5);
    assert_true(w1 - w0 >= 0.02 - 1e-3);   /* 20 ms of CPU take >= 20 ms of wall time */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_line, setup, teardown),
        cmocka_unit_test_setup_teardown(test_appends, setup, teardown),
        cmocka_unit_test_setup_teardown(test_concurrent_writers, setup, teardown),
        cmocka_unit_test_setup_teardown(test_refusals, setup, teardown),
        cmocka_unit_test(test_clocks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
