/* test_sim_dynamics.c — many-grain dynamics through the public API:
 *  - a relaxed 256-grain packing (tests/bench/states), set moving with a drift and
 *    advanced with contact dashpots only: total momentum is conserved to
 *    rounding and the centre of mass moves at P/M;
 *  - the same with global drag: P(t) = P(0) exp(-gamma t / t_c) exactly;
 *  - the protocol (jam_sim_init_random + jam_sim_advance, n = 64) reaches
 *    the target pressure and the stopping rule, Hertz and linear, with the
 *    pressure recomputed on the test side from the written packing;
 *  - mu = 0 never spins a grain and writes F_t = 0; mu > 0 does spin them;
 *  - same seed => identical state; checkpoint + resume => identical state. */
#include "sim_fixtures.h"
#include "sim_checkpoint.h"

#include <sys/stat.h>

#include "config_text.h"

/* JAM_BENCH_STATES: tests/bench/states, relative to the repository root
 * where `make test` runs (pipeline/tests.mk) */
#define BENCH_CONF JAM_BENCH_STATES "/conf_N256.txt"
#define BENCH_VEL JAM_BENCH_STATES "/conf_N256.vel"

static void momentum(const jam_sim *s, double *px, double *py, double *scale)
{
    double a = 0, b = 0, c = 0;
    for (int i = 0; i < s->n; i++) {
        double m = fx_mass(s->r0[i]);
        a += m * s->vx[i];
        b += m * s->vy[i];
        c += m * hypot(s->vx[i], s->vy[i]);
    }
    *px = a;
    *py = b;
    if (scale)
        *scale = c;
}

static jam_packing bench_moving(void)
{
    jam_packing pk;
    /* part of the repository: missing means a broken checkout, not a skip */
    if (access(BENCH_CONF, R_OK) != 0 || access(BENCH_VEL, R_OK) != 0)
        fail_msg("%s or its .vel not readable (run from the repository root)", BENCH_CONF);
    assert_ok(jam_config_text_read(BENCH_CONF, BENCH_VEL, &pk));
    assert_int_equal(pk.n, 256);
    for (int i = 0; i < pk.n; i++) {   /* a drift so that P != 0, and some spin */
        pk.vx[i] += 3.17e-4;
        pk.vy[i] -= 1.91e-4;
        pk.omega[i] = 1e-4 * sin(2.385 * i);
    }
    return pk;
}

