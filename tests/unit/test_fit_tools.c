/* test_fit_tools.c — the table tools end to end: jam_tsvcat,
 * jam_extrapolate and jam_muscale run as programs ($BUILD/bin, default
 * "build") on synthetic tables made from known parameters, checked for
 * recovered values, exit codes on bad input, and identical bytes on a rerun. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "tsv.h"

static char dir[256], bindir[512];

static int setup(void **state)
{
    (void)state;
    const char *b = getenv("BUILD");
    snprintf(bindir, sizeof bindir, "%s/bin", b && *b ? b : "build");
    const char *tmp = getenv("TMPDIR");
    int len = snprintf(dir, sizeof dir, "%s/test_fit_tools.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    return len < (int)sizeof dir && mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (getenv("KEEP_TEST_DIRS")) return 0;   /* for debugging a failure */
    return system(cmd) == 0 ? 0 : -1;
}

/* Run a tool with arguments (a printf format, paths relative to dir);
 * returns its exit status. */
static int tool(const char *name, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static int tool(const char *name, const char *fmt, ...)
{
    char args[2048], cmd[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(args, sizeof args, fmt, ap);
    va_end(ap);
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s/%s' %s 2>>stderr.txt", dir,
             bindir[0] == '/' ? bindir : "", name, args);
    if (bindir[0] != '/') {
        char cwd[1024];
        if (!getcwd(cwd, sizeof cwd)) return -1;
        snprintf(cmd, sizeof cmd, "cd '%s' && '%s/%s/%s' %s 2>>stderr.txt", dir,
                 cwd, bindir, name, args);
    }
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

static void path_of(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
}

static jam_tsv_table read_table(const char *name)
{
    char p[512];
    path_of(p, sizeof p, name);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(p, &t), JAM_OK);
    return t;
}

static double get(const jam_tsv_table *t, int row, const char *col)
{
    int c = jam_tsv_table_col(t, col);
    if (c < 0) fail_msg("column %s missing", col);
    return jam_tsv_table_get(t, row, c);
}

/* --------------------------------------------------------- jam_tsvcat */

static void write_text(const char *name, const char *text)
{
    char p[512];
    path_of(p, sizeof p, name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void test_tsvcat(void **state)
{
    (void)state;
    write_text("a.tsv", "# tool: x\n# scene: tiny\n# col mu: 1, friction\n"
                        "mu\tp\tv\n1\t2e-5\t1\n0.1\t5e-6\t2\n");
    write_text("b.tsv", "# tool: x\n# scene: tiny\nmu\tp\tv\n0.1\t4e-3\t3\n"
                        "1\t2e-5\t4\n0.001\t5e-6\t5\n");
    assert_int_equal(tool("jam_tsvcat", "-o cat.tsv a.tsv b.tsv"), 0);
    jam_tsv_table t = read_table("cat.tsv");
    assert_int_equal(t.nrows, 5);
    const double want[5] = {5, 2, 3, 1, 4};   /* by mu, then p; ties in order */
    for (int r = 0; r < 5; r++) assert_float_equal(get(&t, r, "v"), want[r], 0);
    int have_scene = 0, have_inputs = 0, have_doc = 0;
    for (int i = 0; i < t.ncomments; i++) {
        have_scene += strcmp(t.comment[i], "scene: tiny") == 0;
        have_inputs += strncmp(t.comment[i], "inputs: ", 8) == 0;
        have_doc += strcmp(t.comment[i], "col mu: 1, friction") == 0;
    }
    assert_int_equal(have_scene, 1);
    assert_int_equal(have_inputs, 2);
    assert_int_equal(have_doc, 1);
    jam_tsv_table_free(&t);

    write_text("c.tsv", "mu\tq\tv\n1\t2\t3\n");
    assert_int_equal(tool("jam_tsvcat", "-o bad.tsv a.tsv c.tsv"), 3);
    char p[512];
    path_of(p, sizeof p, "bad.tsv");
    assert_int_not_equal(access(p, F_OK), 0);
    assert_int_equal(tool("jam_tsvcat", "-o bad.tsv"), 2);
    assert_int_equal(tool("jam_tsvcat", "-o bad.tsv missing.tsv"), 4);

    /* --inputs: the same table, byte for byte, from a list (white space
     * apart, as Make's $(file) writes it), after the command line's */
    write_text("list.txt", "a.tsv\n  b.tsv \n");
    assert_int_equal(tool("jam_tsvcat", "-o list_cat.tsv --inputs list.txt"), 0);
    write_text("list_b.txt", "b.tsv");
    assert_int_equal(tool("jam_tsvcat", "-o mixed_cat.tsv --inputs list_b.txt a.tsv"), 0);
    char want_bytes[4096], got_bytes[4096], q[512];
    path_of(p, sizeof p, "cat.tsv");
    FILE *f = fopen(p, "r");
    assert_non_null(f);
    size_t nw = fread(want_bytes, 1, sizeof want_bytes, f);
    fclose(f);
    const char *same_as_cat[] = {"list_cat.tsv", "mixed_cat.tsv"};
    for (int k = 0; k < 2; k++) {
        path_of(q, sizeof q, same_as_cat[k]);
        f = fopen(q, "r");
        assert_non_null(f);
        size_t ng = fread(got_bytes, 1, sizeof got_bytes, f);
        fclose(f);
        assert_int_equal(ng, nw);
        assert_memory_equal(got_bytes, want_bytes, nw);
    }
    write_text("empty.txt", "\n");
    assert_int_equal(tool("jam_tsvcat", "-o bad.tsv --inputs empty.txt"), 2);
    assert_int_equal(tool("jam_tsvcat", "-o bad.tsv --inputs no_list.txt"), 4);
    path_of(q, sizeof q, "bad.tsv");
    assert_int_not_equal(access(q, F_OK), 0);
}

/* ---------------------------------------------------- jam_extrapolate */

static const double PS[6] = {5e-6, 2e-5, 5e-5, 2e-4, 5e-4, 4e-3};
static const double MUS[3] = {1e-3, 0.1, 1e3};
/* truth per mu: z0, phi_pR0, phi_mR0, n_m0 */
static const double TRUTH[3][4] = {{3.9663, 0.8389, 0.80, 0.99},
                                   {3.7531, 0.8236, 0.78, 0.40},
                                   {3.0004, 0.7581, 0.71, 0.0}};

/* Per-packing noise around X0 + amp p^beta; the point table is the mean and
 * standard error of the same rows, as jam_aggregate writes it.  nreal_bias
 * makes the point table claim a different n_real (inconsistent tables). */
static void make_scene(int np, int nreal, int nreal_bias)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 4242);
    const char *rn[] = {"mu", "p_target", "realization", "converged", "z", "n_m",
                        "phi_pR", "phi_mR"};
    const char *pn[] = {"mu", "p_target", "n_real", "n_dropped", "z", "z_se",
                        "n_m", "n_m_se", "phi_pR", "phi_pR_se", "phi_mR",
                        "phi_mR_se"};
    char p1[512], p2[512];
    path_of(p1, sizeof p1, "realizations.tsv");
    path_of(p2, sizeof p2, "points.tsv");
    jam_tsv_writer wr, wp;
    assert_int_equal(jam_tsv_open(&wr, p1), JAM_OK);
    assert_int_equal(jam_tsv_open(&wp, p2), JAM_OK);
    jam_tsv_columns(&wr, 8, rn, NULL);
    jam_tsv_columns(&wp, 12, pn, NULL);
    for (int m = 0; m < 3; m++)
        for (int j = 0; j < np; j++) {
            double p = PS[j], s[4] = {0}, s2[4] = {0};
            for (int k = 0; k < nreal + 1; k++) {
                /* one non-converged packing per point, which must be ignored */
                int conv = k < nreal;
                double x[4];
                x[0] = TRUTH[m][0] + 3.1 * cbrt(p) + gsl_ran_gaussian(r, 0.03);
                x[1] = TRUTH[m][3] == 0
                           ? 0
                           : TRUTH[m][3] - 1.2 * cbrt(p) + gsl_ran_gaussian(r, 0.02);
                x[2] = TRUTH[m][1] + 0.52 * pow(p, 2.0 / 3) + gsl_ran_gaussian(r, 0.003);
                x[3] = TRUTH[m][2] + 0.41 * cbrt(p) + gsl_ran_gaussian(r, 0.004);
                if (!conv)
                    for (int q = 0; q < 4; q++) x[q] += 10;
                double row[8] = {MUS[m], p, k, conv, x[0], x[1], x[2], x[3]};
                jam_tsv_row(&wr, row);
                if (conv)
                    for (int q = 0; q < 4; q++) {
                        s[q] += x[q];
                        s2[q] += x[q] * x[q];
                    }
            }
            double prow[12] = {MUS[m], p, nreal + nreal_bias, 1};
            for (int q = 0; q < 4; q++) {
                double mean = s[q] / nreal;
                double var = (s2[q] - nreal * mean * mean) / (nreal - 1);
                prow[4 + 2 * q] = mean;
                prow[5 + 2 * q] = var > 0 ? sqrt(var / nreal) : 0;
            }
            jam_tsv_row(&wp, prow);
        }
    assert_int_equal(jam_tsv_commit(&wr), JAM_OK);
    assert_int_equal(jam_tsv_commit(&wp), JAM_OK);
    gsl_rng_free(r);
}

static char *slurp(const char *name)
{
    char p[512];
    path_of(p, sizeof p, name);
    FILE *f = fopen(p, "r");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *b = malloc((size_t)n + 1);
    assert_int_equal(fread(b, 1, (size_t)n, f), (size_t)n);
    b[n] = '\0';
    fclose(f);
    return b;
}

static void test_extrapolate(void **state)
{
    (void)state;
    make_scene(6, 30, 0);
    const char *args = "--points points.tsv --realizations realizations.tsv "
                       "--boot 400 -o zero.tsv";
    assert_int_equal(tool("jam_extrapolate", "%s", args), 0);
    jam_tsv_table t = read_table("zero.tsv");
    assert_int_equal(t.nrows, 3);
    const char *xs[4] = {"z0", "phi_pR0", "phi_mR0", "n_m0"};
    for (int m = 0; m < 3; m++) {
        assert_float_equal(get(&t, m, "mu"), MUS[m], 0);
        assert_float_equal(get(&t, m, "n_p"), 6, 0);
        for (int q = 0; q < 4; q++) {
            char se[32], sfit[32], sboot[32];
            snprintf(se, sizeof se, "%s_se", xs[q]);
            snprintf(sfit, sizeof sfit, "%s_se_fit", xs[q]);
            snprintf(sboot, sizeof sboot, "%s_se_boot", xs[q]);
            double v = get(&t, m, xs[q]);
            if (TRUTH[m][q] == 0) {   /* n_m == 0 exactly: no fit, exact 0 */
                assert_float_equal(v, 0, 0);
                assert_float_equal(get(&t, m, se), 0, 0);
                continue;
            }
            double e = get(&t, m, se), fe = get(&t, m, sfit), be = get(&t, m, sboot);
            assert_true(e > 0 && be > 0 && fe > 0);
            /* within 4 sigma of the truth; the error is the larger of the two
             * estimates of the same spread, which agree to within the
             * bootstrap's own noise at 30 realizations */
            if (fabs(v - TRUTH[m][q]) > 4 * e)
                fail_msg("mu %g %s = %g +- %g, truth %g", MUS[m], xs[q], v, e,
                         TRUTH[m][q]);
            assert_float_equal(e, fmax(fe, be), 0);
            assert_true(be > 0.7 * fe && be < 1.4 * fe);
        }
        /* the law holds at every pressure: the rule keeps all six */
        assert_float_equal(get(&t, m, "z_np"), 6, 0);
        assert_float_equal(get(&t, m, "z_fit"), 1, 0);
        assert_float_equal(get(&t, m, "z_beta"), 1.0 / 3, 1e-9);
        assert_float_equal(get(&t, m, "phi_pR_beta"), 2.0 / 3, 1e-9);
        double bf = get(&t, m, "z_beta_free"), bfe = get(&t, m, "z_beta_free_se");
        assert_true(fabs(bf - 1.0 / 3) < 4 * bfe);
    }
    jam_tsv_table_free(&t);

    /* same inputs, same bytes */
    char *first = slurp("zero.tsv");
    assert_int_equal(tool("jam_extrapolate", "%s -o zero2.tsv", args), 0);
    char *second = slurp("zero2.tsv");
    assert_string_equal(first, second);
    free(first);
    free(second);

    /* linear law: every exponent 1/2 */
    assert_int_equal(tool("jam_extrapolate", "%s --law linear -o zl.tsv", args), 0);
    t = read_table("zl.tsv");
    assert_float_equal(get(&t, 0, "phi_pR_beta"), 0.5, 1e-12);
    jam_tsv_table_free(&t);

    assert_int_equal(tool("jam_extrapolate", "%s --law cubic", args), 2);
    assert_int_equal(tool("jam_extrapolate", "--points points.tsv -o x.tsv"), 2);
}

static void test_extrapolate_bad_input(void **state)
{
    (void)state;
    const char *args = "--points points.tsv --realizations realizations.tsv "
                       "--boot 50 -o zero.tsv";
    /* one pressure per mu: no extrapolation; the outcome says so and the
     * numbers are NaN, not made up */
    make_scene(1, 10, 0);
    assert_int_equal(tool("jam_extrapolate", "%s", args), 0);
    jam_tsv_table t = read_table("zero.tsv");
    assert_true(isnan(get(&t, 0, "z0")));
    assert_true(isnan(get(&t, 0, "z0_se")));
    assert_float_equal(get(&t, 0, "z_fit"), 0, 0);
    jam_tsv_table_free(&t);
    /* two pressures: fitted, but the range rule cannot test the law */
    make_scene(2, 10, 0);
    assert_int_equal(tool("jam_extrapolate", "%s -o z2.tsv", args), 0);
    t = read_table("z2.tsv");
    assert_true(isfinite(get(&t, 0, "z0")));
    assert_float_equal(get(&t, 0, "z_fit"), 3, 0);
    jam_tsv_table_free(&t);
    assert_int_equal(tool("jam_extrapolate", "%s --boot 1", args), 3);
    assert_int_equal(tool("jam_extrapolate", "%s --p-max -1", args), 3);
    assert_int_equal(tool("jam_extrapolate", "%s --range some", args), 2);

    /* point table and realization table disagree on n_real */
    make_scene(6, 10, 1);
    assert_int_equal(tool("jam_extrapolate", "%s -o z3.tsv", args), 3);

    /* missing column */
    write_text("points.tsv", "mu\tp_target\tn_real\n0.1\t1e-4\t3\n");
    assert_int_equal(tool("jam_extrapolate", "%s -o z4.tsv", args), 3);
}

/* -------------------------------------------------------- jam_muscale */

/* zero.tsv from the Fig. 4 laws with known exponents:
 *   mu < 1:   z = 3.975 - 1.1 mu^0.7,  phi = 0.8395 - 0.09 mu^0.77
 *   mu >= 1:  phi - 0.758 = d, z - 3 = 270 d^{1.7}, d = 0.0215 mu^-0.6
 *   mu >= 100: exactly at the limits (the plateau) */
static void make_zero(double mus_extra_nan, int flip)
{
    static const double mus[] = {1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1, 2, 5,
                                 10, 20, 50, 100, 300, 1000};
    const int n = sizeof mus / sizeof mus[0];
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 99);
    const char *names[] = {"mu", "z0", "z0_se", "z_fit", "phi_pR0", "phi_pR0_se",
                           "phi_pR_fit"};
    char p[512];
    path_of(p, sizeof p, "zero.tsv");
    jam_tsv_writer w;
    assert_int_equal(jam_tsv_open(&w, p), JAM_OK);
    jam_tsv_columns(&w, 7, names, NULL);
    for (int i = 0; i < n; i++) {
        double mu = mus[i], z, phi, sz = 0.004, sp = 3e-4;
        if (mu < 1) {
            z = 3.975 - 1.1 * pow(mu, 0.7);
            phi = 0.8395 - 0.09 * pow(mu, 0.77);
        } else {
            double u = pow(1 / mu, 0.6);
            phi = 0.758 + 0.0215 * u;
            z = 3.0 + 0.9 * pow(0.0215 * u, 1.7) * 300;
        }
        if (mu >= 100) {   /* the plateau: exactly at the limits */
            z = 3.0;
            phi = 0.758;
        }
        z += gsl_ran_gaussian(r, sz);
        phi += gsl_ran_gaussian(r, sp);
        int outcome = 1;
        if (mu == mus_extra_nan) {   /* a mu without a p -> 0 value */
            z = NAN;
            outcome = 0;
        }
        if (flip && mu == 3e-2) z = 4.2;
        double row[7] = {mu, z, sz, outcome, phi, sp, 1};
        jam_tsv_row(&w, row);
    }
    assert_int_equal(jam_tsv_commit(&w), JAM_OK);
    gsl_rng_free(r);
}

