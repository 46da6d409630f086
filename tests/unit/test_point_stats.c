/* test_point_stats.c — summaries with known answers, bootstrap coverage at
 * its nominal rate, aggregation of hand-built stats files (pooled C(m) jump,
 * dropped realizations, order independence), refusal of bad or mismatched
 * inputs, and the jam_aggregate tool. */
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

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <hdf5.h>

#include "contact_stats.h"
#include "packing.h"
#include "point_stats.h"
#include "tsv.h"

#define TEST_TMPDIR_NAME "test_point_stats"
#include "test_tmpdir.h"

/* ---- summaries ----------------------------------------------------------- */

static void test_summary_known(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    double a[4] = {1.25, 2.5, 3.75, 5.5};
    const double *x[1] = {a};
    jam_point_stats_summary s;
    assert_int_equal(jam_point_stats_summarise(4, 1, x, 500, r, &s), JAM_OK);
    double mean = (1.25 + 2.5 + 3.75 + 5.5) / 4;
    double ss = 0;
    for (int i = 0; i < 4; i++)
        ss += (a[i] - mean) * (a[i] - mean);
    assert_close(s.mean, mean, 1e-14);
    assert_close(s.se, sqrt(ss / 3) / 2, 1e-14);
    assert_true(s.lo >= 1.25 && s.lo < mean && s.hi > mean && s.hi <= 5.5);

    /* {0, 1}: a quarter of the resamples are all 1, a quarter all 0, so the
     * 2.5% and 97.5% points are exactly 0 and 1 (every index is drawn) */
    double zo[2] = {0, 1};
    const double *xz[1] = {zo};
    assert_int_equal(jam_point_stats_summarise(2, 1, xz, 999, r, &s), JAM_OK);
    assert_true(s.lo == 0.0 && s.hi == 1.0 && s.mean == 0.5);

    /* n = 1: no error estimate, degenerate interval */
    assert_int_equal(jam_point_stats_summarise(1, 1, x, 50, r, &s), JAM_OK);
    assert_true(s.mean == 1.25 && isnan(s.se) && s.lo == 1.25 && s.hi == 1.25);
    /* n = 0: everything nan */
    assert_int_equal(jam_point_stats_summarise(0, 1, x, 50, r, &s), JAM_OK);
    assert_true(isnan(s.mean) && isnan(s.se) && isnan(s.lo) && isnan(s.hi));
    /* a NaN value poisons its quantity only */
    double b[4] = {1, NAN, 3, 4};
    const double *y[2] = {a, b};
    jam_point_stats_summary s2[2];
    assert_int_equal(jam_point_stats_summarise(4, 2, y, 50, r, s2), JAM_OK);
    assert_true(isnan(s2[1].mean) && isnan(s2[1].lo) && !isnan(s2[0].lo));
    assert_int_equal(jam_point_stats_summarise(4, 1, x, 0, r, &s), JAM_ERR_USAGE);
    gsl_rng_free(r);
}

static void test_bootstrap_deterministic_paired(void **state)
{
    (void)state;
    double a[6] = {3.1, 2.9, 3.4, 3.0, 2.7, 3.3}, b[6];
    for (int i = 0; i < 6; i++)
        b[i] = 10 * a[i] - 4;
    const double *x1[1] = {a}, *x2[2] = {b, a};
    jam_point_stats_summary s1, s2[2], s3;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 2007);
    assert_int_equal(jam_point_stats_summarise(6, 1, x1, 999, r, &s1), JAM_OK);
    gsl_rng_set(r, 2007);
    assert_int_equal(jam_point_stats_summarise(6, 2, x2, 999, r, s2), JAM_OK);
    /* paired: the same resamples for every quantity, whatever nx */
    assert_true(s2[1].lo == s1.lo && s2[1].hi == s1.hi);
    assert_close(s2[0].lo, 10 * s1.lo - 4, 1e-12);
    gsl_rng_set(r, 2008);
    assert_int_equal(jam_point_stats_summarise(6, 1, x1, 999, r, &s3), JAM_OK);
    assert_true(s3.lo != s1.lo || s3.hi != s1.hi);
    gsl_rng_free(r);
}

/* The percentile interval of the mean of n = 30 normal values covers the true
 * mean about 93-95% of the time (slightly below 95% at this n).  With 400
 * replicates the binomial sd is 1.1%; the window [88%, 98.5%] fails for an
 * interval that is 25% too narrow (coverage ~84%) or 25% too wide (~99%). */
