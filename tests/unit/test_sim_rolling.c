/* test_sim_rolling.c — the rolling-resistance piece of docs/MODEL.md,
 * 'Rolling resistance' (contact/rolling_elastic_plastic.h), on two grains
 * with an applied relative spin and no sliding (w_i = -w_j, equal radii:
 * v_t = 0): the torque is the spring law -k_r theta_r below the cap and the
 * cap mu_roll R* F_n above it, equal and opposite on the two grains (a
 * couple: angular momentum about the contact is kept, and it adds nothing
 * to the tangential torques), unloading elastically from the cap; the
 * rolling angle survives a neighbour-list rebuild and a checkpoint/resume
 * (there bit for bit against an uninterrupted run); and with mu_roll = 0
 * the model is the one without the piece.  All expected values are computed
 * here from the model, not taken from src/. */
#include "sim_fixtures.h"

#include "neighbor.h"
#include "sim_checkpoint.h"

#define R 0.5          /* both radii */
#define DELTA 0.01     /* overlap */
#define KN 2.0         /* linear normal spring */
#define KR_RATIO 0.8
#define OMEGA 0.003    /* w_0 = OMEGA, w_1 = -OMEGA */
#define DT 0.05

/* Two touching grains on a linear spring, frictional (mu large: the
 * Coulomb cap never binds, v_t = 0 anyway), rolling resistance mu_r. */
static void pair_sim(jam_sim *s, double mu_r)
{
    jam_packing pk = fx_packing(2, 10.0);
    fx_put(&pk, 0, 3.0, 4.0, R);
    fx_put(&pk, 1, 3.0 + 2 * R - DELTA, 4.0, R);
    jam_scene sc = fx_scene(10.0);
    sc.normal_law = JAM_LAW_LINEAR;
    sc.k_n = KN;
    sc.mu_roll = mu_r;
    sc.kr_ratio = KR_RATIO;
    assert_ok(jam_sim_init_from(s, &sc, &pk));
    jam_packing_free(&pk);
    s->w[0] = OMEGA;
    s->w[1] = -OMEGA;
    s->dt = DT;
}

/* The model's numbers for this pair: R* = R/2, k_r = kr_ratio k_n R*^2,
 * the cap mu_r R* F_n with F_n = k_n delta. */
static const double RSTAR = 0.5 * R;
static double k_roll(void) { return KR_RATIO * KN * RSTAR * RSTAR; }
static double cap_of(double mu_r) { return mu_r * RSTAR * KN * DELTA; }

static double theta_of(const jam_sim *s)
{
    const double *th = jam_sim_history(s, JAM_SLOT_ROLLING, 0);
    assert_non_null(th);
    assert_int_equal(s->nl.npairs, 1);
    return th[0];
}

/* One force evaluation, advancing the history by dt (the grains stay put). */
static void evaluate(jam_sim *s)
{
    s->forces(s);
}

static void test_spring_then_cap(void **state)
{
    (void)state;
    const double mu_r = 0.2;
    jam_sim s;
    pair_sim(&s, mu_r);
    assert_string_equal(s.force_kernel, "linear+mindlin-coulomb+none+elastic-plastic");
    assert_int_equal(s.nl.nhist, 3);
    const double kr = k_roll(), cap = cap_of(mu_r), rate = 2.0 * OMEGA * DT;
    int capped_at = -1;
    for (int m = 1; m <= 400; m++) {
        evaluate(&s);
        const double theta = rate * m, spring = -kr * theta;
        /* no sliding, no tangential force: the torques are the couple alone */
        assert_true(s.tq[0] == -s.tq[1]);
        if (fabs(spring) <= cap * (1 - 1e-9)) {
            assert_rel(s.tq[0], spring, 1e-12);
            assert_rel(theta_of(&s), theta, 1e-12);
        } else if (fabs(spring) > cap * (1 + 1e-9)) {
            if (capped_at < 0)
                capped_at = m;
            assert_rel(s.tq[0], -cap, 1e-12);   /* opposes the rolling */
            assert_rel(theta_of(&s), cap / kr, 1e-12);   /* the spring at the cap */
        }
    }
    assert_true(capped_at > 1 && capped_at < 400);   /* both regimes were seen */
    /* rolling back unloads the spring elastically from the cap */
    s.w[0] = -OMEGA;
    s.w[1] = OMEGA;
    evaluate(&s);
    assert_rel(s.tq[0], -cap + kr * rate, 1e-12);
    assert_rel(theta_of(&s), cap / kr - rate, 1e-12);
    jam_sim_free(&s);
}

/* With sliding too (w_1 = 0: v_t = w_0 r_i), the rolling piece adds a
 * couple: each grain's torque differs from the run without it by +-M, and
 * the pair's total torque (its angular momentum about the contact) is the
 * tangential one alone. */
static void test_couple_adds_no_net_torque(void **state)
{
    (void)state;
    jam_sim a, b;
    pair_sim(&a, 0.0);
    pair_sim(&b, 0.2);
    assert_string_equal(a.force_kernel, "linear+mindlin-coulomb+none");
    a.w[1] = b.w[1] = 0.0;
    for (int m = 0; m < 5; m++) {
        evaluate(&a);
        evaluate(&b);
    }
    const double theta = 5 * OMEGA * DT, M = -k_roll() * theta;
    assert_true(a.tq[0] != 0.0);   /* the tangential torque is there */
    assert_rel(b.tq[0] - a.tq[0], M, 1e-9);
    assert_rel(b.tq[1] - a.tq[1], -M, 1e-9);
    assert_rel(b.tq[0] + b.tq[1], a.tq[0] + a.tq[1], 1e-12);
    assert_true(a.fx[0] == b.fx[0] && a.fy[0] == b.fy[0]);   /* no force from a couple */
    jam_sim_free(&a);
    jam_sim_free(&b);
}

