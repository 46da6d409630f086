/* test_sim_contact.c — the contact model as slots (sim_contact.h):
 *  - the registry: every built model's name is its pieces' names joined by
 *    '+', and parses back to the same pieces; unknown pieces, missing slots
 *    and unbuilt combinations are refused with a message naming them;
 *  - a scene picks normal from normal_law, tangential from mu, damping from
 *    damp_contact, and the kernel written into packings says so;
 *  - a frictionless scene runs a kernel with no tangential code and no spin
 *    pass: the spin and torque arrays are never read or written, no history
 *    is kept, and the translation is bit-identical whatever they hold. */
#include "sim_fixtures.h"

#include "config_text.h"

#define BENCH_CONF JAM_BENCH_STATES "/conf_N256.txt"
#define BENCH_VEL JAM_BENCH_STATES "/conf_N256.vel"

static void test_names_round_trip(void **state)
{
    (void)state;
    /* spelled here, not taken from the registry */
    static const char *const want[2][2][2] = {
        {{"hertz+none+none", "hertz+none+dashpot"},
         {"hertz+mindlin-coulomb+none", "hertz+mindlin-coulomb+dashpot"}},
        {{"linear+none+none", "linear+none+dashpot"},
         {"linear+mindlin-coulomb+none", "linear+mindlin-coulomb+dashpot"}}};
    int rows_seen = 0;
    for (int n = 0; n < 2; n++)
        for (int t = 0; t < 2; t++)
            for (int d = 0; d < 2; d++) {
                jam_sim_contact m, back;
                char name[JAM_CONTACT_NAME_MAX];
                const int piece[JAM_NSLOTS] = {
                    n ? JAM_NORMAL_LINEAR : JAM_NORMAL_HERTZ,
                    t ? JAM_TANGENTIAL_MINDLIN_COULOMB : JAM_TANGENTIAL_NONE,
                    d ? JAM_DAMPING_DASHPOT : JAM_DAMPING_NONE, JAM_ROLLING_NONE};
                assert_ok(jam_sim_contact_make(piece, &m));
                assert_string_equal(jam_sim_contact_name(&m, name, sizeof name), want[n][t][d]);
                assert_ok(jam_sim_contact_parse(want[n][t][d], &back));
                assert_memory_equal(back.piece, m.piece, sizeof m.piece);
                assert_int_equal(back.row, m.row);
                rows_seen |= 1 << m.row;
            }
    assert_int_equal(rows_seen, 0xff);   /* eight models, eight distinct kernels */
    /* with rolling resistance: on a tangential piece only, named in full */
    for (int n = 0; n < 2; n++)
        for (int d = 0; d < 2; d++) {
            jam_sim_contact m, back;
            char name[JAM_CONTACT_NAME_MAX], want_name[JAM_CONTACT_NAME_MAX];
            const int piece[JAM_NSLOTS] = {n ? JAM_NORMAL_LINEAR : JAM_NORMAL_HERTZ,
                                           JAM_TANGENTIAL_MINDLIN_COULOMB,
                                           d ? JAM_DAMPING_DASHPOT : JAM_DAMPING_NONE,
                                           JAM_ROLLING_ELASTIC_PLASTIC};
            assert_ok(jam_sim_contact_make(piece, &m));
            snprintf(want_name, sizeof want_name, "%s+elastic-plastic", want[n][1][d]);
            assert_string_equal(jam_sim_contact_name(&m, name, sizeof name), want_name);
            assert_ok(jam_sim_contact_parse(want_name, &back));
            assert_memory_equal(back.piece, m.piece, sizeof m.piece);
            rows_seen |= 1 << m.row;
            const int none[JAM_NSLOTS] = {piece[0], JAM_TANGENTIAL_NONE, piece[2],
                                          JAM_ROLLING_ELASTIC_PLASTIC};
            assert_int_equal(jam_sim_contact_make(none, &m), JAM_ERR_INPUT);
            assert_non_null(strstr(jam_last_error(), "is not one that is built"));
        }
    assert_int_equal(rows_seen, 0xfff);
    assert_string_equal(jam_sim_contact_slot_name(JAM_SLOT_DAMPING), "damping");
    assert_null(jam_sim_contact_piece_name(JAM_SLOT_NORMAL, 7));
}

static void test_bad_models_refused(void **state)
{
    (void)state;
    jam_sim_contact m;
    const char *bad[] = {"hertz+none", "hertz+none+none+spring", "hertz+none+none+",
                         "hertz+none+none+none+none", "hooke+none+none",
                         "hertz+viscoelastic+none", "hertz+none+dashpot ", ""};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        assert_int_equal(jam_sim_contact_parse(bad[k], &m), JAM_ERR_INPUT);
        assert_non_null(strstr(jam_last_error(), "contact model"));
    }
    assert_int_equal(jam_sim_contact_parse("hertz+viscoelastic+none", &m), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "tangential"));
    const int bad_piece[JAM_NSLOTS] = {JAM_NORMAL_HERTZ, JAM_DAMPING_DASHPOT, JAM_DAMPING_NONE,
                                       JAM_ROLLING_NONE};
    assert_int_equal(jam_sim_contact_make(bad_piece, &m), JAM_ERR_INPUT);
    char want_msg[64];
    snprintf(want_msg, sizeof want_msg, "tangential piece number %d", JAM_DAMPING_DASHPOT);
    assert_non_null(strstr(jam_last_error(), want_msg));
    assert_int_equal(m.row, -1);
}

