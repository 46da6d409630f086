/* test_event_summary.c — a scene's event log summed up
 * (src/studies/event_summary.h): per tool only its own end events count (the
 * wrapper's line for the simulator does not), SLURM job steps, each
 * packing's state from its last event (done, not converged, failed with
 * its message, queued, running), the scheduler's answer overriding the
 * log, a done packing whose file is gone, and the two reports. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>
#include <sys/stat.h>

#define TEST_TMPDIR_NAME "test_event_summary"
#include "test_tmpdir.h"

#include "event_summary.h"

/* Packing a: run_step.sh's start, the simulator's own start and finish,
 * the wrapper's finish.  b: the simulator's failure with its message.
 * c: the simulator's finish, not converged.  d: the wrapper's failure with
 * exit 6 (not converged: done).  e: submitted to SLURM, started, ended 0,
 * its step with queue and run time.  f: submitted only.  jam_extract: two
 * runs, one failed. */
static const char LOG[] =
    "{\"event\":\"start\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/a.h5\"}\n"
    "{\"event\":\"start\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/a.h5\","
        "\"kernel\":\"k\"}\n"
    "{\"event\":\"checkpoint\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/a.h5\"}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/a.h5\","
        "\"status\":\"ok\",\"wall_s\":10,\"cpu_s\":9}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/a.h5\","
        "\"exit\":0,\"wall_s\":10.5,\"cpu_s\":0}\n"
    "{\"event\":\"failure\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/b.h5\","
        "\"status\":\"bad-input\",\"message\":\"blew up\",\"wall_s\":1,\"cpu_s\":1}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/c.h5\","
        "\"status\":\"not-converged\",\"wall_s\":20,\"cpu_s\":19}\n"
    "{\"event\":\"failure\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/d.h5\","
        "\"exit\":6}\n"
    "{\"event\":\"submit\",\"tool\":\"slurm\",\"target\":\"/x/points/e.h5\",\"job\":\"41\","
        "\"job_log\":\"e.log\"}\n"
    "{\"event\":\"job_start\",\"tool\":\"slurm\",\"target\":\"/x/points/e.h5\",\"job\":\"41\"}\n"
    "{\"event\":\"job_end\",\"tool\":\"slurm\",\"target\":\"/x/points/e.h5\",\"job\":\"41\","
        "\"exit\":0}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"target\":\"/x/points/e.h5\","
        "\"exit\":0,\"job\":\"41\",\"queue_s\":7,\"run_s\":30}\n"
    "{\"event\":\"submit\",\"tool\":\"slurm\",\"target\":\"/x/points/f.h5\",\"job\":\"42\"}\n"
    "{\"event\":\"finish\",\"tool\":\"jam_extract\",\"target\":\"/x/s1\",\"exit\":0,"
        "\"wall_s\":1.5,\"cpu_s\":1.25}\n"
    "{\"event\":\"failure\",\"tool\":\"jam_extract\",\"target\":\"/x/s2\",\"exit\":3,"
        "\"wall_s\":0.5,\"cpu_s\":0.25}\n"
    "not json at all\n";

static void read_log(jam_event_summary *s)
{
    FILE *f = fmemopen((void *)LOG, strlen(LOG), "r");
    assert_non_null(f);
    assert_int_equal(jam_event_summary_read(f, s), JAM_OK);
    fclose(f);
}

static const jam_event_summary_packing *packing(const jam_event_summary *s, const char *name)
{
    char target[64];
    snprintf(target, sizeof target, "/x/points/%s.h5", name);
    for (size_t k = 0; k < s->npk; k++)
        if (strcmp(s->pk[k].target, target) == 0) return &s->pk[k];
    fail_msg("no packing %s", target);
    return NULL;
}