static void test_bootstrap_coverage(void **state)
{
    (void)state;
    const int n = 30, reps = 400, B = 999;
    const double mu = 2.385, sigma = 0.7;
    gsl_rng *data = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng *boot = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(data, 12345);
    gsl_rng_set(boot, 2007);
    double x[30];
    const double *xs[1] = {x};
    int covered = 0;
    double width_ratio = 0;
    for (int k = 0; k < reps; k++) {
        for (int i = 0; i < n; i++)
            x[i] = mu + gsl_ran_gaussian(data, sigma);
        jam_point_stats_summary s;
        assert_int_equal(jam_point_stats_summarise(n, 1, xs, B, boot, &s), JAM_OK);
        covered += s.lo <= mu && mu <= s.hi;
        width_ratio += (s.hi - s.lo) / (2 * 1.959964 * sigma / sqrt(n));
    }
    double cov = (double)covered / reps;
    print_message("bootstrap coverage %.3f, mean width / normal width %.3f\n", cov,
                  width_ratio / reps);
    assert_true(cov >= 0.88 && cov <= 0.985);
    assert_true(width_ratio / reps > 0.9 && width_ratio / reps < 1.05);
    gsl_rng_free(data);
    gsl_rng_free(boot);
}

/* ---- hand-built stats files ---------------------------------------------- */

#define R0 0.5123
#define MU 0.3786
#define P_TARGET 2e-5

/* k x k square lattice with `caged` contact-free particles and, of its 2k^2
 * contacts, the first `mob` at the Coulomb cone; the rest at m = 0.4321. */
static void lattice(jam_packing *pk, int k, int caged, int mob, double mu)
{
    int n = k * k + caged;
    assert_int_equal(jam_packing_alloc(pk, n, 2 * k * k), JAM_OK);
    double a = 2 * R0 * 0.999;
    pk->box = k * a;
    pk->mu = mu;
    pk->p_target = P_TARGET;
    pk->pressure = P_TARGET * (1 + 0.01 * caged);
    pk->converged = 1;
    for (int i = 0; i < n; i++)
        pk->r[i] = i < k * k ? R0 : 0.21;
    int c = 0;
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++) {
            int p = i * k + j, q[2] = {i * k + (j + 1) % k, ((i + 1) % k) * k + j};
            for (int e = 0; e < 2; e++, c++) {
                pk->ci[c] = p < q[e] ? p : q[e];
                pk->cj[c] = p < q[e] ? q[e] : p;
                pk->fn[c] = 1.9 * (1 + 0.25 * cos(0.9 * c));
                pk->ft[c] = (c % 3 ? 1 : -1) * (c < mob ? 1.0 : 0.4321) * mu * pk->fn[c];
                pk->overlap[c] = 1e-3;
            }
        }
}

/* Write DIR/NAME as the stats of such a lattice; returns its analysis. */
static jam_contact_stats stats_file(const char *name, long real, int caged, int mob,
                                    int converged, double mu, double p_target)
{
    jam_packing pk;
    lattice(&pk, 6, caged, mob, mu);
    pk.converged = converged;
    pk.p_target = p_target;
    jam_contact_stats st;
    jam_contact_stats_params par = jam_contact_stats_defaults();
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, real, name, &st), JAM_OK);
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    assert_int_equal(jam_contact_stats_write(p, &st, "hand-built"), JAM_OK);
    jam_packing_free(&pk);
    return st;
}

#define NREAL 4
static char paths[NREAL + 1][512];
static const char *pathv[NREAL + 1];
static jam_contact_stats ref[NREAL + 1];

/* Realizations 0..3 converged (different rattlers and mobilisation), 4 not. */
static void make_point(void)
{
    for (int r = 0; r <= NREAL; r++) {
        char name[64];
        snprintf(name, sizeof name, "r%02d.h5", r);
        ref[r] = stats_file(name, r, r, 10 + 7 * r, r < NREAL, MU, P_TARGET);
        snprintf(paths[r], sizeof paths[r], "%s/%s", dir, name);
        pathv[r] = paths[r];
    }
}

static void free_point(void)
{
    for (int r = 0; r <= NREAL; r++)
        jam_contact_stats_free(&ref[r]);
}

