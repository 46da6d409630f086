/* test_sim_kernels.c — the specialised loops of src/sim/sim_kernels.h: every
 * vector width the machine has (JAM_SIMD=1|2|4|8 caps it) gives the forces,
 * torques, contact history and motion of the scalar width to the last bit,
 * for every built contact model, on the 256-grain bench state (a random
 * contact set: rows of pairs that straddle vector windows, gathers and
 * permutations, padding); the width chosen is the one asked for, capped by
 * the machine; and an analytic two-grain force (docs/MODEL.md, 'Contact
 * law') comes out of every width. */
#include "sim_fixtures.h"

#include "config_text.h"
#include "sim_kernels.h"

#define BENCH_CONF JAM_BENCH_STATES "/conf_N256.txt"
#define BENCH_VEL JAM_BENCH_STATES "/conf_N256.vel"

static const int WIDTHS[] = {1, 2, 4, 8};

/* The scene of one built model row: law, friction, dashpot, rolling. */
static jam_scene model_scene(int linear, int fric, int dash, int roll)
{
    jam_scene sc = fx_scene(fric ? 0.3 : 0.0);
    sc.normal_law = linear ? JAM_LAW_LINEAR : JAM_LAW_HERTZ;
    sc.k_n = 1.0;
    sc.damp_contact = dash ? 0.2 : 0.0;
    sc.mu_roll = roll ? 0.02 : 0.0;
    return sc;
}

/* The bench state run for a few hundred steps at width w (spins given, so
 * the frictional kernels have something to turn). */
static void run_at_width(jam_sim *s, const jam_scene *sc, int w, long steps)
{
    char cap[8];
    snprintf(cap, sizeof cap, "%d", w);
    assert_int_equal(setenv("JAM_SIMD", cap, 1), 0);
    jam_packing pk;
    if (access(BENCH_CONF, R_OK) != 0 || access(BENCH_VEL, R_OK) != 0)
        fail_msg("%s or its .vel not readable (run from the repository root)", BENCH_CONF);
    assert_ok(jam_config_text_read(BENCH_CONF, BENCH_VEL, &pk));
    for (int i = 0; i < pk.n; i++)
        pk.omega[i] = 0.01 * sin(3.0 + i);
    assert_ok(jam_sim_init_from(s, sc, &pk));
    jam_packing_free(&pk);
    assert_ok(jam_sim_advance(s, steps));
    unsetenv("JAM_SIMD");
}

/* Every width, every model: the same bits as W = 1. */
static void test_every_width_is_the_scalar_width(void **state)
{
    (void)state;
    int models = 0, widest = 1;
    for (int linear = 0; linear < 2; linear++)
        for (int fric = 0; fric < 2; fric++)
            for (int dash = 0; dash < 2; dash++)
                for (int roll = 0; roll <= fric; roll++) {
                    const jam_scene sc = model_scene(linear, fric, dash, roll);
                    jam_sim ref;
                    run_at_width(&ref, &sc, 1, 300);
                    assert_int_equal(ref.simd, 1);
                    assert_true(ref.ncontacts > ref.n);
                    models++;
                    for (size_t k = 1; k < sizeof WIDTHS / sizeof *WIDTHS; k++) {
                        jam_sim s;
                        run_at_width(&s, &sc, WIDTHS[k], 300);
                        assert_true(s.simd <= WIDTHS[k]);
                        widest = s.simd > widest ? s.simd : widest;
                        assert_string_equal(s.force_kernel, ref.force_kernel);
                        if (!fx_same_state(&s, &ref))
                            fail_msg("%s: width %d differs from width 1", s.force_kernel, s.simd);
                        assert_memory_equal(s.tq, ref.tq, (size_t)s.n * sizeof *s.tq);
                        assert_true(s.kmax == ref.kmax && s.ncontacts == ref.ncontacts);
                        assert_int_equal(s.nl.npairs, ref.nl.npairs);
                        assert_memory_equal(s.nl.touch, ref.nl.touch, (size_t)s.nl.npairs);
                        for (int h = 0; h < s.nl.nhist; h++)
                            assert_memory_equal(s.nl.hist[h], ref.nl.hist[h],
                                                (size_t)s.nl.npairs * sizeof(double));
                        jam_sim_free(&s);
                    }
                    jam_sim_free(&ref);
                }
    assert_int_equal(models, 12);   /* every row of JAM_CONTACT_MODELS */
    print_message("widest vector width here: %d\n", widest);
}

/* Two grains, overlap delta along a diagonal: F_n = (2/3) sqrt(R*) delta^1.5
 * (Hertz) or k_n delta (linear), repulsive along n, from every width. */
static void test_two_grain_force_every_width(void **state)
{
    (void)state;
    const double R0 = 0.47, R1 = 0.61, delta = 0.013, th = 0.6;
    const double d = R0 + R1 - delta, nx = cos(th), ny = sin(th);
    for (int linear = 0; linear < 2; linear++)
        for (size_t k = 0; k < sizeof WIDTHS / sizeof *WIDTHS; k++) {
            jam_packing pk = fx_packing(2, 10.0);
            fx_put(&pk, 0, 4.0, 4.0, R0);
            fx_put(&pk, 1, 4.0 + d * nx, 4.0 + d * ny, R1);
            jam_scene sc = model_scene(linear, 0, 0, 0);
            sc.k_n = 3.5;
            char cap[8];
            snprintf(cap, sizeof cap, "%d", WIDTHS[k]);
            assert_int_equal(setenv("JAM_SIMD", cap, 1), 0);
            jam_sim s;
            assert_ok(jam_sim_init_from(&s, &sc, &pk));
            unsetenv("JAM_SIMD");
            const double fn = linear ? 3.5 * delta : fx_hertz_force(R0, R1, delta);
            assert_rel(s.fx[0], -fn * nx, 1e-12);
            assert_rel(s.fy[0], -fn * ny, 1e-12);
            assert_true(s.fx[1] == -s.fx[0] && s.fy[1] == -s.fy[0]);
            assert_int_equal(s.ncontacts, 1);
            jam_sim_free(&s);
            jam_packing_free(&pk);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_width_is_the_scalar_width),
        cmocka_unit_test(test_two_grain_force_every_width),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
