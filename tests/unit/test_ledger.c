/* test_ledger.c — the results ledger's records (src/studies/ledger.h): a record
 * written and read back is the same; restored, it aggregates to the same
 * C(m), P(m), scatter and point row as the statistics it came from; a
 * malformed, damaged (checksum), duplicated or misplaced record and a
 * header of other columns are refused naming file, line and packing; the
 * head admits the code it names. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aggregate.h"
#include "contact_stats.h"
#include "ledger.h"
#include "point_stats.h"
#include "strhash.h"

#define TEST_TMPDIR_NAME "test_ledger"
#include "test_tmpdir.h"

#define PK "points/mu_0.1/p_1e-3/r00.h5"
/* fields of a row: path ... cpu_s, a:, s:, d:, d:jump_reason, m_count, scatter */
#define F_REASON (6 + 5 + JAM_CS_NCOLS + JAM_CS_NDIAG)
#define F_COUNTS (F_REASON + 1)
#define F_SCATTER (F_REASON + 2)

/* Statistics as jam_extract leaves them: 5 particles, one rattler, 4
 * network contacts (one fully mobilised, one just below the cut). */
static void fake_stats(jam_contact_stats *st)
{
    memset(st, 0, sizeof *st);
    st->par = jam_contact_stats_defaults();
    st->mu = 0.1;
    st->p_target = 1e-3;
    st->pressure = 1.0000000001e-3;
    st->converged = 1;
    st->realization = 0;
    st->n = 5;
    st->nc_all = 5;
    st->n_i = 4;
    st->n_c = 4;
    st->n_rattlers = 1;
    st->z = 2.0;
    st->rattler_fraction = 0.2;
    st->phi_pR = 0.8123456789012345;
    st->phi_mR = 0.7;
    st->mobilisation_defined = 1;
    st->mean_fn = 1e-3 / 3;
    st->n_m_nm = 1;
    st->n_m = 0.25;
    st->n_m_count[0] = st->n_m_count[1] = st->n_m_count[2] = 1;
    st->n_m_count[3] = st->n_m_count[4] = 2;
    /* the counting rules, the jump NaN with its reason (4 contacts) */
    for (int k = 0; k < JAM_CS_NEPS; k++)
        st->n_m_rule[k] = st->n_m_count[k] / 4.0;
    st->jump = st->n_m_rule[JAM_CS_RULE_JUMP] = NAN;
    snprintf(st->jump_why, sizeof st->jump_why, "%s",
             "fewer than 10 network contacts with 0.2 <= m <= 0.9");
    st->max_m = 1.0;
    st->iso_bound = 3.25;
    st->iso_margin = -1.25;
    st->mean_fn_all = 0.1 / 3;
    st->net_index = calloc(4, sizeof *st->net_index);
    st->m = malloc(4 * sizeof *st->m);
    st->fn_norm = malloc(4 * sizeof *st->fn_norm);
    st->ft_mu_norm = malloc(4 * sizeof *st->ft_mu_norm);
    st->rattler = calloc(5, 1);
    double m[4] = {0.2, 0.9999985, 1.0, 0.0}, fn[4] = {1 / 3.0, 1.1, 2.0 / 7, 1e-7 / 3};
    for (int c = 0; c < 4; c++) {
        st->net_index[c] = c;
        st->m[c] = m[c];
        st->fn_norm[c] = fn[c];
        st->ft_mu_norm[c] = (c % 2 ? -1 : 1) * m[c] * fn[c];
    }
    st->rattler[4] = 1;
}

static void fake_record(jam_ledger_record *r, const char *path, int keep_scatter)
{
    jam_contact_stats st;
    fake_stats(&st);
    memset(r, 0, sizeof *r);
    assert_int_equal(jam_ledger_record_from_stats(&st, keep_scatter, r), JAM_OK);
    jam_contact_stats_free(&st);
    snprintf(r->path, sizeof r->path, "%s", path);
    memset(r->content, 'a', 64);
    snprintf(r->stamp, sizeof r->stamp, "0123456789abcdef");
    snprintf(r->code, sizeof r->code, "src-0123456789ab");
    r->steps = 12345;
    r->cpu_s = 1.5;
}

