/* test_sim_dashpot.c — the contact dashpot (scene damp_contact = zeta;
 * src/sim/contact/damping_dashpot.h: eta = 2 zeta sqrt(m* k), normal and
 * tangential) in a two-grain head-on collision, no global drag, no
 * controller:
 *  - linear law: the pair is a damped oscillator m* x'' = -k_n x - eta x'
 *    while it touches (the dashpot may pull: the force is not cut at zero),
 *    so the coefficient of restitution is e = exp(-pi zeta / sqrt(1 - zeta^2))
 *    and the contact lasts pi / (omega_0 sqrt(1 - zeta^2)), omega_0^2 =
 *    k_n / m*, for any impact speed; the same at mu > 0 (head-on: no slip,
 *    no tangential force, no spin).  Checked at zeta 0 and three others,
 *    to the time-step error, which is shown to shrink with dt;
 *  - Hertz: e = 1 at zeta = 0 (to the step error), e falls as zeta grows,
 *    and e does not depend on the impact speed (a scaling argument);
 *  - both: momentum is conserved and the collision stays on its line. */
#include "sim_fixtures.h"

/* Radii and masses that are not special (sphere masses, rho = 1). */
#define R1 0.5
#define R2 0.3851
#define KN 2.385

typedef struct {
    double e;          /* -(relative normal speed after) / (before)        */
    double duration;   /* time with the pair in contact (whole steps)     */
    double dt;         /* the first step (linear: every step)             */
    double omega0;     /* sqrt(k_n / m*), linear law                      */
} collision;

static double reduced_mass(void)
{
    double m1 = fx_mass(R1), m2 = fx_mass(R2);
    return m1 * m2 / (m1 + m2);
}

/* Grain 0 at rest, grain 1 approaching along -x with speed V on the same
 * line (exactly: equal y), GAP between them, in a box far larger
 * than the pair.  Runs until the pair has touched and let go. */
static collision collide(int law, double mu, double zeta, double V, double gap, double dt_fraction)
{
    jam_scene sc = fx_scene(mu);
    sc.normal_law = law;
    sc.k_n = KN;
    sc.damp_contact = zeta;
    sc.dt_fraction = dt_fraction;
    /* an undamped scene is refused for a packing run, which could never
     * stop; a single collision needs no stop */
    if (zeta > 0)
        assert_ok(jam_scene_validate(&sc));
    jam_packing pk = fx_packing(2, 23.85);
    fx_put(&pk, 0, 7.0, 9.5, R1);
    fx_put(&pk, 1, 7.0 + R1 + R2 + gap, 9.5, R2);
    pk.vx[1] = -V;
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    jam_packing_free(&pk);
    assert_int_equal(s.ncontacts, 0);
    double m1 = fx_mass(R1), m2 = fx_mass(R2);
    double p0 = m1 * s.vx[0] + m2 * s.vx[1];
    double vrel0 = s.vx[1] - s.vx[0];
    int touched = 0;
    collision c = {0};
    c.dt = -1;
    while (s.step < 2000000) {
        assert_ok(jam_sim_advance(&s, 1));
        if (c.dt < 0)
            c.dt = s.dt;
        if (law == JAM_LAW_LINEAR)   /* one stiffness: one step throughout */
            assert_true(s.dt == c.dt);
        if (s.ncontacts) {
            touched = 1;
            c.duration += s.dt;
        } else if (touched) {
            break;
        }
    }
    assert_true(touched && !s.ncontacts);
    c.e = -(s.vx[1] - s.vx[0]) / vrel0;
    c.omega0 = sqrt(KN / reduced_mass());
    /* momentum to rounding; nothing leaves the line of centres */
    assert_close(m1 * s.vx[0] + m2 * s.vx[1], p0, 1e-14 * fabs(p0));
    assert_true(s.vy[0] == 0.0 && s.vy[1] == 0.0);
    assert_true(s.w[0] == 0.0 && s.w[1] == 0.0);
    jam_sim_free(&s);
    return c;
}

static double e_linear(double zeta)
{
    return exp(-M_PI * zeta / sqrt(1.0 - zeta * zeta));
}

/* The largest deviation from the damped oscillator over collisions that
 * begin at different phases of the step (gaps that differ by eighths of
 * V dt): the first touch falls anywhere inside a step, and the dashpot force
 * eta V jumps on there, an O(eta V dt / m*) = O(zeta omega_0 dt) error in e;
 * the contact starts and ends on a step, an error below dt in its duration. */
typedef struct { double de, dtc, wdt, dt; } deviation;

