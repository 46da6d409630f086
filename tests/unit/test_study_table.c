/* test_study_table.c — study_table.c on scenes built by hand, each row
 * rendered into a memory stream and read back by header name against
 * hand-computed values:
 *   cost: means and s.e. over the converged realizations only, cost over
 *   every packing with a finish event (a dropped one included), the d*
 *   columns paired by realization (a realization missing or unconverged on
 *   either side left out), stamp parameters (absent: nan), no reference
 *   point: no pairs; the row order (series, then point by mu numerically,
 *   then level);
 *   damping: f_m = N_m_1e-6 / N_c, iso = z - 3 - n_m, the collapsed count,
 *   n_m min/max, differences of the means with s.e. in quadrature, 0 for
 *   the reference itself, nan without a reference point, the damping_
 *   prefix dropped; the summary of a point with nothing converged. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study.h"
#include "study_table.h"

#define NF 64      /* more fields than either table has */

typedef struct {
    char *buf;
    char *field[NF];
    int n;
} split;

/* Split one line (no trailing newline) into its tab-separated fields. */
static void split_line(split *s, const char *line)
{
    s->buf = strdup(line);
    assert_non_null(s->buf);
    s->n = 0;
    for (char *p = s->buf, *tab; s->n < NF; p = tab + 1) {
        s->field[s->n++] = p;
        if (!(tab = strchr(p, '\t'))) break;
        *tab = '\0';
    }
}

/* A memory stream a call writes one row into. */
typedef struct {
    char *buf;
    size_t len;
    FILE *f;
} mem;

static FILE *mem_open(mem *m)
{
    m->buf = NULL;
    m->len = 0;
    m->f = open_memstream(&m->buf, &m->len);
    assert_non_null(m->f);
    return m->f;
}

/* The row written, as one line without its newline (free m->buf after). */
static const char *mem_row(mem *m)
{
    fclose(m->f);
    assert_true(m->len > 0 && m->buf[m->len - 1] == '\n');
    m->buf[m->len - 1] = '\0';
    assert_null(strchr(m->buf, '\n'));   /* one row */
    return m->buf;
}

/* The point (mu, p) = (0.1, 2e-5) with N realizations REAL and NPAR stamp values. */
static jam_study_point point01(int n, jam_study_realization *real, int npar, char **name, double *value)
{
    return (jam_study_point){.key = "0.1|2e-05", .mu = 0.1, .p_target = 2e-5, .n = n, .real = real,
                             .npar = npar, .par_name = name, .par_value = value};
}

/* Column NAME of ROW, where HEADER names the columns: WANT to the 10
 * significant digits written ("nan" for NaN). */
static void check(const char *header, const char *row, const char *name, double want)
{
    split h, r;
    split_line(&h, header);
    split_line(&r, row);
    assert_int_equal(h.n, r.n);   /* as many fields as the header names */
    int c = -1;
    for (int i = 0; i < h.n; i++)
        if (strcmp(h.field[i], name) == 0) c = i;
    if (c < 0) fail_msg("no column %s", name);
    if (isnan(want)) {
        if (strcmp(r.field[c], "nan") != 0) fail_msg("%s = %s, want nan", name, r.field[c]);
    } else {
        double got = strtod(r.field[c], NULL);
        if (!(fabs(got - want) <= 1e-9 * fabs(want) + 1e-15))
            fail_msg("%s = %s, want %.12g", name, r.field[c], want);
    }
    free(h.buf);
    free(r.buf);
}

/* Field COL of ROW is the text WANT. */
static void check_text(const char *row, int col, const char *want)
{
    split r;
    split_line(&r, row);
    assert_true(col < r.n);
    assert_string_equal(r.field[col], want);
    free(r.buf);
}

typedef struct {
    const char *name;
    double want;
} want;

static void check_all(const char *header, const char *row, const want *w, size_t n)
{
    for (size_t k = 0; k < n; k++) check(header, row, w[k].name, w[k].want);
}

/* ------------------------------------------------------------------ cost */

/* Level: r0, r1, r3 converged (z 4.0 4.2 4.4, n_m 0.5 0.3 0.1, phi_pR
 * 0.80 0.82 0.84), r2 not; finish events for r0-r2 (cpu 2 4 6, steps 100
 * 300 500, wall 3 5 7), none for r3.  Reference: r0-r2 converged, no r3. */