static void test_momentum_conserved(void **state)
{
    (void)state;
    jam_packing pk = bench_moving();
    jam_scene sc = fx_scene(0.5);
    sc.damp_contact = 0.2385;
    assert_ok(jam_scene_validate(&sc));
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_int_equal(s.ncontacts, 546);
    double px0, py0, scale, M = 0, cx = 0, cy = 0;
    momentum(&s, &px0, &py0, &scale);
    for (int i = 0; i < s.n; i++)
        M += fx_mass(s.r0[i]);
    double *xo = malloc(sizeof(double) * (size_t)s.n), *yo = malloc(sizeof(double) * (size_t)s.n);
    double imp = 0;   /* sum over steps of sum_i |F_i| dt: the rounding scale */
    for (int k = 0; k < 1000; k++) {
        memcpy(xo, s.x, sizeof(double) * (size_t)s.n);
        memcpy(yo, s.y, sizeof(double) * (size_t)s.n);
        assert_ok(jam_sim_advance(&s, 1));
        for (int i = 0; i < s.n; i++) {   /* unwrapped centre-of-mass shift */
            double m = fx_mass(s.r0[i]);
            cx += m * fx_wrap(s.x[i] - xo[i], s.L);
            cy += m * fx_wrap(s.y[i] - yo[i], s.L);
            imp += hypot(s.fx[i], s.fy[i]) * s.dt;
        }
    }
    double px, py;
    momentum(&s, &px, &py, NULL);
    assert_true(s.step == 1000 && s.time > 10);
    assert_true(imp > 0.1 * hypot(px0, py0));   /* contacts did push */
    assert_close(px, px0, 1e-13 * (scale + imp));
    assert_close(py, py0, 1e-13 * (scale + imp));
    /* centre of mass: M dX = P t (position rounding ~1e-16 L per step) */
    assert_close(cx, px0 * s.time, 1e-12 * M);
    assert_close(cy, py0 * s.time, 1e-12 * M);
    free(xo);
    free(yo);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

static void test_global_drag_exact(void **state)
{
    (void)state;
    jam_packing pk = bench_moving();
    jam_scene sc = fx_scene(0.5);
    sc.damp_initial = 0.2385;
    sc.damp_final = 0.2385;
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    double px0, py0, px, py;
    momentum(&s, &px0, &py0, NULL);
    assert_ok(jam_sim_advance(&s, 700));
    momentum(&s, &px, &py, NULL);
    double f = exp(-0.2385 / s.t_c * s.time);
    assert_true(f < 0.5);   /* the drag did act */
    assert_rel(px, px0 * f, 1e-10);
    assert_rel(py, py0 * f, 1e-10);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* ---- the protocol ------------------------------------------------------ */

static jam_scene protocol_scene(double mu, double p, int law)
{
    jam_scene sc = fx_small_protocol_scene(mu, p);
    if (law == JAM_LAW_LINEAR) {
        sc.normal_law = JAM_LAW_LINEAR;
        sc.k_n = 2.385;
    }
    assert_ok(jam_scene_validate(&sc));
    return sc;
}

static void run_to_convergence(jam_sim *s)
{
    while (!s->converged && s->step < s->sc.max_steps)
        assert_ok(jam_sim_advance(s, 10000));
    assert_true(s->converged);
}

/* Pressure of a written packing from its positions and radii alone. */
static double packing_pressure(const jam_packing *pk, int law, double k_n, int *ncontacts)
{
    double L = pk->box, virial = 0;
    int nc = 0;
    for (int i = 0; i < pk->n; i++)
        for (int j = i + 1; j < pk->n; j++) {
            double dx = fx_wrap(pk->x[j] - pk->x[i], L), dy = fx_wrap(pk->y[j] - pk->y[i], L);
            double d = hypot(dx, dy), delta = pk->r[i] + pk->r[j] - d;
            if (delta <= 0)
                continue;
            double F = law == JAM_LAW_HERTZ ? fx_hertz_force(pk->r[i], pk->r[j], delta) : k_n * delta;
            virial += d * F;
            nc++;
        }
    *ncontacts = nc;
    double p = virial / (2.0 * L * L);
    return law == JAM_LAW_HERTZ ? p : p / k_n;
}

static void check_protocol(double mu, double p_t, int law)
{
    jam_scene sc = protocol_scene(mu, p_t, law);
    jam_sim s;
    assert_ok(jam_sim_init_random(&s, &sc, jam_scene_point_seed(&sc, mu, p_t, 1)));
    assert_true(s.controller);
    run_to_convergence(&s);
    assert_true(fabs(s.p_hat / p_t - 1.0) < sc.tol_pressure);
    assert_true(s.last_fres < sc.tol_force);
    assert_true(fabs(s.rs_dot) / s.rs < sc.tol_rs);
    jam_packing pk;
    assert_ok(jam_sim_packing(&s, &pk));
    assert_int_equal(pk.converged, 1);
    assert_true(pk.steps == s.step);
    /* written with <d> = 1 exactly */
    double dsum = 0;
    for (int i = 0; i < pk.n; i++)
        dsum += 2.0 * pk.r[i];
    assert_rel(dsum / pk.n, 1.0, 1e-12);
    assert_rel(pk.box, s.L / s.rs, 1e-15);
    int nc;
    double p_indep = packing_pressure(&pk, law, sc.k_n, &nc);
    assert_int_equal(nc, pk.nc);
    assert_true(nc >= pk.n);   /* jammed: z_all well above 2 */
    assert_rel(p_indep, s.p_hat, 1e-9);
    assert_rel(pk.pressure, s.p_hat, 1e-15);
    assert_true(fabs(p_indep / p_t - 1.0) < sc.tol_pressure);
    /* written contacts: i < j, sorted, forces positive */
    for (int c = 0; c < pk.nc; c++) {
        assert_true(pk.ci[c] < pk.cj[c] && pk.fn[c] > 0 && pk.overlap[c] > 0);
        assert_true(fabs(pk.ft[c]) <= mu * pk.fn[c] * (1 + 1e-12));
        if (c)
            assert_true(pk.ci[c - 1] < pk.ci[c] ||
                        (pk.ci[c - 1] == pk.ci[c] && pk.cj[c - 1] < pk.cj[c]));
    }
    if (mu == 0) {
        assert_null(strstr(s.force_kernel, "coulomb"));
        for (int i = 0; i < s.n; i++)
            assert_true(s.w[i] == 0.0 && pk.omega[i] == 0.0);
        for (int c = 0; c < pk.nc; c++)
            assert_true(pk.ft[c] == 0.0);
    } else {
        assert_non_null(strstr(s.force_kernel, "coulomb"));
        int spun = 0, sheared = 0;
        for (int i = 0; i < s.n; i++)
            spun += s.w[i] != 0.0;
        for (int c = 0; c < pk.nc; c++)
            sheared += pk.ft[c] != 0.0;
        assert_true(spun > s.n / 2 && sheared > pk.nc / 2);
    }
    jam_packing_free(&pk);
    jam_sim_free(&s);
}

static void test_protocol_hertz(void **state) { (void)state; check_protocol(0.2385, 1e-3, JAM_LAW_HERTZ); }
static void test_protocol_hertz_frictionless(void **state) { (void)state; check_protocol(0.0, 1e-3, JAM_LAW_HERTZ); }
static void test_protocol_linear(void **state) { (void)state; check_protocol(0.7, 1e-3, JAM_LAW_LINEAR); }
static void test_protocol_linear_frictionless(void **state) { (void)state; check_protocol(0.0, 2.385e-3, JAM_LAW_LINEAR); }

/* ---- determinism -------------------------------------------------------- */

static void test_same_seed_same_state(void **state)
{
    (void)state;
    jam_scene sc = protocol_scene(0.31, 1e-3, JAM_LAW_HERTZ);
    jam_sim a, b, c;
    unsigned long seed = jam_scene_point_seed(&sc, sc.mu, sc.p_target, 2);
    assert_ok(jam_sim_init_random(&a, &sc, seed));
    assert_ok(jam_sim_init_random(&b, &sc, seed));
    assert_ok(jam_sim_init_random(&c, &sc, seed + 1));
    assert_true(fx_same_state(&a, &b));
    assert_false(fx_same_state(&a, &c));
    assert_ok(jam_sim_advance(&a, 4000));
    assert_ok(jam_sim_advance(&b, 1500));
    assert_ok(jam_sim_advance(&b, 2500));   /* chunking does not matter */
    assert_true(fx_same_state(&a, &b));
    jam_sim_free(&a);
    jam_sim_free(&b);
    jam_sim_free(&c);
}

/* The force loop runs W pairs at a time (1, 2, 4 or 8 lanes, JAM_SIMD caps
 * it): every width must give the same bits, for every kernel. */
static void test_every_width_same_state(void **state)
{
    (void)state;
    struct { double mu; int law; double dash; } cases[] = {
        {0.31, JAM_LAW_HERTZ, 0.0}, {0.0, JAM_LAW_HERTZ, 0.0},
        {0.31, JAM_LAW_HERTZ, 0.2}, {0.5, JAM_LAW_LINEAR, 0.2}, {0.0, JAM_LAW_LINEAR, 0.0},
    };
    const char *widths[] = {"1", "2", "4", "8"};
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        jam_scene sc = protocol_scene(cases[c].mu, 1e-3, cases[c].law);
        sc.damp_contact = cases[c].dash;
        unsigned long seed = jam_scene_point_seed(&sc, sc.mu, sc.p_target, 1);
        jam_sim ref;
        for (size_t k = 0; k < 4; k++) {
            jam_sim s;
            setenv("JAM_SIMD", widths[k], 1);
            assert_ok(jam_sim_init_random(&s, &sc, seed));
            unsetenv("JAM_SIMD");
            assert_true(s.simd <= atoi(widths[k]));
            assert_ok(jam_sim_advance(&s, 3000));
            if (k == 0) {
                ref = s;
                assert_true(ref.simd == 1);
                continue;
            }
            if (!fx_same_state(&ref, &s))
                fail_msg("%s mu = %g: width %d differs from width 1", s.force_kernel,
                         sc.mu, s.simd);
            jam_sim_free(&s);
        }
        jam_sim_free(&ref);
    }
}

/* Which pairs are listed (the skin, hence when the list is rebuilt) must not
 * change a single bit: pairs beyond contact add exact zeros. */
static void test_list_rebuilds_do_not_matter(void **state)
{
    (void)state;
    for (int fric = 0; fric < 2; fric++) {
        jam_scene sc = protocol_scene(fric ? 0.2 : 0.0, 1e-3, JAM_LAW_HERTZ);
        unsigned long seed = jam_scene_point_seed(&sc, sc.mu, sc.p_target, 3);
        jam_sim a, b;
        sc.skin = 0.02;
        assert_ok(jam_sim_init_random(&a, &sc, seed));
        sc.skin = 0.4;
        assert_ok(jam_sim_init_random(&b, &sc, seed));
        assert_ok(jam_sim_advance(&a, 5000));
        assert_ok(jam_sim_advance(&b, 5000));
        print_message("mu = %g: %ld list builds with skin 0.02, %ld with 0.4; %d vs %d pairs\n",
                      sc.mu, a.nl.builds, b.nl.builds, a.nl.npairs, b.nl.npairs);
        assert_true(a.nl.builds > 2 * b.nl.builds);   /* the lists really differ */
        assert_true(b.nl.npairs > a.nl.npairs);
        assert_true(fx_same_state(&a, &b));
        jam_sim_free(&a);
        jam_sim_free(&b);
    }
}

static void test_checkpoint_resume(void **state)
{
    (void)state;
    char ck[400], pa[400], pb[400];
    snprintf(ck, sizeof ck, "%s/ck.h5", fx_dir);
    snprintf(pa, sizeof pa, "%s/a.h5", fx_dir);
    snprintf(pb, sizeof pb, "%s/b.h5", fx_dir);
    jam_scene sc = protocol_scene(0.61, 1e-3, JAM_LAW_HERTZ);
    unsigned long seed = jam_scene_point_seed(&sc, sc.mu, sc.p_target, 0);
    jam_sim a, b;
    assert_ok(jam_sim_init_random(&a, &sc, seed));
    assert_ok(jam_sim_advance(&a, 6000));
    assert_false(a.converged);

    assert_ok(jam_sim_init_random(&b, &sc, seed));
    assert_ok(jam_sim_advance(&b, 3700));
    assert_ok(jam_sim_checkpoint_write(&b, ck, "stamp 2.385"));
    jam_sim_free(&b);
    assert_int_equal(fx_count_entries(), 1);   /* no temp file left */
    /* a wrong stamp is refused, naming the file */
    assert_ok(jam_sim_init_random(&b, &sc, seed));
    assert_int_equal(jam_sim_checkpoint_read(&b, &sc, ck, "stamp 2.386"), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), ck));
    jam_sim_free(&b);
    /* the right one resumes bit for bit */
    assert_ok(jam_sim_init_random(&b, &sc, seed));
    assert_ok(jam_sim_checkpoint_read(&b, &sc, ck, "stamp 2.385"));
    assert_int_equal(b.step, 3700);
    assert_ok(jam_sim_advance(&b, 2300));
    assert_true(fx_same_state(&a, &b));
    /* and to the end: the same packing bytes */
    run_to_convergence(&a);
    run_to_convergence(&b);
    jam_packing ka, kb;
    assert_ok(jam_sim_packing(&a, &ka));
    assert_ok(jam_sim_packing(&b, &kb));
    assert_ok(jam_packing_write(pa, &ka));
    assert_ok(jam_packing_write(pb, &kb));
    FILE *fa = fopen(pa, "rb"), *fb = fopen(pb, "rb");
    assert_non_null(fa);
    assert_non_null(fb);
    int ca, cb;
    long nbytes = 0;
    do {
        ca = fgetc(fa);
        cb = fgetc(fb);
        assert_int_equal(ca, cb);
        nbytes++;
    } while (ca != EOF);
    assert_true(nbytes > 1000);
    fclose(fa);
    fclose(fb);
    jam_packing_free(&ka);
    jam_packing_free(&kb);
    /* a truncated checkpoint is refused */
    struct stat st;
    assert_int_equal(stat(ck, &st), 0);
    assert_int_equal(truncate(ck, st.st_size / 2), 0);
    jam_sim c;
    assert_ok(jam_sim_init_random(&c, &sc, seed));
    assert_int_not_equal(jam_sim_checkpoint_read(&c, &sc, ck, "stamp 2.385"), JAM_OK);
    jam_sim_free(&c);
    jam_sim_free(&a);
    jam_sim_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_momentum_conserved),
        cmocka_unit_test(test_global_drag_exact),
        cmocka_unit_test(test_protocol_hertz),
        cmocka_unit_test(test_protocol_hertz_frictionless),
        cmocka_unit_test(test_protocol_linear),
        cmocka_unit_test(test_protocol_linear_frictionless),
        cmocka_unit_test(test_same_seed_same_state),
        cmocka_unit_test(test_every_width_same_state),
        cmocka_unit_test(test_list_rebuilds_do_not_matter),
        cmocka_unit_test_setup_teardown(test_checkpoint_resume, fx_setup_dir, fx_teardown_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
