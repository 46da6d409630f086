/* event_summary.c — a scene's event log summed up (event_summary.h). */
#include "event_summary.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "jsonl.h"
#include "strhash.h"

jam_event_summary_packing *jam_event_summary_packing_of(jam_event_summary *t,
                                                        const char *target)
{
    if (2 * (t->npk + 1) > t->nslot) {
        size_t ns = t->nslot ? 2 * t->nslot : 1024;
        size_t *slot = calloc(ns, sizeof *slot);
        if (!slot)
            return NULL;
        for (size_t k = 0; k < t->npk; k++) {
            size_t h = jam_strhash(t->pk[k].target) & (ns - 1);
            while (slot[h])
                h = (h + 1) & (ns - 1);
            slot[h] = k + 1;
        }
        free(t->slot);
        t->slot = slot;
        t->nslot = ns;
    }
    size_t h = jam_strhash(target) & (t->nslot - 1);
    while (t->slot[h]) {
        jam_event_summary_packing *r = &t->pk[t->slot[h] - 1];
        if (strcmp(r->target, target) == 0)
            return r;
        h = (h + 1) & (t->nslot - 1);
    }
    if (t->npk == t->cap) {
        size_t nc = t->cap ? 2 * t->cap : 256;
        jam_event_summary_packing *nr = realloc(t->pk, nc * sizeof *nr);
        if (!nr)
            return NULL;
        t->pk = nr;
        t->cap = nc;
    }
    jam_event_summary_packing *r = &t->pk[t->npk];
    memset(r, 0, sizeof *r);
    snprintf(r->target, sizeof r->target, "%s", target);
    t->slot[h] = ++t->npk;
    return r;
}

/* One event line for the packing's state. */
void jam_event_summary_apply(jam_event_summary_packing *r, const char *line, const char *ev,
                             const char *tool)
{
    char job[32] = "", val[256];
    int own = strstr(line, "\"kernel\"") || strstr(line, "\"status\"");   /* the simulator's */
    jam_jsonl_field(line, "job", job, sizeof job);
    if (strcmp(tool, "slurm") == 0) {
        if (strcmp(ev, "submit") == 0) {
            /* the job may have logged its start before the submitter its id */
            if (!(r->state == JAM_PACKING_RUNNING && strcmp(r->job, job) == 0))
                r->state = JAM_PACKING_QUEUED;
            snprintf(r->job, sizeof r->job, "%s", job);
            if (jam_jsonl_field(line, "job_log", val, sizeof val))
                snprintf(r->job_log, sizeof r->job_log, "%s", val);
        } else if (strcmp(ev, "job_start") == 0) {
            r->state = JAM_PACKING_RUNNING;
            snprintf(r->job, sizeof r->job, "%s", job);
        } else if (strcmp(ev, "job_end") == 0 && jam_jsonl_field(line, "exit", val, sizeof val)) {
            int code = atoi(val);
            if (code == 0 || code == jam_exit_code(JAM_NOT_CONVERGED)) {
                r->state = JAM_PACKING_DONE;
                r->unconverged = code != 0;
            } else {
                r->state = JAM_PACKING_FAILED;
                if (!r->why[0])
                    snprintf(r->why, sizeof r->why, "job %s exit %d", job, code);
            }
        } else if (strcmp(ev, "cancel") == 0) {
            r->state = JAM_PACKING_FAILED;
            snprintf(r->why, sizeof r->why, "job %s cancelled", job);
        }
        return;
    }
    if (strcmp(ev, "start") == 0) {
        r->state = own ? JAM_PACKING_RUNNING : JAM_PACKING_SUBMITTING;
        r->why[0] = '\0';
        r->unconverged = 0;
    } else if (strcmp(ev, "finish") == 0) {
        r->state = JAM_PACKING_DONE;
        if (own) {
            r->unconverged = jam_jsonl_field(line, "status", val, sizeof val) &&
                             strcmp(val, jam_status_name(JAM_OK)) != 0;
            double w;
            if (jam_jsonl_number(line, "wall_s", &w))
                r->wall = w;
        }
    } else if (strcmp(ev, "failure") == 0) {
        double code = -1;
        if (!own && jam_jsonl_number(line, "exit", &code) &&
            code == jam_exit_code(JAM_NOT_CONVERGED)) {
            r->state = JAM_PACKING_DONE;   /* kept, flagged */
            r->unconverged = 1;
            return;
        }
        r->state = JAM_PACKING_FAILED;
        if (own && jam_jsonl_field(line, "message", val, sizeof val))
            snprintf(r->why, sizeof r->why, "%s", val);
        else if (!own && !r->why[0] && code >= 0)
            snprintf(r->why, sizeof r->why, "exit %d", (int)code);
    }
}

/* Where the packing's file is: under the log's folder from the target's
 * last points/ folder on, if there, else the target itself. */
int jam_event_summary_packing_exists(const char *target, const char *logdir)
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