static double lv0[] = {4.0, 0.5, 0.80}, lv1[] = {4.2, 0.3, 0.82}, lv2[] = {NAN, NAN, NAN},
              lv3[] = {4.4, 0.1, 0.84};
static jam_study_realization lvr[] = {
    {.r = 0, .converged = 1, .v = lv0, .has_cost = 1, .steps = 100, .cpu_s = 2, .wall_s = 3},
    {.r = 1, .converged = 1, .v = lv1, .has_cost = 1, .steps = 300, .cpu_s = 4, .wall_s = 5},
    {.r = 2, .converged = 0, .v = lv2, .has_cost = 1, .steps = 500, .cpu_s = 6, .wall_s = 7},
    {.r = 3, .converged = 1, .v = lv3}};
static double rf0[] = {3.9, 0.45, 0.79}, rf1[] = {4.0, 0.35, 0.80}, rf2[] = {4.1, 0.2, 0.81};
static jam_study_realization rfr[] = {
    {.r = 0, .converged = 1, .v = rf0}, {.r = 1, .converged = 1, .v = rf1}, {.r = 2, .converged = 1, .v = rf2}};
static char *cost_par_name[] = {"tol_force", "hold_steps"};
static double cost_par_value[] = {1e-5, 10000};

static void test_cost_row(void **state)
{
    (void)state;
    jam_study_point pt = point01(4, lvr, 2, cost_par_name, cost_par_value), rp = point01(3, rfr, 0, NULL, NULL);
    jam_study_scene lv = {.name = "lvl", .npoints = 1, .point = &pt};
    jam_study_scene rf = {.name = "ref", .npoints = 1, .point = &rp};
    mem m;
    jam_study_table_cost_row(mem_open(&m), "tol", &lv, &rf, &pt, &rp);
    const char *row = mem_row(&m), *h = jam_study_table_cost_header;
    check_text(row, 0, "tol");
    check_text(row, 1, "lvl");
    check_text(row, 2, "ref");
    const double s3 = sqrt(3.0);
    const want col[] = {
        {"mu", 0.1}, {"p_target", 2e-5}, {"tol_force", 1e-5}, {"tol_ke", NAN}, {"hold_steps", 10000},
        {"dt_fraction", NAN}, {"n_real", 3}, {"n_dropped", 1},
        /* r0, r1, r3: sd 0.2, 0.2, 0.02 */
        {"z", 4.2}, {"z_se", 0.2 / s3}, {"n_m", 0.3}, {"n_m_se", 0.2 / s3},
        {"phi_pR", 0.82}, {"phi_pR_se", 0.02 / s3},
        /* r0, r1, r2 (r2 dropped but its time was spent; r3 has no event) */
        {"cpu_s", 4}, {"cpu_s_se", 2 / s3}, {"wall_s", 5}, {"steps", 300}, {"steps_se", 200 / s3},
        /* r0, r1 only (r2 dropped in the level, r3 not in the reference):
         * dz 0.1 0.2, dn_m 0.05 -0.05, dphi 0.01 0.02; s.e. = |a - b| / 2 */
        {"n_paired", 2}, {"dz", 0.15}, {"dz_se", 0.05}, {"dn_m", 0}, {"dn_m_se", 0.05},
        {"dphi_pR", 0.015}, {"dphi_pR_se", 0.005}};
    check_all(h, row, col, sizeof col / sizeof col[0]);
    free(m.buf);

    /* no reference point: the level's own columns, no pairs */
    jam_study_table_cost_row(mem_open(&m), "tol", &lv, &rf, &pt, NULL);
    const want unpaired[] = {{"z", 4.2}, {"n_paired", 0}, {"dz", NAN}, {"dphi_pR_se", NAN}};
    check_all(h, mem_row(&m), unpaired, 4);
    free(m.buf);
}

/* Three levels of two series over points mu = 0.1, 1, 10 (10 listed first:
 * the order is numeric, "10" < "1" as text is not it). */
