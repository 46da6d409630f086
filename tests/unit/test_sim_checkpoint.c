/* test_sim_checkpoint.c — the checkpoint of src/sim/sim_checkpoint.h
 * (docs/FORMATS.md, 'jam-checkpoint'): a write/read round trip restores
 * every field it lists bit for bit — the grains, the scalars, the counters
 * of the stopping rule, and every touching pair's flag and history doubles
 * (here three per contact: mindlin-coulomb's two and the rolling angle);
 * a damaged file, a file of another format version, another stamp and a
 * file whose history layout is not the model's are refused with a message
 * naming the file and the reason. */
#include "sim_fixtures.h"

#include <hdf5.h>

#include "h5util.h"
#include "sim_checkpoint.h"

#define STAMP "test stamp"

/* Frictional grains with rolling resistance, from a random start: a state
 * with contacts and all three history doubles in use. */
static jam_scene ck_scene(double mu_roll)
{
    jam_scene sc = fx_small_protocol_scene(0.5, 1e-3);
    sc.mu_roll = mu_roll;
    return sc;
}

static void ck_path(char *buf, size_t size)
{
    snprintf(buf, size, "%s/state.ck", fx_dir);
}

/* Pair (i, j) of b's list (the lists may differ beyond contact). */
static int find_pair(const jam_neighbor_list *nl, int i, int j)
{
    for (int q = 0; q < nl->npairs; q++)
        if (nl->pi[q] == i && nl->pj[q] == j)
            return q;
    return -1;
}

#define SAME(field) assert_memory_equal(&a.field, &b.field, sizeof a.field)

static void test_round_trip_every_field(void **state)
{
    (void)state;
    char ck[300];
    ck_path(ck, sizeof ck);
    const jam_scene sc = ck_scene(0.05);
    jam_sim a, b;
    assert_ok(jam_sim_init_random(&a, &sc, 11));
    assert_ok(jam_sim_advance(&a, 2500));
    assert_int_equal(a.nl.nhist, 3);
    assert_ok(jam_sim_checkpoint_write(&a, ck, STAMP));
    assert_ok(jam_sim_init_random(&b, &sc, 11));
    assert_ok(jam_sim_checkpoint_read(&b, &sc, ck, STAMP));
    const size_t sz = (size_t)a.n * sizeof(double);
    double *va[] = {a.x, a.y, a.vx, a.vy, a.w, a.fx, a.fy, a.tq, a.r0};
    double *vb[] = {b.x, b.y, b.vx, b.vy, b.w, b.fx, b.fy, b.tq, b.r0};
    for (int k = 0; k < 9; k++)
        assert_memory_equal(va[k], vb[k], sz);
    SAME(L); SAME(rs); SAME(rs_dot); SAME(dt); SAME(time); SAME(p_hat); SAME(kmax);
    SAME(p_slope); SAME(step); SAME(stage); SAME(hold); SAME(p_hold); SAME(changes);
    SAME(controller);
    /* every touching pair, with every history double; nothing else touching */
    int touching = 0, nonzero[3] = {0, 0, 0};
    for (int p = 0; p < a.nl.npairs; p++) {
        const int q = find_pair(&b.nl, a.nl.pi[p], a.nl.pj[p]);
        if (!a.nl.touch[p]) {
            assert_true(q < 0 || !b.nl.touch[q]);
            continue;
        }
        assert_true(q >= 0 && b.nl.touch[q]);
        touching++;
        for (int k = 0; k < 3; k++) {
            assert_memory_equal(&a.nl.hist[k][p], &b.nl.hist[k][q], sizeof(double));
            nonzero[k] += a.nl.hist[k][p] != 0.0;
        }
    }
    assert_true(touching > a.n / 2);
    assert_true(nonzero[0] > 0 && nonzero[1] > 0 && nonzero[2] > 0);   /* all in use */
    jam_sim_free(&a);
    jam_sim_free(&b);
}

/* A frictionless model keeps no history doubles: it round-trips too. */
static void test_round_trip_without_history(void **state)
{
    (void)state;
    char ck[300];
    ck_path(ck, sizeof ck);
    jam_scene sc = ck_scene(0.0);
    sc.mu = 0.0;
    jam_sim a, b;
    assert_ok(jam_sim_init_random(&a, &sc, 5));
    assert_ok(jam_sim_advance(&a, 1500));
    assert_int_equal(a.nl.nhist, 0);
    assert_ok(jam_sim_checkpoint_write(&a, ck, STAMP));
    assert_ok(jam_sim_init_random(&b, &sc, 5));
    assert_ok(jam_sim_checkpoint_read(&b, &sc, ck, STAMP));
    assert_true(fx_same_state(&a, &b));
    assert_ok(jam_sim_advance(&a, 500));
    assert_ok(jam_sim_advance(&b, 500));
    assert_true(fx_same_state(&a, &b));
    jam_sim_free(&a);
    jam_sim_free(&b);
}

/* Reading ck into a fresh run of sc must fail with a message holding want. */
static void refused(const char *ck, const jam_scene *sc, const char *stamp, const char *want)
{
    jam_sim b;
    assert_ok(jam_sim_init_random(&b, sc, 11));
    assert_int_equal(jam_sim_checkpoint_read(&b, sc, ck, stamp), JAM_ERR_INPUT);
    if (!strstr(jam_last_error(), want) || !strstr(jam_last_error(), ck))
        fail_msg("message '%s' does not name the file and '%s'", jam_last_error(), want);
    jam_sim_free(&b);
}

static void written(const char *ck, const jam_scene *sc)
{
    jam_sim a;
    assert_ok(jam_sim_init_random(&a, sc, 11));
    assert_ok(jam_sim_advance(&a, 500));
    assert_ok(jam_sim_checkpoint_write(&a, ck, STAMP));
    jam_sim_free(&a);
}

static void test_refusals(void **state)
{
    (void)state;
    char ck[300];
    ck_path(ck, sizeof ck);
    const jam_scene sc = ck_scene(0.05);
    written(ck, &sc);
    refused(ck, &sc, "another stamp", "other parameters");
    /* the layout of another contact model: 2 history doubles, not 3 */
    const jam_scene plain = ck_scene(0.0);
    refused(ck, &plain, STAMP, "history doubles");

    /* an older format version (5 kept F_t and a_prev as touch_ft) */
    hid_t f = H5Fopen(ck, H5F_ACC_RDWR, H5P_DEFAULT);
    assert_true(f >= 0);
    assert_true(H5Adelete(f, "format_version") >= 0);
    assert_ok(jam_h5_attr_int(f, "format_version", 5));
    H5Fclose(f);
    refused(ck, &sc, STAMP, "version 5");

    /* truncated: half of it */
    written(ck, &sc);
    FILE *fp = fopen(ck, "r+");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    long len = ftell(fp);
    fclose(fp);
    assert_int_equal(truncate(ck, len / 2), 0);
    refused(ck, &sc, STAMP, "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_round_trip_every_field, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_round_trip_without_history, fx_setup_dir,
                                        fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_refusals, fx_setup_dir, fx_teardown_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
