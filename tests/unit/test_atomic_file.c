/* test_atomic_file.c — outputs appear complete or not at all
 * (src/base/atomic_file.h): the temporary is "PATH.tmp.<pid>", a name that
 * does not fit is refused naming the path; a commit puts the temporary's
 * bytes at PATH (replacing what was there) and leaves no temporary; a
 * commit that fails (no temporary, PATH a directory) is JAM_ERR_IO naming
 * the file, removes the temporary and leaves PATH as it was. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>
#include <sys/stat.h>

#define TEST_TMPDIR_NAME "test_atomic_file"
#include "test_tmpdir.h"

#include "atomic_file.h"

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static const char *slurp(const char *path)
{
    static char buf[256];
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static void test_tmp_name(void **state)
{
    (void)state;
    char buf[64], want[64];
    assert_int_equal(jam_atomic_tmp_name("out/a.h5", buf, sizeof buf), JAM_OK);
    snprintf(want, sizeof want, "out/a.h5.tmp.%ld", (long)getpid());
    assert_string_equal(buf, want);
    /* exactly fitting (with its NUL) is fine, one byte less is refused */
    size_t need = strlen(want) + 1;
    assert_int_equal(jam_atomic_tmp_name("out/a.h5", buf, need), JAM_OK);
    assert_int_equal(jam_atomic_tmp_name("out/a.h5", buf, need - 1), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "out/a.h5: path too long"));
}

static void test_commit(void **state)
{
    (void)state;
    char path[512], tmp[600];
    snprintf(path, sizeof path, "%s/table.tsv", dir);
    assert_int_equal(jam_atomic_tmp_name(path, tmp, sizeof tmp), JAM_OK);
    write_file(tmp, "first\n");
    assert_int_equal(jam_atomic_commit(tmp, path), JAM_OK);
    assert_string_equal(slurp(path), "first\n");
    assert_int_equal(access(tmp, F_OK), -1);
    assert_int_equal(count_entries(), 1);
    /* a second commit replaces the file whole */
    write_file(tmp, "second, longer\n");
    assert_int_equal(jam_atomic_commit(tmp, path), JAM_OK);
    assert_string_equal(slurp(path), "second, longer\n");
    assert_int_equal(count_entries(), 1);
}

static void test_commit_without_temporary(void **state)
{
    (void)state;
    char path[512], tmp[600];
    snprintf(path, sizeof path, "%s/kept.tsv", dir);
    write_file(path, "old\n");
    assert_int_equal(jam_atomic_tmp_name(path, tmp, sizeof tmp), JAM_OK);
    assert_int_equal(jam_atomic_commit(tmp, path), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), tmp));
    assert_string_equal(slurp(path), "old\n");
    assert_int_equal(count_entries(), 1);
}

static void test_commit_over_directory(void **state)
{
    (void)state;
    char path[512], tmp[600], inside[600];
    snprintf(path, sizeof path, "%s/busy", dir);
    assert_int_equal(mkdir(path, 0755), 0);
    snprintf(inside, sizeof inside, "%s/file", path);
    write_file(inside, "x");   /* a non-empty directory cannot be replaced */
    assert_int_equal(jam_atomic_tmp_name(path, tmp, sizeof tmp), JAM_OK);
    write_file(tmp, "new\n");
    assert_int_equal(jam_atomic_commit(tmp, path), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), path));
    assert_non_null(strstr(jam_last_error(), "rename failed"));
    assert_int_equal(access(tmp, F_OK), -1);   /* temporary removed */
    assert_string_equal(slurp(inside), "x");   /* PATH as it was */
    assert_int_equal(count_entries(), 1);
    unlink(inside);
    rmdir(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tmp_name),
        cmocka_unit_test_setup_teardown(test_commit, setup, teardown),
        cmocka_unit_test_setup_teardown(test_commit_without_temporary, setup, teardown),
        cmocka_unit_test_setup_teardown(test_commit_over_directory, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
