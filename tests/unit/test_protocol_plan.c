/* test_protocol_plan.c — the event-log side of the protocol study's plan
 * (src/studies/protocol_plan.h) on a hand-written log: which events are
 * packings, a packing run again counts once with its last event (in the
 * place first seen), the cost ratio worked out by hand from the pairs of
 * equal start (mu, p, realization, n), no pair or a reference of no cost
 * (NaN), the default-protocol log written verbatim without the skipped
 * scenes, and the refusals. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_protocol_plan"
#include "test_tmpdir.h"

#include "protocol_plan.h"

#define FIN "{\"event\":\"finish\",\"tool\":\"jam_simulate\","
/* a simulator finish event: scene, mu, p, realization, n, steps, cpu_s */
#define PK(sc, mu, p, r, n, cpu) \
    FIN "\"scene\":\"" sc "\",\"mu\":" mu ",\"p\":" p ",\"realization\":" r ",\"n\":" n \
        ",\"steps\":100,\"cpu_s\":" cpu "}\n"

static const char *const log_text =
    PK("ref", "0.1", "1e-4", "0", "500", "2")
    PK("ref", "0.1", "1e-4", "1", "500", "4")
    PK("fast", "0.1", "1e-4", "0", "500", "1")
    /* another n, another realization: no pair with the reference */
    PK("fast", "0.1", "1e-4", "1", "1000", "50")
    PK("fast", "0.1", "1e-4", "5", "500", "70")
    /* the wrapper's finish (no steps), another tool, a start: not packings */
    FIN "\"scene\":\"ref\",\"target\":\"x\",\"exit\":0,\"cpu_s\":9}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_extract\",\"scene\":\"ref\",\"mu\":0.1,\"p\":1e-4,"
    "\"realization\":0,\"n\":500,\"steps\":1,\"cpu_s\":9}\n"
    "{\"event\":\"start\",\"tool\":\"jam_simulate\",\"scene\":\"ref\",\"steps\":1}\n"
    /* ref's realization 1 again (re-simulated): this one counts */
    PK("ref", "0.1", "1e-4", "1", "500", "6")
    PK("free", "0.1", "1e-4", "0", "500", "0")
    PK("slow", "0.1", "1e-4", "1", "500", "15");

static char log_path[512];

static void write_log(void)
{
    snprintf(log_path, sizeof log_path, "%s/events.jsonl", dir);
    FILE *f = fopen(log_path, "w");
    assert_non_null(f);
    fputs(log_text, f);
    fclose(f);
}

/* the packings of log_text, read from a file */
static void load(jam_protocol_plan_packings *ps)
{
    write_log();
    *ps = (jam_protocol_plan_packings){0};
    assert_int_equal(jam_protocol_plan_read_log(log_path, ps), JAM_OK);
}

static void drop(jam_protocol_plan_packings *ps)
{
    jam_protocol_plan_packings_free(ps);
    unlink(log_path);
}

static void test_read(void **state)
{
    (void)state;
    jam_protocol_plan_packings ps;
    load(&ps);
    assert_int_equal(ps.n, 7);
    assert_string_equal(ps.pk[1].scene, "ref");
    assert_close(ps.pk[1].realization, 1, 0);
    assert_close(ps.pk[1].cpu_s, 6, 0);   /* the last event, where the first stood */
    assert_string_equal(ps.pk[1].line, PK("ref", "0.1", "1e-4", "1", "500", "6"));
    assert_close(ps.pk[0].mu, 0.1, 0);
    assert_close(ps.pk[0].p, 1e-4, 0);
    assert_close(ps.pk[0].n, 500, 0);
    /* a log that is not there yet adds nothing; a folder cannot be read */
    char none[600];
    snprintf(none, sizeof none, "%s/none.jsonl", dir);
    assert_int_equal(jam_protocol_plan_read_log(none, &ps), JAM_OK);
    assert_int_equal(ps.n, 7);
    assert_int_equal(jam_protocol_plan_read_log(dir, &ps), JAM_ERR_IO);
    /* the same log again: every event a re-run, nothing added */
    assert_int_equal(jam_protocol_plan_read_log(log_path, &ps), JAM_OK);
    assert_int_equal(ps.n, 7);
    drop(&ps);
}

static void test_cost_ratio(void **state)
{
    (void)state;
    jam_protocol_plan_packings ps;
    load(&ps);
    double ratio;
    /* fast: one pair (r 0, n 500): 1 / 2 */
    assert_int_equal(jam_protocol_plan_cost_ratio(&ps, "fast", "ref", &ratio), 1);
    assert_close(ratio, 0.5, 1e-15);
    /* slow: its r 1 against ref's last r 1 (6, not 4): 15 / 6 */
    assert_int_equal(jam_protocol_plan_cost_ratio(&ps, "slow", "ref", &ratio), 1);
    assert_close(ratio, 2.5, 1e-15);
    /* ref against itself: both realizations, 8 / 8 */
    assert_int_equal(jam_protocol_plan_cost_ratio(&ps, "ref", "ref", &ratio), 2);
    assert_close(ratio, 1, 1e-15);
    /* no pair, and a reference that cost nothing: NaN */
    assert_int_equal(jam_protocol_plan_cost_ratio(&ps, "none", "ref", &ratio), 0);
    assert_true(isnan(ratio));
    assert_int_equal(jam_protocol_plan_cost_ratio(&ps, "fast", "free", &ratio), 1);
    assert_true(isnan(ratio));
    drop(&ps);
}

static void test_write(void **state)
{
    (void)state;
    jam_protocol_plan_packings ps;
    load(&ps);
    char out[600];
    snprintf(out, sizeof out, "%s/default.jsonl", dir);
    const char *skip[] = {"fast", "slow", "free"};
    assert_int_equal(jam_protocol_plan_write(&ps, skip, 3, out), JAM_OK);
    FILE *f = fopen(out, "r");
    assert_non_null(f);
    char got[4096];
    size_t n = fread(got, 1, sizeof got - 1, f);
    fclose(f);
    got[n] = 0;
    assert_string_equal(got, PK("ref", "0.1", "1e-4", "0", "500", "2")
                                 PK("ref", "0.1", "1e-4", "1", "500", "6"));
    unlink(out);
    /* a folder that is not there: an error, nothing left behind */
    snprintf(out, sizeof out, "%s/no/default.jsonl", dir);
    assert_int_equal(jam_protocol_plan_write(&ps, skip, 3, out), JAM_ERR_IO);
    drop(&ps);
    assert_int_equal(count_entries(), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_read),
        cmocka_unit_test(test_cost_ratio),
        cmocka_unit_test(test_write),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
