/* test_budget.c — the error budget (src/studies/budget.h) on scene folders
 * written here, against numbers worked out by hand: the mapping (smallest
 * mu, largest mu <= 0.1, lowest p; the other headlines not measured), a
 * knob's paired difference and its s.e., the unpaired one in quadrature, the
 * CPU ratio, K and the CPU per realization of a cost table (unequal done and
 * a missing column refused naming the file), the verify table (a missing
 * column refused), k_needed, the knob specs, and the ways of the curves
 * (CPU factor, statistical scale, systematic error). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "budget.h"

#define TOL 1e-12

static char dir[256];

/* the five points of every full scene: P1 is the smallest mu's lowest p,
 * P3 the largest mu <= 0.1's lowest p */
static const double pmu[5] = {0.001, 0.001, 0.1, 0.1, 1}, pp[5] = {1e-5, 1e-4, 1e-5, 1e-4, 1e-5};
typedef struct {
    int pt, r, conv;
    double z, n_m, phi, cpu;
} rowdef;

/* scene NAME (N grains) under dir from ROWS; Z_SHIFT is added to every z */
static void scene(const char *name, int n, const rowdef *rows, int nrows, double z_shift, double cpu)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    mkdir(path, 0755);
    snprintf(path, sizeof path, "%s/%s/realizations.tsv", dir, name);
    FILE *rt = fopen(path, "w");
    snprintf(path, sizeof path, "%s/%s/events.jsonl", dir, name);
    FILE *ev = fopen(path, "w");
    assert_non_null(rt);
    assert_non_null(ev);
    fprintf(rt, "# code_version: src-test\nmu\tp_target\trealization\tconverged\tz\tn_m\tphi_pR\n");
    int seen[5] = {0};
    for (int i = 0; i < nrows; i++) {
        const rowdef *x = &rows[i];
        fprintf(rt, "%g\t%g\t%d\t%d\t%.10g\t%.10g\t%.10g\n", pmu[x->pt], pp[x->pt], x->r, x->conv, x->z + z_shift,
                x->n_m, x->phi);
        fprintf(ev, "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":%g,\"p\":%g,\"realization\":%d,"
                    "\"steps\":1000,\"wall_s\":1,\"cpu_s\":%g}\n",
                pmu[x->pt], pp[x->pt], x->r, cpu > 0 ? cpu : x->cpu);
        if (seen[x->pt]++) continue;
        snprintf(path, sizeof path, "%s/%s/points", dir, name);
        mkdir(path, 0755);
        snprintf(path, sizeof path, "%s/%s/points/mu_%g", dir, name, pmu[x->pt]);
        mkdir(path, 0755);
        snprintf(path, sizeof path, "%s/%s/points/mu_%g/p_%g", dir, name, pmu[x->pt], pp[x->pt]);
        mkdir(path, 0755);
        snprintf(path, sizeof path, "%s/%s/points/mu_%g/p_%g/stamp.txt", dir, name, pmu[x->pt], pp[x->pt]);
        FILE *s = fopen(path, "w");
        assert_non_null(s);
        fprintf(s, "n = %d\nomega0 = 0.06\ndamp_initial = 0.1\ndamp_final = 0.1\nmu = %g\np_target = %g\n", n,
                pmu[x->pt], pp[x->pt]);
        fclose(s);
    }
    fclose(rt);
    fclose(ev);
}

static const rowdef var_rows[] = {
    {0, 0, 1, 4.0, 0.9, 0.84, 2}, {0, 1, 1, 4.2, 1.0, 0.85, 4}, {0, 2, 0, 9, 9, 9, 6},
    {1, 0, 1, 5.0, 0.8, 0.83, 1}, {1, 1, 1, 5.0, 0.8, 0.83, 1},
    {2, 0, 1, 3.8, 0.5, 0.82, 1}, {2, 1, 1, 3.9, 0.5, 0.82, 1},
    {3, 0, 1, 3.7, 0.4, 0.82, 1}, {3, 1, 1, 3.7, 0.4, 0.82, 1},
    {4, 0, 1, 3.2, 0.0, 0.77, 1}, {4, 1, 1, 3.2, 0.0, 0.77, 1}};
static const rowdef ref_rows[] = {
    {0, 0, 1, 3.9, 0.8, 0.84, 8}, {0, 1, 1, 4.0, 0.8, 0.85, 8}, {0, 2, 1, 4.1, 0.8, 0.86, 8},
    {1, 0, 1, 3.0, 0.8, 0.83, 1}, {1, 1, 1, 3.0, 0.8, 0.83, 1},
    {2, 0, 1, 3.8, 0.6, 0.82, 1}, {2, 1, 1, 3.7, 0.5, 0.82, 1},
    {3, 0, 1, 3.7, 0.4, 0.82, 1}, {3, 1, 1, 3.7, 0.4, 0.82, 1},
    {4, 0, 1, 3.0, 0.0, 0.77, 1}, {4, 1, 1, 3.0, 0.0, 0.77, 1}};

