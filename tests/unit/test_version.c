/* test_version.c — the code version compiled into every tool
 * (src/base/version.h): "src-" and 12 lowercase hex digits (the first 12 of
 * the sha256 of the sources, pipeline/build.mk), the same text
 * on every call, never the "unknown" of a build without the hash. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "version.h"

static void test_format(void **state)
{
    (void)state;
    const char *v = jam_code_version();
    assert_non_null(v);
    assert_int_equal(strlen(v), 4 + 12);
    assert_memory_equal(v, "src-", 4);
    for (int i = 4; i < 16; i++)
        assert_non_null(strchr("0123456789abcdef", v[i]));
}

static void test_stable(void **state)
{
    (void)state;
    char first[64];
    strcpy(first, jam_code_version());
    assert_string_equal(jam_code_version(), first);
    assert_string_not_equal(first, "unknown");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_format),
        cmocka_unit_test(test_stable),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
