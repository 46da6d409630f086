/* test_contact_stats.c — the per-packing analysis on hand-built packings with
 * known answers, the jam-stats file (round trip, same bytes, refusal of bad
 * files) and the jam_extract tool (exit codes, no output on error). */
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
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <hdf5.h>

#include "contact_stats.h"
#include "packing.h"
#include "tsv.h"

/* cmocka 1.1 compares floats only in single precision: a double version
 * with an absolute tolerance that prints both values. */
#define TEST_TMPDIR_NAME "test_contact_stats"
#include "test_tmpdir.h"

/* ---- hand-built packings ----------------------------------------------- */

#define R0 0.5123            /* lattice radius (high-entropy value)          */
#define SQUEEZE 0.999        /* lattice spacing = 2 R0 * SQUEEZE (overlap)   */
#define MU 0.3786

/* A packing with room for n particles and ncmax contacts; pk->nc counts the
 * contacts added so far. */
static void make(jam_packing *pk, int n, int ncmax, double box, double mu)
{
    assert_int_equal(jam_packing_alloc(pk, n, ncmax), JAM_OK);
    pk->nc = 0;
    pk->box = box;
    pk->mu = mu;
    pk->p_target = 2e-5;
    pk->pressure = 2.0001e-5;
    pk->converged = 1;
    pk->steps = 1234;
    for (int i = 0; i < n; i++)
        pk->r[i] = R0;
}

/* Contact forces vary (high entropy) but stay within 30% of 2.385. */
static int add(jam_packing *pk, int i, int j, double ft_over_mufn)
{
    int c = pk->nc++;
    pk->ci[c] = i < j ? i : j;
    pk->cj[c] = i < j ? j : i;
    pk->fn[c] = 2.385 * (1.0 + 0.3 * sin(1.7 * c + 0.4));
    pk->ft[c] = ft_over_mufn * pk->mu * pk->fn[c];
    pk->overlap[c] = 1e-3;
    return c;
}

/* k x k square lattice on the torus: 2 k^2 contacts, z = 4.  Extra particle
 * and contact capacity is left for the caller. */
static void square(jam_packing *pk, int k, int extra_n, int extra_c, double mu)
{
    double a = 2 * R0 * SQUEEZE;
    make(pk, k * k + extra_n, 2 * k * k + extra_c, k * a, mu);
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++) {
            int p = i * k + j;
            pk->x[p] = (j + 0.5) * a;
            pk->y[p] = (i + 0.5) * a;
            add(pk, p, i * k + (j + 1) % k, 0.0);
            add(pk, p, ((i + 1) % k) * k + j, 0.0);
        }
}

static const double SQUARE_PHI = M_PI / 4.0 / (SQUEEZE * SQUEEZE);

static jam_contact_stats analyse(const jam_packing *pk, jam_contact_stats_params par)
{
    jam_contact_stats st;
    jam_status s = jam_contact_stats_analyse(pk, &par, 7, "hand-built", &st);
    if (s)
        fail_msg("analysis failed: %s", jam_last_error());
    return st;
}

static void test_square_lattice(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 0, 0, MU);
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n, 36);
    assert_int_equal(st.n_i, 36);
    assert_int_equal(st.n_c, 72);
    assert_int_equal(st.n_rattlers, 0);
    assert_int_equal(st.n_weak, 0);
    assert_true(st.z == 4.0);
    assert_true(st.rattler_fraction == 0.0);
    assert_close(st.phi_pR, SQUARE_PHI, 1e-12);
    assert_true(st.phi_mR == st.phi_pR);
    assert_int_equal(st.realization, 7);
    /* normalised forces have mean 1 over the network */
    double s = 0;
    for (int k = 0; k < st.n_c; k++)
        s += st.fn_norm[k];
    assert_close(s / st.n_c, 1.0, 1e-13);
    assert_int_equal(st.mobilisation_defined, 1);
    assert_int_equal(st.n_m_count[1], 0);
    assert_true(st.n_m == 0.0);
    assert_true(st.iso_ok);
    assert_close(st.iso_bound, 3.0, 0);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

static void test_triangular_lattice(void **state)
{
    (void)state;
    int k = 6;
    jam_packing pk;
    make(&pk, k * k, 3 * k * k, 6.1, MU);
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++) {
            int p = i * k + j;
            add(&pk, p, i * k + (j + 1) % k, 0.1);
            add(&pk, p, ((i + 1) % k) * k + j, -0.2);
            add(&pk, p, ((i + 1) % k) * k + (j + 1) % k, 0.3);
        }
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n_c, 108);
    assert_true(st.z == 6.0);
    assert_close(st.phi_pR, 36 * M_PI * R0 * R0 / (6.1 * 6.1), 1e-12);
    assert_true(st.iso_ok);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