static void write_one(const char *block, const char *path, int keep_scatter)
{
    jam_ledger_block b = {0};
    jam_ledger_record r;
    fake_record(&r, path, keep_scatter);
    assert_int_equal(jam_ledger_block_add(&b, &r), JAM_OK);
    assert_int_equal(jam_ledger_block_write(block, &b), JAM_OK);
    jam_ledger_block_free(&b);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char *buf = calloc(1, 1 << 20);
    size_t n = fread(buf, 1, (1 << 20) - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static void spit(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

/* Replace field K (0-based) of the record row of PATH by VALUE and give the
 * row a correct checksum again (a well-formed but wrong row). */
static void edit_field(const char *block, int k, const char *value)
{
    char *text = slurp(block), *row = strstr(text, "\n" PK "\t") + 1, out[1 << 16];
    char *end = strchr(row, '\n'), *last = end;
    while (*--last != '\t')
        ;
    size_t n = 0;
    const char *p = row;
    for (int i = 0; p < last; i++) {
        const char *q = strchr(p, '\t');
        n += (size_t)snprintf(out + n, sizeof out - n, "%s%.*s", i ? "\t" : "",
                              i == k ? (int)strlen(value) : (int)(q - p), i == k ? value : p);
        p = q + 1;
    }
    uint64_t h = jam_strhash_bytes(JAM_STRHASH_SEED, out, n);
    FILE *f = fopen(block, "w");
    fprintf(f, "%.*s%s\t%016" PRIx64 "%s", (int)(row - text), text, out, h, end);
    fclose(f);
    free(text);
}

static void expect_refused(const char *block, const char *what)
{
    jam_ledger_block b;
    assert_int_equal(jam_ledger_block_read(block, 0, &b), JAM_ERR_INPUT);
    if (!strstr(jam_last_error(), what) || !strstr(jam_last_error(), block)) {
        print_error("message '%s' lacks '%s' or the file\n", jam_last_error(), what);
        fail();
    }
    assert_int_equal(b.n, 0);
}

static void test_roundtrip(void **state)
{
    (void)state;
    char block[300];
    snprintf(block, sizeof block, "%s/r00.tsv", dir);
    write_one(block, PK, 1);
    jam_ledger_block b;
    assert_int_equal(jam_ledger_block_read(block, 0, &b), JAM_OK);
    assert_int_equal(b.n, 1);
    jam_ledger_record want;
    fake_record(&want, PK, 1);
    const jam_ledger_record *got = jam_ledger_block_find(&b, PK);
    assert_non_null(got);
    char why[256] = "";
    assert_true(jam_ledger_record_same(&want, got, why, sizeof why));
    assert_int_equal(got->steps, 12345);
    assert_true(got->cpu_s == 1.5);
    assert_true(got->st.phi_pR == 0.8123456789012345);   /* every bit */
    /* the counting-rule columns by name, the jump's reason as its text */
    assert_int_equal(got->st.n_m_count[4], 2);
    assert_true(got->st.n_m_rule[3] == 0.5 && isnan(got->st.jump) &&
                isnan(got->st.n_m_rule[JAM_CS_RULE_JUMP]));
    assert_string_equal(got->st.jump_why, "fewer than 10 network contacts with 0.2 <= m <= 0.9");
    /* the counts on the aggregation's grid: 0.2, just below 1 - 1e-6, 1, 0 */
    assert_int_equal(got->st.m_count_bins, JAM_PS_DEFAULT_BINS);
    assert_true(got->st.m_count[0] == 1 && got->st.m_count[40] == 1 &&
                got->st.m_count[199] == 1 && got->st.m_count[200] == 1);
    /* the samples as scatter.tsv prints them */
    assert_true(got->st.fn_norm[0] == 0.3333333333 && got->st.fn_norm[3] == 3.333333333e-08);
    /* a changed statistic is named */
    want.st.z = 2.5;
    assert_false(jam_ledger_record_same(&want, got, why, sizeof why));
    assert_non_null(strstr(why, "s:z = 2.5"));
    want.st.z = got->st.z;
    assert_true(jam_ledger_record_same(&want, got, why, sizeof why));
    snprintf(want.st.jump_why, sizeof want.st.jump_why, "other");
    assert_false(jam_ledger_record_same(&want, got, why, sizeof why));
    assert_non_null(strstr(why, "jump reason 'other'"));
    jam_ledger_record_free(&want);
    jam_ledger_block_free(&b);
}

/* Restored statistics aggregate as the statistics they came from. */
static void test_restore_aggregates_alike(void **state)
{
    (void)state;
    char block[300], orig[300], h5[300], tsv[300], tsv0[300];
    snprintf(block, sizeof block, "%s/r00.tsv", dir);
    snprintf(orig, sizeof orig, "%s/orig.stats.h5", dir);
    snprintf(h5, sizeof h5, "%s/r00.stats.h5", dir);
    snprintf(tsv, sizeof tsv, "%s/r00.stats.tsv", dir);
    snprintf(tsv0, sizeof tsv0, "%s/orig.stats.tsv", dir);
    jam_contact_stats st;
    fake_stats(&st);
    assert_int_equal(jam_contact_stats_write(orig, &st, "r00.h5"), JAM_OK);
    assert_int_equal(jam_contact_stats_write_tsv(tsv0, "r00.h5", "src-0123456789ab", &st), JAM_OK);
    jam_contact_stats_free(&st);
    write_one(block, PK, 1);
    jam_ledger_block b;
    assert_int_equal(jam_ledger_block_read(block, 0, &b), JAM_OK);
    assert_int_equal(jam_ledger_record_restore(&b.rec[0], h5, tsv, "r00.h5"), JAM_OK);
    jam_ledger_block_free(&b);
    char *t0 = slurp(tsv0), *t1 = slurp(tsv);
    assert_string_equal(t0, t1);   /* the table, byte for byte */
    assert_non_null(strstr(t1, "\n# jump: nan: fewer than 10 network contacts"));
    assert_non_null(strstr(t1, "\tn_m_jump\tjump\n"));
    free(t0);
    free(t1);
    jam_contact_stats back;
    assert_int_equal(jam_contact_stats_read(h5, &back), JAM_OK);
    assert_non_null(back.m_count);
    assert_null(back.m);
    assert_string_equal(back.jump_why, "fewer than 10 network contacts with 0.2 <= m <= 0.9");
    assert_true(back.n_m_rule[4] == 0.5 && isnan(back.jump));
    jam_contact_stats_free(&back);

    jam_point_stats_params par = jam_point_stats_defaults();
    jam_point_stats a, c;
    const char *in_a[1] = {orig}, *in_c[1] = {h5};
    assert_int_equal(jam_point_stats_aggregate(1, in_a, &par, &a), JAM_OK);
    assert_int_equal(jam_point_stats_aggregate(1, in_c, &par, &c), JAM_OK);
    assert_int_equal(jam_point_stats_cm_rows(&a), jam_point_stats_cm_rows(&c));
    for (int k = 0; k < jam_point_stats_cm_rows(&a); k++) {
        double m1, c1, p1, m2, c2, p2;
        jam_point_stats_cm_row(&a, k, &m1, &c1, &p1);
        jam_point_stats_cm_row(&c, k, &m2, &c2, &p2);
        assert_true(m1 == m2 && c1 == c2 && p1 == p2);
    }
    for (int j = 0; j < JAM_PS_NX; j++)
        assert_true(a.x[j].mean == c.x[j].mean || (isnan(a.x[j].mean) && isnan(c.x[j].mean)));
    assert_int_equal(a.n_scatter, c.n_scatter);
    for (long k = 0; k < a.n_scatter; k++) {
        char x[32], y[32];
        snprintf(x, sizeof x, "%.10g", a.sc_fn[k]);
        snprintf(y, sizeof y, "%.10g", c.sc_fn[k]);
        assert_string_equal(x, y);
    }
    jam_point_stats_free(&a);
    jam_point_stats_free(&c);

    /* without the samples: the counts aggregate alike, no scatter */
    write_one(block, PK, 0);
    assert_int_equal(jam_ledger_block_read(block, 0, &b), JAM_OK);
    assert_int_equal(jam_ledger_record_restore(&b.rec[0], h5, tsv, "r00.h5"), JAM_OK);
    jam_ledger_block_free(&b);
    assert_int_equal(jam_point_stats_aggregate(1, in_c, &par, &c), JAM_OK);
    assert_int_equal(c.n_scatter, 0);
    assert_int_equal(c.n_pooled, 4);
    jam_point_stats_free(&c);
    /* a grid other than the counts' is refused, naming the file */
    par.nbins = 100;
    assert_int_equal(jam_point_stats_aggregate(1, in_c, &par, &c), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "counts in 200 bins"));
}

static void test_damaged(void **state)
{
    (void)state;
    char block[300];
    snprintf(block, sizeof block, "%s/r00.tsv", dir);
    write_one(block, PK, 0);
    char *text = slurp(block), *row = strstr(text, "\n" PK "\t") + 1;
    char *tab = strstr(row, "\t12345\t");
    tab[1] = '2';   /* steps 22345: the row's checksum no longer agrees */
    spit(block, text);
    free(text);
    expect_refused(block, "record " PK ": its checksum");
}

static void test_malformed(void **state)
{
    (void)state;
    char block[300];
    snprintf(block, sizeof block, "%s/r00.tsv", dir);
    struct { int field; const char *value, *what; } bad[] = {
        {0, "points/mu_0.1/r00.h5", "is not points/mu_<mu>/p_<p>/rNN.h5"},
        {1, "abc", "content_sha256 'abc' is malformed"},
        {4, "1.5", "steps '1.5' is not a count"},
        {6 + 5 + 4, "x", "s:N 'x' is not a number"},
        {6 + 5 + 4, "3", "inconsistent counts"},
        {F_REASON, "a\001b", "d:jump_reason has a control character"},
        {F_COUNTS, "1,2", "m_count: too few bins"},
        {F_SCATTER, "z10:QUJD", "scatter field: not the zlib stream"},
        {F_SCATTER, "z10:Q!JD", "bad base64"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        write_one(block, PK, 1);
        edit_field(block, bad[i].field, bad[i].value);
        expect_refused(block, bad[i].what);
    }
    /* one field too few (the checksum made right): named */
    write_one(block, PK, 0);
    char *text = slurp(block), *row = strstr(text, "\n" PK "\t") + 1;
    char *t = strchr(row, '\t');
    memmove(t, strchr(t + 1, '\t'), strlen(strchr(t + 1, '\t')) + 1);
    spit(block, text);
    free(text);
    edit_field(block, 0, PK);
    expect_refused(block, "fields, the header has");
}

static void test_duplicate_and_misplaced(void **state)
{
    (void)state;
    char block[300];
    snprintf(block, sizeof block, "%s/r00.tsv", dir);
    jam_ledger_block b = {0};
    jam_ledger_record r;
    for (int k = 0; k < 2; k++) {
        fake_record(&r, PK, 0);
        assert_int_equal(jam_ledger_block_add(&b, &r), JAM_OK);
    }
    assert_int_equal(jam_ledger_block_write(block, &b), JAM_OK);
    jam_ledger_block_free(&b);
    expect_refused(block, "record " PK ": also on line");
    write_one(block, "points/mu_0.1/p_1e-3/r01.h5", 0);
    expect_refused(block, "not of realization 0");
}

static void test_header_and_missing(void **state)
{
    (void)state;
    char block[300];
    snprintf(block, sizeof block, "%s/r00.tsv", dir);
    jam_ledger_block b;
    assert_int_equal(jam_ledger_block_read(block, 1, &b), JAM_OK);   /* no file: empty */
    assert_int_equal(b.n, 0);
    assert_int_equal(jam_ledger_block_read(block, 0, &b), JAM_ERR_IO);
    write_one(block, PK, 0);
    char *text = slurp(block), *h = strstr(text, "\ts:z\t");
    memcpy(h, "\ts:Z\t", 5);   /* a column this code does not write */
    spit(block, text);
    free(text);
    expect_refused(block, "column 's:Z' is not one this code writes");
    spit(block, "# nothing\n");
    expect_refused(block, "no header row");
}

static void test_head(void **state)
{
    (void)state;
    char sub[300];
    snprintf(sub, sizeof sub, "%s/ledger", dir);
    jam_ledger_head h;
    assert_int_equal(jam_ledger_head_read(sub, 1, &h), JAM_OK);
    assert_int_equal(h.n, 0);
    assert_int_equal(jam_ledger_head_admit(sub, "tiny", "src-a", "sim1", "the first records"), JAM_OK);
    assert_int_equal(jam_ledger_head_admit(sub, "tiny", "src-b", "sim1", "checked"), JAM_OK);
    assert_int_equal(jam_ledger_head_read(sub, 0, &h), JAM_OK);
    assert_string_equal(h.scene, "tiny");
    assert_true(jam_ledger_head_admits(&h, "src-a", "sim1") && jam_ledger_head_admits(&h, "src-b", "sim1"));
    assert_false(jam_ledger_head_admits(&h, "src-a", "sim2"));
    assert_int_equal(jam_ledger_head_admit(sub, "paper", "src-c", "sim1", "x"), JAM_ERR_INPUT);
    char head[320];
    snprintf(head, sizeof head, "%s/LEDGER", sub);
    spit(head, "scene\ttiny\nadmit\tsrc-a\n");
    assert_int_equal(jam_ledger_head_read(sub, 0, &h), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "LEDGER:2"));
    unlink(head);
    rmdir(sub);
}

static void test_paths(void **state)
{
    (void)state;
    assert_int_equal(jam_ledger_path_realization("points/mu_0.1/p_1e-3/r07.h5"), 7);
    assert_int_equal(jam_ledger_path_realization("points/mu_0.1/p_1e-3/r07.stats.h5"), -1);
    assert_int_equal(jam_ledger_path_realization("mu_0.1/p_1e-3/r07.h5"), -1);
    assert_int_equal(jam_ledger_path_realization("points/mu_0.1/r07.h5"), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_roundtrip, setup, teardown),
        cmocka_unit_test_setup_teardown(test_restore_aggregates_alike, setup, teardown),
        cmocka_unit_test_setup_teardown(test_damaged, setup, teardown),
        cmocka_unit_test_setup_teardown(test_malformed, setup, teardown),
        cmocka_unit_test_setup_teardown(test_duplicate_and_misplaced, setup, teardown),
        cmocka_unit_test_setup_teardown(test_header_and_missing, setup, teardown),
        cmocka_unit_test_setup_teardown(test_head, setup, teardown),
        cmocka_unit_test(test_paths),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