static void test_aggregate(void **state)
{
    (void)state;
    make_point();
    jam_point_stats_params par = jam_point_stats_defaults();
    jam_point_stats pt;
    assert_int_equal(jam_point_stats_aggregate(NREAL + 1, pathv, &par, &pt), JAM_OK);
    assert_int_equal(pt.n_real, NREAL);
    assert_int_equal(pt.n_dropped, 1);
    assert_string_equal(pt.dropped[0], paths[NREAL]);
    assert_true(pt.mu == MU && pt.p_target == P_TARGET);
    double zs = 0, ns = 0, ps = 0, rs = 0;
    long nc = 0, nm = 0;
    for (int r = 0; r < NREAL; r++) {
        zs += ref[r].z;
        ns += ref[r].n_m;
        ps += ref[r].phi_pR;
        rs += ref[r].rattler_fraction;
        nc += ref[r].n_c;
        nm += ref[r].n_m_nm;
    }
    assert_close(pt.x[0].mean, zs / NREAL, 1e-14);
    assert_close(pt.x[1].mean, ns / NREAL, 1e-14);
    assert_close(pt.x[2].mean, ps / NREAL, 1e-14);
    assert_close(pt.x[4].mean, rs / NREAL, 1e-14);
    assert_true(pt.x[1].se > 0 && pt.x[1].lo < pt.x[1].mean && pt.x[1].hi > pt.x[1].mean);
    /* every z is 4 (the cages are rattlers): zero spread */
    assert_true(pt.x[0].se == 0 && pt.x[0].lo == 4 && pt.x[0].hi == 4);

    /* pooled C(m): the dropped packing's contacts are not in it */
    assert_int_equal(pt.n_pooled, nc);
    assert_int_equal(pt.n_m_pooled, nm);
    int rows = jam_point_stats_cm_rows(&pt);
    assert_int_equal(rows, 201);
    double m, c, p, integral = 0, prev_c = 0, prev_m = 0;
    for (int k = 0; k < rows; k++) {
        jam_point_stats_cm_row(&pt, k, &m, &c, &p);
        assert_true(m > prev_m && c >= prev_c);
        integral += p * (m - prev_m);
        prev_m = m;
        prev_c = c;
        if (k == rows - 2) {
            assert_close(m, 1 - 1e-6, 1e-15);
            assert_close(c, 1.0 - (double)nm / nc, 1e-15);
            /* pooled: N_m/N_i = (N_c/N_i)(1 - C(1-)) with sums over packings */
            long ni = 0;
            for (int r = 0; r < NREAL; r++)
                ni += ref[r].n_i;
            assert_close((double)nc / ni * (1 - c), (double)nm / ni, 1e-15);
        }
    }
    assert_true(m == 1.0 && c == 1.0);
    assert_close(integral, 1.0, 1e-9);
    /* all non-mobilised contacts sit at m = 0.4321: C jumps there */
    jam_point_stats_cm_row(&pt, 86, &m, &c, &p);   /* bin [0.43, 0.435) */
    assert_close(m, 0.435, 1e-15);
    assert_close(c, 1.0 - (double)nm / nc, 1e-15);
    jam_point_stats_cm_row(&pt, 85, &m, &c, &p);
    assert_true(c == 0.0);

    /* scatter: every network contact, in (realization, contact) order */
    assert_int_equal(pt.n_scatter, nc);
    assert_true(pt.sc_fn[0] == ref[0].fn_norm[0] && pt.sc_ft[0] == ref[0].ft_mu_norm[0]);
    assert_true(pt.sc_fn[ref[0].n_c] == ref[1].fn_norm[0]);
    jam_point_stats_free(&pt);

    /* capped scatter: evenly strided, deterministic */
    par.scatter_max = 50;
    assert_int_equal(jam_point_stats_aggregate(NREAL + 1, pathv, &par, &pt), JAM_OK);
    assert_int_equal(pt.n_scatter, 50);
    assert_int_equal(pt.scatter_total, nc);
    assert_true(pt.sc_fn[0] == ref[0].fn_norm[0]);
    long g = 25L * nc / 50;   /* sample 25 comes from pooled index g */
    int r = 0;
    while (g >= ref[r].n_c) g -= ref[r++].n_c;
    assert_true(pt.sc_fn[25] == ref[r].fn_norm[g]);
    jam_point_stats_free(&pt);
    free_point();
}

