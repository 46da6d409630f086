/* test_sim_run.c — one run of the simulator as jam_simulate makes it
 * (src/sim/sim_run.h), called as a function: a fresh run converges, writes
 * its packing, logs start and finish and leaves no checkpoint behind; a run
 * asked to stop returns JAM_INTERRUPTED with its checkpoint and no packing,
 * and the rerun resumes from it to the packing of an uninterrupted run (the
 * same content text, bit for bit); a checkpoint of other physics is ignored
 * with a warning and the run starts afresh; a configuration that does not
 * exist fails with nothing written. */
#include "sim_fixtures.h"

#include <sys/stat.h>

#include <gsl/gsl_version.h>

#include "environment.h"
#include "event_log.h"
#include "packing_content.h"
#include "sim_run.h"

static jam_scene small_scene(double mu, double p)
{
    jam_scene sc = fx_small_protocol_scene(mu, p);
    sc.checkpoint_every = 1000;
    return sc;
}

static char *path_in(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", fx_dir, name);
    return buf[k];
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

/* The packing's content text (packing_content.h), malloc'd. */
static char *content(const char *packing)
{
    jam_packing pk;
    assert_int_equal(jam_packing_read(packing, &pk), JAM_OK);
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_int_equal(jam_packing_content_write(f, &pk), JAM_OK);
    fclose(f);
    jam_packing_free(&pk);
    return text;
}

static int count_lines_with(const char *path, const char *needle)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[8192];
    int n = 0;
    while (fgets(line, sizeof line, f))
        n += strstr(line, needle) != NULL;
    fclose(f);
    return n;
}

static jam_sim_run_opts opts(const char *out, const char *ck, const char *log, FILE *report,
                             volatile sig_atomic_t *stop)
{
    return (jam_sim_run_opts){.tool = "test_sim_run", .out = out, .checkpoint = ck,
                              .event_log = log, .realization = 1, .report = report,
                              .quiet = 1, .stop = stop, .wall0 = jam_wall_seconds(),
                              .cpu0 = jam_cpu_seconds()};
}

static void test_fresh_run(void **state)
{
    (void)state;
    jam_scene sc = small_scene(0.1, 1e-3);
    char *out = path_in("a.h5"), *ck = path_in("a.ckpt"), *log = path_in("a.jsonl");
    jam_sim_run_opts o = opts(out, ck, log, stderr, NULL);
    jam_status outcome = JAM_ERR_IO;
    assert_int_equal(jam_sim_run(&o, &sc, &outcome), JAM_OK);
    assert_int_equal(outcome, JAM_OK);
    assert_true(exists(out));
    assert_false(exists(ck));   /* removed once the packing is written */
    assert_int_equal(count_lines_with(log, "\"event\":\"start\""), 1);
    assert_int_equal(count_lines_with(log, "\"event\":\"finish\""), 1);
    assert_true(count_lines_with(log, "\"event\":\"checkpoint\"") > 0);
    /* the first record names the compiler, the libraries and the CPU */
    char needle[300];
    snprintf(needle, sizeof needle, "\"compiler\":\"%s\"", jam_env_compiler());
    assert_int_equal(count_lines_with(log, needle), 1);
    assert_int_equal(count_lines_with(log, "\"hdf5\":\"1."), 1);
    assert_int_equal(count_lines_with(log, "\"gsl\":\"" GSL_VERSION "\""), 1);
    assert_int_equal(count_lines_with(log, "\"glibc\":\""), 1);
    assert_int_equal(count_lines_with(log, "\"cpu\":\""), 1);
    jam_packing pk;
    assert_int_equal(jam_packing_read(out, &pk), JAM_OK);
    assert_int_equal(pk.converged, 1);
    assert_int_equal(pk.n, 64);
    assert_close(pk.pressure / 1e-3, 1.0, 1e-4);   /* the rule's tol_pressure */
    jam_packing_free(&pk);
}

static void test_stop_and_resume(void **state)
{
    (void)state;
    jam_scene sc = small_scene(0.1, 1e-3);
    char *ref = path_in("ref.h5");
    jam_sim_run_opts o = opts(ref, NULL, NULL, stderr, NULL);
    jam_status outcome;
    assert_int_equal(jam_sim_run(&o, &sc, &outcome), JAM_OK);

    char *out = path_in("b.h5"), *ck = path_in("b.ckpt");
    volatile sig_atomic_t stop = SIGINT;   /* asked to stop from the start */
    o = opts(out, ck, NULL, stderr, &stop);
    assert_int_equal(jam_sim_run(&o, &sc, &outcome), JAM_INTERRUPTED);
    assert_non_null(strstr(jam_last_error(), "interrupted by signal"));
    assert_true(exists(ck));
    assert_false(exists(out));

    stop = 0;
    assert_int_equal(jam_sim_run(&o, &sc, &outcome), JAM_OK);
    assert_int_equal(outcome, JAM_OK);
    assert_false(exists(ck));
    char *a = content(ref), *b = content(out);
    assert_string_equal(a, b);
    free(a);
    free(b);
}

static void test_checkpoint_of_other_physics(void **state)
{
    (void)state;
    jam_scene sc = small_scene(0.1, 1e-3);
    char *out = path_in("c.h5"), *ck = path_in("c.ckpt");
    volatile sig_atomic_t stop = SIGTERM;
    jam_sim_run_opts o = opts(out, ck, NULL, stderr, &stop);
    jam_status outcome;
    assert_int_equal(jam_sim_run(&o, &sc, &outcome), JAM_INTERRUPTED);
    assert_true(exists(ck));

    /* the same files, another pressure: the checkpoint is not this run's */
    jam_scene other = small_scene(0.1, 1e-4);
    char *report_text = NULL;
    size_t len = 0;
    FILE *report = open_memstream(&report_text, &len);
    stop = 0;
    o = opts(out, ck, NULL, report, &stop);
    assert_int_equal(jam_sim_run(&o, &other, &outcome), JAM_OK);
    fclose(report);
    assert_non_null(strstr(report_text, "warning: ignoring checkpoint"));
    free(report_text);

    char *fresh = path_in("c_fresh.h5");
    o = opts(fresh, NULL, NULL, stderr, NULL);
    assert_int_equal(jam_sim_run(&o, &other, &outcome), JAM_OK);
    char *a = content(out), *b = content(fresh);
    assert_string_equal(a, b);   /* started afresh: the packing of a fresh run */
    free(a);
    free(b);
}

static void test_missing_configuration(void **state)
{
    (void)state;
    jam_scene sc = small_scene(0.1, 0);
    char *out = path_in("d.h5");
    int before = fx_count_entries();
    jam_sim_run_opts o = opts(out, NULL, NULL, stderr, NULL);
    o.from = path_in("no_such_conf.txt");
    o.evaluate = 1;
    jam_status outcome;
    jam_status st = jam_sim_run(&o, &sc, &outcome);
    assert_int_not_equal(st, JAM_OK);
    assert_non_null(strstr(jam_last_error(), "no_such_conf.txt"));
    assert_false(exists(out));
    assert_int_equal(fx_count_entries(), before);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fresh_run),
        cmocka_unit_test(test_stop_and_resume),
        cmocka_unit_test(test_checkpoint_of_other_physics),
        cmocka_unit_test(test_missing_configuration),
    };
    return cmocka_run_group_tests(tests, fx_setup_dir, fx_teardown_dir);
}
