/* test_tsv.c — the table reader is strict and the writer is atomic. */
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
#include <unistd.h>

#include "tsv.h"

#define TEST_TMPDIR_NAME "test_tsv"
#include "test_tmpdir.h"

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    static char buf[8192];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static void test_round_trip(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/rt.tsv", dir);
    const char *names[] = {"mu", "z", "phi_pR"};
    const char *docs[] = {"1, friction coefficient", "1, contact number", NULL};
    /* High-entropy values, a negative NaN (glibc prints "-nan"), infinities,
     * a tiny number: everything the pipeline can produce. */
    double rows[3][3] = {{2.385e-3, 3.9751234567, 0.8395},
                         {-NAN, INFINITY, -INFINITY},
                         {1e300, -4.25e-310, 0.0}};
    jam_tsv_writer w;
    assert_int_equal(jam_tsv_open(&w, path), JAM_OK);
    jam_tsv_comment(&w, "tool: %s", "test_tsv");
    jam_tsv_comment(&w, "inputs: a.tsv\nb.tsv");   /* embedded newline */
    jam_tsv_columns(&w, 3, names, docs);
    for (int r = 0; r < 3; r++) jam_tsv_row(&w, rows[r]);
    assert_int_equal(jam_tsv_commit(&w), JAM_OK);
    assert_int_equal(count_entries(), 1);   /* no temporary left behind */

    const char *text = slurp(path);
    assert_non_null(strstr(text, "# col mu: 1, friction coefficient\n"));
    assert_null(strstr(text, "# col phi_pR"));
    assert_non_null(strstr(text, "\nnan\tinf\t-inf\n"));
    assert_null(strstr(text, "-nan"));
    assert_non_null(strstr(text, "0.002385\t3.975123457\t0.8395\n"));

    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_OK);
    assert_int_equal(t.ncols, 3);
    assert_int_equal(t.nrows, 3);
    assert_int_equal(jam_tsv_table_col(&t, "phi_pR"), 2);
    assert_int_equal(jam_tsv_table_col(&t, "nope"), -1);
    int col;
    assert_int_equal(jam_tsv_table_require_col(&t, path, "z", &col), JAM_OK);
    assert_int_equal(col, 1);
    assert_int_equal(jam_tsv_table_require_col(&t, path, "nope", &col),
                     JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "nope"));
    assert_string_equal(t.comment[0], "tool: test_tsv");
    assert_string_equal(t.comment[1], "inputs: a.tsv");
    assert_string_equal(t.comment[2], "b.tsv");
    assert_string_equal(t.comment[3], "col mu: 1, friction coefficient");
    assert_int_equal(t.ncomments, 5);
    assert_float_equal(jam_tsv_table_get(&t, 0, 0), 2.385e-3, 0);
    /* %.10g keeps 10 significant digits */
    assert_float_equal(jam_tsv_table_get(&t, 0, 1), 3.975123457, 0);
    assert_true(isnan(jam_tsv_table_get(&t, 1, 0)));
    assert_true(isinf(jam_tsv_table_get(&t, 1, 1)) && jam_tsv_table_get(&t, 1, 1) > 0);
    assert_true(isinf(jam_tsv_table_get(&t, 1, 2)) && jam_tsv_table_get(&t, 1, 2) < 0);
    assert_float_equal(jam_tsv_table_get(&t, 2, 0), 1e300, 0);
    jam_tsv_table_free(&t);
    assert_null(t.v);
}

static void test_reader_tolerances(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/crlf.tsv", dir);
    /* CRLF, a bare "#comment", blank lines, NaN spelled differently, and a
     * header-only table (zero rows is a valid table). */
    write_file(path, "#bare\r\n\r\na\tb\r\n1.5\tNaN\r\n\r\n-2\tInf\r\n");
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_OK);
    assert_int_equal(t.nrows, 2);
    assert_string_equal(t.comment[0], "bare");
    assert_string_equal(t.name[1], "b");
    assert_true(isnan(jam_tsv_table_get(&t, 0, 1)));
    assert_float_equal(jam_tsv_table_get(&t, 1, 0), -2.0, 0);
    jam_tsv_table_free(&t);

    write_file(path, "# only header\nx\ty\tz\n");
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_OK);
    assert_int_equal(t.nrows, 0);
    assert_int_equal(t.ncols, 3);
    jam_tsv_table_free(&t);
}

