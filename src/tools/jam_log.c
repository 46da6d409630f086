/* jam_log — read a scene's event log (JSON Lines written by jam_simulate,
 * pipeline/run_step.sh and the SLURM launcher pipeline/slurm-submit.sh).
 *   jam_log summary --events LOG           per tool: runs, failures, wall, CPU;
 *                                          SLURM jobs: queue wait, run time
 *   jam_log status --events LOG --expect N [--ledger K] [--slurm [--jobs FILE] [--queue-source TEXT]]
 *        packings done of N, running (SLURM: queued, running), failed, ETA;
 *        K packings of the results ledger, not in the log, count as done
 *
 * The log's reading and the states of the packings: src/studies/event_summary.h.
 * Exit: 0 ok, 2 usage, 3 bad --expect or --ledger, 4 cannot read the log or FILE,
 * 8 out of memory. */
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "event_summary.h"
#include "parse_num.h"
#include "status.h"

static const char usage[] =
    "usage: jam_log summary --events LOG\n"
    "       jam_log status --events LOG [--expect N] [--ledger K] [--slurm [--jobs FILE]"
    " [--queue-source TEXT]]\n";

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(usage, stderr);
        return 2;
    }
    const char *cmd = argv[1], *events = NULL, *jobs_path = NULL, *queue_source = NULL;
    long expect = -1, ledger = 0;
    int slurm = 0;
    static const struct option lo[] = {{"events", required_argument, 0, 'e'},
                                       {"expect", required_argument, 0, 'n'},
                                       {"slurm", no_argument, 0, 's'},
                                       {"jobs", required_argument, 0, 'j'},
                                       {"queue-source", required_argument, 0, 'q'},
                                       {"ledger", required_argument, 0, 'l'},
                                       {0, 0, 0, 0}};
    int c;
    optind = 2;
    while ((c = getopt_long(argc, argv, "e:n:sj:q:l:", lo, NULL)) != -1) {
        if (c == 'e') events = optarg;
        else if (c == 's') slurm = 1;
        else if (c == 'j') jobs_path = optarg, slurm = 1;
        else if (c == 'q') queue_source = optarg;
        else if (c == 'n' || c == 'l') {
            jam_status st = jam_parse_option_long(c == 'n' ? "--expect" : "--ledger", optarg, 0,
                                                  LONG_MAX, c == 'n' ? &expect : &ledger);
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
    jam_job_state *jobs = NULL;
    if (status && jobs_path && !(jobs = jam_event_summary_read_jobs(jobs_path, &njobs))) {
        fprintf(stderr, "jam_log: error: %s: cannot read\n", jobs_path);
        return 4;
    }
    FILE *f = fopen(events, "r");
    if (!f) {
        if (status) {
            printf("no events yet (%s): %ld of %ld packings done", events, ledger, expect);
            printf(ledger ? " (%ld from the ledger)\n" : "\n", ledger);
            free(jobs);
            return 0;
        }
        fprintf(stderr, "jam_log: error: %s: cannot read\n", events);
        return 4;
    }
    jam_event_summary sum;
    jam_status st = jam_event_summary_read(f, &sum);
    fclose(f);
    if (st) {
        fprintf(stderr, "jam_log: error: %s: %s\n", events, jam_last_error());
        free(jobs);
        return jam_exit_code(st);
    }
    if (!status) {
        jam_event_summary_print(stdout, &sum, events);
        jam_event_summary_free(&sum);
        return 0;
    }
    /* the log's folder: packings are looked up under it */
    char logdir[4096];
    snprintf(logdir, sizeof logdir, "%s", events);
    char *slash = strrchr(logdir, '/');
    if (slash) *slash = '\0';
    else snprintf(logdir, sizeof logdir, ".");
    jam_event_summary_counts counts;
    jam_event_summary_settle(&sum, slurm, jobs, njobs, logdir, &counts);
    counts.from_ledger = (int)ledger;
    counts.done += (int)ledger;
    jam_event_summary_print_status(stdout, &sum, &counts, expect, slurm, queue_source,
                                   jobs != NULL);
    free(jobs);
    jam_event_summary_free(&sum);
    return 0;
}
