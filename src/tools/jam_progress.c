/* jam_progress — the progress line of one finished pipeline step.
 *
 *   jam_progress --events LOG --target TARGET [--run RUN]
 *
 * pipeline/run_step.sh calls it right after appending the finish (or
 * failure) event of TARGET to the scene's event log LOG; it prints
 *
 *   [37/88] simulate mu=0.01 p=2e-5 r01        16.6 s   ETA 3 min
 *
 * The count and the ETA belong to the make invocation RUN: before it starts,
 * pipeline/plan_run.sh writes one "planned" event per step that invocation
 * will run, so k of its N planned steps have finished.  The ETA is the CPU
 * time the unfinished planned steps are expected to take, divided by the
 * rate at which this run has been using CPU (finished steps plus the
 * elapsed time of the running ones, over the time since its first step
 * started).  A step's expected CPU is the last CPU time the same target took
 * in the log (an earlier run), else the mean of the same tool's steps; a
 * tool never seen counts as free (borrowing the simulator's cost for the
 * analysis steps, the only ones that can be unseen while packings run,
 * overstated the ETA of a first run several times).  "Now" is the time of the latest event in the log, so
 * the line depends on the log alone.  Without --run, or for a run that
 * planned nothing (a make invocation outside a scene's graph), the line has
 * neither count nor ETA.
 *
 * Only the events of run_step.sh are read (they carry "exit" when they end);
 * the tools' own events in the same log are ignored.
 * Exit: 0 ok, 2 usage, 4 cannot read the log, 8 out of memory. */
#include <getopt.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "jsonl.h"
#include "status.h"

#define MAX_TOOLS 64

static const char usage[] = "usage: jam_progress --events LOG --target TARGET [--run RUN]\n";

/* ---- event times ------------------------------------------------------- */

/* "2026-12-15T18:32:09.551Z" as seconds since the epoch; NAN if malformed. */
static double parse_time(const char *s)
{
    struct tm tm = {0};
    double sec;
    if (sscanf(s, "%d-%d-%dT%d:%d:%lfZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
               &tm.tm_min, &sec) != 6)
        return NAN;
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    tm.tm_sec = 0;
    return (double)timegm(&tm) + sec;
}

/* ---- what we know about each target --------------------------------------- */

typedef struct {
    char *target;
    int tool;                 /* index into tools[]                           */
    int has_history;          /* a finished step of this target in the log    */
    double last_cpu;          /* ... and the CPU seconds of the latest one    */
    int planned;              /* this run planned it                          */
    double started;           /* this run started it at (NAN: not started)    */
    int ended;                /* this run finished it (or it failed)          */
    double cpu;               /* ... taking these CPU seconds                 */
} step;

typedef struct { char name[64]; double cpu_sum; long finished; } tool_cost;

typedef struct {
    step *slots;              /* open addressing on the target name           */
    size_t cap, used;
    tool_cost tools[MAX_TOOLS];
    int ntools;
} ledger;

