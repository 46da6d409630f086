/* test_sim_dtcap.c — NOT COMMITTED (fails on the current src): in a run from
 * a configuration with no target pressure (what `jam_simulate --from CONF
 * --steps K` does without --p), the step in which a contact forms is taken
 * with the fixed cap dt = 0.1, whatever the stiffness: a head-on elastic
 * collision with linear springs then returns 3x (k_n = 200) to 100x
 * (k_n = 1000) its kinetic energy. */
#include "sim_fixtures.h"

static double collide(double k_n, double p_target, double *dt_in_contact)
{
    jam_packing pk = fx_packing(2, 10.0);
    fx_put(&pk, 0, 4.0, 5.0, 0.45);
    fx_put(&pk, 1, 5.0123, 5.0, 0.55);
    pk.vx[0] = 0.0517;
    pk.vx[1] = -0.0311;
    jam_scene sc = fx_scene(0.0);
    sc.normal_law = JAM_LAW_LINEAR;
    sc.k_n = k_n;
    sc.p_target = p_target;
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    double E0 = jam_sim_kinetic(&s);
    int touched = 0;
    *dt_in_contact = 0;
    for (int k = 0; k < 100000; k++) {
        assert_ok(jam_sim_advance(&s, 1));
        if (s.ncontacts) {
            touched = 1;
            if (s.dt > *dt_in_contact)
                *dt_in_contact = s.dt;
        } else if (touched) {
            break;
        }
    }
    assert_true(touched && s.ncontacts == 0);
    double r = jam_sim_kinetic(&s) / E0;
    jam_sim_free(&s);
    jam_packing_free(&pk);
    return r;
}

static void test_first_contact_step_bounded(void **state)
{
    (void)state;
    int bad = 0;
    for (double k_n = 1.0; k_n <= 1000.0; k_n *= 10.0) {
        double dt_ok, dt_from;
        double ok = collide(k_n, 1e-3, &dt_ok);      /* p_target > 0: cap from k_n */
        double from = collide(k_n, 0.0, &dt_from);   /* as in --from runs */
        print_message("k_n %-5g KE out/in: p_t>0 %.6f (max dt in contact %.3g), p_t=0 %.6f (%.3g)\n",
                      k_n, ok, dt_ok, from, dt_from);
        assert_true(fabs(ok - 1.0) < 5e-3);
        if (!(fabs(from - 1.0) < 5e-3))
            bad = 1;
    }
    assert_false(bad);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_first_contact_step_bounded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
