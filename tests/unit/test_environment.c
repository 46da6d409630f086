/* test_environment.c — the environment a run records (src/base/environment.h):
 * the compiler that built this test, the HDF5 and GSL versions it runs with
 * (those of the headers it was built against, one installation here), a
 * glibc version and a CPU model, never an empty string. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include <gsl/gsl_version.h>
#include <hdf5.h>

#include "environment.h"

static void test_compiler(void **state)
{
    (void)state;
    const char *c = jam_env_compiler();
#if defined(__clang__)
    assert_int_equal(strncmp(c, "clang ", 6), 0);
#else
    assert_int_equal(strncmp(c, "gcc ", 4), 0);
#endif
    assert_non_null(strstr(c, __VERSION__));
}

static void test_libraries(void **state)
{
    (void)state;
    char v[64], want[64];
    jam_env_hdf5(v, sizeof v);
    snprintf(want, sizeof want, "%d.%d.%d", H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE);
    assert_string_equal(v, want);
    assert_string_equal(jam_env_gsl(), GSL_VERSION);
    const char *g = jam_env_glibc();
    assert_true(g[0] >= '2' && g[0] <= '9' && strchr(g, '.') != NULL);
}

static void test_cpu(void **state)
{
    (void)state;
    char cpu[256];
    jam_env_cpu(cpu, sizeof cpu);
    assert_true(cpu[0] != '\0');
    assert_null(strchr(cpu, '\n'));
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f) {   /* where the kernel names the model, it is that name */
        char line[512];
        int named = 0;
        while (fgets(line, sizeof line, f))
            named |= strncmp(line, "model name", 10) == 0 && strstr(line, cpu) != NULL;
        fclose(f);
        assert_true(named || strcmp(cpu, "unknown") == 0);
    }
    char small[4];   /* a short buffer is cut, not overrun */
    jam_env_cpu(small, sizeof small);
    assert_true(strlen(small) <= 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_compiler),
        cmocka_unit_test(test_libraries),
        cmocka_unit_test(test_cpu),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
