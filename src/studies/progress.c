/* progress.c — the progress line of one finished step (progress.h). */
#include "progress.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "jsonl.h"
#include "strhash.h"

/* "2026-12-15T18:32:09.551Z" as seconds since the epoch; NAN if malformed. */
double jam_progress_parse_time(const char *s)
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

static int grow(jam_progress_ledger *lg)
{
    size_t cap = lg->cap ? 2 * lg->cap : 1024;
    jam_progress_step *slots = calloc(cap, sizeof *slots);
    if (!slots)
        return 0;
    for (size_t i = 0; i < lg->cap; i++) {
        if (!lg->slots[i].target)
            continue;
        size_t j = jam_strhash(lg->slots[i].target) & (cap - 1);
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
static jam_progress_step *entry(jam_progress_ledger *lg, const char *target)
{
    if (2 * (lg->used + 1) > lg->cap && !grow(lg))
        return NULL;
    size_t j = jam_strhash(target) & (lg->cap - 1);
    while (lg->slots[j].target && strcmp(lg->slots[j].target, target))
        j = (j + 1) & (lg->cap - 1);
    jam_progress_step *s = &lg->slots[j];
    if (!s->target) {
        if (!(s->target = strdup(target)))
            return NULL;
        s->tool = -1;
        s->started = NAN;
        lg->used++;
    }
    return s;
}

static int tool_index(jam_progress_ledger *lg, const char *name)
{
    for (int k = 0; k < lg->ntools; k++)
        if (strcmp(lg->tools[k].name, name) == 0)
            return k;
    if (lg->ntools == JAM_PROGRESS_MAX_TOOLS)
        return -1;
    jam_progress_tool *t = &lg->tools[lg->ntools];
    snprintf(t->name, sizeof t->name, "%s", name);
    t->cpu_sum = 0;
    t->finished = 0;
    return lg->ntools++;
}

void jam_progress_describe(const char *tool, const char *target, char *out, size_t size)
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

void jam_progress_format_eta(double seconds, char *out, size_t size)
{
    if (seconds < 90)
        snprintf(out, size, "%.0f s", ceil(seconds));
    else if (seconds < 90 * 60)
        snprintf(out, size, "%.0f min", ceil(seconds / 60));
    else
        snprintf(out, size, "%.1f h", seconds / 3600);
}

jam_status jam_progress_read(FILE *f, const char *run, const char *target,
                             jam_progress_ledger *lg, jam_progress_view *rv)
{
    memset(lg, 0, sizeof *lg);
    memset(rv, 0, sizeof *rv);
    rv->now = -INFINITY;
    rv->began = INFINITY;
    /* the simulator's exit for a packing written but not converged */
    const int not_converged = jam_exit_code(JAM_NOT_CONVERGED);
    char line[16384], ev[32], tool[64], tgt[4096], val[128], line_run[128];
    while (fgets(line, sizeof line, f)) {
        if (!jam_jsonl_field(line, "event", ev, sizeof ev) ||
            !jam_jsonl_field(line, "tool", tool, sizeof tool) ||
            !jam_jsonl_field(line, "target", tgt, sizeof tgt) ||
            !jam_jsonl_field(line, "time", val, sizeof val))
            continue;
        double t = jam_progress_parse_time(val);
        if (t > rv->now)
            rv->now = t;
        int in_run = run && jam_jsonl_field(line, "run", line_run, sizeof line_run) &&
                     strcmp(line_run, run) == 0;
        int is_end = (strcmp(ev, "finish") == 0 || strcmp(ev, "failure") == 0) &&
                     jam_jsonl_field(line, "exit", val, sizeof val);
        if (!is_end && !(in_run && (strcmp(ev, "planned") == 0 || strcmp(ev, "start") == 0)))
            continue;   /* a tool's own event, or another run's plan or start */
        jam_progress_step *s = entry(lg, tgt);
        if (!s) {
            jam_progress_ledger_free(lg);
            return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        }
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
        if (code == 0 || code == not_converged) {   /* a whole run of the jam_progress_step */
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
    return JAM_OK;
}

/* Seconds until this run's planned steps are done, from what they are
 * expected to cost and the rate at which the run uses CPU; NAN when the log
 * cannot tell (nothing left, or no CPU used yet). */
double jam_progress_eta(const jam_progress_ledger *lg, const jam_progress_view *rv)
{
    double left = 0, used = 0;
    long unfinished = 0;
    for (size_t i = 0; i < lg->cap; i++) {
        const jam_progress_step *s = &lg->slots[i];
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
        const jam_progress_tool *tc = s->tool >= 0 ? &lg->tools[s->tool] : NULL;
        double expect = s->has_history ? s->last_cpu
                      : tc && tc->finished ? tc->cpu_sum / tc->finished : 0;
        left += expect > running ? expect - running : 0;
    }
    if (unfinished == 0 || !(used > 0) || !(rv->now > rv->began))
        return NAN;
    return left / (used / (rv->now - rv->began));
}


void jam_progress_ledger_free(jam_progress_ledger *lg)
{
    for (size_t i = 0; i < lg->cap; i++)
        free(lg->slots[i].target);
    free(lg->slots);
    lg->slots = NULL;
    lg->cap = lg->used = 0;
}

void jam_progress_print(FILE *out, const char *run, const char *target,
                        const jam_progress_ledger *lg, const jam_progress_view *rv)
{
    int counted = run && rv->planned > 0;   /* a make run that wrote its plan */
    if (counted) {
        long total = rv->planned > rv->ended ? rv->planned : rv->ended;
        int width = snprintf(NULL, 0, "%ld", total);
        fprintf(out, "[%*ld/%ld] ", width, rv->ended, total);
    }
    char what[256];
    jam_progress_describe(rv->tool, target, what, sizeof what);
    fprintf(out, "%-36s %7.1f s", what, rv->cpu);
    if (rv->exit_code == jam_exit_code(JAM_NOT_CONVERGED))
        fprintf(out, "   not converged (kept)");
    else if (rv->exit_code != 0)
        fprintf(out, "   FAILED (exit %d)", rv->exit_code);
    double eta = counted ? jam_progress_eta(lg, rv) : NAN;
    if (!isnan(eta)) {
        char t[24];
        jam_progress_format_eta(eta, t, sizeof t);
        fprintf(out, "   ETA %s", t);
    }
    fputc('\n', out);
}