static void test_caged_rattler(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 1, 0, MU);
    double rr = 0.2345;
    pk.r[36] = rr;            /* sits in a lattice hole, touches nothing */
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n, 37);
    assert_int_equal(st.n_i, 36);
    assert_int_equal(st.n_rattlers, 1);
    assert_int_equal(st.rattler[36], 1);
    for (int i = 0; i < 36; i++)
        assert_int_equal(st.rattler[i], 0);
    assert_true(st.z == 4.0);
    assert_close(st.rattler_fraction, 1.0 / 37, 1e-15);
    double L2 = pk.box * pk.box;
    assert_close(st.phi_mR, SQUARE_PHI, 1e-12);
    assert_close(st.phi_pR, SQUARE_PHI + M_PI * rr * rr / L2, 1e-12);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* lattice 0 - A - B - C: C goes in sweep 1, B in 2, A in 3; the lattice
 * particle 0 keeps its 4 lattice contacts. */
static void test_cascade(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 3, 3, MU);
    int A = 36, B = 37, C = 38;
    add(&pk, 0, A, 0.5);
    add(&pk, A, B, 0.5);
    add(&pk, B, C, 0.5);
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n_rattlers, 3);
    assert_int_equal(st.rattler_rounds, 3);
    assert_int_equal(st.n_c, 72);
    assert_true(st.z == 4.0);
    assert_int_equal(st.rattler[A] + st.rattler[B] + st.rattler[C], 3);
    assert_int_equal(st.rattler[0], 0);
    /* the chain contacts are not in the network */
    for (int k = 0; k < st.n_c; k++)
        assert_true(st.net_index[k] < 72);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* A detached ring of 5: every member has 2 contacts, so it survives z_min = 2
 * but not z_min = 3. */
static void test_ring_zmin(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 5, 5, MU);
    for (int q = 0; q < 5; q++)
        add(&pk, 36 + q, 36 + (q + 1) % 5, 0.2);
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n_i, 41);
    assert_int_equal(st.n_c, 77);
    assert_close(st.z, 2.0 * 77 / 41, 1e-15);
    jam_contact_stats_free(&st);
    jam_contact_stats_params p3 = jam_contact_stats_defaults();
    p3.z_min = 3;
    st = analyse(&pk, p3);
    assert_int_equal(st.n_i, 36);
    assert_int_equal(st.n_rattlers, 5);
    assert_int_equal(st.rattler_rounds, 1);
    assert_true(st.z == 4.0);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* Two contacts at 0.999 and 1.001 times the cut: only the first breaks. */
static void test_weak_cut(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 0, 0, MU);
    for (int c = 0; c < pk.nc; c++)
        pk.fn[c] = 1.7;
    /* the cut is 1e-3 of the mean over all 72 contacts, these two included;
     * they move the mean by ~1e-5 relative, far below the 1e-3 margins */
    double mean70 = 1.7 * 70.0 / 72.0;
    pk.fn[5] = 0.999e-3 * mean70;
    pk.fn[40] = 1.001e-3 * mean70;
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    double mean = 0;
    for (int c = 0; c < pk.nc; c++)
        mean += pk.fn[c];
    mean /= pk.nc;
    assert_close(st.mean_fn_all, mean, 1e-14);
    assert_true(pk.fn[5] < 1e-3 * mean && pk.fn[40] > 1e-3 * mean);
    assert_int_equal(st.n_weak, 1);
    assert_int_equal(st.n_c, 71);
    assert_int_equal(st.n_rattlers, 0);     /* its ends keep 3 contacts */
    for (int k = 0; k < st.n_c; k++)
        assert_int_not_equal(st.net_index[k], 5);
    assert_close(st.z, 2.0 * 71 / 36, 1e-15);
    jam_contact_stats_free(&st);
    /* the cut is a parameter: at 0 nothing breaks */
    jam_contact_stats_params p0 = jam_contact_stats_defaults();
    p0.weak_cut = 0;
    st = analyse(&pk, p0);
    assert_int_equal(st.n_weak, 0);
    assert_int_equal(st.n_c, 72);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* The reference mean is over all contacts before removal: huge forces on a
 * dangling chain (rattlers) raise it enough to break a lattice contact that
 * the network mean alone would keep. */
static void test_weak_mean_before_removal(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 3, 3, MU);
    for (int c = 0; c < pk.nc; c++)
        pk.fn[c] = 1.0;
    pk.fn[10] = 0.02;
    int c1 = add(&pk, 0, 36, 0), c2 = add(&pk, 36, 37, 0), c3 = add(&pk, 37, 38, 0);
    pk.fn[c1] = pk.fn[c2] = pk.fn[c3] = 1000.0;
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    /* mean_all = (71 + 0.02 + 3000)/75 = 40.9, cut 0.041 > 0.02 */
    assert_close(st.mean_fn_all, (71 + 0.02 + 3000) / 75.0, 1e-12);
    assert_int_equal(st.n_weak, 1);
    assert_int_equal(st.n_c, 71);
    assert_int_equal(st.n_rattlers, 3);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* m known per contact, each group just inside the next tolerance: 3 at
 * 1 - 1e-12, 2 at 1 - 2e-8, 4 at 1 - 2e-6, 1 at 1 - 2e-4, 5 at 0.99, the
 * rest (57) at 0.3025 (mid-bin). */
