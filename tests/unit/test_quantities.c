/* test_quantities.c — the table of per-packing quantities
 * (src/analysis/quantities.h) is well formed, and the layouts fixed at
 * compile time agree with it: every name once, each table's positions
 * 1, 2, ... without a gap or a repeat, a doc wherever a quantity appears,
 * each distance measured from an n_m the realization table has, and the
 * counts and positions of contact_stats.h, point_stats.h, extrapolate.h,
 * protocol_table.h and protocol_trend.h those of the table; the columns
 * the figures ask of points.tsv and zero.tsv, and the cost table's, are the
 * table's.  (That a row added to the table reaches every table:
 * test_quantity_added.c.) */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <string.h>

#include "contact_stats.h"
#include "extrapolate.h"
#include "point_stats.h"
#include "protocol_table.h"
#include "protocol_trend.h"
#include "quantities.h"
#include "study_table.h"

static void test_names_once(void **state)
{
    (void)state;
    int n;
    const jam_quantity *row = jam_quantity_rows(&n);
    assert_true(n > 0 && n <= JAM_QUANTITY_MAX);
    for (int a = 0; a < n; a++) {
        assert_non_null(row[a].name);
        assert_ptr_equal(jam_quantity_find(row[a].name), &row[a]);
        for (int b = a + 1; b < n; b++)
            if (!strcmp(row[a].name, row[b].name)) fail_msg("%s twice", row[a].name);
    }
    assert_null(jam_quantity_find("no such quantity"));
}

/* Positions 1..n in each table, each once, and in that order. */
static void test_positions(void **state)
{
    (void)state;
    const jam_quantity_table tab[] = {JAM_QT_POINT, JAM_QT_ZERO, JAM_QT_PROTOCOL};
    for (size_t t = 0; t < sizeof tab / sizeof *tab; t++) {
        const jam_quantity *q[JAM_QUANTITY_MAX];
        int n = jam_quantities(tab[t], q);
        assert_true(n > 0);
        for (int k = 0; k < n; k++) {
            int p = tab[t] == JAM_QT_POINT ? q[k]->point : tab[t] == JAM_QT_ZERO ? q[k]->zero
                                                                                 : q[k]->protocol;
            if (p != k + 1) fail_msg("table %zu: %s at %d, expected %d", t, q[k]->name, p, k + 1);
        }
    }
}

/* Where a quantity appears, it has the text that table prints. */
static void test_docs(void **state)
{
    (void)state;
    int n;
    const jam_quantity *row = jam_quantity_rows(&n);
    for (int k = 0; k < n; k++) {
        const jam_quantity *q = &row[k];
        if (q->kind != JAM_Q_DISTANCE) {
            assert_non_null(q->doc);
            assert_non_null(strstr(q->doc, ", "));   /* "unit, meaning" */
        }
        if (q->point) assert_true(q->point_doc && strstr(q->point_doc, ", "));
        if (q->zero) assert_true(q->zero_doc && q->beta_hertz > 0);
        if (q->protocol) assert_true(q->protocol_doc && strstr(q->protocol_doc, ", "));
        if (q->trend) assert_true(q->protocol > 0);
    }
}

/* A distance is z - 3 - an n_m of the stats row; optional as it is. */
static void test_distances(void **state)
{
    (void)state;
    int n, nd = 0;
    const jam_quantity *row = jam_quantity_rows(&n);
    for (int k = 0; k < n; k++) {
        if (row[k].kind != JAM_Q_DISTANCE) {
            assert_null(row[k].of);
            continue;
        }
        nd++;
        const jam_quantity *of = jam_quantity_find(row[k].of);
        assert_non_null(of);
        assert_true(of->kind == JAM_Q_REAL && !strncmp(of->name, "n_m", 3));
        assert_int_equal(row[k].optional, of->optional);
    }
    assert_int_equal(nd, 1 + JAM_CS_NRULE);   /* dml and one per counting rule */
}

/* The compile-time layouts are the table's. */
static void test_layouts(void **state)
{
    (void)state;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    assert_int_equal(jam_contact_stats_ncols(), JAM_CS_NCOLS);
    assert_string_equal(jam_contact_stats_col_name(0), "mu");
    assert_string_equal(jam_contact_stats_col_name(JAM_CS_NCOLS - 1), "jump");
    assert_null(jam_contact_stats_col_name(JAM_CS_NCOLS));
    assert_int_equal(jam_quantities(JAM_QT_POINT, q), JAM_PS_NX);
    for (int k = 0; k < JAM_CS_NRULE; k++) {
        char name[32];
        snprintf(name, sizeof name, "n_m_%s", jam_contact_stats_rule_name[k]);
        assert_string_equal(q[JAM_PS_X_RULE0 + k]->name, name);
        assert_string_equal(jam_extrapolate_x_name(JAM_EX_RULE_NM + k), name);
        snprintf(name, sizeof name, "dml_%s", jam_contact_stats_rule_name[k]);
        assert_string_equal(jam_extrapolate_x_name(JAM_EX_RULE_DML + k), name);
        snprintf(name, sizeof name, "d_%s", jam_contact_stats_rule_name[k]);
        assert_string_equal(jam_protocol_table_qname(4 + k), name);
    }
    assert_int_equal(jam_quantities(JAM_QT_ZERO, q), JAM_EXTRAPOLATE_NX);
    assert_int_equal(JAM_EXTRAPOLATE_NRULE, JAM_CS_NRULE);
    assert_string_equal(jam_extrapolate_x_name(JAM_EX_Z), "z");
    assert_string_equal(jam_extrapolate_x_name(JAM_EX_NM), "n_m");
    assert_string_equal(jam_extrapolate_x_name(JAM_EX_PHIP), "phi_pR");
    assert_string_equal(jam_extrapolate_x_name(JAM_EX_PHIM), "phi_mR");
    assert_string_equal(jam_extrapolate_x_name(JAM_EX_DML), "dml");
    assert_null(jam_extrapolate_x_name(JAM_EXTRAPOLATE_NX));
    assert_int_equal(jam_protocol_table_nq(), JAM_PROTOCOL_TABLE_NQ);
    assert_string_equal(jam_protocol_table_qname(0), "d");
    assert_null(jam_protocol_table_qname(JAM_PROTOCOL_TABLE_NQ));
    assert_int_equal(jam_quantities(JAM_QT_TREND, q), JAM_PROTOCOL_TREND_NQ);
    const char *trend[JAM_PROTOCOL_TREND_NQ] = {"d", "z", "n_m", "phi_pR"};
    for (int k = 0; k < JAM_PROTOCOL_TREND_NQ; k++)
        assert_string_equal(jam_quantity_protocol_name(q[k]), trend[k]);
}