/* The result does not depend on the order of the inputs. */
static void test_aggregate_order(void **state)
{
    (void)state;
    make_point();
    jam_point_stats_params par = jam_point_stats_defaults();
    const char *rev[NREAL + 1];
    for (int r = 0; r <= NREAL; r++)
        rev[r] = pathv[NREAL - r];
    jam_point_stats a, b;
    assert_int_equal(jam_point_stats_aggregate(NREAL + 1, pathv, &par, &a), JAM_OK);
    assert_int_equal(jam_point_stats_aggregate(NREAL + 1, rev, &par, &b), JAM_OK);
    assert_memory_equal(a.x, b.x, sizeof a.x);
    assert_memory_equal(a.sc_fn, b.sc_fn, (size_t)a.n_scatter * sizeof(double));
    jam_point_stats_free(&a);
    jam_point_stats_free(&b);
    /* (that the seed matters is tested in test_bootstrap_deterministic_paired:
     * with 4 realizations of discrete values, two seeds can give the same
     * percentiles) */
    free_point();
}

static void test_aggregate_mu_zero(void **state)
{
    (void)state;
    jam_contact_stats s0 = stats_file("z0.h5", 0, 1, 0, 1, 0.0, P_TARGET);
    jam_contact_stats s1 = stats_file("z1.h5", 1, 2, 0, 1, 0.0, P_TARGET);
    char p0[512], p1[512];
    snprintf(p0, sizeof p0, "%s/z0.h5", dir);
    snprintf(p1, sizeof p1, "%s/z1.h5", dir);
    const char *pv[2] = {p0, p1};
    jam_point_stats_params par = jam_point_stats_defaults();
    jam_point_stats pt;
    assert_int_equal(jam_point_stats_aggregate(2, pv, &par, &pt), JAM_OK);
    assert_int_equal(pt.mobilisation_defined, 0);
    assert_true(pt.x[1].mean == 0.0);
    double m, c, p;
    jam_point_stats_cm_row(&pt, 10, &m, &c, &p);
    assert_true(isnan(c) && isnan(p));
    assert_true(isnan(pt.sc_ft[0]) && !isnan(pt.sc_fn[0]));
    jam_point_stats_free(&pt);
    jam_contact_stats_free(&s0);
    jam_contact_stats_free(&s1);
}

static void expect_refused(int n, const char **pv, jam_status want, const char *needle1,
                           const char *needle2)
{
    jam_point_stats_params par = jam_point_stats_defaults();
    jam_point_stats pt;
    jam_status s = jam_point_stats_aggregate(n, pv, &par, &pt);
    if (s != want)
        fail_msg("got status %d (%s), want %d", s, jam_last_error(), want);
    if (needle1 && !strstr(jam_last_error(), needle1))
        fail_msg("message does not name '%s': %s", needle1, jam_last_error());
    if (needle2 && !strstr(jam_last_error(), needle2))
        fail_msg("message does not mention '%s': %s", needle2, jam_last_error());
    assert_null(pt.mhist);
}

static char *slurp(const char *path, long *len)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    *len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)*len + 1);
    assert_int_equal(fread(b, 1, (size_t)*len, f), (size_t)*len);
    b[*len] = '\0';
    fclose(f);
    return b;
}

static void test_aggregate_errors(void **state)
{
    (void)state;
    make_point();
    char p[512];
    const char *pv[3] = {pathv[0], pathv[1], p};

    snprintf(p, sizeof p, "%s/othermu.h5", dir);
    jam_contact_stats s = stats_file("othermu.h5", 7, 0, 3, 1, 0.1, P_TARGET);
    jam_contact_stats_free(&s);
    expect_refused(3, pv, JAM_ERR_INPUT, p, "mu");

    snprintf(p, sizeof p, "%s/otherp.h5", dir);
    s = stats_file("otherp.h5", 7, 0, 3, 1, MU, 5e-5);
    jam_contact_stats_free(&s);
    expect_refused(3, pv, JAM_ERR_INPUT, p, "p_target");

    /* the same realization twice */
    pv[2] = pathv[1];
    expect_refused(3, pv, JAM_ERR_INPUT, "realization 1", NULL);
    pv[2] = p;

    long len;
    char *b = slurp(pathv[0], &len);
    snprintf(p, sizeof p, "%s/trunc.h5", dir);
    FILE *f = fopen(p, "wb");
    fwrite(b, 1, (size_t)len / 3, f);
    fclose(f);
    expect_refused(3, pv, JAM_ERR_INPUT, p, "truncated");

    snprintf(p, sizeof p, "%s/corrupt.h5", dir);
    f = fopen(p, "wb");
    fwrite(b, 1, (size_t)len, f);
    fseek(f, 0, SEEK_SET);
    fwrite("\x89XDF\r\n\x1a\n", 1, 8, f);
    fclose(f);
    expect_refused(3, pv, JAM_ERR_INPUT, p, NULL);

    snprintf(p, sizeof p, "%s/v9.h5", dir);
    f = fopen(p, "wb");
    fwrite(b, 1, (size_t)len, f);
    fclose(f);
    hid_t h = H5Fopen(p, H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t a = H5Aopen(h, "format_version", H5P_DEFAULT);
    long nine = 9;
    H5Awrite(a, H5T_NATIVE_LONG, &nine);
    H5Aclose(a);
    H5Fclose(h);
    expect_refused(3, pv, JAM_ERR_INPUT, p, "version 9");
    free(b);

    snprintf(p, sizeof p, "%s/absent.h5", dir);
    expect_refused(3, pv, JAM_ERR_IO, p, NULL);
    expect_refused(0, pv, JAM_ERR_USAGE, NULL, NULL);
    free_point();
}

/* ---- the jam_aggregate tool --------------------------------------------- */

static char tool[512];

static int have_tool(void)
{
    const char *b = getenv("BUILD");
    snprintf(tool, sizeof tool, "%s/bin/jam_aggregate", b && *b ? b : "build");
    return access(tool, X_OK) == 0;
}

static int run_tool(const char *args)
{
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "%s %s >/dev/null 2>%s/../%s.err", tool, args, dir,
             strrchr(dir, '/') + 1);
    int w = system(cmd);
    assert_true(WIFEXITED(w));
    return WEXITSTATUS(w);
}