static void mobilised_lattice(jam_packing *pk)
{
    square(pk, 6, 0, 0, MU);
    for (int c = 0; c < pk->nc; c++) {
        double m = 0.3025;
        if (c < 3) m = 1 - 1e-12;
        else if (c < 5) m = 1 - 2e-8;
        else if (c < 9) m = 1 - 2e-6;
        else if (c < 10) m = 1 - 2e-4;
        else if (c < 15) m = 0.99;
        pk->ft[c] = (c % 2 ? -1 : 1) * m * pk->mu * pk->fn[c];
    }
}

static void test_mobilisation_counts(void **state)
{
    (void)state;
    jam_packing pk;
    mobilised_lattice(&pk);
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n_m_count[0], 3);    /* eps = 1e-8 */
    assert_int_equal(st.n_m_count[1], 5);    /* eps = 1e-6 */
    assert_int_equal(st.n_m_count[2], 9);    /* eps = 1e-4 */
    assert_int_equal(st.n_m_count[4], 15);   /* eps = 3e-2: 0.99 too */
    assert_int_equal(st.n_m_nm, 5);
    assert_close(st.n_m, 5.0 / 36, 1e-15);
    assert_int_equal(st.n_over_cone, 0);
    assert_close(st.max_m, 1 - 1e-12, 1e-15);
    for (int k = 0; k < st.n_c; k++) {
        int c = st.net_index[k];
        assert_close(st.m[k], fabs(pk.ft[c]) / (MU * pk.fn[c]), 1e-15);
        /* signed, normalised by mu <F_n>_network */
        assert_close(st.ft_mu_norm[k], pk.ft[c] / (MU * st.mean_fn), 1e-14);
    }
    assert_true(st.ft_mu_norm[1] < 0 && st.ft_mu_norm[0] > 0);
    /* m just above the cone by rounding is tolerated, beyond it is counted */
    pk.ft[20] = (1 + 1e-6) * MU * pk.fn[20];
    jam_contact_stats_free(&st);
    st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n_over_cone, 1);
    assert_int_equal(st.n_m_count[0], 4);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* Every counting rule on a packing with a known answer: a 30 x 30 lattice
 * (N_i = 900, N_c = 1800, z = 4) whose contacts hold a flat part (1200
 * contacts at m = (i + 1/2)/1200, so that C is exactly linear on the grid of
 * the jump, C = (2/3) m below the window's end), 500 at the cone and an
 * excess of 100 at m = 0.995, just below it. */
static void test_counting_rules(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 30, 0, 0, MU);
    assert_int_equal(pk.nc, 1800);
    for (int c = 0; c < pk.nc; c++) {
        double m = c < 1200 ? (c + 0.5) / 1200 : c < 1700 ? 1.0 : 0.995;
        pk.ft[c] = (c % 2 ? -1 : 1) * m * pk.mu * pk.fn[c];
    }
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.n_i, 900);
    assert_close(st.z, 4.0, 0);
    /* m >= 1 - eps: the cone alone up to 1e-4; 1e-2 adds the excess and the
     * flat contacts above 0.99 (12), 3e-2 those above 0.97 (36) */
    const int want[JAM_CS_NEPS] = {500, 500, 500, 612, 636};
    for (int e = 0; e < JAM_CS_NEPS; e++) {
        assert_int_equal(st.n_m_count[e], want[e]);
        assert_close(st.n_m_rule[e], want[e] / 900.0, 1e-15);
    }
    assert_close(st.n_m, 500 / 900.0, 1e-15);
    assert_true(st.n_m_rule[JAM_CS_RULE_COUNTED] == st.n_m);   /* the default nm_eps */
    /* jump = 1 - (2/3): the cone and the excess; n_m_jump = (z/2) jump = 600/900 */
    assert_close(st.jump, 1.0 / 3, 1e-12);
    assert_close(st.n_m_rule[JAM_CS_RULE_JUMP], 600 / 900.0, 1e-12);
    assert_string_equal(st.jump_why, "");
    double row[JAM_CS_NCOLS];
    jam_contact_stats_row(&st, row);
    for (int k = 0; k < JAM_CS_NRULE; k++) {
        char name[32];
        snprintf(name, sizeof name, "n_m_%s", jam_contact_stats_rule_name[k]);
        int c = -1;
        for (int j = 0; j < JAM_CS_NCOLS; j++)
            if (!strcmp(jam_contact_stats_col_name(j), name)) c = j;
        assert_true(c >= 0);
        assert_true(row[c] == st.n_m_rule[k]);
    }
    assert_string_equal(jam_contact_stats_col_name(JAM_CS_NCOLS - 1), "jump");
    assert_true(row[JAM_CS_NCOLS - 1] == st.jump);
    jam_contact_stats_free(&st);
    /* too few contacts in 0.2 <= m <= 0.9 for the line: NaN, with the reason */
    for (int c = 0; c < pk.nc; c++)
        pk.ft[c] = (c < 9 ? 0.5 : c < 900 ? 0.1 : 1.0) * pk.mu * pk.fn[c];
    st = analyse(&pk, jam_contact_stats_defaults());
    assert_true(isnan(st.jump) && isnan(st.n_m_rule[JAM_CS_RULE_JUMP]));
    assert_non_null(strstr(st.jump_why, "fewer than 10"));
    assert_int_equal(st.n_m_count[0], 900);   /* the eps rules are unaffected */
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

