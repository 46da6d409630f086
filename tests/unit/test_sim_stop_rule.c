/* test_sim_stop_rule.c — the acceleration stopping rule (scene stop_rule =
 * accel, tol_accel) and the drag switch (drag_off; docs/MODEL.md 'Stopping
 * rule', 'Damping'):
 *  - the criterion is the largest |F_i/m_i - gamma v_i| and R_i |tau_i/I_i -
 *    gamma w_i|, recomputed here from the forces, torques, radii, velocities
 *    and the stage's drag; free grains: exactly 0 without drag, gamma |v| and
 *    R gamma |w| with it (v = v0 exp(-gamma t));
 *  - a drifting rattler beside a packing at rest: the accel rule stops, the
 *    forces rule (kinetic energy) never does;
 *  - drag_off: bit for bit the run without it until the rule first holds,
 *    then stage 3 with the step of an undragged integrator, the rule must
 *    hold again (and does), and a checkpoint in stage 3 resumes bit for bit;
 *  - the scene check refuses drag_off without a dashpot, with the forces
 *    rule, or with a settling stage, naming the keys;
 *  - with both keys at their defaults (written out or not) the packing is
 *    the same. */
#include "sim_fixtures.h"

#include "sim_checkpoint.h"

/* The criterion from the state alone: sphere mass and inertia at the
 * current radii rs R0 (docs/MODEL.md 'Units and system'), drag rate
 * gamma = damp / t_c. */
static double accel_by_hand(const jam_sim *s, double damp)
{
    double gamma = damp / s->t_c, amax = 0;
    for (int i = 0; i < s->n; i++) {
        double R = s->rs * s->r0[i];
        double ax = s->fx[i] / fx_mass(R) - gamma * s->vx[i];
        double ay = s->fy[i] / fx_mass(R) - gamma * s->vy[i];
        amax = fmax(amax, hypot(ax, ay));
        if (s->sc.mu > 0)
            amax = fmax(amax, R * fabs(s->tq[i] / fx_inertia(R) - gamma * s->w[i]));
    }
    return amax;
}

/* ---- the criterion ------------------------------------------------------ */

/* Two free grains, one drifting and one spinning: no force ever acts, so
 * under drag v = v0 exp(-gamma t), w = w0 exp(-gamma t) and the criterion is
 * gamma times the larger of |v| and R|w|; without drag it is exactly 0. */
static void check_free_grains(double damp, double v0, double w0)
{
    jam_scene sc = fx_scene(0.2385);
    sc.stop_rule = JAM_STOP_ACCEL;
    sc.damp_initial = damp;
    jam_packing pk = fx_packing(2, 12.0);
    fx_put(&pk, 0, 2.0, 3.0, 0.55);
    fx_put(&pk, 1, 8.0, 9.0, 0.4385);
    pk.vx[0] = 0.6 * v0;
    pk.vy[0] = -0.8 * v0;
    pk.omega[1] = w0;
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    jam_packing_free(&pk);
    s.last_accel = -1;
    assert_ok(jam_sim_advance(&s, 50));   /* the last step is a check */
    assert_int_equal(s.ncontacts, 0);
    assert_false(s.converged);             /* no contacts: never a packing */
    double gamma = damp / s.t_c, decay = exp(-gamma * s.time);
    double expect = gamma * fmax(fabs(v0), 0.4385 * fabs(w0)) * decay;
    print_message("damp %g: last_accel %.17g, gamma max(|v|, R|w|) %.17g\n", damp,
                  s.last_accel, expect);
    if (damp == 0) {
        assert_true(s.last_accel == 0.0);
        assert_true(s.vx[0] == 0.6 * v0 && s.vy[0] == -0.8 * v0);   /* untouched */
    } else {
        assert_true(decay < 0.9);   /* the drag did act */
        assert_rel(s.last_accel, expect, 1e-12);
    }
    double by_hand = accel_by_hand(&s, damp);
    assert_close(s.last_accel, by_hand, 1e-13 * by_hand);
    jam_sim_free(&s);
}

