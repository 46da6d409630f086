/* test_error_text.c — src/analysis/error_text.h: the text of an error for a
 * table drops every " [file.c:line]", the message's own and those it quotes,
 * and nothing else; it is cut, not overrun, at the buffer's size. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "error_text.h"
#include "status.h"

static void test_locations_dropped(void **state)
{
    (void)state;
    JAM_FAIL(JAM_ERR_NUMERIC, "fit: singular [fits.c:616]");   /* as quoted by a caller */
    char inner[256];
    snprintf(inner, sizeof inner, "%s", jam_last_error());
    JAM_FAIL(JAM_ERR_NUMERIC, "mu = 0.1, z: %s", inner);
    assert_non_null(strstr(jam_last_error(), "[test_error_text.c:"));
    assert_string_equal(jam_last_error_text(), "mu = 0.1, z: fit: singular");
    jam_clear_error();
    assert_string_equal(jam_last_error_text(), "");
}

static void test_other_brackets_kept(void **state)
{
    (void)state;
    const char *msg = "range [0.2:0.9] of m, [a.c:] [b.c:12x] [c.txt:3] [.c:4] x[d.c:5]";
    char out[128];
    assert_string_equal(jam_error_text(msg, out, sizeof out), msg);
    assert_string_equal(jam_error_text("a [e.h:7] b [f.c:88]", out, sizeof out), "a b");
}

static void test_cut_at_size(void **state)
{
    (void)state;
    char out[6];
    assert_string_equal(jam_error_text("abcdefgh [x.c:1]", out, sizeof out), "abcde");
    assert_string_equal(jam_error_text("ab [x.c:1]cd", out, sizeof out), "abcd");
    char none[1] = {'z'};
    assert_string_equal(jam_error_text("abc", none, sizeof none), "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_locations_dropped),
        cmocka_unit_test(test_other_brackets_kept),
        cmocka_unit_test(test_cut_at_size),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
