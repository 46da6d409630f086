/* test_relpath.c — jam_relpath: an input named from its output's
 * folder, for folders next to, below, above and beside each other, through
 * a symlink and "..", from relative paths (the working directory), at the
 * root, and the fallbacks (a folder that does not exist, a buffer too
 * small: the input as given). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <ftw.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "relpath.h"

static char root[PATH_MAX];

static int setup(void **state)
{
    (void)state;
    const char *tmp = getenv("TMPDIR");
    int len = snprintf(root, sizeof root, "%s/test_relpath.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (len >= (int)sizeof root || !mkdtemp(root))
        return -1;
    /* realpath: TMPDIR itself may be reached through a symlink */
    char real[PATH_MAX];
    if (!realpath(root, real))
        return -1;
    snprintf(root, sizeof root, "%s", real);
    const char *dirs[] = {"data", "data/tiny", "data/tiny/points", "data/tiny/points/mu_0.1",
                          "data/tiny/points/mu_0.1/p_1e-3", "data/tiny/other", "data2"};
    char p[PATH_MAX + 64];
    for (size_t k = 0; k < sizeof dirs / sizeof *dirs; k++) {
        snprintf(p, sizeof p, "%s/%s", root, dirs[k]);
        if (mkdir(p, 0755) != 0)
            return -1;
    }
    char target[PATH_MAX + 64];
    snprintf(target, sizeof target, "%s/data/tiny", root);
    snprintf(p, sizeof p, "%s/link", root);
    return symlink(target, p);
}

static int remove_one(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb, (void)flag, (void)ftw;
    return remove(path);
}

static int teardown(void **state)
{
    (void)state;
    return nftw(root, remove_one, 16, FTW_DEPTH | FTW_PHYS);
}

/* jam_relpath(ROOT/in, ROOT/out) must be WANT */
static void expect_rel(const char *in, const char *out, const char *want)
{
    char a[PATH_MAX + 64], b[PATH_MAX + 64], got[PATH_MAX];
    snprintf(a, sizeof a, "%s/%s", root, in);
    snprintf(b, sizeof b, "%s/%s", root, out);
    jam_relpath(a, b, got, sizeof got);
    if (strcmp(got, want) != 0)
        fail_msg("input %s, output %s: got '%s', want '%s'", in, out, got, want);
}

static void test_layouts(void **state)
{
    (void)state;
    const char *pt = "data/tiny/points/mu_0.1/p_1e-3";
    char in[256], out[256];
    /* next to it: a packing and its statistics */
    snprintf(in, sizeof in, "%s/r00.h5", pt);
    snprintf(out, sizeof out, "%s/r00.stats.h5", pt);
    expect_rel(in, out, "r00.h5");
    /* below it: a scene table and its points */
    snprintf(in, sizeof in, "%s/point.tsv", pt);
    expect_rel(in, "data/tiny/points.tsv", "points/mu_0.1/p_1e-3/point.tsv");
    /* above and beside it */
    expect_rel("data/tiny/points.tsv", out, "../../../points.tsv");
    expect_rel("data/tiny/other/x.tsv", out, "../../../other/x.tsv");
    /* names that share a prefix are not a common folder */
    expect_rel("data2/x.tsv", "data/y.tsv", "../data2/x.tsv");
    expect_rel("data/y.tsv", "data2/x.tsv", "../data/y.tsv");
    /* through a symlink and "..": the resolved folders count */
    snprintf(in, sizeof in, "link/points/mu_0.1/p_1e-3/r00.h5");
    expect_rel(in, out, "r00.h5");
    expect_rel("data/tiny/points/../other/x.tsv", "data/tiny/points.tsv", "other/x.tsv");
}

static void test_same_bytes_under_two_roots(void **state)
{
    (void)state;
    /* the point of it all: two data folders, the same recorded name */
    char got1[PATH_MAX], got2[PATH_MAX], a[PATH_MAX + 64], b[PATH_MAX + 64];
    snprintf(a, sizeof a, "%s/data/tiny/points/mu_0.1/p_1e-3/point.tsv", root);
    snprintf(b, sizeof b, "%s/data/tiny/points.tsv", root);
    jam_relpath(a, b, got1, sizeof got1);
    assert_int_equal(mkdir(strcat(strcpy(a, root), "/data2/tiny"), 0755), 0);
    assert_int_equal(mkdir(strcat(a, "/points"), 0755), 0);
    assert_int_equal(mkdir(strcat(a, "/mu_0.1"), 0755), 0);
    assert_int_equal(mkdir(strcat(a, "/p_1e-3"), 0755), 0);
    strcat(a, "/point.tsv");
    snprintf(b, sizeof b, "%s/data2/tiny/points.tsv", root);
    jam_relpath(a, b, got2, sizeof got2);
    assert_string_equal(got1, got2);
    assert_null(strstr(got1, root));
}

static void test_working_directory_and_root(void **state)
{
    (void)state;
    char cwd[PATH_MAX], got[PATH_MAX];
    assert_non_null(getcwd(cwd, sizeof cwd));
    char pt[PATH_MAX + 64];
    snprintf(pt, sizeof pt, "%s/data/tiny", root);
    assert_int_equal(chdir(pt), 0);
    /* bare names: both in the working directory */
    assert_string_equal(jam_relpath("r00.h5", "r00.stats.h5", got, sizeof got), "r00.h5");
    assert_string_equal(jam_relpath("points/mu_0.1/p_1e-3/point.tsv", "points.tsv", got,
                                          sizeof got),
                        "points/mu_0.1/p_1e-3/point.tsv");
    assert_string_equal(jam_relpath("./points/../points.tsv", "other/t.tsv", got, sizeof got),
                        "../points.tsv");
    assert_int_equal(chdir(cwd), 0);
    /* the root folder on either side */
    char in[PATH_MAX + 64];
    snprintf(in, sizeof in, "%s/data/x.h5", root);
    jam_relpath(in, "/out.tsv", got, sizeof got);
    assert_true(got[0] != '/' && strstr(got, "data/x.h5") != NULL);
    jam_relpath("/in.h5", in, got, sizeof got);
    assert_true(strncmp(got, "../", 3) == 0 && strstr(got, "/in.h5") != NULL);
}

static void test_fallbacks(void **state)
{
    (void)state;
    char got[PATH_MAX], in[PATH_MAX + 64], out[PATH_MAX + 64];
    /* a folder that does not exist: the input as given */
    snprintf(in, sizeof in, "%s/no/such/r00.h5", root);
    snprintf(out, sizeof out, "%s/data/s.h5", root);
    assert_string_equal(jam_relpath(in, out, got, sizeof got), in);
    snprintf(in, sizeof in, "%s/data/r00.h5", root);
    snprintf(out, sizeof out, "%s/no/such/s.h5", root);
    assert_string_equal(jam_relpath(in, out, got, sizeof got), in);
    /* a buffer too small for the relative name: the input, cut to fit */
    char small[4];
    snprintf(in, sizeof in, "%s/data/tiny/points/mu_0.1/p_1e-3/point.tsv", root);
    snprintf(out, sizeof out, "%s/data/tiny/points.tsv", root);
    jam_relpath(in, out, small, sizeof small);
    assert_int_equal(strncmp(small, in, 3), 0);
    assert_int_equal(small[3], '\0');
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_layouts, setup, teardown),
        cmocka_unit_test_setup_teardown(test_same_bytes_under_two_roots, setup, teardown),
        cmocka_unit_test_setup_teardown(test_working_directory_and_root, setup, teardown),
        cmocka_unit_test_setup_teardown(test_fallbacks, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
