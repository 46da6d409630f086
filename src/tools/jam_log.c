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

/* The command line. */
typedef struct {
    const char *cmd, *events, *jobs_path, *queue_source;
    long expect, ledger;
    int slurm;
} log_args;

/* Read the command line into A: -1 when it is good, else the exit code. */
static int read_args(int argc, char **argv, log_args *a)
{
    if (argc < 2) {
        fputs(usage, stderr);
        return 2;
    }
    *a = (log_args){.cmd = argv[1], .expect = -1};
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
        if (c == 'e') a->events = optarg;
        else if (c == 's') a->slurm = 1;
        else if (c == 'j') a->jobs_path = optarg, a->slurm = 1;
        else if (c == 'q') a->queue_source = optarg;
        else if (c == 'n' || c == 'l') {
            jam_status st = jam_parse_option_long(c == 'n' ? "--expect" : "--ledger", optarg, 0,
                                                  LONG_MAX, c == 'n' ? &a->expect : &a->ledger);
            if (st) {   /* bad input, exit 3, like every tool's bad number */
                fprintf(stderr, "jam_log: error: %s\n", jam_last_error());
                return jam_exit_code(st);
            }
        } else {
            fputs(usage, stderr);
            return 2;
        }
    }
    if (!a->events || optind < argc || (strcmp(a->cmd, "summary") && strcmp(a->cmd, "status"))) {
        fputs(usage, stderr);
        return 2;
    }
    return -1;
}

/* `status`: the packings' states settled against the log's folder (where
 * packings are looked up), the SLURM JOBS and the ledger. */
static void print_status(jam_event_summary *sum, const log_args *a, jam_job_state *jobs,
                         size_t njobs)
{
    char logdir[4096];
    snprintf(logdir, sizeof logdir, "%s", a->events);
    char *slash = strrchr(logdir, '/');
    if (slash) *slash = '\0';
    else snprintf(logdir, sizeof logdir, ".");
    jam_event_summary_counts counts;
    jam_event_summary_settle(sum, a->slurm, jobs, njobs, logdir, &counts);
    counts.from_ledger = (int)a->ledger;
    counts.done += (int)a->ledger;
    jam_event_summary_print_status(stdout, sum, &counts, a->expect, a->slurm, a->queue_source,
                                   jobs != NULL);
}

int main(int argc, char **argv)
{
    log_args a;
    int rc = read_args(argc, argv, &a);
    if (rc >= 0) return rc;
    const char *events = a.events;
    int status = strcmp(a.cmd, "status") == 0;
    size_t njobs = 0;
    jam_job_state *jobs = NULL;
    if (status && a.jobs_path && !(jobs = jam_event_summary_read_jobs(a.jobs_path, &njobs))) {
        fprintf(stderr, "jam_log: error: %s: cannot read\n", a.jobs_path);
        return 4;
    }
    FILE *f = fopen(events, "r");
    if (!f) {
        if (status) {
            printf("no events yet (%s): %ld of %ld packings done", events, a.ledger, a.expect);
            printf(a.ledger ? " (%ld from the ledger)\n" : "\n", a.ledger);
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
    if (status)
        print_status(&sum, &a, jobs, njobs);
    else
        jam_event_summary_print(stdout, &sum, events);
    free(jobs);
    jam_event_summary_free(&sum);
    return 0;
}
