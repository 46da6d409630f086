/* test_sim_forces.c — the normal contact laws of docs/MODEL.md, 'Contact law',
 * and the contact-virial pressure of its 'Protocol: the pressure controller',
 * through the public API (jam_sim_init_from
 * + jam_sim_evaluate) on hand-built packings with analytic answers: Hertz
 * F = (2/3) sqrt(R*) delta^1.5 and its stiffness sqrt(R* delta), the linear
 * spring, the minimum image across the periodic edges, and a relaxed 256-grain
 * packing made by an independent generator (tests/bench/states). */
#include "sim_fixtures.h"

#include "config_text.h"

/* JAM_BENCH_STATES: tests/bench/states, relative to the repository root
 * where `make test` runs (pipeline/tests.mk) */
#define BENCH_CONF JAM_BENCH_STATES "/conf_N256.txt"

/* Two grains touching along the unit vector at angle theta, plus a far
 * grain; returns the packing.  Grain 1 sits at grain 0 + (R0+R1-delta) n. */
static jam_packing pair_packing(double L, double x0, double y0, double R0, double R1,
                                double delta, double theta)
{
    jam_packing pk = fx_packing(3, L);
    double d = R0 + R1 - delta;
    fx_put(&pk, 0, x0, y0, R0);
    fx_put(&pk, 1, x0 + d * cos(theta), y0 + d * sin(theta), R1);
    fx_put(&pk, 2, fmod(x0 + 0.5 * L, L), fmod(y0 + 0.5 * L, L), 0.4913);
    return pk;
}

static void check_pair_forces(const jam_sim *s, double F, double theta, double tol)
{
    double nx = cos(theta), ny = sin(theta);
    /* on i: -F n (pushes i away from j); on j: +F n */
    assert_close(s->fx[0], -F * nx, tol);
    assert_close(s->fy[0], -F * ny, tol);
    assert_close(s->fx[1], F * nx, tol);
    assert_close(s->fy[1], F * ny, tol);
    assert_true(s->fx[2] == 0.0 && s->fy[2] == 0.0);   /* the far grain feels nothing */
}