static double hist_sum(const gsl_histogram *h, size_t upto)
{
    double s = 0;
    for (size_t k = 0; k <= upto; k++)
        s += gsl_histogram_get(h, k);
    return s;
}

/* n_m = (z/2)(1 - C(1-)) with C(1-) read off the histogram edge 1 - eps. */
static void test_nm_equals_cm_jump(void **state)
{
    (void)state;
    jam_packing pk;
    mobilised_lattice(&pk);
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    gsl_histogram *h;
    assert_int_equal(jam_contact_stats_mhist_alloc(200, st.par.nm_eps, &h), JAM_OK);
    assert_int_equal(gsl_histogram_bins(h), 201);
    jam_contact_stats_mhist_add(h, st.m, st.n_c);
    assert_true(hist_sum(h, 200) == st.n_c);           /* C(1) = 1 */
    double c_below = hist_sum(h, 199) / st.n_c;        /* C(1 - eps) */
    assert_close(jam_contact_stats_mhist_upper(h, 199), 1 - 1e-6, 0);
    assert_true(jam_contact_stats_mhist_upper(h, 200) == 1.0);
    assert_close(c_below, 1.0 - 5.0 / 72, 1e-15);
    assert_close(st.n_m, st.z / 2 * (1 - c_below), 1e-15);
    /* 0.99 falls in [0.985, 0.99)/[0.99, 0.995) depending on rounding, and
     * never in the fully mobilised bin; 0.3025 is inside bin 60 */
    assert_true(gsl_histogram_get(h, 197) + gsl_histogram_get(h, 198) == 5);
    assert_true(gsl_histogram_get(h, 60) == 72 - 15);
    assert_true(gsl_histogram_get(h, 199) == 4 + 1);   /* [0.995, 1 - eps) */
    /* m = 1 exactly and m above 1 go to the last bin; NaN is skipped */
    double extra[3] = {1.0, 1.0 + 1e-3, NAN};
    jam_contact_stats_mhist_add(h, extra, 3);
    assert_true(gsl_histogram_get(h, 200) == 5 + 2);
    gsl_histogram_free(h);
    assert_int_equal(jam_contact_stats_mhist_alloc(1, 1e-6, &h), JAM_ERR_USAGE);
    assert_int_equal(jam_contact_stats_mhist_alloc(200, 0.01, &h), JAM_ERR_USAGE);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

static void test_mu_zero(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 0, 0, 0.0);
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(st.mobilisation_defined, 0);
    for (int e = 0; e < JAM_CS_NEPS; e++)
        assert_int_equal(st.n_m_count[e], 0);
    assert_true(st.n_m == 0.0);
    for (int e = 0; e < JAM_CS_NEPS; e++)
        assert_true(st.n_m_rule[e] == 0.0);
    assert_true(isnan(st.jump) && isnan(st.n_m_rule[JAM_CS_RULE_JUMP]));
    assert_non_null(strstr(st.jump_why, "mu = 0"));
    assert_true(isnan(st.m[0]) && isnan(st.ft_mu_norm[0]));
    assert_true(!isnan(st.fn_norm[0]));
    assert_true(st.iso_bound == 4.0);          /* frictionless: z >= 2d */
    assert_true(st.iso_ok);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* Every contact at the cone: n_m = 2, z = 4 < 3 + n_m = 5, flagged. */
static void test_iso_flag(void **state)
{
    (void)state;
    jam_packing pk;
    square(&pk, 6, 0, 0, MU);
    for (int c = 0; c < pk.nc; c++)
        pk.ft[c] = MU * pk.fn[c];
    jam_contact_stats st = analyse(&pk, jam_contact_stats_defaults());
    assert_close(st.n_m, 2.0, 1e-15);
    assert_close(st.iso_margin, -1.0, 1e-15);
    assert_false(st.iso_ok);
    jam_contact_stats_free(&st);
    /* half of the contacts at the cone: n_m = 1, z = 4 = 3 + n_m, marginal */
    for (int c = 0; c < pk.nc; c++)
        pk.ft[c] = (c % 2 ? 0.5 : 1.0) * MU * pk.fn[c];
    st = analyse(&pk, jam_contact_stats_defaults());
    assert_close(st.n_m, 1.0, 1e-15);
    assert_true(st.iso_ok);
    jam_contact_stats_free(&st);
    /* three more at the cone: n_m = 39/36, margin -3/36 < -(2/36 + 0.005) */
    pk.ft[1] = MU * pk.fn[1];
    pk.ft[3] = MU * pk.fn[3];
    pk.ft[5] = MU * pk.fn[5];
    st = analyse(&pk, jam_contact_stats_defaults());
    assert_false(st.iso_ok);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

static void test_bad_packing(void **state)
{
    (void)state;
    jam_packing pk;
    jam_contact_stats st;
    jam_contact_stats_params par = jam_contact_stats_defaults();
    square(&pk, 4, 0, 0, MU);
    pk.cj[3] = 99;
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, -1, "bad.h5", &st), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "bad.h5"));
    assert_non_null(strstr(jam_last_error(), "contact 3"));
    assert_null(st.m);
    pk.cj[3] = pk.ci[3];
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, -1, "bad.h5", &st), JAM_ERR_INPUT);
    pk.cj[3] = pk.ci[3] + 1;
    pk.fn[2] = NAN;
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, -1, "bad.h5", &st), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "non-finite"));
    pk.fn[2] = 1;
    pk.mu = -0.1;
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, -1, "bad.h5", &st), JAM_ERR_INPUT);
    pk.mu = MU;
    par.nm_eps = 0;
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, -1, "bad.h5", &st), JAM_ERR_USAGE);
    par = jam_contact_stats_defaults();
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, -1, "bad.h5", &st), JAM_OK);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
    /* a packing with particles but no contacts: all rattlers, z is NaN, and
     * the stats file (empty network datasets) still round-trips */
    make(&pk, 5, 0, 3.0, MU);
    assert_int_equal(jam_contact_stats_analyse(&pk, &par, -1, "empty", &st), JAM_OK);
    assert_int_equal(st.n_i, 0);
    assert_true(isnan(st.z) && st.rattler_fraction == 1.0);
    char p[512];
    snprintf(p, sizeof p, "%s/empty.h5", dir);
    assert_int_equal(jam_contact_stats_write(p, &st, NULL), JAM_OK);
    jam_contact_stats rd;
    assert_int_equal(jam_contact_stats_read(p, &rd), JAM_OK);
    assert_int_equal(rd.n_c, 0);
    assert_int_equal(rd.n_rattlers, 5);
    assert_true(isnan(rd.z) && isnan(rd.mean_fn));
    jam_contact_stats_free(&rd);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
}

