/* test_targets.c — the targets file of jam_verify (src/analysis/targets.h): a
 * good file parsed field by field, the select forms and mu conditions, and
 * every way a file is refused (status and the message naming the line). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_targets"
#include "test_tmpdir.h"

#include "targets.h"

static const char header[] =
    "# a comment\n"
    "name\tvalue\ttol\ttol_by\ttable\tcolumn\terror\tstatus\tselect\twhere\thint\n";

/* Write HEADER then BODY to a file of the scratch folder; its path. */
static const char *write_file(const char *name, const char *head, const char *body)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(head, f);
    fputs(body, f);
    fclose(f);
    return path;
}

static void test_good_file(void **state)
{
    (void)state;
    const char *p = write_file("good.tsv", header,
        "z00\t3.975\t0.020\tpaper\tmuscale\tz00\tz00_se\ta_fit\trow\tFig. 4\tcheck a\n"
        "\n"
        "marg\t0\t0.05\tours\tzero\tdml0\tdml0_se\tdml_fit\tall,mu>0,mu<=0.1\ttext\th\n"
        "rat\t0.04\t0.01\tours\tpoints\trf\trf_se*t:n_real\t-\tmin_mu<=0.01,max_p>=5e-5\tx\ty\n");
    jam_target_list tl;
    assert_int_equal(jam_targets_read(p, &tl), JAM_OK);
    assert_int_equal(tl.n, 3);
    const jam_target *t = &tl.t[0];
    assert_string_equal(t->f[JAM_TF_NAME], "z00");
    assert_string_equal(t->f[JAM_TF_HINT], "check a");
    assert_int_equal(t->line, 3);
    assert_close(t->value, 3.975, 0);
    assert_close(t->tol, 0.020, 0);
    assert_int_equal(t->table, JAM_TABLE_MUSCALE);
    assert_int_equal(t->sel, JAM_SELECT_ROW);
    t = &tl.t[1];
    assert_int_equal(t->line, 5);
    assert_int_equal(t->table, JAM_TABLE_ZERO);
    assert_int_equal(t->sel, JAM_SELECT_ALL);
    assert_int_equal(t->ncond, 2);
    assert_int_equal(t->cond_op[0], JAM_MU_GT);
    assert_int_equal(t->cond_op[1], JAM_MU_LE);
    assert_close(t->cond_v[1], 0.1, 0);
    t = &tl.t[2];
    assert_int_equal(t->table, JAM_TABLE_POINTS);
    assert_int_equal(t->sel, JAM_SELECT_EXTREME);
    assert_int_equal(t->mu_dir, -1);
    assert_int_equal(t->p_dir, +1);
    assert_close(t->mu_lim, 0.01, 0);
    assert_close(t->p_lim, 5e-5, 0);
    jam_targets_free(&tl);
    assert_null(tl.t);
    assert_int_equal(tl.n, 0);
}

/* The columns may come in any order: they are found by name. */
static void test_columns_by_name(void **state)
{
    (void)state;
    const char *p = write_file("order.tsv",
        "hint\twhere\tselect\tstatus\terror\tcolumn\ttable\ttol_by\ttol\tvalue\tname\n",
        "h\tw\twmean\t-\t-\tc\tzero\tours\t0.5\t2\tn\n");
    jam_target_list tl;
    assert_int_equal(jam_targets_read(p, &tl), JAM_OK);
    assert_string_equal(tl.t[0].f[JAM_TF_NAME], "n");
    assert_close(tl.t[0].value, 2, 0);
    assert_close(tl.t[0].tol, 0.5, 0);
    assert_int_equal(tl.t[0].sel, JAM_SELECT_WMEAN);
    assert_int_equal(tl.t[0].ncond, 0);
    jam_targets_free(&tl);
}

/* The optional column counted: no marks a target shown, not counted;
 * without the column every target is counted. */
static void test_counted(void **state)
{
    (void)state;
    const char *p = write_file("counted.tsv",
        "name\tvalue\ttol\ttol_by\ttable\tcolumn\terror\tstatus\tselect\twhere\thint\tcounted\n",
        "m\t0\t0.05\tours\tzero\tdml0\tdml0_se\tdml_fit\tall\tw\th\tyes\n"
        "m_jump\t0\t0.05\tours\tzero\tdml_jump0\tdml_jump0_se\tdml_jump_fit\tall\tw\th\tno\n");
    jam_target_list tl;
    assert_int_equal(jam_targets_read(p, &tl), JAM_OK);
    assert_int_equal(tl.n, 2);
    assert_int_equal(tl.t[0].shown_only, 0);
    assert_int_equal(tl.t[1].shown_only, 1);
    jam_targets_free(&tl);
    p = write_file("uncounted.tsv", header, "m\t0\t0.05\tours\tzero\tdml0\t-\t-\tall\tw\th\n");
    assert_int_equal(jam_targets_read(p, &tl), JAM_OK);
    assert_int_equal(tl.t[0].shown_only, 0);
    jam_targets_free(&tl);
}

