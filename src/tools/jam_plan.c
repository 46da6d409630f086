/* jam_plan — predict the CPU and wall time of a scene before running it,
 * from the packings the event logs already hold (`make plan SCENE=name`):
 * the command line of src/lib/plan.h, which holds the cost model and its
 * uncertainty.
 * Exit: 0 ok, 2 usage, 3 bad input (scene, no usable event), 4 unreadable
 * log, 8 out of memory. */
#include <getopt.h>
#include <stdio.h>

#include "parse_num.h"
#include "plan.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_plan --scene SCENE --events LOG [--events LOG ...] [-j JOBS]\n"
    "                [--tsv OUT.tsv] [--actual LOG]\n"
    "Predict the CPU and wall time of every packing of SCENE from the finished\n"
    "jam_simulate runs of the event logs (any scenes): measured means where the\n"
    "logs hold the same (mu, p, N), else a least-squares model of log10(steps)\n"
    "in log10 p, log10 mu (and log10 N when the logs hold several N).\n"
    "Most expensive points first; totals with their uncertainty.\n"
    "  --scene FILE     the scene to plan (pipeline/scenes/NAME.scene)\n"
    "  --events LOG     an events.jsonl (repeatable; missing files are skipped)\n"
    "  -j, --jobs J     packings run at once (default 1)\n"
    "  --tsv FILE       the per-point table as TSV too\n"
    "  --actual LOG     the scene's own event log: what its finished packings\n"
    "                   cost, point by point, next to the prediction (the\n"
    "                   --tsv table is then that comparison); pass the other\n"
    "                   scenes' logs as --events, so the prediction is the one\n"
    "                   made before the run\n"
    "exit: 0 ok, 2 usage, 3 bad input or no finished packing in the logs,\n"
    "      4 a log cannot be read, 8 out of memory\n";

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"scene", required_argument, NULL, 's'},
        {"events", required_argument, NULL, 'e'},
        {"jobs", required_argument, NULL, 'j'},
        {"tsv", required_argument, NULL, 'o'},
        {"actual", required_argument, NULL, 'a'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *scene = NULL, *tsv = NULL;
    long jobs = 1;
    jam_plan_runs rs = {0}, actual = {0};
    int with_actual = 0;
    int nlogs = 0, c;
    jam_status st = JAM_OK;
    while (!st && (c = getopt_long(argc, argv, "s:e:j:o:a:h", opts, NULL)) != -1) {
        switch (c) {
        case 's': scene = optarg; break;
        case 'e': nlogs++; st = jam_plan_read_log(optarg, &rs); break;
        case 'j': st = jam_parse_option_long("--jobs", optarg, 1, 100000, &jobs); break;
        case 'o': tsv = optarg; break;
        case 'a': with_actual = 1; st = jam_plan_read_log(optarg, &actual); break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!st && (!scene || !nlogs || optind < argc)) {
        fprintf(stderr, "jam_plan: error: %s\n",
                optind < argc ? "unexpected argument" : "--scene and --events are required");
        fputs(usage_text, stderr);
        jam_plan_runs_free(&rs);
        jam_plan_runs_free(&actual);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!st) st = jam_plan_report(stdout, scene, &rs, jobs, tsv, with_actual ? &actual : NULL);
    jam_plan_runs_free(&rs);
    jam_plan_runs_free(&actual);
    if (st) {
        fprintf(stderr, "jam_plan: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