/* ---- the jam-stats file ---------------------------------------------- */

static char *slurp(const char *path, long *len)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    *len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)*len + 1);
    assert_int_equal(fread(b, 1, (size_t)*len, f), (size_t)*len);
    fclose(f);
    return b;
}

static void write_stats(const char *path, jam_contact_stats *st)
{
    jam_packing pk;
    mobilised_lattice(&pk);
    pk.r[3] = 0.1;
    pk.nc -= 4;      /* particle 35 keeps 1 contact: a rattler */
    *st = analyse(&pk, jam_contact_stats_defaults());
    assert_int_equal(jam_contact_stats_write(path, st, "in.h5"), JAM_OK);
    jam_packing_free(&pk);
}

static void test_stats_roundtrip(void **state)
{
    (void)state;
    char p1[512], p2[512];
    snprintf(p1, sizeof p1, "%s/a.h5", dir);
    snprintf(p2, sizeof p2, "%s/b.h5", dir);
    jam_contact_stats st, rd;
    write_stats(p1, &st);
    assert_int_equal(count_entries(), 1);       /* no temporary left */
    assert_int_equal(jam_contact_stats_read(p1, &rd), JAM_OK);
    assert_int_equal(rd.n, st.n);
    assert_int_equal(rd.n_i, st.n_i);
    assert_int_equal(rd.n_c, st.n_c);
    assert_int_equal(rd.n_rattlers, st.n_rattlers);
    assert_int_equal(rd.realization, 7);
    assert_int_equal(rd.converged, 1);
    assert_true(rd.z == st.z && rd.n_m == st.n_m && rd.phi_pR == st.phi_pR &&
                rd.phi_mR == st.phi_mR && rd.mean_fn == st.mean_fn &&
                rd.pressure == st.pressure && rd.mu == st.mu &&
                rd.p_target == st.p_target && rd.mean_fn_all == st.mean_fn_all);
    for (int e = 0; e < JAM_CS_NEPS; e++)
        assert_int_equal(rd.n_m_count[e], st.n_m_count[e]);
    for (int k = 0; k < JAM_CS_NRULE; k++)
        assert_true(rd.n_m_rule[k] == st.n_m_rule[k]);
    assert_true(isfinite(st.jump) && rd.jump == st.jump);
    assert_string_equal(rd.jump_why, st.jump_why);
    assert_true(rd.par.weak_cut == 1e-3 && rd.par.z_min == 2 && rd.par.nm_eps == 1e-6);
    assert_int_equal(rd.mobilisation_defined, 1);
    assert_int_equal(rd.iso_ok, st.iso_ok);
    assert_memory_equal(rd.m, st.m, (size_t)st.n_c * sizeof(double));
    assert_memory_equal(rd.fn_norm, st.fn_norm, (size_t)st.n_c * sizeof(double));
    assert_memory_equal(rd.ft_mu_norm, st.ft_mu_norm, (size_t)st.n_c * sizeof(double));
    assert_memory_equal(rd.net_index, st.net_index, (size_t)st.n_c * sizeof(int));
    assert_memory_equal(rd.rattler, st.rattler, (size_t)st.n);
    jam_contact_stats_free(&rd);
    /* same inputs => same bytes */
    sleep(1);
    assert_int_equal(jam_contact_stats_write(p2, &st, "in.h5"), JAM_OK);
    long l1, l2;
    char *b1 = slurp(p1, &l1), *b2 = slurp(p2, &l2);
    assert_int_equal(l1, l2);
    assert_memory_equal(b1, b2, (size_t)l1);
    free(b1);
    free(b2);
    jam_contact_stats_free(&st);
}

