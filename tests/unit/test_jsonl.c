/* test_jsonl.c — reading flat event-log objects (src/base/jsonl.h): string
 * values without their quotes and with every JSON backslash escape undone
 * (\" \\ \/ \b \f \n \r \t and the \u00XX that event_log.c writes for
 * control characters), raw number values, absent keys; a key is matched
 * whole — never as the tail or head of a longer key ("cpu_s" inside
 * "wall_cpu_s", "cpu" inside "cpu_s") nor inside a string value; numbers:
 * parsed strictly, null/text/absent and quoted numbers ("1.5") give 0; an
 * output buffer too small cuts
 * the value, never overruns. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "jsonl.h"

static const char LINE[] =
    "{\"time\":\"2026-12-15T22:00:00.000Z\",\"event\":\"finish\",\"tool\":\"jam_simulate\","
    "\"wall_cpu_s\":9.5,\"cpu_s\":1.25,\"n\":500,\"mu\":1e-3,\"exit\":0,\"status\":null}";

static void test_fields(void **state)
{
    (void)state;
    char out[64];
    assert_int_equal(jam_jsonl_field(LINE, "event", out, sizeof out), 1);
    assert_string_equal(out, "finish");
    assert_int_equal(jam_jsonl_field(LINE, "tool", out, sizeof out), 1);
    assert_string_equal(out, "jam_simulate");
    assert_int_equal(jam_jsonl_field(LINE, "time", out, sizeof out), 1);
    assert_string_equal(out, "2026-12-15T22:00:00.000Z");
    /* a number's raw text, the last field too (ends at '}') */
    assert_int_equal(jam_jsonl_field(LINE, "mu", out, sizeof out), 1);
    assert_string_equal(out, "1e-3");
    assert_int_equal(jam_jsonl_field(LINE, "status", out, sizeof out), 1);
    assert_string_equal(out, "null");
    assert_int_equal(jam_jsonl_field(LINE, "steps", out, sizeof out), 0);
    assert_int_equal(jam_jsonl_field("", "event", out, sizeof out), 0);
}

static void test_numbers(void **state)
{
    (void)state;
    double v = -1;
    assert_int_equal(jam_jsonl_number(LINE, "cpu_s", &v), 1);
    assert_true(v == 1.25);
    assert_int_equal(jam_jsonl_number(LINE, "wall_cpu_s", &v), 1);
    assert_true(v == 9.5);
    assert_int_equal(jam_jsonl_number(LINE, "n", &v), 1);
    assert_true(v == 500);
    assert_int_equal(jam_jsonl_number(LINE, "mu", &v), 1);
    assert_true(v == 1e-3);
    assert_int_equal(jam_jsonl_number(LINE, "exit", &v), 1);
    assert_true(v == 0);
    /* null, a word, an absent key, a number with garbage after it */
    assert_int_equal(jam_jsonl_number(LINE, "status", &v), 0);
    assert_int_equal(jam_jsonl_number(LINE, "tool", &v), 0);
    assert_int_equal(jam_jsonl_number(LINE, "steps", &v), 0);
    assert_int_equal(jam_jsonl_number("{\"steps\":12x}", "steps", &v), 0);
    /* a quoted number is a string: refused, v untouched (the field reader
     * still gives its text) */
    v = 2.385;
    assert_int_equal(jam_jsonl_number("{\"cpu_s\":\"1.5\",\"n\":64}", "cpu_s", &v), 0);
    assert_true(v == 2.385);
    assert_int_equal(jam_jsonl_number("{\"cpu_s\":\" 7\"}", "cpu_s", &v), 0);
    assert_int_equal(jam_jsonl_number("{\"cpu_s\":\"\"}", "cpu_s", &v), 0);
    char buf[16];
    assert_int_equal(jam_jsonl_field("{\"cpu_s\":\"1.5\"}", "cpu_s", buf, sizeof buf), 1);
    assert_string_equal(buf, "1.5");
    assert_int_equal(jam_jsonl_number("{\"cpu_s\":1.5}", "cpu_s", &v), 1);
    assert_true(v == 1.5);
}

static void test_whole_keys(void **state)
{
    (void)state;
    double v;
    char out[32];
    /* the longer key first: "cpu_s" must not be read from "wall_cpu_s" */
    const char *line = "{\"wall_cpu_s\":9.5,\"cpu_s\":1.25}";
    assert_int_equal(jam_jsonl_number(line, "cpu_s", &v), 1);
    assert_true(v == 1.25);
    /* only the longer key present: "cpu_s" is absent */
    assert_int_equal(jam_jsonl_number("{\"wall_cpu_s\":9.5}", "cpu_s", &v), 0);
    /* a key that is the head of a present key is absent */
    assert_int_equal(jam_jsonl_number("{\"cpu_s\":1.25}", "cpu", &v), 0);
    /* a value that looks like the key is not the key */
    line = "{\"message\":\"bad \\\"p\\\":3 in scene\",\"p\":1e-4}";
    assert_int_equal(jam_jsonl_number(line, "p", &v), 1);
    assert_true(v == 1e-4);
    assert_int_equal(jam_jsonl_field("{\"what\":\"tool\",\"x\":1}", "tool", out, sizeof out), 0);
}

static void test_escapes(void **state)
{
    (void)state;
    char out[64];
    assert_int_equal(jam_jsonl_field("{\"m\":\"say \\\"hi\\\" to C:\\\\dir\\/x\"}", "m", out,
                                     sizeof out), 1);
    assert_string_equal(out, "say \"hi\" to C:\\dir/x");
    assert_int_equal(jam_jsonl_field("{\"m\":\"a\\nb\\tc\\rd\\be\\ff\"}", "m", out, sizeof out), 1);
    assert_string_equal(out, "a\nb\tc\rd\be\ff");
    /* event_log.c writes control characters as \u00XX */
    assert_int_equal(jam_jsonl_field("{\"m\":\"x\\u000ay\\u0001z\"}", "m", out, sizeof out), 1);
    assert_string_equal(out, "x\ny\001z");
    /* beyond ASCII: UTF-8 (U+00E9, U+20AC) */
    assert_int_equal(jam_jsonl_field("{\"m\":\"\\u00e9\\u20AC\"}", "m", out, sizeof out), 1);
    assert_string_equal(out, "\xc3\xa9\xe2\x82\xac");
    /* a string ends at its first unescaped quote, even followed by more */
    assert_int_equal(jam_jsonl_field("{\"m\":\"end\\\\\",\"n\":1}", "m", out, sizeof out), 1);
    assert_string_equal(out, "end\\");
}

static void test_small_buffer(void **state)
{
    (void)state;
    char out[8];
    memset(out, '#', sizeof out);
    assert_int_equal(jam_jsonl_field(LINE, "tool", out, 5), 1);
    assert_string_equal(out, "jam_");
    assert_int_equal(out[5], '#');   /* nothing past the size given */
    /* a multi-byte character that does not fit is left out whole */
    assert_int_equal(jam_jsonl_field("{\"m\":\"ab\\u20ac\"}", "m", out, 4), 1);
    assert_string_equal(out, "ab");
    assert_int_equal(jam_jsonl_field(LINE, "tool", out, 0), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fields),
        cmocka_unit_test(test_numbers),
        cmocka_unit_test(test_whole_keys),
        cmocka_unit_test(test_escapes),
        cmocka_unit_test(test_small_buffer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