static deviation linear_deviation(double mu, double zeta, double V, double dt_fraction)
{
    const double e0 = e_linear(zeta);
    deviation d = {0};
    double dt = 0;
    for (int g = 0; g < 8; g++) {   /* first touch g/8 of a step later each time */
        collision c = collide(JAM_LAW_LINEAR, mu, zeta, V, 0.05 + V * dt * g / 8.0, dt_fraction);
        dt = c.dt;
        double tc = M_PI / (c.omega0 * sqrt(1.0 - zeta * zeta));
        d.de = fmax(d.de, fabs(c.e - e0));
        d.dtc = fmax(d.dtc, fabs(c.duration - tc));
        d.wdt = c.omega0 * c.dt;
        d.dt = c.dt;
    }
    return d;
}

/* e and the contact time against the damped oscillator at the default step
 * and at a tenth of it.  Measured: |de| ~ 1.5 zeta omega_0 dt — first order,
 * as the dashpot reads the half-step velocity and switches on inside a step
 * (zeta = 0.2385, mu = 0.5: 0.0145 at omega_0 dt = 0.057, 0.0009 at 0.0057) —
 * and, undamped, second order (|1 - e| ~ 0.1 (omega_0 dt)^2). */
static void check_linear(double mu)
{
    deviation z = linear_deviation(mu, 0.0, 0.1, 0.02);
    deviation z10 = linear_deviation(mu, 0.0, 0.1, 0.002);
    print_message("mu %g zeta 0 (e 1): |de| %.3g at omega0 dt %.4f, %.3g at %.4f\n", mu, z.de,
                  z.wdt, z10.de, z10.wdt);
    assert_true(z.de <= 0.2 * z.wdt * z.wdt && z10.de <= 0.2 * z10.wdt * z10.wdt);
    assert_true(z.dtc <= z.dt && z10.dtc <= z10.dt);
    const double zetas[] = {0.05, 0.2385, 0.5};
    for (size_t k = 0; k < sizeof zetas / sizeof *zetas; k++) {
        double zeta = zetas[k];
        deviation a = linear_deviation(mu, zeta, 0.1, 0.02);
        deviation b = linear_deviation(mu, zeta, 0.1, 0.002);
        print_message("mu %g zeta %g (e %.6f): |de| %.3g at omega0 dt %.4f, %.3g at %.4f;"
                      " |d t_contact|/dt %.3f, %.3f\n", mu, zeta, e_linear(zeta), a.de, a.wdt,
                      b.de, b.wdt, a.dtc / a.dt, b.dtc / b.dt);
        assert_true(a.de <= 2.0 * zeta * a.wdt);
        assert_true(b.de <= 2.0 * zeta * b.wdt);
        assert_true(b.de < 0.3 * a.de);   /* the step's error: a tenth of dt, a tenth of it */
        assert_true(a.dtc <= 2.0 * a.dt && b.dtc <= 2.0 * b.dt);
        /* e of a linear oscillator does not depend on the impact speed */
        deviation c = linear_deviation(mu, zeta, 0.02385, 0.002);
        assert_true(c.de <= 2.0 * zeta * c.wdt);
        assert_true(c.dtc <= 2.0 * c.dt);
    }
}

static void test_linear_restitution_frictionless(void **state) { (void)state; check_linear(0.0); }
static void test_linear_restitution_friction(void **state) { (void)state; check_linear(0.5); }

/* Hertz: no closed form for e, but zeta = 0 is elastic, more damping takes
 * more energy, and e does not depend on the impact speed: with k = a =
 * sqrt(R* delta) the dashpot scales as delta^(1/4) delta', and rescaling
 * delta by A and time by the elastic time T ~ A^(-1/4) leaves
 * u'' = -(2/3) u^(3/2) - 2 zeta u^(1/4) u' with no A in it. */
static void test_hertz_restitution(void **state)
{
    (void)state;
    const double zetas[] = {0.0, 0.05, 0.2385, 0.5};
    double prev = INFINITY;
    for (size_t k = 0; k < sizeof zetas / sizeof *zetas; k++) {
        collision c = collide(JAM_LAW_HERTZ, 0.0, zetas[k], 0.1, 0.05, 0.002);
        collision slow = collide(JAM_LAW_HERTZ, 0.0, zetas[k], 0.02385, 0.05, 0.002);
        print_message("hertz zeta %g: e %.6f, 1 - e %.3g (first dt %.3g); at 0.2385 of the"
                      " speed e %.6f\n", zetas[k], c.e, 1.0 - c.e, c.dt, slow.e);
        if (k == 0)
            assert_close(c.e, 1.0, 1e-4);
        else
            assert_true(c.e < prev - 0.01);
        assert_close(slow.e, c.e, 1e-3);
        prev = c.e;
    }
    assert_true(prev > 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_restitution_frictionless),
        cmocka_unit_test(test_linear_restitution_friction),
        cmocka_unit_test(test_hertz_restitution),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
