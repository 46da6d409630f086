/* jam_log — read a scene's event log (JSON Lines written by jam_simulate and
 * pipeline/run_step.sh).
 *   jam_log summary --events LOG           per tool: runs, failures, wall, CPU
 *   jam_log status --events LOG --expect N packings done / N, running, ETA
 * Exit: 0 ok, 2 usage, 3 bad --expect, 4 cannot read the log. */
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse_num.h"
#include "status.h"

/* Value of "key": in a flat JSON object line (strings unescaped minimally). */
static int field(const char *line, const char *key, char *out, size_t size)
{
    char pat[80];
    snprintf(pat, sizeof pat, "\"%s\":", key);
    const char *p = strstr(line, pat);
    if (!p)
        return 0;
    p += strlen(pat);
    size_t k = 0;
    if (*p == '"') {
        for (p++; *p && *p != '"' && k + 1 < size; p++) {
            if (*p == '\\' && p[1])
                p++;
            out[k++] = *p;
        }
    } else {
        while (*p && *p != ',' && *p != '}' && k + 1 < size)
            out[k++] = *p++;
    }
    out[k] = '\0';
    return 1;
}

typedef struct { char tool[64]; long runs, fails; double wall, cpu; } tool_sum;
typedef struct { char target[512]; int state; double wall; } sim_rec;  /* 1 running, 2 done, 3 failed */

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: jam_log summary|status --events LOG [--expect N]\n");
        return 2;
    }
    const char *cmd = argv[1], *events = NULL;
    long expect = -1;
    static const struct option lo[] = {{"events", required_argument, 0, 'e'},
                                       {"expect", required_argument, 0, 'n'}, {0, 0, 0, 0}};
    int c;
    optind = 2;
    while ((c = getopt_long(argc, argv, "e:n:", lo, NULL)) != -1) {
        if (c == 'e') events = optarg;
        else if (c == 'n') {
            jam_status st = jam_option_long("--expect", optarg, 0, LONG_MAX, &expect);
            if (st) {   /* bad input, exit 3, like every tool's bad number */
                fprintf(stderr, "jam_log: error: %s\n", jam_last_error());
                return jam_exit_code(st);
            }
        } else return 2;
    }
    if (!events || (strcmp(cmd, "summary") && strcmp(cmd, "status"))) {
        fprintf(stderr, "usage: jam_log summary|status --events LOG [--expect N]\n");
        return 2;
    }
    FILE *f = fopen(events, "r");
    if (!f) {
        if (strcmp(cmd, "status") == 0) {
            printf("no events yet (%s): 0 of %ld packings done\n", events, expect);
            return 0;
        }
        fprintf(stderr, "jam_log: error: %s: cannot read\n", events);
        return 4;
    }
    tool_sum tools[64];
    int ntools = 0;
    sim_rec *sims = NULL;
    int nsims = 0, cap = 0;
    char line[16384], ev[32], tool[64], target[512], num[64];
    long lines = 0;
    while (fgets(line, sizeof line, f)) {
        lines++;
        if (!field(line, "event", ev, sizeof ev) || !field(line, "tool", tool, sizeof tool))
            continue;
        field(line, "target", target, sizeof target) || (target[0] = 0);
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
                tools[k].runs++;
                tools[k].fails += fail;
                if (field(line, "wall_s", num, sizeof num)) tools[k].wall += atof(num);
                if (field(line, "cpu_s", num, sizeof num)) tools[k].cpu += atof(num);
            }
        }
        if (strcmp(tool, "jam_simulate") == 0 && !from_wrapper) {
            int k;
            for (k = 0; k < nsims && strcmp(sims[k].target, target); k++)
                ;
            if (k == nsims) {
                if (nsims == cap) {
                    cap = cap ? 2 * cap : 256;
                    sims = realloc(sims, (size_t)cap * sizeof *sims);
                    if (!sims)
                        return 8;
                }
                snprintf(sims[k].target, sizeof sims[k].target, "%s", target);
                sims[k].state = 0;
                sims[k].wall = 0;
                nsims++;
            }
            if (strcmp(ev, "start") == 0) sims[k].state = 1;
            else if (fin) {
                sims[k].state = 2;
                if (field(line, "wall_s", num, sizeof num)) sims[k].wall = atof(num);
            } else if (fail) sims[k].state = 3;
        }
    }
    fclose(f);
    if (strcmp(cmd, "summary") == 0) {
        printf("%-16s %8s %8s %12s %12s\n", "tool", "runs", "failed", "wall_s", "cpu_s");
        for (int k = 0; k < ntools; k++)
            printf("%-16s %8ld %8ld %12.1f %12.1f\n", tools[k].tool, tools[k].runs,
                   tools[k].fails, tools[k].wall, tools[k].cpu);
        int nf = 0;
        for (int k = 0; k < nsims; k++)
            if (sims[k].state == 3) {
                if (!nf++) printf("failed packings (last event a failure):\n");
                printf("  %s\n", sims[k].target);
            }
        printf("%ld events read from %s\n", lines, events);
    } else {
        int done = 0, running = 0, failed = 0;
        double wsum = 0;
        for (int k = 0; k < nsims; k++) {
            done += sims[k].state == 2;
            running += sims[k].state == 1;
            failed += sims[k].state == 3;
            if (sims[k].state == 2) wsum += sims[k].wall;
        }
        printf("packings: %d done", done);
        if (expect >= 0) printf(" of %ld", expect);
        printf(", %d running (or killed), %d failed\n", running, failed);
        if (done > 0 && expect > done) {
            double mean = wsum / done, left = (double)(expect - done) * mean;
            int par = running > 0 ? running : 1;
            printf("mean %.1f s wall per packing; ETA %.0f s at %d in parallel\n", mean, left / par, par);
        }
    }
    free(sims);
    return 0;
}