static void test_free_grains(void **state)
{
    (void)state;
    check_free_grains(0.0, 2.385e-3, 1.7e-3);
    check_free_grains(0.2385, 2.385e-3, 1.7e-3);    /* the drift dominates */
    check_free_grains(0.2385, 2.385e-3, 1.7e-2);    /* the spin dominates */
}

/* A protocol run at checks while the packing forms: the simulator's
 * criterion against the one computed here.  The quench stage begins at the
 * first check (KE/N < damp_switch_ke p_t from the start at these settings),
 * so its drag damp_final is the one that counts; damp_initial is given
 * another value to see that. */
static void test_protocol_state(void **state)
{
    (void)state;
    jam_scene sc = fx_small_protocol_scene(0.31, 1e-3);
    sc.stop_rule = JAM_STOP_ACCEL;
    sc.damp_contact = 0.2385;
    sc.damp_initial = 0.31;
    assert_ok(jam_scene_validate(&sc));
    jam_sim s;
    assert_ok(jam_sim_init_random(&s, &sc, fx_seed_of(&sc)));
    const long at[] = {500, 3000, 9000, 15000};
    for (size_t k = 0; k < sizeof at / sizeof *at; k++) {
        assert_ok(jam_sim_advance(&s, at[k] - s.step));
        assert_int_equal(s.step, at[k]);
        assert_false(s.converged);
        assert_int_equal(s.stage, 1);
        double a = accel_by_hand(&s, sc.damp_final);
        print_message("step %ld stage %d: last_accel %.17g, by hand %.17g, drag-free %.3g\n",
                      s.step, s.stage, s.last_accel, a, accel_by_hand(&s, 0.0));
        assert_true(s.ncontacts > 0 && a > 0);
        assert_rel(s.last_accel, a, 1e-12);
        assert_true(fabs(accel_by_hand(&s, sc.damp_initial) / a - 1.0) > 1e-6);
    }
    jam_sim_free(&s);
}

/* ---- a rattler ------------------------------------------------------------ */

/* A packing at rest that a test can see is at rest: four equal grains in a
 * row spanning the periodic box (x = 0, L/4, L/2, 3L/4 on one line, each
 * pressed by both neighbours alike, overlap 0.0025), and a fifth, smaller
 * grain drifting along x on a line L/2 away, which never touches. */
static jam_packing chain_and_rattler(double v)
{
    const double L = 3.99;
    jam_packing pk = fx_packing(5, L);
    for (int i = 0; i < 4; i++)
        fx_put(&pk, i, 0.25 * L * i, 0.5 * L, 0.5);
    fx_put(&pk, 4, 0.3, 0.0, 0.3);
    pk.vx[4] = v;
    return pk;
}

static jam_sim run_chain(int rule, double damp, long steps)
{
    /* no damping at all: nothing moves in the chain, nothing brakes the
     * rattler (a scene the check refuses for a protocol run) */
    jam_scene sc = fx_scene(0.0);
    sc.normal_law = JAM_LAW_LINEAR;
    sc.stop_rule = rule;
    sc.damp_initial = damp;
    sc.hold_steps = 200;
    jam_packing pk = chain_and_rattler(2.385e-3);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    jam_packing_free(&pk);
    assert_int_equal(s.ncontacts, 4);
    assert_ok(jam_sim_advance(&s, steps));
    return s;
}

