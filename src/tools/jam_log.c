/* jam_log — read a scene's event log (JSON Lines written by jam_simulate,
 * pipeline/run_step.sh and the SLURM launcher pipeline/slurm-submit.sh).
 *   jam_log summary --events LOG           per tool: runs, failures, wall, CPU;
 *                                          SLURM jobs: queue wait, run time
 *   jam_log status --events LOG --expect N [--slurm [--jobs FILE] [--queue-source TEXT]]
 *        packings done of N, running (SLURM: queued, running), failed, ETA
 *
 * A packing's state is that of its last event (run_step.sh's, the
 * simulator's own, or a SLURM job's: submit -> queued, job_start or the
 * simulator's start -> running, finish -> done, failure -> failed; exit 6,
 * not converged, is done: kept and flagged).  A packing counts as done only
 * if its file exists: it is looked up under the log's folder (the target's
 * path from its points/ folder on, so a moved data folder still counts),
 * else as the target names it.  A finished packing whose file is gone is
 * "missing" (make remakes it).
 *
 * --jobs FILE: the scheduler's answer, one "JOBID STATE" per line (sacct's
 * lines, then squeue's, which win: pipeline/slurm-status.sh writes it).  A
 * packing the log has queued or running is then as the scheduler says:
 * PENDING... queued, RUNNING... running, FAILED, CANCELLED, TIMEOUT... failed,
 * and a job the scheduler does not know any more failed ("gone from the
 * queue without an end record").  --queue-source names what answered.
 * Exit: 0 ok, 2 usage, 3 bad --expect, 4 cannot read the log or FILE,
 * 8 out of memory. */
#include <getopt.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "jsonl.h"
#include "parse_num.h"
#include "status.h"

enum { ST_NONE, ST_SUBMITTING, ST_QUEUED, ST_RUNNING, ST_DONE, ST_FAILED };

typedef struct { char tool[64]; long runs, fails; double wall, cpu; } tool_sum;
typedef struct {
    char target[512];
    int state, unconverged;
    char job[32];         /* the SLURM job of the latest submission */
    char job_log[512];
    char why[256];        /* the failure: the simulator's message, the exit, the job's state */
    double wall;          /* the simulator's wall seconds when it finished */
} sim_rec;

typedef struct {
    sim_rec *r;
    size_t n, cap;
    size_t *slot;         /* open addressing: index + 1, 0 empty */
    size_t nslot;
} sim_table;

