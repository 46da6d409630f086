/* test_sim_evaluate_idempotent.c — NOT COMMITTED (fails on the current src):
 * jam_sim_evaluate ("evaluate forces at the current state without moving")
 * applies the incremental tangential update -k_t v_t dt again with the last
 * step's dt, so calling it between steps changes F_t and the run's future. */
#include "sim_fixtures.h"

static void test_evaluate_twice_same_forces(void **state)
{
    (void)state;
    jam_packing pk = fx_packing(2, 10.0);
    fx_put(&pk, 0, 3.7, 4.9, 0.5213);
    fx_put(&pk, 1, 3.7 + 0.98, 4.9, 0.4787);
    pk.vy[0] = 0.0123;
    pk.vy[1] = -0.0123;
    jam_scene sc = fx_scene(10.0);
    jam_sim a, b;
    assert_ok(jam_sim_init_from(&a, &sc, &pk));
    assert_ok(jam_sim_init_from(&b, &sc, &pk));
    assert_ok(jam_sim_advance(&a, 5));
    assert_ok(jam_sim_advance(&b, 5));
    double fy0 = b.fy[0];
    assert_ok(jam_sim_evaluate(&b));
    assert_ok(jam_sim_evaluate(&b));
    assert_true(b.fy[0] == fy0);            /* same state => same forces */
    assert_ok(jam_sim_advance(&a, 5));
    assert_ok(jam_sim_advance(&b, 5));
    assert_true(a.fy[0] == b.fy[0]);        /* and the run is not perturbed */
    jam_sim_free(&a);
    jam_sim_free(&b);
    jam_packing_free(&pk);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_evaluate_twice_same_forces),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