static void test_drifting_rattler(void **state)
{
    (void)state;
    /* accel: the rattler has no acceleration, the chain none to rounding */
    jam_sim a = run_chain(JAM_STOP_ACCEL, 0.0, 5000);
    print_message("accel rule: converged %d at step %ld, last_accel %.3g\n", a.converged, a.step,
                  a.last_accel);
    assert_true(a.converged);
    assert_int_equal(a.step, a.sc.hold_steps);
    assert_true(a.last_accel < 1e-16);
    assert_true(a.vx[4] == 2.385e-3);   /* it was let be */
    assert_true(a.x[4] > 0.3 + 0.9 * 2.385e-3 * a.time);
    jam_sim_free(&a);
    /* forces: the same state never stops, for the rattler's kinetic energy */
    jam_sim f = run_chain(JAM_STOP_FORCES, 0.0, 5000);
    print_message("forces rule: converged %d, KE/N %.3g, |F|/F %.3g\n", f.converged, f.last_ke,
                  f.last_fres);
    assert_false(f.converged);
    assert_true(f.last_fres < f.sc.tol_force);
    assert_true(f.last_ke > 1e6 * f.sc.tol_ke * f.last_fmean * 0.0025);
    jam_sim_free(&f);
    /* with drag the drift is an acceleration gamma v, and the rule waits */
    jam_sim d = run_chain(JAM_STOP_ACCEL, 0.2385, 500);
    double gamma = 0.2385 / d.t_c, v = 2.385e-3 * exp(-gamma * d.time);
    print_message("accel rule, drag: last_accel %.17g, gamma v %.17g (t %g)\n", d.last_accel,
                  gamma * v, d.time);
    assert_false(d.converged);
    assert_true(v < 0.9 * 2.385e-3);
    assert_rel(d.last_accel, gamma * v, 1e-10);
    assert_rel(d.last_accel, gamma * fabs(d.vx[4]), 1e-12);
    jam_sim_free(&d);
}

/* ---- drag_off ---------------------------------------------------------- */

static jam_scene dragoff_scene(int drag_off)
{
    /* mu = 0.31, zeta = 0.2385 at this seed: the rule first holds at step
     * 54800, and in stage 3 it breaks before it holds again */
    jam_scene sc = fx_small_protocol_scene(0.31, 1e-3);
    sc.damp_contact = 0.2385;
    sc.stop_rule = JAM_STOP_ACCEL;
    sc.drag_off = drag_off;
    assert_ok(jam_scene_validate(&sc));
    return sc;
}

/* Same state but for the stage and the hold (what drag_off changes). */
static int same_but_stage(const jam_sim *a, const jam_sim *b)
{
    jam_sim t = *b;
    t.stage = a->stage;
    t.hold = a->hold;
    return fx_same_state(a, &t);
}

/* One step, and the velocities and spins it must give: the integrator's
 * drag, half kick | drift | half kick, drag, the drag a factor
 * exp(-damp h / t_c) over each half step h (docs/MODEL.md 'Integrator' and
 * 'Damping'; the order of operations of sim_motion.h), from the forces
 * before and after the step.  Returns whether every grain matches exactly. */
static int step_matches(jam_sim *s, double damp)
{
    int n = s->n, ok = 1;
    size_t sz = sizeof(double) * (size_t)n;
    double *v = malloc(3 * sz), *f = malloc(3 * sz);
    memcpy(v, s->vx, sz); memcpy(v + n, s->vy, sz); memcpy(v + 2 * n, s->w, sz);
    memcpy(f, s->fx, sz); memcpy(f + n, s->fy, sz); memcpy(f + 2 * n, s->tq, sz);
    double ms0 = s->m_scale, is0 = s->I_scale;
    assert_ok(jam_sim_advance(s, 1));
    double h = 0.5 * s->dt, F = damp > 0 ? exp(-damp / s->t_c * h) : 1.0;
    for (int i = 0; i < n; i++) {
        double im0 = ms0 * h * s->invm0[i], im1 = s->m_scale * h * s->invm0[i];
        double ii0 = is0 * h * s->invI0[i], ii1 = s->I_scale * h * s->invI0[i];
        double ux = ((v[i] * F + im0 * f[i]) + im1 * s->fx[i]) * F;
        double uy = ((v[n + i] * F + im0 * f[n + i]) + im1 * s->fy[i]) * F;
        double uw = ((v[2 * n + i] * F + ii0 * f[2 * n + i]) + ii1 * s->tq[i]) * F;
        ok = ok && ux == s->vx[i] && uy == s->vy[i] && uw == s->w[i];
    }
    free(v);
    free(f);
    return ok;
}