static void test_scene_picks_pieces(void **state)
{
    (void)state;
    jam_packing pk = fx_packing(2, 10.0);
    fx_put(&pk, 0, 3.0, 3.0, 0.5);
    fx_put(&pk, 1, 3.99, 3.0, 0.5);
    for (int law = 0; law < 2; law++)
        for (int fric = 0; fric < 2; fric++)
            for (int dash = 0; dash < 2; dash++) {
                jam_scene sc = fx_scene(fric ? 1e-6 : 0.0);   /* any mu > 0 is friction */
                sc.normal_law = law ? JAM_LAW_LINEAR : JAM_LAW_HERTZ;
                sc.damp_contact = dash ? 1e-6 : 0.0;
                jam_sim s;
                assert_ok(jam_sim_init_from(&s, &sc, &pk));
                assert_int_equal(s.contact.piece[JAM_SLOT_NORMAL],
                                 law ? JAM_NORMAL_LINEAR : JAM_NORMAL_HERTZ);
                assert_int_equal(s.contact.piece[JAM_SLOT_TANGENTIAL],
                                 fric ? JAM_TANGENTIAL_MINDLIN_COULOMB : JAM_TANGENTIAL_NONE);
                assert_int_equal(s.contact.piece[JAM_SLOT_DAMPING],
                                 dash ? JAM_DAMPING_DASHPOT : JAM_DAMPING_NONE);
                assert_int_equal(s.spin, fric);
                jam_sim_contact m;
                assert_ok(jam_sim_contact_parse(s.force_kernel, &m));
                assert_memory_equal(m.piece, s.contact.piece, sizeof m.piece);
                jam_sim_free(&s);
            }
    jam_packing_free(&pk);
}

/* The relaxed 256-grain packing, moving, with the given spins. */
static jam_sim frictionless_run(double spin, double torque, long steps)
{
    jam_packing pk;
    if (access(BENCH_CONF, R_OK) != 0 || access(BENCH_VEL, R_OK) != 0)
        fail_msg("%s or its .vel not readable (run from the repository root)", BENCH_CONF);
    assert_ok(jam_config_text_read(BENCH_CONF, BENCH_VEL, &pk));
    jam_scene sc = fx_scene(0.0);
    sc.damp_contact = 0.2;
    sc.damp_initial = 0.1;   /* global drag too: it would act on spins */
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    jam_packing_free(&pk);
    for (int i = 0; i < s.n; i++) {   /* values the spin pass would change */
        s.w[i] = spin * sin(1.0 + i);
        s.tq[i] = torque * cos(1.0 + i);
    }
    assert_ok(jam_sim_advance(&s, steps));
    return s;
}

static void test_frictionless_kernel_has_no_tangential_code_or_spin_pass(void **state)
{
    (void)state;
    jam_sim a = frictionless_run(0.0, 0.0, 2000), b = frictionless_run(0.3, 0.7, 2000);
    assert_string_equal(b.force_kernel, "hertz+none+dashpot");
    assert_int_equal(b.contact.piece[JAM_SLOT_TANGENTIAL], JAM_TANGENTIAL_NONE);
    assert_int_equal(b.spin, 0);
    /* no tangential history, no torque slots */
    assert_int_equal(b.nl.nhist, 0);
    assert_null(b.nl.hist[0]);
    assert_null(jam_sim_history(&b, JAM_SLOT_TANGENTIAL, JAM_MINDLIN_COULOMB_FT));
    assert_null(b.nl.slot_tq);
    assert_true(b.nl.npairs > b.n);
    /* spins and torques as they were set: never written */
    for (int i = 0; i < b.n; i++) {
        assert_true(b.w[i] == 0.3 * sin(1.0 + i));
        assert_true(b.tq[i] == 0.7 * cos(1.0 + i));
    }
    /* ... and never read: the motion is the same to the bit */
    assert_true(a.step == b.step && a.time == b.time);
    assert_memory_equal(a.x, b.x, (size_t)a.n * sizeof *a.x);
    assert_memory_equal(a.vy, b.vy, (size_t)a.n * sizeof *a.vy);
    assert_memory_equal(a.fx, b.fx, (size_t)a.n * sizeof *a.fx);
    jam_sim_free(&a);
    jam_sim_free(&b);
}

/* The converse, so that the test above can tell: with friction the spin
 * pass runs and the torques are recomputed. */