static char *err_text(void)
{
    char p[512];
    long len;
    snprintf(p, sizeof p, "%s/../%s.err", dir, strrchr(dir, '/') + 1);
    char *t = slurp(p, &len);
    unlink(p);
    return t;
}

static void test_aggregate_cli(void **state)
{
    (void)state;
    if (!have_tool()) {
        print_message("jam_aggregate not built (make tools); skipping\n");
        skip();
    }
    make_point();
    char args[8192], po[512], cm[512], sc[512];
    snprintf(po, sizeof po, "%s/point.tsv", dir);
    snprintf(cm, sizeof cm, "%s/cm.tsv", dir);
    snprintf(sc, sizeof sc, "%s/sc.tsv", dir);
    int off = snprintf(args, sizeof args, "-o %s --cm %s --scatter %s --bootstrap 300",
                       po, cm, sc);
    for (int r = NREAL; r >= 0; r--)
        off += snprintf(args + off, sizeof args - (size_t)off, " %s", pathv[r]);
    assert_int_equal(run_tool(args), 0);
    char *e = err_text();
    assert_non_null(strstr(e, "dropped"));
    assert_non_null(strstr(e, paths[NREAL]));
    free(e);

    /* the same inputs in another order give the same bytes */
    char po2[512], cm2[512];
    snprintf(po2, sizeof po2, "%s/point2.tsv", dir);
    snprintf(cm2, sizeof cm2, "%s/cm2.tsv", dir);
    off = snprintf(args, sizeof args, "-o %s --cm %s --bootstrap 300", po2, cm2);
    for (int r = 0; r <= NREAL; r++)
        off += snprintf(args + off, sizeof args - (size_t)off, " %s", pathv[r]);
    assert_int_equal(run_tool(args), 0);
    free(err_text());
    long l1, l2;
    char *b1 = slurp(po, &l1), *b2 = slurp(po2, &l2);
    assert_string_equal(b1, b2);
    free(b1); free(b2);
    b1 = slurp(cm, &l1);
    b2 = slurp(cm2, &l2);
    assert_string_equal(b1, b2);
    free(b1); free(b2);
    unlink(po2);
    unlink(cm2);

    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(po, &t), JAM_OK);
    assert_int_equal(t.nrows, 1);
    assert_int_equal(t.ncols, 4 + 4 * JAM_PS_NX);
    const char *want[] = {"mu", "p_target", "n_real", "n_dropped", "z", "z_se", "z_lo",
                          "z_hi", "n_m", "n_m_se", "n_m_lo", "n_m_hi", "phi_pR"};
    for (size_t k = 0; k < sizeof want / sizeof *want; k++)
        assert_string_equal(t.name[k], want[k]);
    assert_string_equal(t.name[27], "pressure_hi");
    assert_true(jam_tsv_table_get(&t, 0, 2) == NREAL && jam_tsv_table_get(&t, 0, 3) == 1);
    double nm = 0;
    for (int r = 0; r < NREAL; r++)
        nm += ref[r].n_m;
    assert_close(jam_tsv_table_get(&t, 0, 8), nm / NREAL, 1e-9);
    /* every counting rule, read back by its header name: the mean over the
     * converged realizations and its standard error */
    for (int k = 0; k < JAM_CS_NRULE; k++) {
        char name[64], se[80];
        snprintf(name, sizeof name, "n_m_%s", jam_contact_stats_rule_name[k]);
        snprintf(se, sizeof se, "%s_se", name);
        int c = jam_tsv_table_col(&t, name), cse = jam_tsv_table_col(&t, se);
        assert_true(c >= 0 && cse >= 0);
        double x[NREAL], mean = 0;
        for (int r = 0; r < NREAL; r++)
            mean += (x[r] = ref[r].n_m_rule[k]) / NREAL;
        assert_true(isfinite(mean));
        assert_close(jam_tsv_table_get(&t, 0, c), mean, 1e-9);
        assert_close(jam_tsv_table_get(&t, 0, cse),
                     gsl_stats_sd(x, 1, NREAL) / sqrt((double)NREAL), 1e-9);
    }
    int dropped_line = 0, seed_line = 0;
    for (int k = 0; k < t.ncomments; k++) {
        dropped_line |= strstr(t.comment[k], "dropped: ") == t.comment[k];
        seed_line |= strstr(t.comment[k], "seed 2007") != NULL;
    }
    assert_true(dropped_line && seed_line);
    jam_tsv_table_free(&t);

    assert_int_equal(jam_tsv_table_read(cm, &t), JAM_OK);
    assert_int_equal(t.nrows, 201);
    assert_string_equal(t.name[0], "m");
    assert_string_equal(t.name[1], "C");
    assert_string_equal(t.name[2], "P");
    assert_true(jam_tsv_table_get(&t, 200, 0) == 1.0 && jam_tsv_table_get(&t, 200, 1) == 1.0);
    assert_close(jam_tsv_table_get(&t, 199, 0), 1 - 1e-6, 1e-12);
    jam_tsv_table_free(&t);

    assert_int_equal(jam_tsv_table_read(sc, &t), JAM_OK);
    long nc = 0;
    for (int r = 0; r < NREAL; r++)
        nc += ref[r].n_c;
    assert_int_equal(t.nrows, nc);
    assert_close(jam_tsv_table_get(&t, 0, 0), ref[0].fn_norm[0], 1e-9);
    jam_tsv_table_free(&t);

    /* mismatched input: exit 3 naming the file, and no outputs at all */
    for (int k = 0; k < 3; k++)
        unlink(k == 0 ? po : k == 1 ? cm : sc);
    jam_contact_stats s = stats_file("othermu.h5", 9, 0, 3, 1, 0.1, P_TARGET);
    jam_contact_stats_free(&s);
    int before = count_entries();
    snprintf(args, sizeof args, "-o %s --cm %s --scatter %s %s %s/othermu.h5", po, cm,
             sc, pathv[0], dir);
    assert_int_equal(run_tool(args), 3);
    e = err_text();
    assert_non_null(strstr(e, "othermu.h5"));
    free(e);
    assert_int_equal(count_entries(), before);

    snprintf(args, sizeof args, "--cm %s %s", cm, pathv[0]);
    assert_int_equal(run_tool(args), 2);
    free(err_text());
    snprintf(args, sizeof args, "-o %s --bootstrap 0 %s", po, pathv[0]);
    assert_int_equal(run_tool(args), 3);   /* a bad number is bad input */
    e = err_text();
    assert_non_null(strstr(e, "--bootstrap '0'"));
    free(e);
    snprintf(args, sizeof args, "-o %s %s", pathv[0], pathv[0]);
    assert_int_equal(run_tool(args), 2);
    free(err_text());
    assert_int_equal(count_entries(), before);
    free_point();
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_summary_known),
        cmocka_unit_test(test_bootstrap_deterministic_paired),
        cmocka_unit_test(test_bootstrap_coverage),
        cmocka_unit_test_setup_teardown(test_aggregate, setup, teardown),
        cmocka_unit_test_setup_teardown(test_aggregate_order, setup, teardown),
        cmocka_unit_test_setup_teardown(test_aggregate_mu_zero, setup, teardown),
        cmocka_unit_test_setup_teardown(test_aggregate_errors, setup, teardown),
        cmocka_unit_test_setup_teardown(test_aggregate_cli, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
