/* test_sim_settle.c — the settling stage (scene settle_hold, damp_settle,
 * settle_contact; docs/MODEL.md 'Damping'): a run is bit for bit the
 * reference run until the pressure has held within tol_pressure for
 * settle_hold steps, then enters stage 2 with its drag and, with
 * settle_contact > 0, the force loop with a contact dashpot; a settling
 * stage with the quench stage's drag and no dashpot gives the reference
 * packing exactly; a checkpoint taken in stage 2 resumes bit for bit, with
 * the dashpot kernel; a settling stage that could never come to rest is
 * refused by the scene check. */
#include "sim_fixtures.h"

#include "sim_checkpoint.h"


static jam_scene settle_scene(double damp, double dashpot)
{
    jam_scene sc = fx_small_protocol_scene(0.31, 1e-3);
    sc.settle_hold = 2000;
    sc.damp_settle = damp;
    sc.settle_contact = dashpot;
    assert_ok(jam_scene_validate(&sc));
    return sc;
}

/* Advance both in chunks until b enters stage 2; they must agree until then. */
static void lockstep_to_settle(jam_sim *ref, jam_sim *b)
{
    while (b->stage < 2 && !b->converged && b->step < b->sc.max_steps) {
        assert_true(fx_same_state(ref, b));
        assert_ok(jam_sim_advance(ref, 100));
        assert_ok(jam_sim_advance(b, 100));
    }
    assert_int_equal(b->stage, 2);
}

static void test_enters_settle_after_hold(void **state)
{
    (void)state;
    jam_scene rsc = fx_small_protocol_scene(0.31, 1e-3), ssc = settle_scene(0.02, 0.2);
    jam_sim ref, b;
    assert_ok(jam_sim_init_random(&ref, &rsc, fx_seed_of(&rsc)));
    assert_ok(jam_sim_init_random(&b, &ssc, fx_seed_of(&ssc)));
    assert_null(strstr(b.force_kernel, "dashpot"));
    lockstep_to_settle(&ref, &b);
    /* it switched because the pressure had held, and only then */
    assert_true(b.p_hold >= ssc.settle_hold);
    assert_true(fabs(b.p_hat / ssc.p_target - 1.0) < ssc.tol_pressure);
    assert_true(b.step >= ssc.settle_hold);
    assert_int_equal(ref.stage, 1);
    assert_non_null(strstr(b.force_kernel, "dashpot"));
    assert_true(b.sc.damp_contact == 0.2);
    /* from here the runs differ: another drag acts */
    assert_ok(jam_sim_advance(&ref, 500));
    assert_ok(jam_sim_advance(&b, 500));
    assert_false(fx_same_state(&ref, &b));
    while (!b.converged && b.step < b.sc.max_steps)
        assert_ok(jam_sim_advance(&b, 10000));
    assert_true(b.converged);
    assert_int_equal(b.stage, 2);
    jam_sim_free(&ref);
    jam_sim_free(&b);
}

/* The stage machinery alone changes nothing: damp_settle = damp_final and
 * no dashpot give the reference packing's content exactly. */
static void test_same_drag_same_packing(void **state)
{
    (void)state;
    jam_scene rsc = fx_small_protocol_scene(0.31, 1e-3);
    jam_scene ssc = settle_scene(rsc.damp_final, 0.0);
    jam_sim ref, b;
    assert_ok(jam_sim_init_random(&ref, &rsc, fx_seed_of(&rsc)));
    assert_ok(jam_sim_init_random(&b, &ssc, fx_seed_of(&ssc)));
    char *ta = fx_content_of(&ref), *tb = fx_content_of(&b);
    assert_int_equal(b.stage, 2);
    assert_int_equal(ref.stage, 1);
    assert_string_equal(ta, tb);
    free(ta);
    free(tb);
    jam_sim_free(&ref);
    jam_sim_free(&b);
}

static void test_checkpoint_in_settle_resumes(void **state)
{
    (void)state;
    char ck[400];
    snprintf(ck, sizeof ck, "%s/settle.ckpt", fx_dir);
    jam_scene sc = settle_scene(0.02, 0.2);
    jam_sim a, b, ref;
    assert_ok(jam_sim_init_random(&ref, &sc, fx_seed_of(&sc)));
    assert_ok(jam_sim_init_random(&a, &sc, fx_seed_of(&sc)));
    lockstep_to_settle(&ref, &a);
    assert_ok(jam_sim_advance(&a, 300));
    assert_ok(jam_sim_checkpoint_write(&a, ck, "settle"));
    assert_ok(jam_sim_init_random(&b, &sc, fx_seed_of(&sc)));
    assert_null(strstr(b.force_kernel, "dashpot"));
    assert_ok(jam_sim_checkpoint_read(&b, &sc, ck, "settle"));
    assert_int_equal(b.stage, 2);
    assert_int_equal(b.p_hold, a.p_hold);
    assert_non_null(strstr(b.force_kernel, "dashpot"));
    assert_ok(jam_sim_advance(&a, 1700));
    assert_ok(jam_sim_advance(&b, 1700));
    assert_true(fx_same_state(&a, &b));
    jam_sim_free(&a);
    jam_sim_free(&b);
    jam_sim_free(&ref);
}

static void test_settle_that_never_rests_refused(void **state)
{
    (void)state;
    jam_scene sc = fx_small_protocol_scene(0.31, 1e-3);
    sc.settle_hold = 1000;
    sc.damp_settle = 0.0;
    assert_int_equal(jam_scene_validate(&sc), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "settle_hold"));
    sc.settle_contact = 0.3;   /* a dashpot can bring it to rest */
    assert_ok(jam_scene_validate(&sc));
    sc.settle_hold = 0;        /* no settling stage: its drag is never used */
    sc.settle_contact = 0.0;
    assert_ok(jam_scene_validate(&sc));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_enters_settle_after_hold),
        cmocka_unit_test(test_same_drag_same_packing),
        cmocka_unit_test_setup_teardown(test_checkpoint_in_settle_resumes, fx_setup_dir,
                                        fx_teardown_dir),
        cmocka_unit_test(test_settle_that_never_rests_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