jam_packing_state jam_event_summary_job_state(const jam_job_state *js, size_t n,
                                              const char *job, char *why, size_t size)
{
    static const char *queued[] = {"PENDING", "REQUEUED", "REQUEUE_HOLD", "REQUEUE_FED",
                                   "RESV_DEL_HOLD", "CONFIGURING", NULL};
    static const char *running[] = {"RUNNING", "COMPLETING", "SUSPENDED", "STOPPED",
                                    "SIGNALING", "STAGE_OUT", "RESIZING", NULL};
    for (size_t k = n; k-- > 0;) {
        if (strcmp(js[k].id, job))
            continue;
        for (int i = 0; queued[i]; i++)
            if (strcmp(js[k].state, queued[i]) == 0)
                return JAM_PACKING_QUEUED;
        for (int i = 0; running[i]; i++)
            if (strcmp(js[k].state, running[i]) == 0)
                return JAM_PACKING_RUNNING;
        if (strcmp(js[k].state, "COMPLETED") == 0)
            return JAM_PACKING_DONE;
        snprintf(why, size, "job %s %s", job, js[k].state);
        return JAM_PACKING_FAILED;
    }
    return JAM_PACKING_NONE;
}

jam_job_state *jam_event_summary_read_jobs(const char *path, size_t *n)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return NULL;
    jam_job_state *js = NULL;
    size_t cap = 0;
    char line[512];
    *n = 0;
    while (fgets(line, sizeof line, f)) {
        jam_job_state j;
        if (sscanf(line, "%31s %31s", j.id, j.state) != 2 || j.id[0] == '#')
            continue;
        if (*n == cap) {
            cap = cap ? 2 * cap : 256;
            jam_job_state *nj = realloc(js, cap * sizeof *nj);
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


void jam_event_summary_free(jam_event_summary *s)
{
    free(s->pk);
    free(s->slot);
    memset(s, 0, sizeof *s);
}

/* A tool's own finish or failure: its runs, failures and times. */
static void count_tool(jam_event_summary *s, const char *line, const char *tool, int fail)
{
    int k;
    for (k = 0; k < s->ntools && strcmp(s->tools[k].tool, tool); k++)
        ;
    if (k == s->ntools && s->ntools < JAM_EVENT_SUMMARY_MAX_TOOLS) {
        memset(&s->tools[k], 0, sizeof s->tools[k]);
        snprintf(s->tools[k].tool, sizeof s->tools[k].tool, "%s", tool);
        s->ntools++;
    }
    if (k < JAM_EVENT_SUMMARY_MAX_TOOLS) {
        double v;
        s->tools[k].runs++;
        s->tools[k].fails += fail;
        if (jam_jsonl_number(line, "wall_s", &v)) s->tools[k].wall += v;
        if (jam_jsonl_number(line, "cpu_s", &v)) s->tools[k].cpu += v;
    }
}

jam_status jam_event_summary_read(FILE *f, jam_event_summary *s)
{
    memset(s, 0, sizeof *s);
    char line[16384], ev[32], tool[64], target[512];
    while (fgets(line, sizeof line, f)) {
        s->lines++;
        if (!jam_jsonl_field(line, "event", ev, sizeof ev) ||
            !jam_jsonl_field(line, "tool", tool, sizeof tool))
            continue;
        jam_jsonl_field(line, "target", target, sizeof target) || (target[0] = 0);
        int fin = strcmp(ev, "finish") == 0, fail = strcmp(ev, "failure") == 0;
        /* jam_simulate logs itself; run_step.sh logs it too: count the tool's own lines */
        int from_wrapper = !strstr(line, "\"kernel\"") && !strstr(line, "\"status\"") &&
                           strcmp(tool, "jam_simulate") == 0;
        if ((fin || fail) && !from_wrapper)
            count_tool(s, line, tool, fail);
        if ((fin || fail) && from_wrapper && strstr(line, "\"job\":")) {   /* a SLURM job's step */
            double q = 0, r = 0;
            s->job_runs++;
            if (jam_jsonl_number(line, "queue_s", &q)) {
                s->queue_sum += q;
                if (q > s->queue_max) s->queue_max = q;
            }
            if (jam_jsonl_number(line, "run_s", &r)) s->run_sum += r;
        }
        if (target[0] && (strcmp(tool, "jam_simulate") == 0 || strcmp(tool, "slurm") == 0) &&
            strcmp(ev, "planned") && strcmp(ev, "checkpoint")) {
            jam_event_summary_packing *r = jam_event_summary_packing_of(s, target);
            if (!r) {
                jam_event_summary_free(s);
                return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
            }
            jam_event_summary_apply(r, line, ev, tool);
        }
    }
    return JAM_OK;
}

void jam_event_summary_print(FILE *out, const jam_event_summary *s, const char *events)
{
    fprintf(out, "%-16s %8s %8s %12s %12s\n", "tool", "runs", "failed", "wall_s", "cpu_s");
    for (int k = 0; k < s->ntools; k++)
        fprintf(out, "%-16s %8ld %8ld %12.1f %12.1f\n", s->tools[k].tool, s->tools[k].runs,
                s->tools[k].fails, s->tools[k].wall, s->tools[k].cpu);
    if (s->job_runs)
        fprintf(out, "SLURM jobs: %ld, queue wait %.1f s in all (longest %.1f s), "
                "run time %.1f s\n", s->job_runs, s->queue_sum, s->queue_max, s->run_sum);
    int nf = 0;
    for (size_t k = 0; k < s->npk; k++)
        if (s->pk[k].state == JAM_PACKING_FAILED) {
            if (!nf++) fprintf(out, "failed packings (last event a failure):\n");
            fprintf(out, "  %s\n", s->pk[k].target);
        }
    fprintf(out, "%ld events read from %s\n", s->lines, events);
}

void jam_event_summary_settle(jam_event_summary *s, int slurm, const jam_job_state *jobs,
                              size_t njobs, const char *logdir, jam_event_summary_counts *c)
{
    memset(c, 0, sizeof *c);
    for (size_t k = 0; k < s->npk; k++) {
        jam_event_summary_packing *r = &s->pk[k];
        if (r->state == JAM_PACKING_SUBMITTING)
            r->state = slurm ? JAM_PACKING_QUEUED : JAM_PACKING_RUNNING;
        if (jobs && r->job[0] &&
            (r->state == JAM_PACKING_QUEUED || r->state == JAM_PACKING_RUNNING)) {
            jam_packing_state js = jam_event_summary_job_state(jobs, njobs, r->job, r->why,
                                                               sizeof r->why);
            if (js == JAM_PACKING_NONE) {
                snprintf(r->why, sizeof r->why,
                         "job %s gone from the queue without an end record", r->job);
                r->state = JAM_PACKING_FAILED;
                c->gone++;
            } else {
                r->state = js;
            }
        }
        if (r->state == JAM_PACKING_DONE &&
            !jam_event_summary_packing_exists(r->target, logdir)) {
            r->state = JAM_PACKING_NONE;
            c->missing++;
        }
        c->done += r->state == JAM_PACKING_DONE;
        c->unconverged += r->state == JAM_PACKING_DONE && r->unconverged;
        c->queued += r->state == JAM_PACKING_QUEUED;
        c->running += r->state == JAM_PACKING_RUNNING;
        c->failed += r->state == JAM_PACKING_FAILED;
        if (r->state == JAM_PACKING_DONE) c->wall_done += r->wall;
    }
}

void jam_event_summary_print_status(FILE *out, const jam_event_summary *s,
                                    const jam_event_summary_counts *c, long expect, int slurm,
                                    const char *queue_source, int have_jobs)
{
    fprintf(out, "packings: %d done", c->done);
    if (expect >= 0) fprintf(out, " of %ld", expect);
    if (c->from_ledger) fprintf(out, " (%d from the ledger)", c->from_ledger);
    if (slurm)
        fprintf(out, ", %d queued, %d running, %d failed", c->queued, c->running, c->failed);
    else
        fprintf(out, ", %d running (or killed), %d failed", c->running, c->failed);
    if (c->missing)
        fprintf(out, ", %d missing (finished once, file gone: make remakes them)", c->missing);
    if (slurm)
        fprintf(out, " (queue: %s)", queue_source ? queue_source
                                     : have_jobs ? "the scheduler" : "the event log");
    fprintf(out, "\n");
    if (c->unconverged)
        fprintf(out, "%d of the done packings did not converge (kept, flagged)\n",
                c->unconverged);
    int shown = 0;
    for (size_t k = 0; k < s->npk; k++) {
        const jam_event_summary_packing *r = &s->pk[k];
        if (r->state != JAM_PACKING_FAILED)
            continue;
        if (shown++ == 10) {
            fprintf(out, "  ... (%d failed in all: make log lists them)\n", c->failed);
            break;
        }
        fprintf(out, "  failed: %s: %s", r->target, r->why[0] ? r->why : "no message");
        if (r->job[0] && r->job_log[0]) fprintf(out, " (job %s, log %s)", r->job, r->job_log);
        fprintf(out, "\n");
    }
    if (c->gone)
        fprintf(out, "%d job(s) left the queue without logging their end (time limit, memory, "
                "node?): see sacct -j ID and the job log\n", c->gone);
    int simulated = c->done - c->from_ledger;
    if (simulated > 0 && expect > c->done) {
        double mean = c->wall_done / simulated, left = (double)(expect - c->done) * mean;
        int par = c->running > 0 ? c->running : 1;
        fprintf(out, "mean %.1f s wall per packing; ETA %.0f s at %d in parallel\n", mean,
                left / par, par);
    }
}