static void expect_refused(const char *path, jam_status want, const char *what)
{
    jam_contact_stats rd;
    jam_status s = jam_contact_stats_read(path, &rd);
    if (s != want)
        fail_msg("%s: got status %d (%s), want %d", what, s, jam_last_error(), want);
    assert_non_null(strstr(jam_last_error(), path));
    assert_null(rd.m);
}

static void test_stats_bad_files(void **state)
{
    (void)state;
    char good[512], p[512];
    snprintf(good, sizeof good, "%s/good.h5", dir);
    jam_contact_stats st;
    write_stats(good, &st);
    jam_contact_stats_free(&st);
    long len;
    char *b = slurp(good, &len);

    snprintf(p, sizeof p, "%s/missing.h5", dir);
    expect_refused(p, JAM_ERR_IO, "missing");

    snprintf(p, sizeof p, "%s/trunc.h5", dir);
    FILE *f = fopen(p, "wb");
    fwrite(b, 1, (size_t)len / 2, f);
    fclose(f);
    expect_refused(p, JAM_ERR_INPUT, "truncated");
    assert_non_null(strstr(jam_last_error(), "truncated"));

    snprintf(p, sizeof p, "%s/corrupt.h5", dir);
    f = fopen(p, "wb");
    fwrite(b, 1, (size_t)len, f);
    fseek(f, 0, SEEK_SET);
    fwrite("garbage!", 1, 8, f);       /* the HDF5 signature */
    fclose(f);
    expect_refused(p, JAM_ERR_INPUT, "corrupt");

    snprintf(p, sizeof p, "%s/text.h5", dir);
    f = fopen(p, "w");
    fputs("mu\tz\n0.1\t3.5\n", f);
    fclose(f);
    expect_refused(p, JAM_ERR_INPUT, "text");

    /* older versions (3: before the summary form; 2: before the checksums;
     * 1: before the counting rules): rewrite @format_version in a copy */
    hid_t h, a;
    for (long old = 3; old >= 2; old--) {
        char want[32];
        snprintf(want, sizeof want, "version %ld", old);
        snprintf(p, sizeof p, "%s/v%ld.h5", dir, old);
        f = fopen(p, "wb");
        fwrite(b, 1, (size_t)len, f);
        fclose(f);
        h = H5Fopen(p, H5F_ACC_RDWR, H5P_DEFAULT);
        assert_true(h >= 0);
        a = H5Aopen(h, "format_version", H5P_DEFAULT);
        assert_true(H5Awrite(a, H5T_NATIVE_LONG, &old) >= 0);
        H5Aclose(a);
        H5Fclose(h);
        expect_refused(p, JAM_ERR_INPUT, want);
        assert_non_null(strstr(jam_last_error(), want));
        assert_non_null(strstr(jam_last_error(), "make the file again"));
    }

    /* a valid HDF5 file of another format (a packing) */
    snprintf(p, sizeof p, "%s/packing.h5", dir);
    jam_packing pk;
    square(&pk, 4, 0, 0, MU);
    assert_int_equal(jam_packing_write(p, &pk), JAM_OK);
    jam_packing_free(&pk);
    expect_refused(p, JAM_ERR_INPUT, "packing");
    assert_non_null(strstr(jam_last_error(), "jam-packing"));

    /* scalars and arrays that disagree: drop a network dataset */
    snprintf(p, sizeof p, "%s/nodata.h5", dir);
    f = fopen(p, "wb");
    fwrite(b, 1, (size_t)len, f);
    fclose(f);
    h = H5Fopen(p, H5F_ACC_RDWR, H5P_DEFAULT);
    assert_true(H5Ldelete(h, "/network/m", H5P_DEFAULT) >= 0);
    H5Fclose(h);
    expect_refused(p, JAM_ERR_INPUT, "no /network/m");
    assert_non_null(strstr(jam_last_error(), "network/m"));
    free(b);
}

