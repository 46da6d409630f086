/* test_sim_coulomb.c — the tangential law of docs/MODEL.md, 'Contact law',
 * on two grains: one velocity-Verlet step replicated by hand (incremental Mindlin
 * dF_t = -k_t v_t dt with half-step velocities after the drift, lever arms
 * R - delta/2, torques r F_t on both grains), the sign convention (v_t > 0
 * gives F_t < 0, which slows the slip), the Coulomb cone |F_t| <= mu F_n at
 * every step with the force cut back when F_n shrinks at the cone, the cap on
 * the dashpot-inclusive force, and the frictionless path (mu = 0: no
 * tangential force, no spin, ever). */
#include "sim_fixtures.h"

typedef struct {
    double R0, R1, delta, theta;      /* geometry: 1 at 0 + (R0+R1-delta) n(theta) */
    double vt0, vn0;                  /* relative tangential / normal speed (i minus j) */
    double w0, w1;                    /* spins */
} pair_setup;

/* Grain 0 at (3.7, 4.9), grain 1 along n; velocities split symmetrically:
 * v_i - v_j = vt0 t + vn0 n (vn0 > 0: approaching). */
static jam_packing pair_from(const pair_setup *ps)
{
    jam_packing pk = fx_packing(2, 10.0);
    double nx = cos(ps->theta), ny = sin(ps->theta), tx = -ny, ty = nx;
    double d = ps->R0 + ps->R1 - ps->delta;
    fx_put(&pk, 0, 3.7, 4.9, ps->R0);
    fx_put(&pk, 1, 3.7 + d * nx, 4.9 + d * ny, ps->R1);
    pk.vx[0] = 0.5 * (ps->vt0 * tx + ps->vn0 * nx);
    pk.vy[0] = 0.5 * (ps->vt0 * ty + ps->vn0 * ny);
    pk.vx[1] = -pk.vx[0];
    pk.vy[1] = -pk.vy[0];
    pk.omega[0] = ps->w0;
    pk.omega[1] = ps->w1;
    return pk;
}

/* Contact geometry of the current state (test side). */
typedef struct { double nx, ny, d, delta, ri, rj, vt; } geom;
static geom geometry(const jam_sim *s)
{
    geom g;
    double dx = fx_wrap(s->x[1] - s->x[0], s->L), dy = fx_wrap(s->y[1] - s->y[0], s->L);
    g.d = hypot(dx, dy);
    g.nx = dx / g.d;
    g.ny = dy / g.d;
    g.delta = s->r0[0] + s->r0[1] - g.d;
    g.ri = s->r0[0] - 0.5 * g.delta;
    g.rj = s->r0[1] - 0.5 * g.delta;
    g.vt = -(s->vx[0] - s->vx[1]) * g.ny + (s->vy[0] - s->vy[1]) * g.nx +
           s->w[0] * g.ri + s->w[1] * g.rj;
    return g;
}

/* The elastic contact state as written to a packing: F_n, F_t (nc = 0 -> 0). */
static int contact_forces(const jam_sim *s, double *fn, double *ft)
{
    jam_packing out;
    assert_ok(jam_sim_packing(s, &out));
    int nc = out.nc;
    *fn = nc ? out.fn[0] : 0.0;
    *ft = nc ? out.ft[0] : 0.0;
    if (nc) {
        assert_int_equal(out.ci[0], 0);
        assert_int_equal(out.cj[0], 1);
    }
    jam_packing_free(&out);
    return nc;
}

/* One step from F_t = 0, replicated from the spec: kick with F_n only, drift,
 * then F_t = -k_t(a) v_t dt with the half-step velocities at the new
 * positions.  mu is large so the cone does not bind. */