/* Each bad file must give JAM_ERR_INPUT with a message naming the file, the
 * line and the kind of problem. */
static void expect_input_error(const char *text, const char *line_tag,
                               const char *what)
{
    char path[512];
    snprintf(path, sizeof path, "%s/bad.tsv", dir);
    write_file(path, text);
    jam_tsv_table t;
    jam_clear_error();
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_ERR_INPUT);
    const char *msg = jam_last_error();
    assert_non_null(strstr(msg, path));
    if (line_tag) assert_non_null(strstr(msg, line_tag));
    assert_non_null(strstr(msg, what));
    assert_null(t.v);
    assert_int_equal(t.ncols, 0);
}

static void test_reader_errors(void **state)
{
    (void)state;
    expect_input_error("# c\na\tb\n1\t2\n3\n", ":4:", "ragged");
    expect_input_error("a\tb\n1\t2\t3\n", ":2:", "ragged");
    expect_input_error("a\tb\n1\t2x\n", ":2:", "not a number");
    expect_input_error("a\tb\n1\t\n", ":2:", "not a number");
    expect_input_error("# c\n1\t2\n", ":2:", "no header");
    expect_input_error("# only comments\n\n", NULL, "no header");
    expect_input_error("", NULL, "no header");
    expect_input_error("mu\tz\tmu\n", ":1:", "duplicate column");
    expect_input_error("mu\t\tz\n", ":1:", "empty name");

    jam_tsv_table t;
    char path[512];
    snprintf(path, sizeof path, "%s/does-not-exist.tsv", dir);
    assert_int_equal(jam_tsv_table_read(path, &t), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), "does-not-exist"));
}

static void test_abort_leaves_nothing(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/aborted.tsv", dir);
    const char *names[] = {"a"};
    double v = 1.0;
    jam_tsv_writer w;
    assert_int_equal(jam_tsv_open(&w, path), JAM_OK);
    jam_tsv_columns(&w, 1, names, NULL);
    jam_tsv_row(&w, &v);
    /* While writing, only the temporary exists, never the target. */
    char tmp[600];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    assert_int_equal(access(tmp, F_OK), 0);
    assert_int_not_equal(access(path, F_OK), 0);
    jam_tsv_abort(&w);
    assert_int_equal(count_entries(), 0);
    jam_tsv_abort(&w);   /* idempotent */

    /* An existing target survives an aborted rewrite untouched. */
    write_file(path, "a\n7\n");
    assert_int_equal(jam_tsv_open(&w, path), JAM_OK);
    jam_tsv_columns(&w, 1, names, NULL);
    jam_tsv_row(&w, &v);
    jam_tsv_abort(&w);
    assert_string_equal(slurp(path), "a\n7\n");
    assert_int_equal(count_entries(), 1);
    unlink(path);
}

/* A row written before the header cannot become a table: commit fails and
 * leaves nothing behind. */
static void test_row_before_header(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/misuse.tsv", dir);
    jam_tsv_writer w;
    double v = 2.5;
    assert_int_equal(jam_tsv_open(&w, path), JAM_OK);
    jam_tsv_row(&w, &v);
    assert_int_equal(jam_tsv_commit(&w), JAM_ERR_IO);
    assert_int_equal(count_entries(), 0);
}

static void test_open_failure(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/no/such/dir/x.tsv", dir);
    jam_tsv_writer w;
    assert_int_equal(jam_tsv_open(&w, path), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), "x.tsv.tmp."));
    jam_tsv_abort(&w);   /* safe on a writer that failed to open */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_round_trip, setup, teardown),
        cmocka_unit_test_setup_teardown(test_reader_tolerances, setup, teardown),
        cmocka_unit_test_setup_teardown(test_reader_errors, setup, teardown),
        cmocka_unit_test_setup_teardown(test_abort_leaves_nothing, setup, teardown),
        cmocka_unit_test_setup_teardown(test_row_before_header, setup, teardown),
        cmocka_unit_test_setup_teardown(test_open_failure, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