/* ---- the jam_extract tool --------------------------------------------- */

static char tool[512];

static int have_tool(void)
{
    const char *b = getenv("BUILD");
    snprintf(tool, sizeof tool, "%s/bin/jam_extract", b && *b ? b : "build");
    return access(tool, X_OK) == 0;
}

/* Run the tool through the shell with stderr to DIR/err; exit status. */
static int run_tool(const char *args)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s >%s/out 2>%s/err", tool, args, dir, dir);
    int w = system(cmd);
    assert_true(WIFEXITED(w));
    return WEXITSTATUS(w);
}

static char *err_text(void)
{
    char p[512];
    long len;
    snprintf(p, sizeof p, "%s/err", dir);
    return slurp(p, &len);
}

static void rm(const char *name)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    unlink(p);
}

static void test_extract_cli(void **state)
{
    (void)state;
    if (!have_tool()) {
        print_message("jam_extract not built (make tools); skipping\n");
        skip();
    }
    char pkp[512], args[2048], sp[512], tp[512];
    snprintf(pkp, sizeof pkp, "%s/pk.h5", dir);
    snprintf(sp, sizeof sp, "%s/st.h5", dir);
    snprintf(tp, sizeof tp, "%s/st.tsv", dir);
    jam_packing pk;
    square(&pk, 6, 1, 0, MU);
    pk.r[36] = 0.2;
    assert_int_equal(jam_packing_meta_set(&pk.meta, "realization", "12"), JAM_OK);
    assert_int_equal(jam_packing_write(pkp, &pk), JAM_OK);

    snprintf(args, sizeof args, "%s -o %s --tsv %s", pkp, sp, tp);
    assert_int_equal(run_tool(args), 0);
    jam_contact_stats rd;
    assert_int_equal(jam_contact_stats_read(sp, &rd), JAM_OK);
    assert_int_equal(rd.realization, 12);
    assert_int_equal(rd.n_rattlers, 1);
    assert_true(rd.z == 4.0);
    jam_contact_stats_free(&rd);
    jam_tsv_table t;
    assert_int_equal(jam_tsv_table_read(tp, &t), JAM_OK);
    assert_int_equal(t.nrows, 1);
    assert_int_equal(t.ncols, JAM_CS_NCOLS);
    for (int c = 0; c < JAM_CS_NCOLS; c++)
        assert_string_equal(t.name[c], jam_contact_stats_col_name(c));
    assert_true(jam_tsv_table_get(&t, 0, jam_tsv_table_col(&t, "z")) == 4.0);
    assert_true(jam_tsv_table_get(&t, 0, jam_tsv_table_col(&t, "realization")) == 12);
    assert_true(jam_tsv_table_get(&t, 0, jam_tsv_table_col(&t, "mu")) == MU);
    int has_tool = 0, has_inputs = 0, has_col = 0;
    for (int k = 0; k < t.ncomments; k++) {
        has_tool |= strcmp(t.comment[k], "tool: jam_extract") == 0;
        has_inputs |= strncmp(t.comment[k], "inputs: ", 8) == 0;
        has_col |= strncmp(t.comment[k], "col z: ", 7) == 0;
    }
    assert_true(has_tool && has_inputs && has_col);
    jam_tsv_table_free(&t);

    /* --realization overrides the parameter; the weak cut is recorded */
    snprintf(args, sizeof args, "%s -o %s --realization 3 --weak-cut 0.8", pkp, sp);
    assert_int_equal(run_tool(args), 0);
    assert_int_equal(jam_contact_stats_read(sp, &rd), JAM_OK);
    assert_int_equal(rd.realization, 3);
    assert_true(rd.par.weak_cut == 0.8);
    assert_true(rd.n_weak > 0);
    jam_contact_stats_free(&rd);

    /* a realization parameter that is not an integer is bad input */
    assert_int_equal(jam_packing_meta_set(&pk.meta, "realization", "r12"), JAM_OK);
    assert_int_equal(jam_packing_write(pkp, &pk), JAM_OK);
    rm("st.h5");
    snprintf(args, sizeof args, "%s -o %s", pkp, sp);
    assert_int_equal(run_tool(args), 3);
    char *e0 = err_text();
    assert_non_null(strstr(e0, "r12"));
    free(e0);
    assert_int_equal(access(sp, F_OK), -1);

    /* isostaticity violation is a warning, not an error */
    for (int c = 0; c < pk.nc; c++)
        pk.ft[c] = MU * pk.fn[c];
    jam_packing_meta_free(&pk.meta);
    assert_int_equal(jam_packing_write(pkp, &pk), JAM_OK);
    snprintf(args, sizeof args, "%s -o %s", pkp, sp);
    assert_int_equal(run_tool(args), 0);
    char *e = err_text();
    assert_non_null(strstr(e, "isostaticity"));
    free(e);
    assert_int_equal(jam_contact_stats_read(sp, &rd), JAM_OK);
    assert_int_equal(rd.realization, -1);
    jam_contact_stats_free(&rd);
    jam_packing_free(&pk);
    rm("pk.h5"); rm("st.h5"); rm("st.tsv"); rm("out"); rm("err");
}