static void test_one_step_by_hand(void **state)
{
    (void)state;
    const pair_setup ps = {0.5213, 0.4787, 0.01731, 0.3817, 0.02385, 0.00731, 0.00371, -0.01193};
    const double kt_ratio = 0.8731;
    jam_packing pk = pair_from(&ps);
    jam_scene sc = fx_scene(10.0);
    sc.kt_ratio = kt_ratio;
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    geom g0 = geometry(&s);
    assert_true(g0.vt > 0);
    double F0 = fx_hertz_force(ps.R0, ps.R1, g0.delta);
    assert_ok(jam_sim_advance(&s, 1));
    double dt = s.dt, h = 0.5 * dt;
    assert_true(dt > 0 && dt <= 0.1);

    /* half-step velocities and the drift */
    double m0 = fx_mass(ps.R0), m1 = fx_mass(ps.R1);
    double vx0 = pk.vx[0] - h * F0 * g0.nx / m0, vy0 = pk.vy[0] - h * F0 * g0.ny / m0;
    double vx1 = pk.vx[1] + h * F0 * g0.nx / m1, vy1 = pk.vy[1] + h * F0 * g0.ny / m1;
    double x0 = pk.x[0] + dt * vx0, y0 = pk.y[0] + dt * vy0;
    double x1 = pk.x[1] + dt * vx1, y1 = pk.y[1] + dt * vy1;
    assert_close(s.x[0], x0, 1e-14);
    assert_close(s.y[1], y1, 1e-14);
    double dx = x1 - x0, dy = y1 - y0, d = hypot(dx, dy);
    double nx = dx / d, ny = dy / d, delta = ps.R0 + ps.R1 - d;
    double ri = ps.R0 - 0.5 * delta, rj = ps.R1 - 0.5 * delta;
    double vt = -(vx0 - vx1) * ny + (vy0 - vy1) * nx + ps.w0 * ri + ps.w1 * rj;
    double kt = kt_ratio * fx_hertz_stiffness(ps.R0, ps.R1, delta);
    double Ft = -kt * vt * dt, Fn = fx_hertz_force(ps.R0, ps.R1, delta);
    assert_true(fabs(Ft) < 10.0 * Fn);   /* premise: inside the cone */

    double fn, ft;
    assert_int_equal(contact_forces(&s, &fn, &ft), 1);
    assert_rel(fn, Fn, 1e-10);
    assert_rel(ft, Ft, 1e-9);
    assert_true(ft < 0);                 /* opposes v_t > 0 */
    /* force on i: -F_n n + F_t t, t = (-n_y, n_x); on j the opposite */
    assert_close(s.fx[0], -Fn * nx - Ft * ny, 1e-10 * Fn);
    assert_close(s.fy[0], -Fn * ny + Ft * nx, 1e-10 * Fn);
    assert_close(s.fx[1], Fn * nx + Ft * ny, 1e-10 * Fn);
    assert_close(s.fy[1], Fn * ny - Ft * nx, 1e-10 * Fn);
    /* torques r F_t on both, same sign */
    assert_rel(s.tq[0], ri * Ft, 1e-9);
    assert_rel(s.tq[1], rj * Ft, 1e-9);
    /* second half-kick: the spins move so as to reduce v_t */
    assert_rel(s.w[0], ps.w0 + h * ri * Ft / fx_inertia(ps.R0), 1e-12);
    assert_rel(s.w[1], ps.w1 + h * rj * Ft / fx_inertia(ps.R1), 1e-12);
    assert_true((s.w[0] - ps.w0) * ri + (s.w[1] - ps.w1) * rj < 0);
    geom g1 = geometry(&s);
    assert_true(g1.vt < vt);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* The mirror case: v_t < 0 gives F_t > 0. */
static void test_sign_mirror(void **state)
{
    (void)state;
    const pair_setup ps = {0.4581, 0.5419, 0.0213, -2.0117, -0.0317, 0.0, 0.0, 0.0};
    jam_packing pk = pair_from(&ps);
    jam_scene sc = fx_scene(3.3);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_true(geometry(&s).vt < 0);
    assert_ok(jam_sim_advance(&s, 1));
    double fn, ft;
    assert_int_equal(contact_forces(&s, &fn, &ft), 1);
    assert_true(ft > 0 && ft < 3.3 * fn);
    assert_true(s.tq[0] > 0 && s.tq[1] > 0);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* A fast slip on a contact that unloads: F_t grows elastically, saturates
 * at mu F_n, stays on the cone (cut back each step as F_n shrinks) and never
 * leaves it outward; the contact then breaks and its history is gone. */
static void run_slip(double mu, double zeta, int law)
{
    const pair_setup ps = {0.5213, 0.4787, 0.02385, 0.3817, 0.0913, -0.0021, 0.0, 0.0};
    jam_packing pk = pair_from(&ps);
    jam_scene sc = fx_scene(mu);
    sc.damp_contact = zeta;
    sc.dt_fraction = 0.002;
    if (law == JAM_LAW_LINEAR) {
        sc.normal_law = JAM_LAW_LINEAR;
        sc.k_n = 0.0517;
    }
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    const double eps = 1e-12;
    int steps = 0, at_cone = 0, below_first = 0, cut_back = 0;
    double fn_prev = 0, ft_prev = 0;
    int prev_at_cone = 0;
    for (; steps < 100000; steps++) {
        assert_ok(jam_sim_advance(&s, 1));
        double fn, ft;
        if (!contact_forces(&s, &fn, &ft))
            break;
        geom g = geometry(&s);
        double cap = mu * fn;
        /* the cone, every step, to rounding */
        if (!(fabs(ft) <= cap * (1 + eps))) {
            print_error("step %d: |F_t| = %.17g > mu F_n = %.17g\n", steps, fabs(ft), cap);
            fail();
        }
        /* the force actually applied (elastic + dashpot) is capped too */
        double ftot = s.fx[0] * (-g.ny) + s.fy[0] * g.nx;
        if (!(fabs(ftot) <= cap * (1 + 1e-9) + 1e-18)) {
            print_error("step %d: applied tangential force %.17g beyond mu F_n = %.17g\n", steps,
                        ftot, cap);
            fail();
        }
        assert_true(ft < 0);        /* the slip stays positive, so F_t opposes it */
        assert_true(g.vt > 0);
        int on = fabs(ft) >= cap * (1 - eps);
        if (steps == 0)
            below_first = !on;
        at_cone += on;
        if (prev_at_cone && fn < fn_prev) {
            /* unloading at the cone: cut back to the new mu F_n, not kept */
            assert_true(on);
            assert_true(fabs(ft) < fabs(ft_prev));
            assert_rel(fabs(ft), cap, eps);
            cut_back++;
        }
        prev_at_cone = on;
        fn_prev = fn;
        ft_prev = ft;
    }
    assert_true(below_first);         /* the first increment is elastic ... */
    assert_true(at_cone > 20);        /* ... then it saturates */
    assert_true(cut_back > 20);
    assert_true(steps > 40 && steps < 100000);   /* the contact did break */
    /* no history survives a lost contact: with the grains apart, nothing */
    assert_int_equal(s.ncontacts, 0);
    for (int i = 0; i < 2; i++)
        assert_true(s.fx[i] == 0.0 && s.fy[i] == 0.0 && s.tq[i] == 0.0);
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

static void test_cone_hertz(void **state) { (void)state; run_slip(0.3817, 0.0, JAM_LAW_HERTZ); }
static void test_cone_hertz_dashpot(void **state) { (void)state; run_slip(0.2385, 0.41, JAM_LAW_HERTZ); }
static void test_cone_linear(void **state) { (void)state; run_slip(0.5129, 0.0, JAM_LAW_LINEAR); }

/* mu = 0: no tangential force, the spins given in the file are dropped and
 * stay exactly 0, forces are purely normal; mu = 1e-3 > 0 does all of it. */
static void test_frictionless_path(void **state)
{
    (void)state;
    const pair_setup ps = {0.5213, 0.4787, 0.01731, 0.3817, 0.02385, 0.00731, 0.0371, -0.0193};
    for (int fric = 0; fric < 2; fric++) {
        jam_packing pk = pair_from(&ps);
        jam_scene sc = fx_scene(fric ? 1e-3 : 0.0);
        jam_sim s;
        assert_ok(jam_sim_init_from(&s, &sc, &pk));
        assert_int_equal(s.friction, fric);
        assert_int_equal(strstr(s.force_kernel, "coulomb") != NULL, fric);
        double tmax = 0;
        for (int k = 0; k < 15; k++) {
            assert_ok(jam_sim_advance(&s, 1));
            geom g = geometry(&s);
            double f = hypot(s.fx[0], s.fy[0]);
            double ftan = fabs(s.fx[0] * (-g.ny) + s.fy[0] * g.nx);
            if (!fric) {
                assert_true(s.w[0] == 0.0 && s.w[1] == 0.0);
                assert_true(s.tq[0] == 0.0 && s.tq[1] == 0.0);
                assert_true(ftan <= 1e-14 * f);
            }
            if (ftan / f > tmax)
                tmax = ftan / f;
        }
        jam_packing out;
        assert_ok(jam_sim_packing(&s, &out));
        assert_int_equal(out.nc, 1);
        if (!fric) {
            assert_true(out.ft[0] == 0.0);
            assert_true(out.omega[0] == 0.0 && out.omega[1] == 0.0);
            assert_true(jam_sim_kinetic(&s) > 0);
        } else {
            assert_true(out.ft[0] != 0.0);
            assert_true(s.w[0] != ps.w0);
            assert_true(tmax > 1e-4);
        }
        jam_packing_free(&out);
        jam_sim_free(&s);
        jam_packing_free(&pk);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_step_by_hand),
        cmocka_unit_test(test_sign_mirror),
        cmocka_unit_test(test_cone_hertz),
        cmocka_unit_test(test_cone_hertz_dashpot),
        cmocka_unit_test(test_cone_linear),
        cmocka_unit_test(test_frictionless_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
