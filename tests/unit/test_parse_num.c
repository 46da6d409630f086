/* test_parse_num.c — strict number parsing (src/base/parse_num.h): the whole
 * string must be the number (trailing blanks allowed, trailing garbage
 * refused), no overflow or underflow to a wrong value, doubles finite (NaN,
 * inf refused); the option parsers check [lo, hi], return JAM_ERR_INPUT
 * (exit 3) and name the option and its text in the documented message. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "parse_num.h"

static void test_double_accepted(void **state)
{
    (void)state;
    static const struct {
        const char *text;
        double value;
    } ok[] = {
        {"0", 0.0},        {"1.5", 1.5},           {"-2.25e-3", -2.25e-3}, {"1e300", 1e300},
        {"0x1p-3", 0.125}, {"3.0  ", 3.0},         {"7\n", 7.0},           {"  4", 4.0},
        {"+0.5\t", 0.5},   {"-1.7976931348623157e308", -1.7976931348623157e308},
    };
    for (size_t k = 0; k < sizeof ok / sizeof ok[0]; k++) {
        double v = NAN;
        assert_int_equal(jam_parse_double(ok[k].text, &v), 1);
        assert_true(v == ok[k].value);
    }
}

static void test_double_refused(void **state)
{
    (void)state;
    static const char *bad[] = {"", " ", "abc", "1.5x", "1.5 x", "1,5", "nan", "NaN", "inf",
                                "-infinity", "1e400", "-1e999", "--1", "1e", "0x"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        double v;
        if (jam_parse_double(bad[k], &v))
            fail_msg("'%s' accepted as %g", bad[k], v);
    }
}

static void test_long(void **state)
{
    (void)state;
    long v = 0;
    assert_int_equal(jam_parse_long("42", &v), 1);
    assert_int_equal(v, 42);
    assert_int_equal(jam_parse_long("-7 ", &v), 1);
    assert_int_equal(v, -7);
    char text[32];
    snprintf(text, sizeof text, "%ld", LONG_MAX);
    assert_int_equal(jam_parse_long(text, &v), 1);
    assert_true(v == LONG_MAX);
    snprintf(text, sizeof text, "%ld", LONG_MIN);
    assert_int_equal(jam_parse_long(text, &v), 1);
    assert_true(v == LONG_MIN);
    /* one past the range, a fraction, an exponent, garbage, nothing */
    static const char *bad[] = {"9223372036854775808", "-9223372036854775809",
                                "99999999999999999999", "1.5", "1e3", "12abc", "", " ", "x"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++)
        if (jam_parse_long(bad[k], &v))
            fail_msg("'%s' accepted as %ld", bad[k], v);
}

static void test_option_double(void **state)
{
    (void)state;
    double v = 0;
    assert_int_equal(jam_parse_option_double("--mu", "0.25", 0, 1, &v), JAM_OK);
    assert_true(v == 0.25);
    /* the bounds are inclusive */
    assert_int_equal(jam_parse_option_double("--mu", "0", 0, 1, &v), JAM_OK);
    assert_int_equal(jam_parse_option_double("--mu", "1", 0, 1, &v), JAM_OK);
    assert_int_equal(jam_parse_option_double("--p", "1e300", 0, HUGE_VAL, &v), JAM_OK);

    jam_status st = jam_parse_option_double("--mu", "1.5", 0, 1, &v);
    assert_int_equal(st, JAM_ERR_INPUT);
    assert_int_equal(jam_exit_code(st), 3);
    assert_non_null(strstr(jam_last_error(), "--mu '1.5': not a number in [0, 1]"));
    assert_int_equal(jam_parse_option_double("--mu", "-0.1", 0, 1, &v), JAM_ERR_INPUT);
    assert_int_equal(jam_parse_option_double("--mu", "nan", 0, 1, &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--mu 'nan'"));
    assert_int_equal(jam_parse_option_double("--p", "0.5q", 0, HUGE_VAL, &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--p '0.5q': not a number >= 0"));
    assert_int_equal(jam_parse_option_double("--p", "inf", 0, HUGE_VAL, &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--p 'inf'"));
}

static void test_option_long(void **state)
{
    (void)state;
    long v = 0;
    assert_int_equal(jam_parse_option_long("--n", "500", 2, 1000000, &v), JAM_OK);
    assert_int_equal(v, 500);
    assert_int_equal(jam_parse_option_long("--n", "2", 2, 1000000, &v), JAM_OK);
    assert_int_equal(jam_parse_option_long("--seed", "0", 0, LONG_MAX, &v), JAM_OK);

    assert_int_equal(jam_parse_option_long("--n", "1", 2, 1000000, &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--n '1': not an integer in [2, 1000000]"));
    assert_int_equal(jam_parse_option_long("--n", "2.5", 2, 1000000, &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--n '2.5'"));
    assert_int_equal(jam_parse_option_long("--seed", "-1", 0, LONG_MAX, &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--seed '-1': not an integer >= 0"));
    assert_int_equal(jam_parse_option_long("--seed", "99999999999999999999", 0, LONG_MAX, &v),
                     JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--seed '99999999999999999999'"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_double_accepted),
        cmocka_unit_test(test_double_refused),
        cmocka_unit_test(test_long),
        cmocka_unit_test(test_option_double),
        cmocka_unit_test(test_option_long),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