static void test_frictional_kernel_spins(void **state)
{
    (void)state;
    jam_packing pk;
    assert_ok(jam_config_text_read(BENCH_CONF, BENCH_VEL, &pk));
    jam_scene sc = fx_scene(0.1);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    jam_packing_free(&pk);
    assert_string_equal(s.force_kernel, "hertz+mindlin-coulomb+none");
    assert_int_equal(s.spin, 1);
    assert_int_equal(s.nl.nhist, 2);   /* F_t and a_prev: what mindlin-coulomb declares */
    assert_non_null(jam_sim_history(&s, JAM_SLOT_TANGENTIAL, JAM_MINDLIN_COULOMB_FT));
    assert_non_null(jam_sim_history(&s, JAM_SLOT_TANGENTIAL, JAM_MINDLIN_COULOMB_APREV));
    assert_null(jam_sim_history(&s, JAM_SLOT_TANGENTIAL, 2));
    double w0 = s.w[3] = 0.3;
    assert_ok(jam_sim_advance(&s, 10));
    assert_true(s.w[3] != w0);
    jam_sim_free(&s);
}

/* Every piece's registration: the keys it declares are numeric scene keys
 * (their values reach param[] in the order declared), and its history is
 * what the model's layout reserves for it, slot after slot. */
static void test_pieces_declare_keys_and_history(void **state)
{
    (void)state;
    jam_scene sc = fx_scene(0.37);
    sc.normal_law = JAM_LAW_LINEAR;
    sc.k_n = 2.5;
    sc.kt_ratio = 0.75;
    sc.damp_contact = 0.125;
    sc.mu_roll = 0.0625;
    sc.kr_ratio = 0.5;
    jam_sim_contact m;
    assert_ok(jam_sim_contact_for_scene(&sc, &m));
    assert_int_equal(m.piece[JAM_SLOT_ROLLING], JAM_ROLLING_ELASTIC_PLASTIC);
    int at = 0;
    for (int slot = 0; slot < JAM_NSLOTS; slot++) {
        const char *keys = jam_sim_contact_piece_keys(slot, m.piece[slot]);
        assert_non_null(keys);
        char buf[256], *save = NULL;
        snprintf(buf, sizeof buf, "%s", keys);
        int k = 0;
        for (char *key = strtok_r(buf, " ", &save); key; key = strtok_r(NULL, " ", &save), k++) {
            double v;
            assert_ok(jam_scene_number(&sc, key, &v));
            assert_true(m.param[slot][k] == v);
        }
        assert_int_equal(m.history_at[slot], at);
        at += jam_sim_contact_piece_history(slot, m.piece[slot]);
    }
    assert_int_equal(m.history, at);
    assert_int_equal(m.history, 3);   /* F_t, a_prev; theta_r */
    /* spelled here: what each piece reads */
    assert_true(m.param[JAM_SLOT_NORMAL][JAM_NORMAL_LINEAR_KN] == 2.5);
    assert_true(m.param[JAM_SLOT_TANGENTIAL][JAM_MINDLIN_COULOMB_MU] == 0.37);
    assert_true(m.param[JAM_SLOT_TANGENTIAL][JAM_MINDLIN_COULOMB_KT_RATIO] == 0.75);
    assert_true(m.param[JAM_SLOT_DAMPING][JAM_DAMPING_DASHPOT_ZETA] == 0.125);
    assert_true(m.param[JAM_SLOT_ROLLING][JAM_ROLLING_ELASTIC_PLASTIC_MU] == 0.0625);
    assert_true(m.param[JAM_SLOT_ROLLING][JAM_ROLLING_ELASTIC_PLASTIC_KR_RATIO] == 0.5);
    assert_int_equal(jam_sim_contact_piece_history(JAM_SLOT_ROLLING, JAM_ROLLING_NONE), 0);
    assert_int_equal(jam_sim_contact_piece_history(JAM_SLOT_NORMAL, JAM_ROLLING_NONE), -1);
    /* rolling resistance needs friction: at mu = 0, or mu_roll = 0, no piece */
    sc.mu = 0.0;
    assert_ok(jam_sim_contact_for_scene(&sc, &m));
    assert_int_equal(m.piece[JAM_SLOT_ROLLING], JAM_ROLLING_NONE);
    assert_int_equal(m.history, 0);
    sc.mu = 0.37;
    sc.mu_roll = 0.0;
    assert_ok(jam_sim_contact_for_scene(&sc, &m));
    assert_int_equal(m.piece[JAM_SLOT_ROLLING], JAM_ROLLING_NONE);
    assert_int_equal(m.history, 2);
    double v;
    assert_int_equal(jam_scene_number(&sc, "mu_list", &v), JAM_ERR_INPUT);
    assert_int_equal(jam_scene_number(&sc, "no_such_key", &v), JAM_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_round_trip),
        cmocka_unit_test(test_bad_models_refused),
        cmocka_unit_test(test_pieces_declare_keys_and_history),
        cmocka_unit_test(test_scene_picks_pieces),
        cmocka_unit_test(test_frictionless_kernel_has_no_tangential_code_or_spin_pass),
        cmocka_unit_test(test_frictional_kernel_spins),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
