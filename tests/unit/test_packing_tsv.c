/* test_packing_tsv.c — the jam_packing_tsv tool on a hand-built packing with
 * known answers: rattlers (one contact; only weak contacts; none), network
 * and weak contacts, the minimum image across the periodic boundary, the
 * mobilisation flag at two tolerances, fn_norm; exit codes and no output on
 * error.  The tool is run as $BUILD/bin/jam_packing_tsv. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "packing.h"
#include "tsv.h"

#define TEST_TMPDIR_NAME "test_packing_tsv"
#define TEST_TMPDIR_OWN_SETUP
#include "test_tmpdir.h"

static char tool[512], pkpath[512], dpath[512], cpath[512];

#define MU 0.4817
#define BOX 9.731

/* Particles 0, 1, 2: a triangle across the x boundary (all have 2 network
 * contacts).  3: one contact with 0 (rattler).  4: no contact (rattler).
 * 5: only weak contacts with 1 and 2 (rattler).  Contacts, sorted:
 *   (0,1) m = 1 exactly         network, mobilised
 *   (0,2) m = 0.5               network
 *   (0,3) m = 1                 not network (3 is a rattler)
 *   (1,2) m = 1 - 1e-7          network, mobilised at eps 1e-6, not at 1e-8
 *   (1,5) F_n = 1e-9            weak
 *   (2,5) F_n = 1e-9            weak */
static const double FN[6] = {0.0137, 0.0221, 0.0159, 0.0302, 1e-9, 1e-9};
static const double M[6] = {1.0, 0.5, 1.0, 1.0 - 1e-7, 0.3, 0.2};
static const int CI[6] = {0, 0, 0, 1, 1, 2}, CJ[6] = {1, 2, 3, 2, 5, 5};

static void write_packing(void)
{
    jam_packing pk;
    assert_int_equal(jam_packing_alloc(&pk, 6, 6), JAM_OK);
    const double x[6] = {BOX - 0.4, 0.41, 0.003, BOX - 1.2, 4.5, 0.9};
    const double y[6] = {5.0, 5.02, 5.69, 5.0, 2.0, 6.1};
    for (int i = 0; i < 6; i++) {
        pk.x[i] = x[i];
        pk.y[i] = y[i];
        pk.r[i] = 0.42 + 0.01 * i;
    }
    pk.box = BOX;
    pk.mu = MU;
    pk.p_target = 2e-5;
    pk.pressure = 2.0003e-5;
    pk.converged = 1;
    pk.steps = 77;
    for (int c = 0; c < 6; c++) {
        pk.ci[c] = CI[c];
        pk.cj[c] = CJ[c];
        pk.fn[c] = FN[c];
        pk.ft[c] = (c % 2 ? 1 : -1) * M[c] * MU * FN[c];
        pk.overlap[c] = 1e-3;
    }
    assert_int_equal(jam_packing_write(pkpath, &pk), JAM_OK);
    jam_packing_free(&pk);
}

static int setup(void **state)
{
    (void)state;
    if (tmpdir_make())
        return -1;
    const char *b = getenv("BUILD");
    snprintf(tool, sizeof tool, "%s/bin/jam_packing_tsv", b && *b ? b : "build");
    snprintf(pkpath, sizeof pkpath, "%s/pk.h5", dir);
    snprintf(dpath, sizeof dpath, "%s/d.tsv", dir);
    snprintf(cpath, sizeof cpath, "%s/c.tsv", dir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    tmpdir_remove();
    return 0;
}

static int run_tool(const char *args)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s >%s/out 2>%s/err", tool, args, dir, dir);
    int w = system(cmd);
    assert_true(WIFEXITED(w));
    return WEXITSTATUS(w);
}

static void skip_without_tool(void)
{
    if (access(tool, X_OK) != 0) {
        print_message("%s not built (make tools); skipping\n", tool);
        skip();
    }
}

static double get(const jam_tsv_table *t, int row, const char *col)
{
    int c = jam_tsv_table_col(t, col);
    if (c < 0)
        fail_msg("column %s missing", col);
    return jam_tsv_table_get(t, row, c);
}