static void near(const jam_tsv_table *t, const char *col, double truth, double k)
{
    char se[64];
    snprintf(se, sizeof se, "%s_se", col);
    double v = get(t, 0, col), e = get(t, 0, se);
    if (!(e > 0) || fabs(v - truth) > k * e)
        fail_msg("%s = %g +- %g, truth %g", col, v, e, truth);
}

static void test_muscale(void **state)
{
    (void)state;
    make_zero(-1, 0);
    /* c over mu <= 0.5: the synthetic mu = 1 point belongs to the large-mu
     * law, not to the small-mu ones c is built from */
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o mu.tsv --c-mu-max 0.5"), 0);
    jam_tsv_table t = read_table("mu.tsv");
    assert_int_equal(t.nrows, 1);
    near(&t, "z00", 3.975, 4);
    near(&t, "a", 0.7, 4);
    near(&t, "phi00", 0.8395, 4);
    near(&t, "b", 0.77, 4);
    /* mu <= 1 obeys both small-mu laws exactly, so c = a/b */
    near(&t, "c", 0.7 / 0.77, 4);
    near(&t, "zinf", 3.0, 4);
    near(&t, "phiinf", 0.758, 4);
    near(&t, "e", 1.7, 4);
    assert_float_equal(get(&t, 0, "small_mu_max"), 0.1, 0);
    assert_float_equal(get(&t, 0, "large_mu_min"), 1, 0);
    assert_float_equal(get(&t, 0, "n_small"), 5, 0);
    assert_float_equal(get(&t, 0, "n_plateau"), 3, 0);
    assert_true(get(&t, 0, "a_chi2dof") < 5);
    for (const char *const *f = (const char *const[]){"a_fit", "b_fit", "c_fit",
                                                       "inf_fit", "e_fit", NULL};
         *f; f++)
        assert_float_equal(get(&t, 0, *f), 1, 0);
    jam_tsv_table_free(&t);

    /* a tighter small-mu range is honoured and recorded */
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o mu2.tsv "
                          "--small-mu-max 0.05 --large-mu-min 2"), 0);
    t = read_table("mu2.tsv");
    assert_float_equal(get(&t, 0, "n_small"), 4, 0);
    assert_float_equal(get(&t, 0, "small_mu_max"), 0.05, 0);
    jam_tsv_table_free(&t);
}