static void test_read(void **state)
{
    (void)state;
    jam_event_summary s;
    read_log(&s);
    assert_int_equal(s.lines, 16);
    assert_int_equal(s.ntools, 2);
    assert_string_equal(s.tools[0].tool, "jam_simulate");
    assert_int_equal(s.tools[0].runs, 3);     /* a, b, c: the simulator's own lines */
    assert_int_equal(s.tools[0].fails, 1);
    assert_close(s.tools[0].wall, 31, 0);
    assert_close(s.tools[0].cpu, 29, 0);
    assert_string_equal(s.tools[1].tool, "jam_extract");
    assert_int_equal(s.tools[1].runs, 2);
    assert_int_equal(s.tools[1].fails, 1);
    assert_close(s.tools[1].cpu, 1.5, 0);
    assert_int_equal(s.job_runs, 1);
    assert_close(s.queue_sum, 7, 0);
    assert_close(s.run_sum, 30, 0);
    assert_int_equal(s.npk, 6);
    assert_string_equal(s.pk[0].target, "/x/points/a.h5");   /* first-event order */
    assert_int_equal(packing(&s, "a")->state, JAM_PACKING_DONE);
    assert_false(packing(&s, "a")->unconverged);
    assert_close(packing(&s, "a")->wall, 10, 0);
    assert_int_equal(packing(&s, "b")->state, JAM_PACKING_FAILED);
    assert_string_equal(packing(&s, "b")->why, "blew up");
    assert_int_equal(packing(&s, "c")->state, JAM_PACKING_DONE);
    assert_true(packing(&s, "c")->unconverged);
    assert_int_equal(packing(&s, "d")->state, JAM_PACKING_DONE);
    assert_true(packing(&s, "d")->unconverged);
    assert_int_equal(packing(&s, "e")->state, JAM_PACKING_DONE);
    assert_string_equal(packing(&s, "e")->job_log, "e.log");
    assert_int_equal(packing(&s, "f")->state, JAM_PACKING_QUEUED);
    assert_string_equal(packing(&s, "f")->job, "42");
    jam_event_summary_free(&s);
    assert_null(s.pk);
}

/* The wrapper's start before the simulator's: submitting, then queued
 * (SLURM) or running; a SLURM job ending badly or cancelled fails. */
static void test_apply(void **state)
{
    (void)state;
    jam_event_summary_packing r;
    memset(&r, 0, sizeof r);
    jam_event_summary_apply(&r, "{\"x\":1}", "start", "jam_simulate");
    assert_int_equal(r.state, JAM_PACKING_SUBMITTING);
    jam_event_summary_apply(&r, "{\"kernel\":\"k\"}", "start", "jam_simulate");
    assert_int_equal(r.state, JAM_PACKING_RUNNING);
    jam_event_summary_apply(&r, "{\"job\":\"9\",\"exit\":1}", "job_end", "slurm");
    assert_int_equal(r.state, JAM_PACKING_FAILED);
    assert_string_equal(r.why, "job 9 exit 1");
    jam_event_summary_apply(&r, "{\"job\":\"9\"}", "cancel", "slurm");
    assert_string_equal(r.why, "job 9 cancelled");
    /* a job that logged its start before the submitter its id stays running */
    jam_event_summary_apply(&r, "{\"job\":\"10\"}", "job_start", "slurm");
    jam_event_summary_apply(&r, "{\"job\":\"10\"}", "submit", "slurm");
    assert_int_equal(r.state, JAM_PACKING_RUNNING);
    jam_event_summary_apply(&r, "{\"exit\":4}", "failure", "jam_simulate");
    assert_int_equal(r.state, JAM_PACKING_FAILED);
}

static void test_jobs(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/jobs.txt", dir);
    FILE *f = fopen(path, "w");
    fputs("# sacct\n5 PENDING\n6 RUNNING\n7 COMPLETED\n8 TIMEOUT\nbroken\n5 RUNNING\n", f);
    fclose(f);
    size_t n;
    jam_job_state *js = jam_event_summary_read_jobs(path, &n);
    assert_non_null(js);
    assert_int_equal(n, 5);
    char why[64] = "";
    assert_int_equal(jam_event_summary_job_state(js, n, "5", why, sizeof why),
                     JAM_PACKING_RUNNING);   /* the later line wins */
    assert_int_equal(jam_event_summary_job_state(js, n, "7", why, sizeof why), JAM_PACKING_DONE);
    assert_int_equal(jam_event_summary_job_state(js, n, "8", why, sizeof why),
                     JAM_PACKING_FAILED);
    assert_string_equal(why, "job 8 TIMEOUT");
    assert_int_equal(jam_event_summary_job_state(js, n, "99", why, sizeof why),
                     JAM_PACKING_NONE);
    free(js);
    unlink(path);
    snprintf(path, sizeof path, "%s/none.txt", dir);
    assert_null(jam_event_summary_read_jobs(path, &n));
}