static void test_tables(void **state)
{
    (void)state;
    skip_without_tool();
    write_packing();
    char args[2048];
    snprintf(args, sizeof args, "%s --disks %s --contacts %s", pkpath, dpath, cpath);
    assert_int_equal(run_tool(args), 0);

    jam_tsv_table d, c;
    assert_int_equal(jam_tsv_table_read(dpath, &d), JAM_OK);
    assert_int_equal(jam_tsv_table_read(cpath, &c), JAM_OK);
    assert_int_equal(d.nrows, 6);
    assert_int_equal(c.nrows, 6);
    const int rattler[6] = {0, 0, 0, 1, 1, 1};
    for (int i = 0; i < 6; i++) {
        assert_close(get(&d, i, "rattler"), rattler[i], 0);
        assert_close(get(&d, i, "r"), 0.42 + 0.01 * i, 1e-12);
        assert_close(get(&d, i, "box"), BOX, 1e-12);
    }
    assert_close(get(&d, 0, "x"), BOX - 0.4, 1e-12);

    const int net[6] = {1, 1, 0, 1, 0, 0}, mob[6] = {1, 0, 0, 1, 0, 0};
    const double mean = (FN[0] + FN[1] + FN[3]) / 3.0;   /* network contacts */
    for (int k = 0; k < 6; k++) {
        assert_close(get(&c, k, "network"), net[k], 0);
        assert_close(get(&c, k, "mobilised"), mob[k], 0);
        assert_close(get(&c, k, "fn"), FN[k], 1e-9 * FN[k]);
        assert_close(get(&c, k, "fn_norm"), FN[k] / mean, 1e-9);
        assert_close(get(&c, k, "m"), M[k], 1e-9);
    }
    /* (0,1): from x = BOX - 0.4 towards the image of 1 at BOX + 0.41 */
    assert_close(get(&c, 0, "x1"), BOX - 0.4, 1e-12);
    assert_close(get(&c, 0, "x2"), BOX + 0.41, 1e-9);
    assert_close(get(&c, 0, "y2"), 5.02, 1e-12);
    /* (1,2): both inside, no shift */
    assert_close(get(&c, 3, "x1"), 0.41, 1e-12);
    assert_close(get(&c, 3, "x2"), 0.003, 1e-12);
    /* (0,2): towards the image of 2 at BOX + 0.003 */
    assert_close(get(&c, 1, "x2"), BOX + 0.003, 1e-9);
    jam_tsv_table_free(&d);
    jam_tsv_table_free(&c);

    /* a stricter eps drops the contact at m = 1 - 1e-7 */
    snprintf(args, sizeof args, "%s --disks %s --contacts %s --eps 1e-8", pkpath, dpath,
             cpath);
    assert_int_equal(run_tool(args), 0);
    assert_int_equal(jam_tsv_table_read(cpath, &c), JAM_OK);
    assert_close(get(&c, 0, "mobilised"), 1, 0);
    assert_close(get(&c, 3, "mobilised"), 0, 0);
    jam_tsv_table_free(&c);
    unlink(dpath);
    unlink(cpath);
}

static void test_errors(void **state)
{
    (void)state;
    skip_without_tool();
    write_packing();
    unlink(dpath);
    unlink(cpath);
    char args[2048];
    /* usage: missing --contacts; a bad eps is bad input */
    snprintf(args, sizeof args, "%s --disks %s", pkpath, dpath);
    assert_int_equal(run_tool(args), 2);
    snprintf(args, sizeof args, "%s --disks %s --contacts %s --eps 1.5", pkpath, dpath, cpath);
    assert_int_equal(run_tool(args), 3);
    /* missing input: I/O error 4; not an HDF5 file: bad input 3 */
    snprintf(args, sizeof args, "%s/none.h5 --disks %s --contacts %s", dir, dpath, cpath);
    assert_int_equal(run_tool(args), 4);
    char txt[600];
    snprintf(txt, sizeof txt, "%s/not.h5", dir);
    FILE *f = fopen(txt, "w");
    assert_non_null(f);
    fputs("x y r\n", f);
    fclose(f);
    snprintf(args, sizeof args, "%s --disks %s --contacts %s", txt, dpath, cpath);
    assert_int_equal(run_tool(args), 3);
    /* an unwritable output: I/O error, and the other table is not left */
    snprintf(args, sizeof args, "%s --disks %s --contacts %s/nodir/c.tsv", pkpath, dpath, dir);
    assert_int_equal(run_tool(args), 4);
    assert_int_not_equal(access(dpath, F_OK), 0);
    assert_int_equal(run_tool("--help"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tables),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