static void test_drag_off_run(void **state)
{
    (void)state;
    jam_scene asc = dragoff_scene(0), bsc = dragoff_scene(1);
    jam_sim a, b;
    assert_ok(jam_sim_init_random(&a, &asc, fx_seed_of(&asc)));
    assert_ok(jam_sim_init_random(&b, &bsc, fx_seed_of(&bsc)));
    /* the integrator as replayed here, with the forming stage's drag (and
     * not without it: the test can tell) */
    assert_true(step_matches(&a, asc.damp_initial));
    assert_false(step_matches(&b, 0.0));
    /* to a check (every 10 steps), so that b stops where the stage switches */
    assert_ok(jam_sim_advance(&a, 9));
    assert_ok(jam_sim_advance(&b, 9));
    /* lockstep, a check at a time, until b leaves the stage of a */
    while (b.stage != 3 && !a.converged && b.step < bsc.max_steps) {
        assert_true(fx_same_state(&a, &b));
        assert_ok(jam_sim_advance(&a, 10));
        assert_ok(jam_sim_advance(&b, 10));
    }
    print_message("the rule first held at step %ld (stage %d); drag_off: stage %d\n", a.step,
                  a.stage, b.stage);
    assert_true(a.converged);
    assert_int_equal(a.stage, 1);
    assert_int_equal(b.stage, 3);
    assert_false(b.converged);
    assert_int_equal(b.hold, 0);
    assert_true(a.hold >= asc.hold_steps);
    assert_true(same_but_stage(&a, &b));
    assert_true(a.last_accel < asc.tol_accel);
    assert_rel(a.last_accel, accel_by_hand(&a, asc.damp_final), 1e-12);
    jam_sim_free(&a);
    long s3 = b.step;
    /* stage 3: the step is the undragged one, exactly */
    assert_true(step_matches(&b, 0.0));
    /* it comes to rest again, under the dashpots alone */
    long breaks = 0;
    while (!b.converged && b.step < bsc.max_steps) {
        long hold = b.hold;
        assert_ok(jam_sim_advance(&b, 10));
        breaks += b.hold < hold;
    }
    print_message("stage 3 from step %ld to %ld, the hold broken %ld times; last_accel %.3g\n", s3,
                  b.step, breaks, b.last_accel);
    assert_true(b.converged);
    assert_int_equal(b.stage, 3);
    assert_true(b.step >= s3 + bsc.hold_steps);
    assert_true(breaks > 0);   /* the drag-free packing moved: a real second stage */
    assert_true(b.last_accel < bsc.tol_accel);
    assert_rel(b.last_accel, accel_by_hand(&b, 0.0), 1e-12);
    jam_sim_free(&b);
}

static void test_checkpoint_in_stage3_resumes(void **state)
{
    (void)state;
    char ck[400];
    snprintf(ck, sizeof ck, "%s/stage3.ckpt", fx_dir);
    jam_scene sc = dragoff_scene(1);
    jam_sim a, b;
    assert_ok(jam_sim_init_random(&a, &sc, fx_seed_of(&sc)));
    while (a.stage != 3 && !a.converged && a.step < sc.max_steps)
        assert_ok(jam_sim_advance(&a, 10000));
    assert_int_equal(a.stage, 3);
    assert_ok(jam_sim_advance(&a, 300));
    assert_false(a.converged);
    assert_ok(jam_sim_checkpoint_write(&a, ck, "stage 3"));
    assert_ok(jam_sim_init_random(&b, &sc, fx_seed_of(&sc)));
    assert_ok(jam_sim_checkpoint_read(&b, &sc, ck, "stage 3"));
    assert_int_equal(b.stage, 3);
    assert_int_equal(b.hold, a.hold);
    assert_true(fx_same_state(&a, &b));
    assert_ok(jam_sim_advance(&a, 1700));
    assert_ok(jam_sim_advance(&b, 1700));
    assert_true(fx_same_state(&a, &b));
    while (!a.converged && a.step < sc.max_steps)
        assert_ok(jam_sim_advance(&a, 10000));
    while (!b.converged && b.step < sc.max_steps)
        assert_ok(jam_sim_advance(&b, 10000));
    assert_true(a.converged && b.converged);
    assert_true(fx_same_state(&a, &b));
    jam_sim_free(&a);
    jam_sim_free(&b);
}

