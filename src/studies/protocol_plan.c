/* protocol_plan.c — packings, cost ratios and the default-protocol log of the
 * protocol study's plan (protocol_plan.h), read through jsonl.h. */
#include "protocol_plan.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "jsonl.h"

/* The packing of a finish event of the simulator's, or 0 (another event). */
static int packing_of(const char *line, jam_protocol_plan_packing *x)
{
    char ev[32], tool[64];
    if (!jam_jsonl_field(line, "event", ev, sizeof ev) || strcmp(ev, "finish") ||
        !jam_jsonl_field(line, "tool", tool, sizeof tool) || strcmp(tool, "jam_simulate"))
        return 0;
    double steps;
    if (!jam_jsonl_number(line, "steps", &steps)) return 0;   /* the wrapper's finish */
    if (!jam_jsonl_field(line, "scene", x->scene, sizeof x->scene)) x->scene[0] = 0;
    /* a field the event lacks: NaN, a packing of its own (it matches no other) */
    double *v[] = {&x->mu, &x->p, &x->realization, &x->n, &x->cpu_s};
    const char *key[] = {"mu", "p", "realization", "n", "cpu_s"};
    for (int k = 0; k < 5; k++)
        if (!jam_jsonl_number(line, key[k], v[k])) *v[k] = NAN;
    return 1;
}

static int same_start(const jam_protocol_plan_packing *a, const jam_protocol_plan_packing *b)
{
    return a->mu == b->mu && a->p == b->p && a->realization == b->realization && a->n == b->n;
}

static jam_status add(jam_protocol_plan_packings *ps, const jam_protocol_plan_packing *x)
{
    char *line = strdup(x->line);
    if (!line) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int i = 0; i < ps->n; i++)
        if (!strcmp(ps->pk[i].scene, x->scene) && same_start(&ps->pk[i], x)) {
            free(ps->pk[i].line);
            ps->pk[i] = *x;
            ps->pk[i].line = line;
            return JAM_OK;
        }
    if (ps->n == ps->cap) {
        int cap = ps->cap ? 2 * ps->cap : 256;
        jam_protocol_plan_packing *np = realloc(ps->pk, (size_t)cap * sizeof *np);
        if (!np) {
            free(line);
            return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        }
        ps->pk = np;
        ps->cap = cap;
    }
    ps->pk[ps->n] = *x;
    ps->pk[ps->n++].line = line;
    return JAM_OK;
}

jam_status jam_protocol_plan_read_log(const char *path, jam_protocol_plan_packings *ps)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        if (errno == ENOENT) return JAM_OK;   /* a scene not run yet */
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot read: %s", path, strerror(errno));
    }
    char line[16384];
    jam_status st = JAM_OK;
    while (!st && fgets(line, sizeof line, f)) {
        jam_protocol_plan_packing x = {.line = line};
        if (packing_of(line, &x)) st = add(ps, &x);
    }
    if (!st && ferror(f)) st = JAM_FAIL(JAM_ERR_IO, "%s: read error", path);
    fclose(f);
    return st;
}

void jam_protocol_plan_packings_free(jam_protocol_plan_packings *ps)
{
    for (int i = 0; i < ps->n; i++) free(ps->pk[i].line);
    free(ps->pk);
    *ps = (jam_protocol_plan_packings){0};
}

int jam_protocol_plan_cost_ratio(const jam_protocol_plan_packings *ps, const char *variant,
                                 const char *ref, double *ratio)
{
    double sum_v = 0, sum_r = 0;
    int pairs = 0;
    for (int i = 0; i < ps->n; i++) {
        if (strcmp(ps->pk[i].scene, variant)) continue;
        for (int j = 0; j < ps->n; j++)
            if (!strcmp(ps->pk[j].scene, ref) && same_start(&ps->pk[i], &ps->pk[j])) {
                sum_v += ps->pk[i].cpu_s;
                sum_r += ps->pk[j].cpu_s;
                pairs++;
                break;   /* one packing per scene and start (add replaces) */
            }
    }
    *ratio = pairs && sum_r > 0 ? sum_v / sum_r : NAN;
    return pairs;
}

jam_status jam_protocol_plan_write(const jam_protocol_plan_packings *ps, const char **skip, int nskip,
                                   const char *out)
{
    char tmp[4096];
    jam_status st = jam_atomic_tmp_name(out, tmp, sizeof tmp);
    if (st) return st;
    FILE *f = fopen(tmp, "w");
    if (!f) return JAM_FAIL(JAM_ERR_IO, "%s: cannot write: %s", tmp, strerror(errno));
    for (int i = 0; i < ps->n; i++) {
        int skipped = 0;
        for (int k = 0; k < nskip && !skipped; k++) skipped = !strcmp(ps->pk[i].scene, skip[k]);
        if (!skipped) fputs(ps->pk[i].line, f);
    }
    if (ferror(f) | fclose(f)) st = JAM_FAIL(JAM_ERR_IO, "%s: write error", tmp);
    if (!st) st = jam_atomic_commit(tmp, out);
    if (st) remove(tmp);
    return st;
}