static void test_cost_order(void **state)
{
    (void)state;
    static double v[] = {4, 0.5, 0.8};
    jam_study_realization re = {.r = 0, .converged = 1, .v = v};
    jam_study_point p10 = {.key = "10|2e-05", .mu = 10, .p_target = 2e-5, .n = 1, .real = &re};
    jam_study_point p01 = {.key = "0.1|2e-05", .mu = 0.1, .p_target = 2e-5, .n = 1, .real = &re};
    jam_study_point p1 = {.key = "1|2e-05", .mu = 1, .p_target = 2e-5, .n = 1, .real = &re};
    jam_study_point l1p[] = {p10, p01}, l2p[] = {p01}, l3p[] = {p1, p01}, rp[] = {p01, p1, p10};
    jam_study_scene l1 = {.name = "L1", .npoints = 2, .point = l1p};
    jam_study_scene l2 = {.name = "L2", .npoints = 1, .point = l2p};
    jam_study_scene l3 = {.name = "L3", .npoints = 2, .point = l3p};
    jam_study_scene r = {.name = "R", .npoints = 3, .point = rp};
    const char *ser[] = {"tol", "dt", "tol"};
    jam_study_scene *lv[] = {&l1, &l2, &l3}, *rf[] = {&r, &r, &r};
    mem m;
    jam_study_table_cost_rows(mem_open(&m), 3, ser, lv, rf);
    fclose(m.f);
    static const char *const order[] = {"tol\tL1\tR\t0.1\t", "tol\tL3\tR\t0.1\t", "tol\tL3\tR\t1\t",
                                       "tol\tL1\tR\t10\t", "dt\tL2\tR\t0.1\t"};
    const char *line = m.buf;
    for (int i = 0; i < 5; i++) {
        assert_non_null(line);
        if (strncmp(line, order[i], strlen(order[i])) != 0) fail_msg("row %d: %.20s, want %s", i, line, order[i]);
        char one[1024];
        snprintf(one, sizeof one, "%.*s", (int)strcspn(line, "\n"), line);
        check(jam_study_table_cost_header, one, "n_paired", 1);   /* paired with R */
        line = strchr(line, '\n');
        line = line && line[1] ? line + 1 : NULL;
    }
    assert_null(line);
    free(m.buf);
}

/* --------------------------------------------------------------- damping */

/* v[]: z, n_m, phi_pR, rattler_fraction, N_c, N_m_1e-6.
 * Scene damping_x: r0 (f_m 0.4, iso 0.5), r1 (f_m 0.01 < 0.02: collapsed,
 * iso 0.1) converged, r2 not; cpu 1 3 5, steps 10 30 50.
 * Reference: z 3.7 3.9, n_m 0.4 0.6, f_m 0.2 0.4, phi_pR 0.78 0.80. */
static double dx0[] = {4.0, 0.5, 0.80, 0.04, 1000, 400}, dx1[] = {3.8, 0.7, 0.82, 0.06, 1000, 10},
              dx2[] = {NAN, NAN, NAN, NAN, NAN, NAN};
static jam_study_realization dxr[] = {
    {.r = 0, .converged = 1, .v = dx0, .has_cost = 1, .steps = 10, .cpu_s = 1},
    {.r = 1, .converged = 1, .v = dx1, .has_cost = 1, .steps = 30, .cpu_s = 3},
    {.r = 2, .converged = 0, .v = dx2, .has_cost = 1, .steps = 50, .cpu_s = 5}};
static double dr0[] = {3.7, 0.4, 0.78, 0.05, 500, 100}, dr1[] = {3.9, 0.6, 0.80, 0.05, 500, 200};
static jam_study_realization drr[] = {{.r = 0, .converged = 1, .v = dr0}, {.r = 1, .converged = 1, .v = dr1}};
static char *damp_par_name[] = {"damp_initial", "damp_final", "damp_switch_ke"};
static double damp_par_value[] = {0.01, 0.05, 0.1};