static void expect_cli_error(const char *args, int code, const char *needle)
{
    int before = count_entries();
    int rc = run_tool(args);
    char *e = err_text();
    if (rc != code)
        fail_msg("'%s': exit %d, want %d; stderr: %s", args, rc, code, e);
    if (needle && !strstr(e, needle))
        fail_msg("'%s': stderr does not mention '%s': %s", args, needle, e);
    free(e);
    /* no output and no temporary left behind (out and err already existed
     * after the first run, and are rewritten, not added) */
    assert_int_equal(count_entries(), before);
}

static void test_extract_cli_errors(void **state)
{
    (void)state;
    if (!have_tool()) {
        print_message("jam_extract not built (make tools); skipping\n");
        skip();
    }
    char pkp[512], bad[512], args[2048];
    snprintf(pkp, sizeof pkp, "%s/pk.h5", dir);
    jam_packing pk;
    square(&pk, 5, 0, 0, MU);
    assert_int_equal(jam_packing_write(pkp, &pk), JAM_OK);
    jam_packing_free(&pk);
    long len;
    char *b = slurp(pkp, &len);
    assert_int_equal(run_tool("--help"), 0);   /* creates out and err */

    snprintf(bad, sizeof bad, "%s/trunc.h5", dir);
    FILE *f = fopen(bad, "wb");
    fwrite(b, 1, (size_t)len * 2 / 3, f);
    fclose(f);
    free(b);
    snprintf(args, sizeof args, "%s -o %s/s.h5 --tsv %s/s.tsv", bad, dir, dir);
    expect_cli_error(args, 3, bad);

    /* a stats file is not a packing */
    char sp[512];
    snprintf(sp, sizeof sp, "%s/stats.h5", dir);
    jam_contact_stats st;
    write_stats(sp, &st);
    jam_contact_stats_free(&st);
    snprintf(args, sizeof args, "%s -o %s/s.h5 --tsv %s/s.tsv", sp, dir, dir);
    expect_cli_error(args, 3, "jam-stats");

    snprintf(args, sizeof args, "%s/nope.h5 -o %s/s.h5", dir, dir);
    expect_cli_error(args, 4, "nope.h5");

    snprintf(args, sizeof args, "%s", pkp);
    expect_cli_error(args, 2, "-o");
    /* a bad number is bad input, named with its option and value */
    snprintf(args, sizeof args, "%s -o %s/s.h5 --zmin x", pkp, dir);
    expect_cli_error(args, 3, "--zmin 'x'");
    snprintf(args, sizeof args, "%s -o %s/s.h5 --weak-cut -1", pkp, dir);
    expect_cli_error(args, 3, "--weak-cut '-1'");
    snprintf(args, sizeof args, "%s -o %s", pkp, pkp);
    expect_cli_error(args, 2, "different");

    /* an unwritable output directory: I/O error, nothing left */
    snprintf(args, sizeof args, "%s -o %s/no/such/dir/s.h5", pkp, dir);
    expect_cli_error(args, 4, "s.h5");
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_square_lattice),
        cmocka_unit_test(test_triangular_lattice),
        cmocka_unit_test(test_caged_rattler),
        cmocka_unit_test(test_cascade),
        cmocka_unit_test(test_ring_zmin),
        cmocka_unit_test(test_weak_cut),
        cmocka_unit_test(test_weak_mean_before_removal),
        cmocka_unit_test(test_mobilisation_counts),
        cmocka_unit_test(test_counting_rules),
        cmocka_unit_test(test_nm_equals_cm_jump),
        cmocka_unit_test(test_mu_zero),
        cmocka_unit_test(test_iso_flag),
        cmocka_unit_test_setup_teardown(test_bad_packing, setup, teardown),
        cmocka_unit_test_setup_teardown(test_stats_roundtrip, setup, teardown),
        cmocka_unit_test_setup_teardown(test_stats_bad_files, setup, teardown),
        cmocka_unit_test_setup_teardown(test_extract_cli, setup, teardown),
        cmocka_unit_test_setup_teardown(test_extract_cli_errors, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