/* The rolling angle goes with its pair through a rebuild of the list, and
 * goes on from there. */
static void test_history_survives_rebuild(void **state)
{
    (void)state;
    jam_sim s;
    pair_sim(&s, 1.0);
    for (int m = 0; m < 7; m++)
        evaluate(&s);
    const double before = theta_of(&s);
    assert_rel(before, 7 * 2.0 * OMEGA * DT, 1e-12);
    const long builds = s.nl.builds;
    assert_ok(jam_neighbor_build(&s.nl, s.x, s.y, s.r0, s.rs, s.r0max, s.L, s.sc.skin * s.rs));
    assert_true(s.nl.builds == builds + 1);
    assert_true(theta_of(&s) == before);
    evaluate(&s);
    assert_rel(theta_of(&s), 8 * 2.0 * OMEGA * DT, 1e-12);
    jam_sim_free(&s);
}

/* A frictional, rolling packing made from a random start (a few thousand
 * steps of it). */
static jam_scene rolling_scene(void)
{
    jam_scene sc = fx_small_protocol_scene(0.5, 1e-3);
    sc.mu_roll = 0.05;
    return sc;
}

static void test_checkpoint_resume_bit_identical(void **state)
{
    (void)state;
    char ck[300];
    snprintf(ck, sizeof ck, "%s/rolling.ck", fx_dir);
    const jam_scene sc = rolling_scene();
    jam_sim a, b;
    assert_ok(jam_sim_init_random(&a, &sc, 7));
    assert_string_equal(a.force_kernel, "hertz+mindlin-coulomb+none+elastic-plastic");
    assert_ok(jam_sim_advance(&a, 3000));
    assert_ok(jam_sim_checkpoint_write(&a, ck, "rolling test"));
    assert_ok(jam_sim_init_random(&b, &sc, 7));
    assert_ok(jam_sim_checkpoint_read(&b, &sc, ck, "rolling test"));
    /* every touching pair's angle restored */
    const double *ta = jam_sim_history(&a, JAM_SLOT_ROLLING, 0);
    const double *tb = jam_sim_history(&b, JAM_SLOT_ROLLING, 0);
    int rolled = 0;
    for (int p = 0, q = 0; p < a.nl.npairs; p++) {
        if (!a.nl.touch[p])
            continue;
        while (q < b.nl.npairs && (b.nl.pi[q] != a.nl.pi[p] || b.nl.pj[q] != a.nl.pj[p]))
            q++;
        assert_true(q < b.nl.npairs && b.nl.touch[q]);
        assert_true(ta[p] == tb[q]);
        rolled += ta[p] != 0.0;
    }
    assert_true(rolled > 0);
    assert_ok(jam_sim_advance(&a, 2000));
    assert_ok(jam_sim_advance(&b, 2000));
    assert_true(fx_same_state(&a, &b));
    assert_memory_equal(a.tq, b.tq, (size_t)a.n * sizeof *a.tq);
    jam_sim_free(&a);
    jam_sim_free(&b);
}

/* mu_roll = 0 is the model without the piece: the same kernel and history
 * layout as a scene that never names the key; mu_roll > 0 changes the run. */
static void test_off_is_the_model_without_it(void **state)
{
    (void)state;
    jam_scene sc = rolling_scene(), off = rolling_scene();
    off.mu_roll = 0.0;
    jam_scene plain;
    jam_scene_defaults(&plain);
    plain.n = sc.n;
    plain.mu = sc.mu;
    plain.p_target = sc.p_target;
    jam_sim a, b, c;
    assert_ok(jam_sim_init_random(&a, &off, 7));
    assert_ok(jam_sim_init_random(&b, &plain, 7));
    assert_ok(jam_sim_init_random(&c, &sc, 7));
    assert_true(a.forces == b.forces);
    assert_string_equal(a.force_kernel, "hertz+mindlin-coulomb+none");
    assert_int_equal(a.nl.nhist, 2);
    assert_null(jam_sim_history(&a, JAM_SLOT_ROLLING, 0));
    for (jam_sim *s = &a; s <= &c; s++)
        assert_ok(jam_sim_advance(s, 1500));
    assert_memory_equal(a.x, b.x, (size_t)a.n * sizeof *a.x);
    assert_memory_equal(a.w, b.w, (size_t)a.n * sizeof *a.w);
    assert_true(memcmp(a.w, c.w, (size_t)a.n * sizeof *a.w) != 0);
    jam_sim_free(&a);
    jam_sim_free(&b);
    jam_sim_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spring_then_cap),
        cmocka_unit_test(test_couple_adds_no_net_torque),
        cmocka_unit_test(test_history_survives_rebuild),
        cmocka_unit_test_setup_teardown(test_checkpoint_resume_bit_identical, fx_setup_dir,
                                        fx_teardown_dir),
        cmocka_unit_test(test_off_is_the_model_without_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