static void test_select(void **state)
{
    (void)state;
    jam_target t;
    assert_true(jam_targets_parse_select("row", &t));
    assert_int_equal(t.sel, JAM_SELECT_ROW);
    assert_true(jam_targets_parse_select("wmean,mu>=1,mu<100", &t));
    assert_int_equal(t.sel, JAM_SELECT_WMEAN);
    assert_int_equal(t.ncond, 2);
    assert_int_equal(t.cond_op[0], JAM_MU_GE);
    assert_int_equal(t.cond_op[1], JAM_MU_LT);
    assert_true(jam_targets_parse_select("max_mu>=10", &t));
    assert_int_equal(t.mu_dir, +1);
    assert_int_equal(t.p_dir, 0);
    assert_true(jam_targets_parse_select("min_p<=2e-5", &t));
    assert_int_equal(t.mu_dir, 0);
    assert_int_equal(t.p_dir, -1);
    /* refused: unknown words, no number, two mu choices, too many conditions */
    assert_false(jam_targets_parse_select("rows", &t));
    assert_false(jam_targets_parse_select("allx", &t));
    assert_false(jam_targets_parse_select("all,mu=1", &t));
    assert_false(jam_targets_parse_select("all,mu>x", &t));
    assert_false(jam_targets_parse_select("min_mu<=", &t));
    assert_false(jam_targets_parse_select("min_mu<=1,max_mu>=2", &t));
    assert_false(jam_targets_parse_select("min_p<=1,min_p<=2", &t));
    assert_false(jam_targets_parse_select("all,mu>1,mu>2,mu>3,mu>4,mu>5", &t));
    assert_false(jam_targets_parse_select("", &t));
}

static void test_row_kept(void **state)
{
    (void)state;
    jam_target t;
    assert_true(jam_targets_parse_select("all", &t));
    assert_true(jam_targets_row_kept(&t, -5));
    assert_true(jam_targets_parse_select("all,mu>0,mu<=0.1", &t));
    assert_false(jam_targets_row_kept(&t, 0));
    assert_true(jam_targets_row_kept(&t, 1e-3));
    assert_true(jam_targets_row_kept(&t, 0.1));
    assert_false(jam_targets_row_kept(&t, 0.1000001));
    assert_true(jam_targets_parse_select("all,mu>=1,mu<10", &t));
    assert_true(jam_targets_row_kept(&t, 1));
    assert_false(jam_targets_row_kept(&t, 10));
}

/* A file refused: STATUS, a message containing WANT, nothing allocated. */
static void refused(const char *head, const char *body, jam_status status, const char *want)
{
    const char *p = write_file("bad.tsv", head, body);
    jam_target_list tl = {(jam_target *)1, 7};
    assert_int_equal(jam_targets_read(p, &tl), status);
    if (!strstr(jam_last_error(), want))
        fail_msg("message '%s' lacks '%s'", jam_last_error(), want);
    assert_null(tl.t);
    assert_int_equal(tl.n, 0);
}

static void test_refused(void **state)
{
    (void)state;
    const char *ok = "n\t1\t0.1\tpaper\tzero\tc\t-\t-\trow\tw\th\n";
    refused("name\tvalue\ttol\n", ok, JAM_ERR_INPUT, "lacks column 'tol_by'");
    refused("", "", JAM_ERR_INPUT, "no header row");
    refused(header, "", JAM_ERR_INPUT, "no targets");
    refused(header, "n\t1\t0.1\n", JAM_ERR_INPUT, ":3: 3 fields, the header has 11");
    refused(header, "\t1\t0.1\tpaper\tzero\tc\t-\t-\trow\tw\th\n", JAM_ERR_INPUT, "empty name");
    refused(header, "n\tx\t0.1\tpaper\tzero\tc\t-\t-\trow\tw\th\n", JAM_ERR_INPUT,
            "value 'x' is not a number");
    refused(header, "n\t1\t0\tpaper\tzero\tc\t-\t-\trow\tw\th\n", JAM_ERR_INPUT,
            "tol '0' is not a number > 0");
    refused(header, "n\t1\t0.1\tme\tzero\tc\t-\t-\trow\tw\th\n", JAM_ERR_INPUT,
            "tol_by 'me'");
    refused(header, "n\t1\t0.1\tpaper\tzeros\tc\t-\t-\trow\tw\th\n", JAM_ERR_INPUT,
            "table 'zeros'");
    refused(header, "n\t1\t0.1\tpaper\tzero\tc\t-\t-\tfirst\tw\th\n", JAM_ERR_INPUT,
            "select 'first'");
    refused(header, "n\t1\t0.1\tpaper\tzero\tc\t\t-\trow\tw\th\n", JAM_ERR_INPUT,
            "empty column, error or status");
    refused("name\tvalue\ttol\ttol_by\ttable\tcolumn\terror\tstatus\tselect\twhere\thint\tcounted\n",
            "n\t1\t0.1\tpaper\tzero\tc\t-\t-\trow\tw\th\tshown\n", JAM_ERR_INPUT,
            ":2: counted 'shown' is neither 'yes' nor 'no'");
    /* a good row before a bad one: the good one is freed too */
    char two[256];
    snprintf(two, sizeof two, "%sm\t1\t0.1\tpaper\tzero\t\t-\t-\trow\tw\th\n", ok);
    refused(header, two, JAM_ERR_INPUT, ":4: empty column");

    jam_target_list tl;
    char missing[512];
    snprintf(missing, sizeof missing, "%s/none.tsv", dir);
    assert_int_equal(jam_targets_read(missing, &tl), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), "cannot open"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_file),
        cmocka_unit_test(test_columns_by_name),
        cmocka_unit_test(test_counted),
        cmocka_unit_test(test_select),
        cmocka_unit_test(test_row_kept),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