static void file(const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static const char *at(const char *name)
{
    static char path[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(path[k], sizeof path[k], "%s/%s", dir, name);
    return path[k];
}

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s/test_budget.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    assert_non_null(mkdtemp(dir));
    scene("var", 500, var_rows, 11, 0, 0);
    scene("ref", 500, ref_rows, 11, 0, 0);
    scene("small", 250, var_rows, 11, 0.2, 2);   /* var's packings, z + 0.2, N = 250 */
    scene("fast", 500, ref_rows, 11, 0.3, 1);    /* ref's, z + 0.3 */
    scene("thin", 500, ref_rows + 5, 2, 0, 0);   /* only P3 */
    file("cost.tsv", "# tool: jam_plan --actual\n# cpu_done_s: 7200\nmu\tp_target\tdone\tcpu_s\n"
                     "0.001\t1e-5\t3\t1\n0.1\t1e-5\t3\t1\n");
    file("cost_partial.tsv", "# cpu_done_s: 7200\nmu\tp_target\tdone\n0.001\t1e-5\t3\n0.1\t1e-5\t2\n");
    file("cost_nodone.tsv", "# cpu_done_s: 7200\nmu\tp_target\tpackings\n0.001\t1e-5\t3\n");
    file("verify.tsv", "# tool: jam_verify\nname\tvalue\ttol\ttol_by\tx\te\tverdict\treason\tall_x\tp5e-4_x\n"
                       "z00\t3.975\t0.020\tpaper\t3.98\t0.006\tPASS\tok\t3.99\t3.97\n"
                       "a\t0.70\t0.10\tpaper\t0.68\t0.05\tPASS\tok\t0.69\tnan\n"
                       "n_m_small_mu\t1.0\t0.075\tours\t0.93\t0.009\tPASS\tok\tnan\tnan\n"
                       "marginal_line\t0\t0.05\tours\t0.15\t0.03\tFAIL\tfar\t0.15\t0.14\n");
    file("verify_noe.tsv", "name\tvalue\ttol\tx\tall_x\tp5e-4_x\nz00\t3.975\t0.02\t3.98\t3.99\t3.97\n");
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

static void knob(const char *spec, jam_budget_knob *k)
{
    char buf[1024];
    const char *p = strchr(strchr(spec, ':') + 1, ':') + 1;   /* DIR:REF[:unpaired] after KNOB:SETTING: */
    char d[64], r[64], rest[64] = "";
    assert_true(sscanf(p, "%63[^:]:%63[^:]:%63s", d, r, rest) >= 2);
    snprintf(buf, sizeof buf, "%.*s%s/%s:%s/%s%s%s", (int)(p - spec), spec, dir, d, dir, r, rest[0] ? ":" : "", rest);
    assert_int_equal(jam_budget_knob_parse(buf, k), JAM_OK);
    assert_int_equal(jam_budget_knob_read(k), JAM_OK);
}

static void test_map_and_pick(void **state)
{
    (void)state;
    int q;
    jam_budget_rule rule;
    assert_true(jam_budget_map("z00", &q, &rule) && q == 1 && rule == JAM_BUDGET_SMALLEST_MU);
    assert_true(jam_budget_map("phi00", &q, &rule) && q == 3 && rule == JAM_BUDGET_SMALLEST_MU);
    assert_true(jam_budget_map("n_m_small_mu", &q, &rule) && q == 2 && rule == JAM_BUDGET_SMALLEST_MU);
    assert_true(jam_budget_map("marginal_line", &q, &rule) && q == 0 && rule == JAM_BUDGET_MU_LE_0P1);
    assert_false(jam_budget_map("zinf", &q, &rule));
    assert_true(q == -1 && rule == JAM_BUDGET_UNMEASURED);
    jam_budget_knob k;
    knob("dt:default:var:ref", &k);
    const jam_study_point *pt = jam_budget_pick(&k.s.st, JAM_BUDGET_SMALLEST_MU);
    assert_true(pt && pt->mu == 0.001 && pt->p_target == 1e-5);
    pt = jam_budget_pick(&k.s.st, JAM_BUDGET_MU_LE_0P1);
    assert_true(pt && pt->mu == 0.1 && pt->p_target == 1e-5);
    assert_null(jam_budget_pick(&k.s.st, JAM_BUDGET_UNMEASURED));
    jam_budget_knob_free(&k);
    /* no mu <= 0.1 at all */
    jam_study_point big[2] = {{.mu = 1, .p_target = 1e-5}, {.mu = 10, .p_target = 1e-5}};
    jam_study_scene s = {.npoints = 2, .point = big};
    assert_null(jam_budget_pick(&s, JAM_BUDGET_MU_LE_0P1));
    assert_ptr_equal(jam_budget_pick(&s, JAM_BUDGET_SMALLEST_MU), &big[0]);
}

static void test_k_needed(void **state)
{
    (void)state;
    /* ceil(3 (0.03 / 0.02)^2) = ceil(6.75) */
    assert_true(jam_budget_k_needed(3, 0.03, 0.02) == 7);
    assert_true(jam_budget_k_needed(3, 0.006, 0.02) == 1);          /* 0.27 */
    assert_true(jam_budget_k_needed(3, 0.006, 0.02 / 3) == 3);      /* 2.43 */
    assert_true(isnan(jam_budget_k_needed(NAN, 0.1, 1)) && isnan(jam_budget_k_needed(2, NAN, 1)));
}

static void test_cost(void **state)
{
    (void)state;
    jam_budget_cost c;
    assert_int_equal(jam_budget_cost_read(at("cost.tsv"), &c), JAM_OK);
    assert_int_equal(c.k, 3);
    assert_true(c.cpu_done_s == 7200 && c.cpu_per_real == 2400);
    assert_int_equal(jam_budget_cost_read(at("cost_partial.tsv"), &c), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "cost_partial.tsv"));
    assert_non_null(strstr(jam_last_error(), "done ranges 2 .. 3"));
    assert_int_equal(jam_budget_cost_read(at("cost_nodone.tsv"), &c), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "cost_nodone.tsv"));
    assert_non_null(strstr(jam_last_error(), "'done'"));
}