static uint64_t hash(const char *s)
{
    uint64_t h = 1469598103934665603ull;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

/* The record of TARGET, created if new; NULL when out of memory. */
static sim_rec *sim_of(sim_table *t, const char *target)
{
    if (2 * (t->n + 1) > t->nslot) {
        size_t ns = t->nslot ? 2 * t->nslot : 1024;
        size_t *slot = calloc(ns, sizeof *slot);
        if (!slot)
            return NULL;
        for (size_t k = 0; k < t->n; k++) {
            size_t h = hash(t->r[k].target) & (ns - 1);
            while (slot[h])
                h = (h + 1) & (ns - 1);
            slot[h] = k + 1;
        }
        free(t->slot);
        t->slot = slot;
        t->nslot = ns;
    }
    size_t h = hash(target) & (t->nslot - 1);
    while (t->slot[h]) {
        sim_rec *r = &t->r[t->slot[h] - 1];
        if (strcmp(r->target, target) == 0)
            return r;
        h = (h + 1) & (t->nslot - 1);
    }
    if (t->n == t->cap) {
        size_t nc = t->cap ? 2 * t->cap : 256;
        sim_rec *nr = realloc(t->r, nc * sizeof *nr);
        if (!nr)
            return NULL;
        t->r = nr;
        t->cap = nc;
    }
    sim_rec *r = &t->r[t->n];
    memset(r, 0, sizeof *r);
    snprintf(r->target, sizeof r->target, "%s", target);
    t->slot[h] = ++t->n;
    return r;
}

/* One event line for the packing's state. */
static void sim_event(sim_rec *r, const char *line, const char *ev, const char *tool)
{
    char job[32] = "", val[256];
    int own = strstr(line, "\"kernel\"") || strstr(line, "\"status\"");   /* the simulator's */
    jam_jsonl_field(line, "job", job, sizeof job);
    if (strcmp(tool, "slurm") == 0) {
        if (strcmp(ev, "submit") == 0) {
            /* the job may have logged its start before the submitter its id */
            if (!(r->state == ST_RUNNING && strcmp(r->job, job) == 0))
                r->state = ST_QUEUED;
            snprintf(r->job, sizeof r->job, "%s", job);
            if (jam_jsonl_field(line, "job_log", val, sizeof val))
                snprintf(r->job_log, sizeof r->job_log, "%s", val);
        } else if (strcmp(ev, "job_start") == 0) {
            r->state = ST_RUNNING;
            snprintf(r->job, sizeof r->job, "%s", job);
        } else if (strcmp(ev, "job_end") == 0 && jam_jsonl_field(line, "exit", val, sizeof val)) {
            int code = atoi(val);
            if (code == 0 || code == jam_exit_code(JAM_NOT_CONVERGED)) {
                r->state = ST_DONE;
                r->unconverged = code != 0;
            } else {
                r->state = ST_FAILED;
                if (!r->why[0])
                    snprintf(r->why, sizeof r->why, "job %s exit %d", job, code);
            }
        } else if (strcmp(ev, "cancel") == 0) {
            r->state = ST_FAILED;
            snprintf(r->why, sizeof r->why, "job %s cancelled", job);
        }
        return;
    }
    if (strcmp(ev, "start") == 0) {
        r->state = own ? ST_RUNNING : ST_SUBMITTING;
        r->why[0] = '\0';
        r->unconverged = 0;
    } else if (strcmp(ev, "finish") == 0) {
        r->state = ST_DONE;
        if (own) {
            r->unconverged = jam_jsonl_field(line, "status", val, sizeof val) &&
                             strcmp(val, jam_status_name(JAM_OK)) != 0;
            double w;
            if (jam_jsonl_number(line, "wall_s", &w))
                r->wall = w;
        }
    } else if (strcmp(ev, "failure") == 0) {
        double code = -1;
        if (!own && jam_jsonl_number(line, "exit", &code) && code == jam_exit_code(JAM_NOT_CONVERGED)) {
            r->state = ST_DONE;   /* kept, flagged */
            r->unconverged = 1;
            return;
        }
        r->state = ST_FAILED;
        if (own && jam_jsonl_field(line, "message", val, sizeof val))
            snprintf(r->why, sizeof r->why, "%s", val);
        else if (!own && !r->why[0] && code >= 0)
            snprintf(r->why, sizeof r->why, "exit %d", (int)code);
    }
}

/* Where the packing's file is: under the log's folder from the target's
 * last points/ folder on, if there, else the target itself. */
static int packing_exists(const char *target, const char *logdir)
{
    const char *p = NULL;
    for (const char *q = strstr(target, "points/"); q; q = strstr(q + 1, "points/"))
        if (q == target || q[-1] == '/')
            p = q;
    if (p) {
        char path[8192];
        int len = snprintf(path, sizeof path, "%s/%s", logdir, p);
        if (len > 0 && (size_t)len < sizeof path && access(path, F_OK) == 0)
            return 1;
    }
    return access(target, F_OK) == 0;
}

/* The scheduler's state of JOB from the --jobs file (later lines win):
 * ST_QUEUED, ST_RUNNING, ST_DONE (COMPLETED), ST_FAILED with its name in
 * why, or ST_NONE if the file does not list it. */
typedef struct { char id[32]; char state[32]; } job_state;
static int job_lookup(const job_state *js, size_t n, const char *job, char *why, size_t size)
{
    static const char *queued[] = {"PENDING", "REQUEUED", "REQUEUE_HOLD", "REQUEUE_FED",
                                   "RESV_DEL_HOLD", "CONFIGURING", NULL};
    static const char *running[] = {"RUNNING", "COMPLETING", "SUSPENDED", "STOPPED", "SIGNALING",
                                    "STAGE_OUT", "RESIZING", NULL};
    for (size_t k = n; k-- > 0;) {
        if (strcmp(js[k].id, job))
            continue;
        for (int i = 0; queued[i]; i++)
            if (strcmp(js[k].state, queued[i]) == 0)
                return ST_QUEUED;
        for (int i = 0; running[i]; i++)
            if (strcmp(js[k].state, running[i]) == 0)
                return ST_RUNNING;
        if (strcmp(js[k].state, "COMPLETED") == 0)
            return ST_DONE;
        snprintf(why, size, "job %s %s", job, js[k].state);
        return ST_FAILED;
    }
    return ST_NONE;
}

static job_state *read_jobs(const char *path, size_t *n)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return NULL;
    job_state *js = NULL;
    size_t cap = 0;
    char line[512];
    *n = 0;
    while (fgets(line, sizeof line, f)) {
        job_state j;
        if (sscanf(line, "%31s %31s", j.id, j.state) != 2 || j.id[0] == '#')
            continue;
        if (*n == cap) {
            cap = cap ? 2 * cap : 256;
            job_state *nj = realloc(js, cap * sizeof *nj);
            if (!nj) {
                free(js);
                fclose(f);
                *n = 0;
                return NULL;
            }
            js = nj;
        }
        js[(*n)++] = j;
    }
    fclose(f);
    if (!js)
        js = malloc(1);   /* an empty answer: no job queued or running */
    return js;
}