/* ---- the scene check ----------------------------------------------------- */

static void refused_naming(const jam_scene *sc, const char *key)
{
    assert_int_equal(jam_scene_validate(sc), JAM_ERR_INPUT);
    if (!strstr(jam_last_error(), "drag_off") || !strstr(jam_last_error(), key))
        fail_msg("refusal '%s' does not name drag_off and %s", jam_last_error(), key);
}

static void test_drag_off_refusals(void **state)
{
    (void)state;
    jam_scene ok = dragoff_scene(1), sc;
    sc = ok;
    sc.damp_contact = 0.0;   /* the drag gone, nothing damps */
    refused_naming(&sc, "damp_contact");
    sc = ok;
    sc.stop_rule = JAM_STOP_FORCES;
    refused_naming(&sc, "stop_rule");
    sc = ok;
    sc.settle_hold = 2385;
    sc.damp_settle = 0.05;
    refused_naming(&sc, "settle_hold");
    /* each alone is fine without drag_off */
    sc.drag_off = 0;
    assert_ok(jam_scene_validate(&sc));
    sc = ok;
    sc.drag_off = 0;
    sc.damp_contact = 0.0;
    sc.stop_rule = JAM_STOP_FORCES;
    assert_ok(jam_scene_validate(&sc));
    /* the keys as a scene file writes them */
    jam_scene t;
    jam_scene_defaults(&t);
    assert_int_equal(t.stop_rule, JAM_STOP_FORCES);
    assert_int_equal(t.drag_off, 0);
    assert_true(t.tol_accel == 1e-10);
    assert_ok(jam_scene_set(&t, "stop_rule", "accel"));
    assert_int_equal(t.stop_rule, JAM_STOP_ACCEL);
    assert_ok(jam_scene_set(&t, "drag_off", "1"));
    assert_int_equal(t.drag_off, 1);
    assert_int_equal(jam_scene_set(&t, "drag_off", "2"), JAM_ERR_INPUT);
    assert_int_equal(jam_scene_set(&t, "stop_rule", "energy"), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "forces accel"));
}

/* ---- the defaults ---------------------------------------------------------- */

static char *content_of_scene(const char *name, const char *text)
{
    char path[400];
    snprintf(path, sizeof path, "%s/%s", fx_dir, name);
    fx_write_text(path, text);
    jam_scene sc;
    assert_ok(jam_scene_load(path, &sc, "0.31", "1e-3"));
    jam_sim s;
    assert_ok(jam_sim_init_random(&s, &sc, fx_seed_of(&sc)));
    char *content = fx_content_of(&s);
    jam_sim_free(&s);
    return content;
}

#define SMALL_SCENE "n = 64\nhold_steps = 500\ntol_force = 1e-4\nmu_list = 0.31\np_list = 1e-3\n"

static void test_defaults_same_packing(void **state)
{
    (void)state;
    char *plain = content_of_scene("plain.scene", SMALL_SCENE);
    char *spelled = content_of_scene("spelled.scene", SMALL_SCENE "stop_rule = forces\ndrag_off = 0\n");
    /* tol_accel is read by the accel rule only */
    char *inert = content_of_scene("inert.scene", SMALL_SCENE "tol_accel = 2.385e-3\n");
    assert_true(strlen(plain) > 1000);
    assert_string_equal(plain, spelled);
    assert_string_equal(plain, inert);
    free(plain);
    free(spelled);
    free(inert);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_free_grains),
        cmocka_unit_test(test_protocol_state),
        cmocka_unit_test(test_drifting_rattler),
        cmocka_unit_test(test_drag_off_run),
        cmocka_unit_test_setup_teardown(test_checkpoint_in_stage3_resumes, fx_setup_dir,
                                        fx_teardown_dir),
        cmocka_unit_test(test_drag_off_refusals),
        cmocka_unit_test_setup_teardown(test_defaults_same_packing, fx_setup_dir, fx_teardown_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