static void test_verify(void **state)
{
    (void)state;
    jam_budget_verify v;
    assert_int_equal(jam_budget_verify_read(at("verify.tsv"), &v), JAM_OK);
    assert_int_equal(v.n, 4);
    assert_string_equal(v.h[0].name, "z00");
    assert_true(v.h[0].t == 0.02 && v.h[0].x == 3.98 && v.h[0].e == 0.006);
    assert_true(v.h[0].all_x == 3.99 && v.h[0].p5_x == 3.97);
    assert_true(isnan(v.h[1].p5_x) && isnan(v.h[2].all_x));
    jam_budget_verify_free(&v);
    assert_int_equal(jam_budget_verify_read(at("verify_noe.tsv"), &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "verify_noe.tsv"));
    assert_non_null(strstr(jam_last_error(), "'e'"));
    assert_int_equal(jam_budget_verify_read(at("nowhere.tsv"), &v), JAM_ERR_INPUT);
}

static void test_knob_parse(void **state)
{
    (void)state;
    jam_budget_knob k;
    assert_int_equal(jam_budget_knob_parse("N:500:d/a:d/b:unpaired", &k), JAM_OK);
    assert_true(!strcmp(k.knob, "N") && !strcmp(k.setting, "500") && !strcmp(k.dir, "d/a") &&
                !strcmp(k.ref_dir, "d/b") && k.unpaired);
    assert_int_equal(jam_budget_knob_parse("dt:0.04:d/a:d/b", &k), JAM_OK);
    assert_false(k.unpaired);
    const char *bad[] = {"dt:0.04:d/a", "dt:0.04:d/a:d/b:paired", "d t:x:a:b", "dt::a:b", "dt:x::b",
                         "realizations:3:a:b", "fit_range:all:a:b", "dt:x:a:b:unpaired:more"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++)
        assert_int_equal(jam_budget_knob_parse(bad[i], &k), JAM_ERR_USAGE);
}

static void test_paired_effect(void **state)
{
    (void)state;
    jam_budget_knob k;
    jam_budget_effect ef;
    knob("dt:default:var:ref", &k);
    /* z at P1: 4.0 - 3.9, 4.2 - 4.0 (r2 of var not converged): 0.15 +- 0.05 */
    assert_int_equal(jam_budget_knob_effect(&k, "z00", &ef), JAM_OK);
    assert_true(ef.measured && ef.mu == 0.001 && ef.p_target == 1e-5 && ef.n_pairs == 2);
    assert_true(fabs(ef.effect - 0.15) < TOL && fabs(ef.effect_se - 0.05) < TOL);
    /* CPU (2 + 4 + 6) / 3 against 8 */
    assert_true(ef.cpu_s == 4 && ef.ref_cpu_s == 8 && ef.cpu_ratio == 0.5);
    /* n_m at P1: 0.1, 0.2 */
    assert_int_equal(jam_budget_knob_effect(&k, "n_m_small_mu", &ef), JAM_OK);
    assert_true(fabs(ef.effect - 0.15) < TOL && fabs(ef.effect_se - 0.05) < TOL);
    /* d at P3 (mu = 0.1, not 1): 0.3 - 0.2, 0.4 - 0.2 */
    assert_int_equal(jam_budget_knob_effect(&k, "marginal_line", &ef), JAM_OK);
    assert_true(ef.mu == 0.1 && ef.p_target == 1e-5);
    assert_true(fabs(ef.effect - 0.15) < TOL && fabs(ef.effect_se - 0.05) < TOL);
    /* phi at P1: 0, 0 */
    assert_int_equal(jam_budget_knob_effect(&k, "phi00", &ef), JAM_OK);
    assert_true(fabs(ef.effect) < TOL && fabs(ef.effect_se) < TOL);
    assert_int_equal(jam_budget_knob_effect(&k, "zinf", &ef), JAM_OK);
    assert_true(!ef.measured && isnan(ef.effect) && isnan(ef.effect_se) && isnan(ef.mu));
    jam_budget_knob_free(&k);
    /* a reference without the point */
    knob("dt:default:var:thin", &k);
    assert_int_equal(jam_budget_knob_effect(&k, "z00", &ef), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "thin has no point mu = 0.001, p = 1e-05"));
    jam_budget_knob_free(&k);
}