static const char usage[] =
    "usage: jam_log summary --events LOG\n"
    "       jam_log status --events LOG [--expect N] [--slurm [--jobs FILE] [--queue-source TEXT]]\n";

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(usage, stderr);
        return 2;
    }
    const char *cmd = argv[1], *events = NULL, *jobs_path = NULL, *queue_source = NULL;
    long expect = -1;
    int slurm = 0;
    static const struct option lo[] = {{"events", required_argument, 0, 'e'},
                                       {"expect", required_argument, 0, 'n'},
                                       {"slurm", no_argument, 0, 's'},
                                       {"jobs", required_argument, 0, 'j'},
                                       {"queue-source", required_argument, 0, 'q'},
                                       {0, 0, 0, 0}};
    int c;
    optind = 2;
    while ((c = getopt_long(argc, argv, "e:n:sj:q:", lo, NULL)) != -1) {
        if (c == 'e') events = optarg;
        else if (c == 's') slurm = 1;
        else if (c == 'j') jobs_path = optarg, slurm = 1;
        else if (c == 'q') queue_source = optarg;
        else if (c == 'n') {
            jam_status st = jam_parse_option_long("--expect", optarg, 0, LONG_MAX, &expect);
            if (st) {   /* bad input, exit 3, like every tool's bad number */
                fprintf(stderr, "jam_log: error: %s\n", jam_last_error());
                return jam_exit_code(st);
            }
        } else {
            fputs(usage, stderr);
            return 2;
        }
    }
    if (!events || optind < argc || (strcmp(cmd, "summary") && strcmp(cmd, "status"))) {
        fputs(usage, stderr);
        return 2;
    }
    int status = strcmp(cmd, "status") == 0;
    size_t njobs = 0;
    job_state *jobs = NULL;
    if (status && jobs_path && !(jobs = read_jobs(jobs_path, &njobs))) {
        fprintf(stderr, "jam_log: error: %s: cannot read\n", jobs_path);
        return 4;
    }
    FILE *f = fopen(events, "r");
    if (!f) {
        if (status) {
            printf("no events yet (%s): 0 of %ld packings done\n", events, expect);
            free(jobs);
            return 0;
        }
        fprintf(stderr, "jam_log: error: %s: cannot read\n", events);
        return 4;
    }
    tool_sum tools[64];
    int ntools = 0;
    sim_table sims = {0};
    long njob_runs = 0;
    double queue_sum = 0, queue_max = 0, run_sum = 0;
    char line[16384], ev[32], tool[64], target[512];
    long lines = 0;
    while (fgets(line, sizeof line, f)) {
        lines++;
        if (!jam_jsonl_field(line, "event", ev, sizeof ev) ||
            !jam_jsonl_field(line, "tool", tool, sizeof tool))
            continue;
        jam_jsonl_field(line, "target", target, sizeof target) || (target[0] = 0);
        int fin = strcmp(ev, "finish") == 0, fail = strcmp(ev, "failure") == 0;
        /* jam_simulate logs itself; run_step.sh logs it too: count the tool's own lines */
        int from_wrapper = !strstr(line, "\"kernel\"") && !strstr(line, "\"status\"") &&
                           strcmp(tool, "jam_simulate") == 0;
        if ((fin || fail) && !from_wrapper) {
            int k;
            for (k = 0; k < ntools && strcmp(tools[k].tool, tool); k++)
                ;
            if (k == ntools && ntools < 64) {
                memset(&tools[k], 0, sizeof tools[k]);
                snprintf(tools[k].tool, sizeof tools[k].tool, "%s", tool);
                ntools++;
            }
            if (k < 64) {
                double v;
                tools[k].runs++;
                tools[k].fails += fail;
                if (jam_jsonl_number(line, "wall_s", &v)) tools[k].wall += v;
                if (jam_jsonl_number(line, "cpu_s", &v)) tools[k].cpu += v;
            }
        }
        if ((fin || fail) && from_wrapper && strstr(line, "\"job\":")) {   /* a SLURM job's step */
            double q = 0, r = 0;
            njob_runs++;
            if (jam_jsonl_number(line, "queue_s", &q)) {
                queue_sum += q;
                if (q > queue_max) queue_max = q;
            }
            if (jam_jsonl_number(line, "run_s", &r)) run_sum += r;
        }
        if (target[0] && (strcmp(tool, "jam_simulate") == 0 || strcmp(tool, "slurm") == 0) &&
            strcmp(ev, "planned") && strcmp(ev, "checkpoint")) {
            sim_rec *r = sim_of(&sims, target);
            if (!r) {
                fclose(f);
                return 8;
            }
            sim_event(r, line, ev, tool);
        }
    }
    fclose(f);

    if (!status) {
        printf("%-16s %8s %8s %12s %12s\n", "tool", "runs", "failed", "wall_s", "cpu_s");
        for (int k = 0; k < ntools; k++)
            printf("%-16s %8ld %8ld %12.1f %12.1f\n", tools[k].tool, tools[k].runs,
                   tools[k].fails, tools[k].wall, tools[k].cpu);
        if (njob_runs)
            printf("SLURM jobs: %ld, queue wait %.1f s in all (longest %.1f s), run time %.1f s\n",
                   njob_runs, queue_sum, queue_max, run_sum);
        int nf = 0;
        for (size_t k = 0; k < sims.n; k++)
            if (sims.r[k].state == ST_FAILED) {
                if (!nf++) printf("failed packings (last event a failure):\n");
                printf("  %s\n", sims.r[k].target);
            }
        printf("%ld events read from %s\n", lines, events);
        free(sims.r);
        free(sims.slot);
        return 0;
    }

    char logdir[4096];
    snprintf(logdir, sizeof logdir, "%s", events);
    char *slash = strrchr(logdir, '/');
    if (slash) *slash = '\0';
    else snprintf(logdir, sizeof logdir, ".");
    int done = 0, queued = 0, running = 0, failed = 0, missing = 0, unconverged = 0, gone = 0;
    double wsum = 0;
    for (size_t k = 0; k < sims.n; k++) {
        sim_rec *r = &sims.r[k];
        if (r->state == ST_SUBMITTING)
            r->state = slurm ? ST_QUEUED : ST_RUNNING;
        if (jobs && r->job[0] && (r->state == ST_QUEUED || r->state == ST_RUNNING)) {
            int js = job_lookup(jobs, njobs, r->job, r->why, sizeof r->why);
            if (js == ST_NONE) {
                snprintf(r->why, sizeof r->why, "job %s gone from the queue without an end record", r->job);
                r->state = ST_FAILED;
                gone++;
            } else {
                r->state = js;
            }
        }
        if (r->state == ST_DONE && !packing_exists(r->target, logdir)) {
            r->state = ST_NONE;
            missing++;
        }
        done += r->state == ST_DONE;
        unconverged += r->state == ST_DONE && r->unconverged;
        queued += r->state == ST_QUEUED;
        running += r->state == ST_RUNNING;
        failed += r->state == ST_FAILED;
        if (r->state == ST_DONE) wsum += r->wall;
    }
    printf("packings: %d done", done);
    if (expect >= 0) printf(" of %ld", expect);
    if (slurm)
        printf(", %d queued, %d running, %d failed", queued, running, failed);
    else
        printf(", %d running (or killed), %d failed", running, failed);
    if (missing) printf(", %d missing (finished once, file gone: make remakes them)", missing);
    if (slurm)
        printf(" (queue: %s)", queue_source ? queue_source : jobs ? "the scheduler" : "the event log");
    printf("\n");
    if (unconverged)
        printf("%d of the done packings did not converge (kept, flagged)\n", unconverged);
    int shown = 0;
    for (size_t k = 0; k < sims.n; k++) {
        const sim_rec *r = &sims.r[k];
        if (r->state != ST_FAILED)
            continue;
        if (shown++ == 10) {
            printf("  ... (%d failed in all: make log lists them)\n", failed);
            break;
        }
        printf("  failed: %s: %s", r->target, r->why[0] ? r->why : "no message");
        if (r->job[0] && r->job_log[0]) printf(" (job %s, log %s)", r->job, r->job_log);
        printf("\n");
    }
    if (gone)
        printf("%d job(s) left the queue without logging their end (time limit, memory, node?): "
               "see sacct -j ID and the job log\n", gone);
    if (done > 0 && expect > done) {
        double mean = wsum / done, left = (double)(expect - done) * mean;
        int par = running > 0 ? running : 1;
        printf("mean %.1f s wall per packing; ETA %.0f s at %d in parallel\n", mean, left / par, par);
    }
    free(jobs);
    free(sims.r);
    free(sims.slot);
    return 0;
}
