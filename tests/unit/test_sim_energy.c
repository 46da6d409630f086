/* test_sim_energy.c — energy bookkeeping of two-grain oblique impacts run
 * from a configuration (controller off, no global drag).  The energy is
 * computed on the test side: kinetic (sphere m, I at rs = 1) + normal elastic
 * energy (Hertz (4/15) sqrt(R*) delta^2.5 = integral of F d delta, or
 * k_n delta^2 / 2) + tangential spring energy F_t^2 / (2 k_t).
 *  - undamped and frictionless, velocity Verlet conserves it to O(dt^2);
 *  - with contact dashpots it never increases, step by step, for both laws
 *    at every mu (Hertz needs the Mindlin unloading rescale: without it an
 *    undamped collision at mu >= 0.5 gains energy);
 *  - undamped, a Hertz collision never returns more kinetic energy than it
 *    got, beyond the O(dt^2) error. */
#include "sim_fixtures.h"

#include <gsl/gsl_rng.h>

static double energy(const jam_sim *s)
{
    double E = 0;
    for (int i = 0; i < s->n; i++) {
        double R = s->r0[i];
        E += 0.5 * fx_mass(R) * (s->vx[i] * s->vx[i] + s->vy[i] * s->vy[i]);
        E += 0.5 * fx_inertia(R) * s->w[i] * s->w[i];
    }
    jam_packing pk;
    assert_ok(jam_sim_packing(s, &pk));
    for (int c = 0; c < pk.nc; c++) {
        double Ri = pk.r[pk.ci[c]], Rj = pk.r[pk.cj[c]], d = pk.overlap[c], kt;
        if (s->sc.normal_law == JAM_LAW_HERTZ) {
            E += fx_hertz_energy(Ri, Rj, d);
            kt = s->sc.kt_ratio * fx_hertz_stiffness(Ri, Rj, d);
        } else {
            E += 0.5 * s->sc.k_n * d * d;
            kt = s->sc.kt_ratio * s->sc.k_n;
        }
        if (s->friction)
            E += pk.ft[c] * pk.ft[c] / (2.0 * kt);
    }
    jam_packing_free(&pk);
    return E;
}

/* An oblique impact with spins, drawn from a fixed generator. */
static jam_packing impact(gsl_rng *r)
{
    jam_packing pk = fx_packing(2, 10.0);
    double R0 = 0.4 + 0.2 * gsl_rng_uniform(r), R1 = 0.4 + 0.2 * gsl_rng_uniform(r);
    double b = 0.9 * gsl_rng_uniform(r);                    /* impact parameter / (R0+R1) */
    fx_put(&pk, 0, 3.9, 5.1, R0);
    fx_put(&pk, 1, 3.9 + R0 + R1 + 0.3, 5.1 + b * (R0 + R1), R1);
    pk.vx[0] = 0.01 + 0.05 * gsl_rng_uniform(r);
    pk.vy[0] = 0.02 * (gsl_rng_uniform(r) - 0.5);
    pk.vx[1] = -0.05 * gsl_rng_uniform(r);
    pk.vy[1] = 0.02 * (gsl_rng_uniform(r) - 0.5);
    pk.omega[0] = 0.2 * (gsl_rng_uniform(r) - 0.5);
    pk.omega[1] = 0.2 * (gsl_rng_uniform(r) - 0.5);
    return pk;
}

typedef struct {
    double max_step_gain;   /* max over steps of E_{k+1} - E_k, over E0 */
    double max_dev;         /* max |E - E0| / E0 */
    double net;             /* KE after separation / E0 - 1 */
    int contact_steps;
} impact_result;

/* p_target > 0 only so that the step cap comes from the contact stiffness
 * (the controller is off in runs from a configuration). */
static impact_result run_impact(const jam_scene *sc_in, const jam_packing *pk)
{
    jam_scene sc = *sc_in;
    sc.p_target = 1e-3;
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, pk));
    impact_result res = {0, 0, 0, 0};
    double E0 = energy(&s), Ep = E0;
    assert_true(s.ncontacts == 0 && E0 > 0);
    int touched = 0, k;
    for (k = 0; k < 300000; k++) {
        assert_ok(jam_sim_advance(&s, 1));
        double E = energy(&s);
        if ((E - Ep) / E0 > res.max_step_gain)
            res.max_step_gain = (E - Ep) / E0;
        if (fabs(E - E0) / E0 > res.max_dev)
            res.max_dev = fabs(E - E0) / E0;
        Ep = E;
        if (s.ncontacts) {
            touched = 1;
            res.contact_steps++;
        } else if (touched) {
            break;
        }
    }
    assert_true(touched && k < 300000);
    res.net = energy(&s) / E0 - 1.0;
    jam_sim_free(&s);
    return res;
}

static const double MU_LIST[] = {0, 1e-3, 0.1, 0.5, 1, 10, 1e3};

