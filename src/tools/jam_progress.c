/* jam_progress — the progress line of one finished pipeline step.
 *
 *   jam_progress --events LOG --target TARGET [--run RUN]
 *
 * pipeline/run_step.sh calls it right after appending the finish (or
 * failure) event of TARGET to the scene's event log LOG; the count, the ETA
 * and what is read of the log: src/studies/progress.h.
 * Exit: 0 ok, 2 usage, 4 cannot read the log, 8 out of memory. */
#include <getopt.h>
#include <stdio.h>

#include "progress.h"
#include "status.h"

static const char usage[] = "usage: jam_progress --events LOG --target TARGET [--run RUN]\n";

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
    jam_progress_ledger lg;
    jam_progress_view rv;
    jam_status st = jam_progress_read(f, run, target, &lg, &rv);
    fclose(f);
    if (st) {
        fprintf(stderr, "jam_progress: error: %s\n", jam_last_error());
        return jam_exit_code(st);
    }
    if (!rv.found) {
        fprintf(stderr, "jam_progress: error: %s: no finish or failure event of %s\n", events,
                target);
        jam_progress_ledger_free(&lg);
        return jam_exit_code(JAM_ERR_IO);
    }
    jam_progress_print(stdout, run, target, &lg, &rv);
    jam_progress_ledger_free(&lg);
    return 0;
}