static uint64_t hash(const char *s)
{
    uint64_t h = 1469598103934665603ull;   /* FNV-1a */
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

static int grow(ledger *lg)
{
    size_t cap = lg->cap ? 2 * lg->cap : 1024;
    step *slots = calloc(cap, sizeof *slots);
    if (!slots)
        return 0;
    for (size_t i = 0; i < lg->cap; i++) {
        if (!lg->slots[i].target)
            continue;
        size_t j = hash(lg->slots[i].target) & (cap - 1);
        while (slots[j].target)
            j = (j + 1) & (cap - 1);
        slots[j] = lg->slots[i];
    }
    free(lg->slots);
    lg->slots = slots;
    lg->cap = cap;
    return 1;
}

/* The entry of target, created on first use; NULL when out of memory. */
static step *entry(ledger *lg, const char *target)
{
    if (2 * (lg->used + 1) > lg->cap && !grow(lg))
        return NULL;
    size_t j = hash(target) & (lg->cap - 1);
    while (lg->slots[j].target && strcmp(lg->slots[j].target, target))
        j = (j + 1) & (lg->cap - 1);
    step *s = &lg->slots[j];
    if (!s->target) {
        if (!(s->target = strdup(target)))
            return NULL;
        s->tool = -1;
        s->started = NAN;
        lg->used++;
    }
    return s;
}

static int tool_index(ledger *lg, const char *name)
{
    for (int k = 0; k < lg->ntools; k++)
        if (strcmp(lg->tools[k].name, name) == 0)
            return k;
    if (lg->ntools == MAX_TOOLS)
        return -1;
    tool_cost *t = &lg->tools[lg->ntools];
    snprintf(t->name, sizeof t->name, "%s", name);
    t->cpu_sum = 0;
    t->finished = 0;
    return lg->ntools++;
}

/* ---- the line ----------------------------------------------------------- */

/* "simulate mu=0.01 p=2e-5 r01" from jam_simulate and
 * .../points/mu_0.01/p_2e-5/r01.h5; "table points.tsv" from jam_tsvcat. */
static void describe(const char *tool, const char *target, char *out, size_t size)
{
    const char *verb = strncmp(tool, "jam_", 4) == 0 ? tool + 4 : tool;
    if (strcmp(tool, "jam_tsvcat") == 0)
        verb = "table";
    else if (strcmp(tool, "gnuplot") == 0)
        verb = "figure";
    const char *base = strrchr(target, '/');
    base = base ? base + 1 : target;
    const char *mu = strstr(target, "/mu_"), *p = mu ? strstr(mu, "/p_") : NULL;
    if (!p) {
        snprintf(out, size, "%s %s", verb, base);
        return;
    }
    int mu_len = (int)(p - (mu + 4));
    const char *p_end = strchr(p + 3, '/');
    int p_len = p_end ? (int)(p_end - (p + 3)) : (int)strlen(p + 3);
    int r_len = 0;
    if (base[0] == 'r' && base[1] >= '0' && base[1] <= '9')
        r_len = (int)strcspn(base, ".");
    snprintf(out, size, "%s mu=%.*s p=%.*s%s%.*s", verb, mu_len, mu + 4, p_len, p + 3,
             r_len ? " " : "", r_len, base);
}

static void format_eta(double seconds, char *out, size_t size)
{
    if (seconds < 90)
        snprintf(out, size, "%.0f s", ceil(seconds));
    else if (seconds < 90 * 60)
        snprintf(out, size, "%.0f min", ceil(seconds / 60));
    else
        snprintf(out, size, "%.1f h", seconds / 3600);
}

/* What the log says about this run and about the step just ended. */
typedef struct {
    double now;               /* time of the latest event                     */
    double began;             /* first start of this run                      */
    long planned, ended;      /* this run's planned and ended steps           */
    int found;                /* the step's end event was seen, and its ...   */
    int exit_code;            /* ... exit status, ...                         */
    double cpu;               /* ... CPU seconds                              */
    char tool[64];            /* ... and tool                                 */
} run_view;

/* Reads the log into lg and rv; 0 when out of memory. */
static int read_log(FILE *f, const char *run, const char *target, ledger *lg, run_view *rv)
{
    /* the simulator's exit for a packing written but not converged */
    const int not_converged = jam_exit_code(JAM_NOT_CONVERGED);
    char line[16384], ev[32], tool[64], tgt[4096], val[128], line_run[128];
    while (fgets(line, sizeof line, f)) {
        if (!jam_jsonl_field(line, "event", ev, sizeof ev) ||
            !jam_jsonl_field(line, "tool", tool, sizeof tool) ||
            !jam_jsonl_field(line, "target", tgt, sizeof tgt) ||
            !jam_jsonl_field(line, "time", val, sizeof val))
            continue;
        double t = parse_time(val);
        if (t > rv->now)
            rv->now = t;
        int in_run = run && jam_jsonl_field(line, "run", line_run, sizeof line_run) &&
                     strcmp(line_run, run) == 0;
        int is_end = (strcmp(ev, "finish") == 0 || strcmp(ev, "failure") == 0) &&
                     jam_jsonl_field(line, "exit", val, sizeof val);
        if (!is_end && !(in_run && (strcmp(ev, "planned") == 0 || strcmp(ev, "start") == 0)))
            continue;   /* a tool's own event, or another run's plan or start */
        step *s = entry(lg, tgt);
        if (!s)
            return 0;
        int k = tool_index(lg, tool);
        s->tool = k;
        if (strcmp(ev, "planned") == 0) {
            rv->planned += !s->planned;
            s->planned = 1;
            continue;
        }
        if (strcmp(ev, "start") == 0) {
            s->started = t;
            if (t < rv->began)
                rv->began = t;
            continue;
        }
        int code = atoi(val);
        double cpu = 0;
        jam_jsonl_number(line, "cpu_s", &cpu);
        if (code == 0 || code == not_converged) {   /* a whole run of the step */
            s->has_history = 1;
            s->last_cpu = cpu;
            if (k >= 0) {
                lg->tools[k].cpu_sum += cpu;
                lg->tools[k].finished++;
            }
        }
        if (in_run) {
            rv->ended += !s->ended;
            s->ended = 1;
            s->cpu = cpu;
        }
        if (strcmp(tgt, target) == 0) {
            rv->found = 1;
            rv->exit_code = code;
            rv->cpu = cpu;
            snprintf(rv->tool, sizeof rv->tool, "%s", tool);
        }
    }
    return 1;
}

/* Seconds until this run's planned steps are done, from what they are
 * expected to cost and the rate at which the run uses CPU; NAN when the log
 * cannot tell (nothing left, or no CPU used yet). */
static double eta_seconds(const ledger *lg, const run_view *rv)
{
    double left = 0, used = 0;
    long unfinished = 0;
    for (size_t i = 0; i < lg->cap; i++) {
        const step *s = &lg->slots[i];
        if (!s->target)
            continue;
        if (s->ended) {
            used += s->cpu;
            continue;
        }
        double running = isnan(s->started) ? 0 : rv->now - s->started;
        used += running;
        if (!s->planned)
            continue;
        unfinished++;
        const tool_cost *tc = s->tool >= 0 ? &lg->tools[s->tool] : NULL;
        double expect = s->has_history ? s->last_cpu
                      : tc && tc->finished ? tc->cpu_sum / tc->finished : 0;
        left += expect > running ? expect - running : 0;
    }
    if (unfinished == 0 || !(used > 0) || !(rv->now > rv->began))
        return NAN;
    return left / (used / (rv->now - rv->began));
}

int main(int argc, char **argv)
{
    const char *events = NULL, *target = NULL, *run = NULL;
    static const struct option lo[] = {{"events", required_argument, 0, 'e'},
                                       {"target", required_argument, 0, 't'},
                                       {"run", required_argument, 0, 'r'},
                                       {0, 0, 0, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "", lo, NULL)) != -1) {
        if (c == 'e') events = optarg;
        else if (c == 't') target = optarg;
        else if (c == 'r') run = optarg[0] ? optarg : NULL;
        else { fputs(usage, stderr); return jam_exit_code(JAM_ERR_USAGE); }
    }
    if (!events || !target || optind != argc) {
        fputs(usage, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    FILE *f = fopen(events, "r");
    if (!f) {
        fprintf(stderr, "jam_progress: error: %s: cannot read the event log\n", events);
        return jam_exit_code(JAM_ERR_IO);
    }
    ledger lg = {0};
    run_view rv = {.now = -INFINITY, .began = INFINITY};
    int read_ok = read_log(f, run, target, &lg, &rv);
    fclose(f);
    if (!read_ok) {
        fputs("jam_progress: error: out of memory\n", stderr);
        return jam_exit_code(JAM_ERR_NOMEM);
    }
    if (!rv.found) {
        fprintf(stderr, "jam_progress: error: %s: no finish or failure event of %s\n", events,
                target);
        return jam_exit_code(JAM_ERR_IO);
    }

    int counted = run && rv.planned > 0;   /* a make run that wrote its plan */
    if (counted) {
        long total = rv.planned > rv.ended ? rv.planned : rv.ended;
        int width = snprintf(NULL, 0, "%ld", total);
        printf("[%*ld/%ld] ", width, rv.ended, total);
    }
    char what[256];
    describe(rv.tool, target, what, sizeof what);
    printf("%-36s %7.1f s", what, rv.cpu);
    if (rv.exit_code == jam_exit_code(JAM_NOT_CONVERGED))
        printf("   not converged (kept)");
    else if (rv.exit_code != 0)
        printf("   FAILED (exit %d)", rv.exit_code);
    double eta = counted ? eta_seconds(&lg, &rv) : NAN;
    if (!isnan(eta)) {
        char t[24];
        format_eta(eta, t, sizeof t);
        printf("   ETA %s", t);
    }
    putchar('\n');

    for (size_t i = 0; i < lg.cap; i++)
        free(lg.slots[i].target);
    free(lg.slots);
    return 0;
}