static void test_unpaired_effect(void **state)
{
    (void)state;
    jam_budget_knob k;
    jam_budget_effect ef;
    knob("N:500:var:ref:unpaired", &k);
    /* z at P1: means 4.1 (s.e. 0.1) and 4.0 (s.e. 0.1 / sqrt 3) */
    assert_int_equal(jam_budget_knob_effect(&k, "z00", &ef), JAM_OK);
    assert_true(ef.n_pairs == 0 && ef.n_real == 2);
    assert_true(fabs(ef.effect - 0.1) < TOL && fabs(ef.effect_se - hypot(0.1, 0.1 / sqrt(3))) < TOL);
    jam_budget_knob_free(&k);
}

static void test_ways(void **state)
{
    (void)state;
    jam_budget b = {.verify_path = at("verify.tsv"), .cost_path = at("cost.tsv"), .nk = 3};
    jam_budget_knob kn[3];
    b.knob = kn;
    assert_int_equal(jam_budget_verify_read(b.verify_path, &b.verify), JAM_OK);
    assert_int_equal(jam_budget_cost_read(b.cost_path, &b.cost), JAM_OK);
    knob("dt:default:var:ref", &kn[0]);
    knob("N:250:small:var:unpaired", &kn[1]);
    knob("dt:0.04:fast:ref", &kn[2]);
    assert_int_equal(jam_budget_effects(&b), JAM_OK);
    jam_budget_way w[4];
    assert_int_equal(jam_budget_ways(&b, 0, w), 4);
    double s_dt = hypot(0.15, 0.05);
    /* the default grid: the dt term */
    assert_string_equal(w[0].name, "realizations");
    assert_true(w[0].cpu_factor == 1 && w[0].stat_scale == 1 && fabs(w[0].sys - s_dt) < TOL);
    /* dt at its reference: CPU / 0.5, no systematic left */
    assert_string_equal(w[1].name, "dt ref");
    assert_true(w[1].cpu_factor == 2 && w[1].stat_scale == 1 && fabs(w[1].sys) < TOL);
    /* N 250 (no default spec of N: the grid is at var's N 500): CPU 2/4,
     * stat sqrt(500/250), the N term (0.2 +- 0.1 sqrt 2) added */
    assert_string_equal(w[2].name, "N 250");
    assert_true(w[2].cpu_factor == 0.5 && fabs(w[2].stat_scale - sqrt(2)) < TOL);
    assert_true(fabs(w[2].sys - sqrt(s_dt * s_dt + 0.06)) < TOL);
    /* dt 0.04 replaces the default dt: CPU 1/4, its term 0.3 +- 0 instead */
    assert_string_equal(w[3].name, "dt 0.04");
    assert_true(w[3].cpu_factor == 0.25 && w[3].stat_scale == 1 && fabs(w[3].sys - 0.3) < 1e-9);
    /* the two tables, and the curves refused without n_m_small_mu */
    assert_int_equal(jam_budget_write(at("budget.tsv"), &b), JAM_OK);
    assert_int_equal(jam_budget_write_curves(at("curves.tsv"), &b), JAM_OK);
    snprintf(b.verify.h[2].name, sizeof b.verify.h[2].name, "other");
    assert_int_equal(jam_budget_write_curves(at("curves2.tsv"), &b), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "n_m_small_mu"));
    assert_int_equal(access(at("curves2.tsv"), F_OK), -1);
    jam_budget_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_map_and_pick),  cmocka_unit_test(test_k_needed),
        cmocka_unit_test(test_cost),          cmocka_unit_test(test_verify),
        cmocka_unit_test(test_knob_parse),    cmocka_unit_test(test_paired_effect),
        cmocka_unit_test(test_unpaired_effect), cmocka_unit_test(test_ways),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