/* NAME is a column of points.tsv: mu p_target n_real n_dropped, then
 * X X_se X_lo X_hi of each point quantity. */
static int is_point_column(const char *name)
{
    static const char *const fixed[] = {"mu", "p_target", "n_real", "n_dropped"};
    static const char *const suffix[] = {"", "_se", "_lo", "_hi"};
    for (size_t k = 0; k < sizeof fixed / sizeof *fixed; k++)
        if (!strcmp(name, fixed[k])) return 1;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int n = jam_quantities(JAM_QT_POINT, q);
    for (int k = 0; k < n; k++)
        for (size_t m = 0; m < sizeof suffix / sizeof *suffix; m++) {
            char col[96];
            snprintf(col, sizeof col, "%s%s", q[k]->name, suffix[m]);
            if (!strcmp(name, col)) return 1;
        }
    return 0;
}

/* NAME is a column of zero.tsv: mu n_p, then each zero quantity's fit. */
static int is_zero_column(const char *name)
{
    if (!strcmp(name, "mu") || !strcmp(name, "n_p")) return 1;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int n = jam_quantities(JAM_QT_ZERO, q);
    for (int k = 0; k < n; k++)
        for (int s = 0; s < JAM_EX_NPERX; s++) {
            char col[128];
            jam_extrapolate_col_name(col, sizeof col, q[k]->name, jam_extrapolate_suffix(s));
            if (!strcmp(name, col)) return 1;
        }
    return 0;
}

/* The figures read the scene tables by header name (figures/header.gp
 * stops a figure naming a missing column): every column a figure requires
 * of points.tsv (POINTS) or zero.tsv (ZERO) is one the quantity table
 * gives them.  Run from the repository root, as the tests are. */
static void test_figure_columns(void **state)
{
    (void)state;
    DIR *d = opendir("figures");
    if (!d) skip();
    struct dirent *e;
    int checked = 0;
    while ((e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len < 4 || strcmp(e->d_name + len - 3, ".gp")) continue;
        char path[512], line[2048];
        snprintf(path, sizeof path, "figures/%s", e->d_name);
        FILE *f = fopen(path, "r");
        assert_non_null(f);
        while (fgets(line, sizeof line, f)) {
            const char *call = strstr(line, "\"header.gp\" ");
            if (!call) continue;
            call += strlen("\"header.gp\" ");
            int points = !strncmp(call, "POINTS \"", 8), zero = !strncmp(call, "ZERO \"", 6);
            if (!points && !zero) continue;   /* another table (fig4's MUSCALE) */
            char *list = strchr(call, '"') + 1, *end = strchr(list, '"');
            assert_non_null(end);
            *end = '\0';
            for (char *w = strtok(list, " "); w; w = strtok(NULL, " ")) {
                if (points ? !is_point_column(w) : !is_zero_column(w))
                    fail_msg("%s asks %s for column %s, which the quantity table does not give",
                             path, points ? "points.tsv" : "zero.tsv", w);
                checked++;
            }
        }
        fclose(f);
    }
    closedir(d);
    assert_true(checked >= 20);   /* fig1, fig3, fig4 ask for that many */
}

/* The cost table (study_table.h) spells its quantities in its header: they
 * are the protocol tables' quantities with a required column of their own
 * (z n_m phi_pR), each as X X_se and dX dX_se. */
static void test_cost_table_columns(void **state)
{
    (void)state;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int n = jam_quantities(JAM_QT_PROTOCOL, q), found = 0;
    for (int k = 0; k < n; k++) {
        if (q[k]->optional || q[k]->kind == JAM_Q_DISTANCE) continue;
        char want[2][80];
        snprintf(want[0], sizeof want[0], "\t%s\t%s_se\t", q[k]->name, q[k]->name);
        snprintf(want[1], sizeof want[1], "\td%s\td%s_se", q[k]->name, q[k]->name);
        for (int m = 0; m < 2; m++)
            if (!strstr(jam_study_table_cost_header, want[m]))
                fail_msg("the cost header has no '%s'", want[m]);
        assert_string_equal(jam_study_table_cols[found], q[k]->name);
        found++;
    }
    assert_int_equal(found, 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_once),
        cmocka_unit_test(test_positions),
        cmocka_unit_test(test_docs),
        cmocka_unit_test(test_distances),
        cmocka_unit_test(test_layouts),
        cmocka_unit_test(test_figure_columns),
        cmocka_unit_test(test_cost_table_columns),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