/* A law that cannot be fitted is an outcome with its reason, not a failure
 * of the tool: no data (too few points) is 0, a series that contradicts the
 * law is -1 (refused); bad options and bad input still fail. */
static int has_comment(const jam_tsv_table *t, const char *prefix)
{
    for (int k = 0; k < t->ncomments; k++)
        if (strncmp(t->comment[k], prefix, strlen(prefix)) == 0) return 1;
    return 0;
}

static void test_muscale_outcomes(void **state)
{
    (void)state;
    make_zero(-1, 0);
    /* two small-mu points: fewer than the 3 parameters of z00 - A mu^a */
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o m.tsv "
                          "--small-mu-max 0.003"), 0);
    jam_tsv_table t = read_table("m.tsv");
    assert_float_equal(get(&t, 0, "a_fit"), 0, 0);
    assert_float_equal(get(&t, 0, "c_fit"), 0, 0);
    assert_true(isnan(get(&t, 0, "a")) && isnan(get(&t, 0, "z00")));
    assert_true(has_comment(&t, "a_fit: z0 vs mu: 2 points in the range"));
    jam_tsv_table_free(&t);
    /* no plateau: zinf, phiinf and e have no data, a is still fitted */
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o m.tsv "
                          "--plateau-mu-min 5000"), 0);
    t = read_table("m.tsv");
    assert_true(isnan(get(&t, 0, "zinf")) && isnan(get(&t, 0, "e")));
    assert_float_equal(get(&t, 0, "inf_fit"), 0, 0);
    assert_float_equal(get(&t, 0, "e_fit"), 0, 0);
    assert_true(isfinite(get(&t, 0, "a")));
    jam_tsv_table_free(&t);
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o m.tsv "
                          "--large-mu-min 200"), 2);
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o m.tsv "
                          "--small-mu-max abc"), 3);
    /* a mu without a p -> 0 value is left out, and said */
    make_zero(1e-2, 0);
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o m2.tsv"), 0);
    t = read_table("m2.tsv");
    assert_float_equal(get(&t, 0, "n_small"), 4, 0);
    assert_true(has_comment(&t, "left out: mu = 0.01"));
    jam_tsv_table_free(&t);
    /* a series that turns round contradicts the law: refused, and c (built
     * on a's limit) with it */
    make_zero(-1, 1);
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o m3.tsv"), 0);
    t = read_table("m3.tsv");
    assert_float_equal(get(&t, 0, "a_fit"), -1, 0);
    assert_float_equal(get(&t, 0, "b_fit"), 1, 0);
    assert_float_equal(get(&t, 0, "c_fit"), -1, 0);
    assert_true(has_comment(&t, "a_fit: z0 vs mu: series is not monotonic"));
    jam_tsv_table_free(&t);
    /* a table without the outcome columns is bad input */
    write_text("zero.tsv", "mu\tz0\tz0_se\tphi_pR0\tphi_pR0_se\n0.1\t3.9\t0.01\t0.83\t0.001\n");
    assert_int_equal(tool("jam_muscale", "--zero zero.tsv -o m4.tsv"), 3);
    char p[512];
    path_of(p, sizeof p, "m4.tsv");
    assert_int_not_equal(access(p, F_OK), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_tsvcat, setup, teardown),
        cmocka_unit_test_setup_teardown(test_extrapolate, setup, teardown),
        cmocka_unit_test_setup_teardown(test_extrapolate_bad_input, setup, teardown),
        cmocka_unit_test_setup_teardown(test_muscale, setup, teardown),
        cmocka_unit_test_setup_teardown(test_muscale_outcomes, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