static void test_damping_row(void **state)
{
    (void)state;
    jam_study_point pt = point01(3, dxr, 3, damp_par_name, damp_par_value), rp = point01(2, drr, 0, NULL, NULL);
    jam_study_scene s = {.name = "damping_x", .npoints = 1, .point = &pt};
    jam_study_scene ref = {.name = "damping_ref", .npoints = 1, .point = &rp};
    mem m;
    jam_study_table_damping_row(mem_open(&m), &s, &pt, &ref, &rp);
    const char *row = mem_row(&m), *h = jam_study_table_damping_header;
    check_text(row, 0, "x");
    const double s2 = sqrt(2.0), s3 = sqrt(3.0);
    const want col[] = {
        {"mu", 0.1}, {"p_target", 2e-5}, {"damp_initial", 0.01}, {"damp_final", 0.05},
        {"damp_switch_ke", 0.1}, {"n_real", 2}, {"n_dropped", 1},
        /* two values a, b: mean (a + b) / 2, s.e. |a - b| / 2 */
        {"z", 3.9}, {"z_se", 0.1}, {"n_m", 0.6}, {"n_m_se", 0.1}, {"f_m", 0.205}, {"f_m_se", 0.195},
        {"phi_pR", 0.81}, {"phi_pR_se", 0.01}, {"iso", 0.3}, {"iso_se", 0.2},
        {"rattler_fraction", 0.05}, {"rattler_fraction_se", 0.01},
        {"n_collapsed", 1}, {"n_m_min", 0.5}, {"n_m_max", 0.7},
        {"cpu_s", 3}, {"cpu_s_se", 2 / s3}, {"steps", 30}, {"steps_se", 20 / s3},
        /* reference: z 3.8 +- 0.1, n_m 0.5 +- 0.1, f_m 0.3 +- 0.1, phi_pR 0.79 +- 0.01 */
        {"dz", 0.1}, {"dz_se", 0.1 * s2}, {"dn_m", 0.1}, {"dn_m_se", 0.1 * s2},
        {"df_m", -0.095}, {"df_m_se", sqrt(0.195 * 0.195 + 0.01)}, {"dphi_pR", 0.02}, {"dphi_pR_se", 0.01 * s2}};
    check_all(h, row, col, sizeof col / sizeof col[0]);
    free(m.buf);

    /* the reference against itself: differences 0; no reference point: nan */
    jam_study_table_damping_row(mem_open(&m), &ref, &rp, &ref, &rp);
    row = mem_row(&m);
    check_text(row, 0, "ref");
    const want itself[] = {{"dz", 0}, {"df_m_se", 0}, {"cpu_s", NAN} /* no finish events */};
    check_all(h, row, itself, 3);
    free(m.buf);
    jam_study_table_damping_row(mem_open(&m), &s, &pt, &ref, NULL);
    const want no_reference[] = {{"z", 3.9}, {"dz", NAN}, {"dphi_pR_se", NAN}};
    check_all(h, mem_row(&m), no_reference, 3);
    free(m.buf);
}

/* N_c = 0: f_m NaN, not counted as collapsed; nothing converged: NaN
 * means, min and max, zero counts. */
static void test_damping_summary(void **state)
{
    (void)state;
    double v0[] = {3.0, 0, 0.8, 1, 0, 0};
    jam_study_realization re[] = {{.r = 0, .converged = 1, .v = v0}, {.r = 1, .converged = 0, .v = dx2}};
    jam_study_point pt = {.key = "1|1e-05", .n = 2, .real = re};
    double mean[JAM_STUDY_TABLE_NQ], se[JAM_STUDY_TABLE_NQ], c[4];
    jam_study_table_damping_summary(&pt, mean, se, c);
    assert_true(isnan(mean[JAM_STUDY_TABLE_Q_F_M]));
    assert_true(mean[JAM_STUDY_TABLE_Q_ISO] == 0 && isnan(se[JAM_STUDY_TABLE_Q_ISO]));   /* 3 - 3 - 0; one value */
    assert_true(c[0] == 0 && c[1] == 1 && c[2] == 0 && c[3] == 0);
    re[0].converged = 0;
    jam_study_table_damping_summary(&pt, mean, se, c);
    for (int k = 0; k < JAM_STUDY_TABLE_NQ; k++) assert_true(isnan(mean[k]) && isnan(se[k]));
    assert_true(c[0] == 0 && c[1] == 0 && isnan(c[2]) && isnan(c[3]));
    jam_study_table_damping_summary(&pt, mean, se, NULL);   /* counts are optional */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cost_row),
        cmocka_unit_test(test_cost_order),
        cmocka_unit_test(test_damping_row),
        cmocka_unit_test(test_damping_summary),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