static void damped_never_gains(int law, double mu_max)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    for (size_t m = 0; m < sizeof MU_LIST / sizeof *MU_LIST; m++) {
        double mu = MU_LIST[m];
        if (mu > mu_max)
            continue;
        gsl_rng_set(r, 2385);
        for (int t = 0; t < 12; t++) {
            jam_packing pk = impact(r);
            jam_scene sc = fx_scene(mu);
            sc.damp_contact = 0.05;
            sc.dt_fraction = 0.005;
            if (law == JAM_LAW_LINEAR) {
                sc.normal_law = JAM_LAW_LINEAR;
                sc.k_n = 0.0613;
            }
            assert_ok(jam_scene_validate(&sc));   /* a legal scene: dashpot only */
            impact_result res = run_impact(&sc, &pk);
            if (!(res.max_step_gain <= 1e-12) || !(res.net < 0)) {
                print_error("%s mu = %g impact %d: energy rose by %.3e E0 in one step, net %.3e\n",
                            law == JAM_LAW_LINEAR ? "linear" : "hertz", mu, t,
                            res.max_step_gain, res.net);
                fail();
            }
            assert_true(res.contact_steps > 20);
            jam_packing_free(&pk);
        }
    }
    gsl_rng_free(r);
}

static void test_damped_linear_all_mu(void **state)
{
    (void)state;
    damped_never_gains(JAM_LAW_LINEAR, INFINITY);
}

static void test_damped_hertz_small_mu(void **state)
{
    (void)state;
    damped_never_gains(JAM_LAW_HERTZ, 0.1);
}

/* No damping, mu = 0: Verlet keeps the energy to O(dt^2) during the impact
 * and returns it after; a force law inconsistent with the energy would not. */
static void test_undamped_frictionless_conserves(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 4471);
    for (int law = 0; law < 2; law++)
        for (int t = 0; t < 6; t++) {
            jam_packing pk = impact(r);
            jam_scene sc = fx_scene(0.0);
            sc.dt_fraction = 0.005;
            if (law) {
                sc.normal_law = JAM_LAW_LINEAR;
                sc.k_n = 0.0613;
            }
            impact_result res = run_impact(&sc, &pk);
            if (!(res.max_dev < 1e-3) || !(fabs(res.net) < 1e-4)) {
                print_error("law %d impact %d: max |E/E0 - 1| = %.3e, net %.3e\n", law, t,
                            res.max_dev, res.net);
                fail();
            }
            jam_packing_free(&pk);
        }
    gsl_rng_free(r);
}

/* Halving dt cuts the frictionless Verlet energy error about fourfold. */
static void test_energy_error_second_order(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 9173);
    jam_packing pk = impact(r);
    double dev[2];
    for (int k = 0; k < 2; k++) {
        jam_scene sc = fx_scene(0.0);
        sc.dt_fraction = k ? 0.005 : 0.01;
        dev[k] = run_impact(&sc, &pk).max_dev;
    }
    assert_true(dev[0] > 1e-7);
    assert_true(dev[0] / dev[1] > 3.0 && dev[0] / dev[1] < 5.5);
    jam_packing_free(&pk);
    gsl_rng_free(r);
}

static void test_damped_hertz_all_mu(void **state)
{
    (void)state;
    damped_never_gains(JAM_LAW_HERTZ, INFINITY);
}

/* Undamped, the collision must not return more kinetic energy than it got
 * (beyond the O(dt^2) Verlet error, < 1e-4 here). */
static void test_undamped_hertz_no_net_gain(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    int bad = 0;
    for (size_t m = 0; m < sizeof MU_LIST / sizeof *MU_LIST; m++) {
        gsl_rng_set(r, 2385);
        double worst = -1;
        for (int t = 0; t < 12; t++) {
            jam_packing pk = impact(r);
            jam_scene sc = fx_scene(MU_LIST[m]);
            sc.dt_fraction = 0.005;
            impact_result res = run_impact(&sc, &pk);
            if (res.net > worst)
                worst = res.net;
            jam_packing_free(&pk);
        }
        print_message("mu %-6g worst KE_after/KE_before - 1 = %+.3e\n", MU_LIST[m], worst);
        if (!(worst < 1e-4)) {
            print_error("mu = %g: an undamped collision gained %.3e of its energy\n", MU_LIST[m], worst);
            bad = 1;
        }
    }
    gsl_rng_free(r);
    assert_false(bad);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_damped_linear_all_mu),
        cmocka_unit_test(test_damped_hertz_small_mu),
        cmocka_unit_test(test_damped_hertz_all_mu),
        cmocka_unit_test(test_undamped_hertz_no_net_gain),
        cmocka_unit_test(test_undamped_frictionless_conserves),
        cmocka_unit_test(test_energy_error_second_order),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