static void test_packing_exists(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/points", dir);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/points/a.h5", dir);
    fclose(fopen(path, "w"));
    /* found under the log's folder whatever folder the target names */
    assert_true(jam_event_summary_packing_exists("/moved/away/points/a.h5", dir));
    assert_false(jam_event_summary_packing_exists("/moved/away/points/b.h5", dir));
    assert_true(jam_event_summary_packing_exists(path, "/nonexistent"));
    unlink(path);
    snprintf(path, sizeof path, "%s/points", dir);
    rmdir(path);
}

static char *report(const jam_event_summary *s, const jam_event_summary_counts *c, long expect,
                    int slurm, int have_jobs)
{
    char *text = NULL;
    size_t len;
    FILE *f = open_memstream(&text, &len);
    if (c) jam_event_summary_print_status(f, s, c, expect, slurm, NULL, have_jobs);
    else jam_event_summary_print(f, s, "log");
    fclose(f);
    return text;
}

static void test_status(void **state)
{
    (void)state;
    jam_event_summary s;
    read_log(&s);
    /* a.h5 and c.h5 are there; d.h5 and e.h5 are gone (missing) */
    char path[512];
    snprintf(path, sizeof path, "%s/points", dir);
    mkdir(path, 0777);
    const char *there[] = {"a", "c"};
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/points/%s.h5", dir, there[k]);
        fclose(fopen(path, "w"));
    }
    /* the scheduler no longer knows job 42: failed, gone */
    jam_job_state jobs[1] = {{"41", "COMPLETED"}};
    jam_event_summary_counts c;
    jam_event_summary_settle(&s, 1, jobs, 1, dir, &c);
    assert_int_equal(c.done, 2);
    assert_int_equal(c.unconverged, 1);
    assert_int_equal(c.missing, 2);
    assert_int_equal(c.failed, 2);
    assert_int_equal(c.gone, 1);
    assert_int_equal(c.queued + c.running, 0);
    assert_close(c.wall_done, 10 + 20, 0);
    assert_string_equal(packing(&s, "f")->why,
                        "job 42 gone from the queue without an end record");
    char *text = report(&s, &c, 6, 1, 1);
    /* mean 15 s per packing, 4 to go, one at a time: 60 s */
    assert_string_equal(text,
        "packings: 2 done of 6, 0 queued, 0 running, 2 failed, 2 missing (finished once, "
        "file gone: make remakes them) (queue: the scheduler)\n"
        "1 of the done packings did not converge (kept, flagged)\n"
        "  failed: /x/points/b.h5: blew up\n"
        "  failed: /x/points/f.h5: job 42 gone from the queue without an end record\n"
        "1 job(s) left the queue without logging their end (time limit, memory, node?): "
        "see sacct -j ID and the job log\n"
        "mean 15.0 s wall per packing; ETA 60 s at 1 in parallel\n");
    free(text);
    text = report(&s, NULL, 0, 0, 0);
    assert_non_null(strstr(text, "jam_simulate            3        1         31.0         29.0\n"));
    assert_non_null(strstr(text, "SLURM jobs: 1, queue wait 7.0 s in all (longest 7.0 s), "
                                 "run time 30.0 s\n"));
    assert_non_null(strstr(text, "failed packings (last event a failure):\n  /x/points/b.h5\n"
                                 "  /x/points/f.h5\n16 events read from log\n"));
    free(text);
    jam_event_summary_free(&s);
    /* without SLURM a submission not yet started runs (or was killed) */
    read_log(&s);
    jam_event_summary_settle(&s, 0, NULL, 0, dir, &c);
    assert_int_equal(c.queued, 1);   /* f: the log's own "submit" is queued */
    assert_int_equal(c.gone, 0);
    jam_event_summary_free(&s);
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/points/%s.h5", dir, there[k]);
        unlink(path);
    }
    snprintf(path, sizeof path, "%s/points", dir);
    rmdir(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_read),
        cmocka_unit_test(test_apply),
        cmocka_unit_test(test_jobs),
        cmocka_unit_test(test_packing_exists),
        cmocka_unit_test(test_status),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