static void test_hertz_pair(void **state)
{
    (void)state;
    const double R0 = 0.5371, R1 = 0.4629, delta = 0.02385, theta = 0.6137, L = 10.0;
    jam_packing pk = pair_packing(L, 3.217, 4.113, R0, R1, delta, theta);
    jam_scene sc = fx_scene(0.0);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_ok(jam_sim_evaluate(&s));
    double F = fx_hertz_force(R0, R1, delta);
    /* sanity of the test's own formula: (2/3) sqrt(R*) delta^1.5 with R* = R0 R1/(R0+R1) */
    assert_close(F, 2.0 / 3.0 * sqrt(0.5371 * 0.4629 / 1.0) * 0.02385 * sqrt(0.02385), 1e-15);
    check_pair_forces(&s, F, theta, 1e-13 * F);
    assert_int_equal(s.ncontacts, 1);
    /* p = sum |l| F_n / (2 L^2), divided by rs = 1 for Hertz */
    assert_rel(s.p_hat, (R0 + R1 - delta) * F / (2.0 * L * L), 1e-12);
    /* stiffest spring: k_n = dF/d delta = a = sqrt(R* delta) */
    assert_rel(s.kmax, fx_hertz_stiffness(R0, R1, delta), 1e-12);

    /* the written packing: one contact (0,1), elastic F_n and the overlap */
    jam_packing out;
    assert_ok(jam_sim_packing(&s, &out));
    assert_int_equal(out.nc, 1);
    assert_int_equal(out.ci[0], 0);
    assert_int_equal(out.cj[0], 1);
    assert_rel(out.fn[0], F, 1e-12);
    assert_rel(out.overlap[0], delta, 1e-10);
    assert_true(out.ft[0] == 0.0);
    assert_rel(out.pressure, s.p_hat, 1e-15);
    jam_packing_free(&out);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* dF/d delta from the code's own forces (central difference) equals a. */
static double hertz_fn_at(double delta)
{
    const double R0 = 0.6123, R1 = 0.3911;
    jam_packing pk = pair_packing(10.0, 5.5, 2.25, R0, R1, delta, -1.234);
    jam_scene sc = fx_scene(0.0);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_ok(jam_sim_evaluate(&s));
    double f = hypot(s.fx[1], s.fy[1]);
    jam_sim_free(&s);
    jam_packing_free(&pk);
    return f;
}

static void test_hertz_stiffness(void **state)
{
    (void)state;
    const double R0 = 0.6123, R1 = 0.3911;
    for (double delta = 3.7e-4; delta < 0.1; delta *= 4.3) {
        double h = 1e-4 * delta;
        double k = (hertz_fn_at(delta + h) - hertz_fn_at(delta - h)) / (2.0 * h);
        assert_rel(k, fx_hertz_stiffness(R0, R1, delta), 1e-6);
        assert_rel(hertz_fn_at(delta), fx_hertz_force(R0, R1, delta), 1e-11);
    }
}

static void test_linear_pair(void **state)
{
    (void)state;
    const double R0 = 0.4471, R1 = 0.5529, delta = 0.0713, theta = 2.9173, L = 10.0;
    jam_packing pk = pair_packing(L, 6.02, 7.7, R0, R1, delta, theta);
    jam_scene sc = fx_scene(0.0);
    sc.normal_law = JAM_LAW_LINEAR;
    sc.k_n = 2.385;
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_ok(jam_sim_evaluate(&s));
    assert_non_null(strstr(s.force_kernel, "linear"));
    double F = 2.385 * delta;
    check_pair_forces(&s, F, theta, 1e-13);
    assert_int_equal(s.ncontacts, 1);
    /* linear: p_hat = p / k_n */
    assert_rel(s.p_hat, (R0 + R1 - delta) * F / (2.0 * L * L) / 2.385, 1e-12);
    assert_rel(s.kmax, 2.385, 1e-15);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* Grains that do not overlap feel nothing and give no pressure. */
static void test_gap_no_force(void **state)
{
    (void)state;
    jam_packing pk = pair_packing(10.0, 1.5, 1.5, 0.5, 0.5, -1e-9, 0.777);
    jam_scene sc = fx_scene(0.0);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_ok(jam_sim_evaluate(&s));
    for (int i = 0; i < 3; i++)
        assert_true(s.fx[i] == 0.0 && s.fy[i] == 0.0);
    assert_int_equal(s.ncontacts, 0);
    assert_true(s.p_hat == 0.0);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* Pairs across x = 0/L, across the corner, and given outside [0, L): the
 * force follows the nearest image. */
static void test_minimum_image(void **state)
{
    (void)state;
    const double L = 10.0, R0 = 0.5183, R1 = 0.4817;
    struct { double x0, y0, x1, y1; } cases[] = {
        {0.1234, 5.321, L - 0.8117, 5.321 + 0.1379},        /* straddles x = 0/L */
        {4.4, L - 0.0711, 4.4 - 0.2203, 0.8309},             /* straddles y = 0/L */
        {0.0517, 0.0931, L - 0.6203, L - 0.6419},            /* across the corner */
        {-0.1377, 3.3, L - 1.0733, 3.2},                      /* x given below 0 */
    };
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        jam_packing pk = fx_packing(3, L);
        fx_put(&pk, 0, cases[c].x0, cases[c].y0, R0);
        fx_put(&pk, 1, cases[c].x1, cases[c].y1, R1);
        fx_put(&pk, 2, 5.0, 5.0, 0.5);
        double dx = fx_wrap(cases[c].x1 - cases[c].x0, L);
        double dy = fx_wrap(cases[c].y1 - cases[c].y0, L);
        double d = hypot(dx, dy), delta = R0 + R1 - d;
        assert_true(delta > 0 && delta < 0.2);                           /* the test's premise */
        assert_true(hypot(cases[c].x1 - cases[c].x0, cases[c].y1 - cases[c].y0) > 5.0);
        jam_scene sc = fx_scene(0.0);
        jam_sim s;
        assert_ok(jam_sim_init_from(&s, &sc, &pk));
        assert_ok(jam_sim_evaluate(&s));
        double F = fx_hertz_force(R0, R1, delta);
        assert_int_equal(s.ncontacts, 1);
        assert_close(s.fx[0], -F * dx / d, 1e-12 * F);
        assert_close(s.fy[0], -F * dy / d, 1e-12 * F);
        assert_close(s.fx[1], F * dx / d, 1e-12 * F);
        assert_close(s.fy[1], F * dy / d, 1e-12 * F);
        assert_rel(s.p_hat, d * F / (2.0 * L * L), 1e-11);
        /* positions come back wrapped into [0, L) */
        for (int i = 0; i < 3; i++)
            assert_true(s.x[i] >= 0 && s.x[i] < L && s.y[i] >= 0 && s.y[i] < L);
        jam_sim_free(&s);
        jam_packing_free(&pk);
    }
}

/* A relaxed 256-grain Hertz packing from tests/bench/states (gen_packing.py,
 * its own Hertz code): every grain's net force vanishes, the contact count matches
 * its header (546), and forces and pressure match a test-side O(N^2) sum. */
static void test_bench_packing(void **state)
{
    (void)state;
    /* part of the repository: missing means a broken checkout, not a skip */
    if (access(BENCH_CONF, R_OK) != 0)
        fail_msg("%s not readable (run from the repository root)", BENCH_CONF);
    jam_packing pk;
    assert_ok(jam_config_text_read(BENCH_CONF, NULL, &pk));
    assert_int_equal(pk.n, 256);
    jam_scene sc = fx_scene(0.0);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_ok(jam_sim_evaluate(&s));
    int n = pk.n, nc = 0;
    double L = pk.box, virial = 0, fmean = 0;
    double *gx = calloc((size_t)n, sizeof *gx), *gy = calloc((size_t)n, sizeof *gy);
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            double dx = fx_wrap(pk.x[j] - pk.x[i], L), dy = fx_wrap(pk.y[j] - pk.y[i], L);
            double d = hypot(dx, dy), delta = pk.r[i] + pk.r[j] - d;
            if (delta <= 0)
                continue;
            double F = fx_hertz_force(pk.r[i], pk.r[j], delta);
            gx[i] -= F * dx / d; gy[i] -= F * dy / d;
            gx[j] += F * dx / d; gy[j] += F * dy / d;
            virial += d * F;
            fmean += F;
            nc++;
        }
    fmean /= nc;
    assert_int_equal(nc, 546);
    assert_int_equal(s.ncontacts, 546);
    double fres = 0;
    for (int i = 0; i < n; i++) {
        assert_close(s.fx[i], gx[i], 1e-12 * fmean);
        assert_close(s.fy[i], gy[i], 1e-12 * fmean);
        double f = hypot(s.fx[i], s.fy[i]);
        if (f > fres)
            fres = f;
    }
    /* the generator's header says residual max |F| 9.83e-10 */
    assert_true(fres < 2e-9);
    assert_true(fres < 1e-5 * fmean);
    assert_rel(s.p_hat, virial / (2.0 * L * L), 1e-12);
    free(gx);
    free(gy);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* The tool refuses boxes smaller than twice the interaction range. */
static void test_box_too_small(void **state)
{
    (void)state;
    jam_packing pk = fx_packing(2, 2.1);
    fx_put(&pk, 0, 0.3, 0.3, 0.5);
    fx_put(&pk, 1, 1.3, 1.3, 0.5);
    jam_scene sc = fx_scene(0.0);
    jam_sim s;
    assert_int_equal(jam_sim_init_from(&s, &sc, &pk), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "too small for its box"));
    jam_sim_free(&s);
    jam_packing_free(&pk);
    /* and bad radii / positions */
    pk = fx_packing(2, 10.0);
    fx_put(&pk, 0, 0.3, 0.3, 0.5);
    fx_put(&pk, 1, NAN, 1.3, 0.5);
    assert_int_equal(jam_sim_init_from(&s, &sc, &pk), JAM_ERR_INPUT);
    jam_sim_free(&s);
    pk.x[1] = 1.3;
    pk.r[0] = 0.0;
    assert_int_equal(jam_sim_init_from(&s, &sc, &pk), JAM_ERR_INPUT);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* Contact-model slots pick the kernel once: its name says which. */
static void test_kernel_names(void **state)
{
    (void)state;
    jam_packing pk = pair_packing(10.0, 3.0, 3.0, 0.5, 0.5, 0.01, 0.3);
    for (int law = 0; law < 2; law++)
        for (int fric = 0; fric < 2; fric++)
            for (int dash = 0; dash < 2; dash++) {
                jam_scene sc = fx_scene(fric ? 0.2385 : 0.0);
                sc.normal_law = law ? JAM_LAW_LINEAR : JAM_LAW_HERTZ;
                sc.damp_contact = dash ? 0.31 : 0.0;
                jam_sim s;
                assert_ok(jam_sim_init_from(&s, &sc, &pk));
                const char *k = s.force_kernel;
                assert_non_null(k);
                assert_true((strstr(k, law ? "linear" : "hertz")) != NULL);
                assert_int_equal(strstr(k, "coulomb") != NULL, fric);
                assert_int_equal(strstr(k, "dashpot") != NULL, dash);
                assert_int_equal(s.friction, fric);
                jam_sim_free(&s);
            }
    jam_packing_free(&pk);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hertz_pair),
        cmocka_unit_test(test_hertz_stiffness),
        cmocka_unit_test(test_linear_pair),
        cmocka_unit_test(test_gap_no_force),
        cmocka_unit_test(test_minimum_image),
        cmocka_unit_test(test_bench_packing),
        cmocka_unit_test(test_box_too_small),
        cmocka_unit_test(test_kernel_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
