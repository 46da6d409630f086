/* test_config_text.c — the reader of plain-text configurations
 * (src/sim/config_text.h): "x y radius" lines, '#' header lines one of
 * which gives "L = <box>", blank lines ignored, velocities from an optional
 * "vx vy" file (zero without one); refused with JAM_ERR_INPUT naming the
 * file (and line): a line that is not three numbers, a radius <= 0 or not
 * finite, no finite box > 0, fewer than 2 grains, a velocity file with too
 * few or too many lines; a missing file is JAM_ERR_IO naming it; a refusal
 * leaves the packing empty.  And the bench state tests/bench/states/
 * conf_N256.txt as its header describes it. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_config_text"
#define TEST_TMPDIR_OWN_SETUP
#include "test_tmpdir.h"

#include "config_text.h"

static char conf[512], vel[512];

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static int own_setup(void **state)
{
    (void)state;
    if (tmpdir_make())
        return -1;
    snprintf(conf, sizeof conf, "%s/conf.txt", dir);
    snprintf(vel, sizeof vel, "%s/conf.vel", dir);
    return 0;
}

static int own_teardown(void **state)
{
    (void)state;
    tmpdir_remove();
    return 0;
}

static const char GOOD[] = "# made by hand\n"
                           "# box: periodic, L = 4.5\n"
                           "0.5 1.25 0.5\n"
                           "\n"
                           "  3.0\t2.0 0.7\n"
                           "4.25 4.0 0.6\n";

static void test_read(void **state)
{
    (void)state;
    write_file(conf, GOOD);
    write_file(vel, "# vx vy\n1e-4 -2e-4\n0 0\n-3.5e-5 7e-5\n");
    jam_packing pk;
    assert_int_equal(jam_config_text_read(conf, vel, &pk), JAM_OK);
    assert_int_equal(pk.n, 3);
    assert_true(pk.box == 4.5);
    const double x[] = {0.5, 3.0, 4.25}, y[] = {1.25, 2.0, 4.0}, r[] = {0.5, 0.7, 0.6};
    const double vx[] = {1e-4, 0, -3.5e-5}, vy[] = {-2e-4, 0, 7e-5};
    for (int i = 0; i < 3; i++) {
        assert_true(pk.x[i] == x[i] && pk.y[i] == y[i] && pk.r[i] == r[i]);
        assert_true(pk.vx[i] == vx[i] && pk.vy[i] == vy[i]);
        assert_true(pk.omega[i] == 0);
    }
    assert_int_equal(pk.nc, 0);
    jam_packing_free(&pk);

    assert_int_equal(jam_config_text_read(conf, NULL, &pk), JAM_OK);
    for (int i = 0; i < 3; i++) assert_true(pk.vx[i] == 0 && pk.vy[i] == 0);
    jam_packing_free(&pk);
}

static void test_bench_state(void **state)
{
    (void)state;
    jam_packing pk;
    assert_int_equal(jam_config_text_read(JAM_BENCH_STATES "/conf_N256.txt",
                                          JAM_BENCH_STATES "/conf_N256.vel", &pk), JAM_OK);
    assert_int_equal(pk.n, 256);
    assert_true(pk.box == 15.477428371430177);   /* its header line */
    /* phi = 0.85 (the header's gen_packing.py phi=0.850000) */
    double area = 0;
    for (int i = 0; i < pk.n; i++) {
        area += M_PI * pk.r[i] * pk.r[i];
        assert_true(pk.x[i] >= 0 && pk.x[i] < pk.box && pk.y[i] >= 0 && pk.y[i] < pk.box);
    }
    assert_close(area / (pk.box * pk.box), 0.85, 1e-6);
    jam_packing_free(&pk);
}

/* A refusal: the status, the message naming `names`, an empty packing. */
static void refused(const char *conf_text, const char *vel_text, jam_status want,
                    const char *names)
{
    write_file(conf, conf_text);
    if (vel_text)
        write_file(vel, vel_text);
    jam_packing pk;
    jam_status st = jam_config_text_read(conf, vel_text ? vel : NULL, &pk);
    if (st != want)
        fail_msg("status %d, expected %d for\n%s", st, want, conf_text);
    if (!strstr(jam_last_error(), names))
        fail_msg("message '%s' does not name '%s'", jam_last_error(), names);
    assert_int_equal(pk.n, 0);
    assert_null(pk.x);
}

static void test_refusals(void **state)
{
    (void)state;
    char at[600];
    snprintf(at, sizeof at, "%s:3: expected 'x y radius'", conf);
    refused("# L = 4\n0 0 1\n1 2\n", NULL, JAM_ERR_INPUT, at);           /* two numbers */
    refused("# L = 4\n0 0 1\n1 2 3 4\n", NULL, JAM_ERR_INPUT, at);       /* four */
    refused("# L = 4\n0 0 1\n1 2 0\n", NULL, JAM_ERR_INPUT, at);         /* radius 0 */
    refused("# L = 4\n0 0 1\n1 2 -0.5\n", NULL, JAM_ERR_INPUT, at);      /* negative */
    refused("# L = 4\n0 0 1\n1 2 nan\n", NULL, JAM_ERR_INPUT, at);
    refused("# L = 4\n0 0 1\n1 inf 1\n", NULL, JAM_ERR_INPUT, at);
    refused("# L = 4\n0 0 1\nabc\n1 1 1\n", NULL, JAM_ERR_INPUT, at);    /* not a number (was skipped) */
    refused("# L = 4\n0 0 1\nx 1 2\n1 1 1\n", NULL, JAM_ERR_INPUT, at);
    snprintf(at, sizeof at, "%s: no '# ... L = <box>'", conf);
    refused("0 0 1\n1 1 1\n", NULL, JAM_ERR_INPUT, at);                  /* no header */
    refused("# L = 0\n0 0 1\n1 1 1\n", NULL, JAM_ERR_INPUT, at);
    refused("# L = -3\n0 0 1\n1 1 1\n", NULL, JAM_ERR_INPUT, at);
    refused("# L = inf\n0 0 1\n1 1 1\n", NULL, JAM_ERR_INPUT, at);
    snprintf(at, sizeof at, "%s: fewer than 2 grains", conf);
    refused("# L = 4\n0 0 1\n", NULL, JAM_ERR_INPUT, at);
    /* velocities: one short, one too many, a line of one number */
    snprintf(at, sizeof at, "%s: 2 velocities for 3 grains", vel);
    refused(GOOD, "0 0\n0 0\n", JAM_ERR_INPUT, at);
    snprintf(at, sizeof at, "%s:4: expected 'vx vy'", vel);
    refused(GOOD, "0 0\n0 0\n0 0\n0 0\n", JAM_ERR_INPUT, at);
    snprintf(at, sizeof at, "%s:2: expected 'vx vy'", vel);
    refused(GOOD, "0 0\n1\n0 0\n", JAM_ERR_INPUT, at);
    refused(GOOD, "0 0\nvx vy\n0 0\n0 0\n", JAM_ERR_INPUT, at);            /* not numbers */
    /* missing files */
    unlink(vel);
    jam_packing pk;
    write_file(conf, GOOD);
    assert_int_equal(jam_config_text_read(conf, vel, &pk), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), vel));
    assert_int_equal(pk.n, 0);
    unlink(conf);
    assert_int_equal(jam_config_text_read(conf, NULL, &pk), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), conf));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_read, own_setup, own_teardown),
        cmocka_unit_test(test_bench_state),
        cmocka_unit_test_setup_teardown(test_refusals, own_setup, own_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
