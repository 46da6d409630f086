/* jam_plan — predict the CPU and wall time of a scene before running it,
 * from the packings the event logs already hold (`make plan SCENE=name`):
 * the command line of src/studies/plan.h, which holds the cost model and its
 * uncertainty; --actual: what the scene's own runs cost against that plan
 * (src/studies/run_cost.h).  --packings: the protocol study's inputs instead
 * (pipeline/protocol_plan.sh; src/studies/protocol_plan.h).
 * Exit: 0 ok, 2 usage, 3 bad input (scene, no usable event), 4 unreadable
 * log, 8 out of memory. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

#include "parse_num.h"
#include "plan.h"
#include "protocol_plan.h"
#include "run_cost.h"
#include "scene.h"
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
    "   or: jam_plan --packings OUT.jsonl --reference REF [--variant V ...]\n"
    "                --events LOG [--events LOG ...]\n"
    "The protocol study's inputs (pipeline/protocol_plan.sh): into OUT the last\n"
    "jam_simulate finish event of each packing (scene, mu, p, realization, n)\n"
    "of the logs but the variant scenes' (the --events of the study's plans);\n"
    "on stdout per variant \"V RATIO PAIRS\": V's CPU over REF's on the PAIRS\n"
    "packings both ran (RATIO nan without a pair)\n"
    "exit: 0 ok, 2 usage, 3 bad input or no finished packing in the logs,\n"
    "      4 a log cannot be read, 8 out of memory\n";

/* The plan of SCENE_PATH from RS at JOBS packings at once: the report on
 * OUT, most expensive points first, and with TSV (may be NULL) the table.
 * With ACTUAL (may be NULL: the scene's own finished runs), the report adds
 * what they cost against the plan and TSV is that comparison
 * (run_cost.h).  Here, not in plan.c, because run_cost.h is built on
 * plan.h: the tool joins the two.  JAM_ERR_INPUT: a bad scene, no finished
 * packing in RS. */
static jam_status plan_report(FILE *out, const char *scene_path, const jam_plan_runs *rs,
                              long jobs, const char *tsv, const jam_plan_runs *actual)
{
    jam_scene sc;
    jam_plan pl;
    jam_status st = jam_scene_load(scene_path, &sc, NULL, NULL);
    if (st) return st;
    if ((st = jam_plan_make(&sc, rs, &pl))) {
        jam_plan_free(&pl);
        return st;
    }
    jam_plan_print(out, &pl, scene_path, &sc, jobs);
    if (actual) {
        jam_run_cost rc;
        st = jam_run_cost_make(&pl, actual, sc.n, sc.realizations, &rc);
        if (!st) {
            jam_run_cost_print(out, &rc);
            if (tsv) st = jam_run_cost_write_tsv(&rc, scene_path, tsv);
        }
        jam_run_cost_free(&rc);
    } else if (tsv) {
        st = jam_plan_write_tsv(&pl, scene_path, tsv);
    }
    jam_plan_free(&pl);
    return st;
}

/* --packings: the default-protocol packings of LOGS into OUT, and each
 * variant's cost ratio to REF on stdout */
static jam_status protocol_packings(const char **logs, int nlogs, const char *ref,
                                    const char **variants, int nvariants, const char *out)
{
    jam_protocol_plan_packings ps = {0};
    jam_status st = JAM_OK;
    for (int i = 0; i < nlogs && !st; i++) st = jam_protocol_plan_read_log(logs[i], &ps);
    if (!st) st = jam_protocol_plan_write(&ps, variants, nvariants, out);
    for (int v = 0; v < nvariants && !st; v++) {
        double ratio;
        int pairs = jam_protocol_plan_cost_ratio(&ps, variants[v], ref, &ratio);
        printf("%s %.3f %d\n", variants[v], ratio, pairs);
    }
    jam_protocol_plan_packings_free(&ps);
    return st;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"scene", required_argument, NULL, 's'},
        {"events", required_argument, NULL, 'e'},
        {"jobs", required_argument, NULL, 'j'},
        {"tsv", required_argument, NULL, 'o'},
        {"actual", required_argument, NULL, 'a'},
        {"packings", required_argument, NULL, 'P'},
        {"reference", required_argument, NULL, 'R'},
        {"variant", required_argument, NULL, 'V'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *scene = NULL, *tsv = NULL, *packings = NULL, *ref = NULL;
    /* the --events and --variant arguments, read after the options */
    const char **logs = calloc((size_t)argc, sizeof *logs);
    const char **variants = calloc((size_t)argc, sizeof *variants);
    int nvariants = 0;
    long jobs = 1;
    jam_plan_runs rs = {0}, actual = {0};
    int with_actual = 0;
    int nlogs = 0, c;
    jam_status st = (!logs || !variants) ? JAM_FAIL(JAM_ERR_NOMEM, "out of memory") : JAM_OK;
    while (!st && (c = getopt_long(argc, argv, "s:e:j:o:a:h", opts, NULL)) != -1) {
        switch (c) {
        case 's': scene = optarg; break;
        case 'e': logs[nlogs++] = optarg; break;
        case 'j': st = jam_parse_option_long("--jobs", optarg, 1, 100000, &jobs); break;
        case 'o': tsv = optarg; break;
        case 'a': with_actual = 1; st = jam_plan_read_log(optarg, &actual); break;
        case 'P': packings = optarg; break;
        case 'R': ref = optarg; break;
        case 'V': variants[nvariants++] = optarg; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    const char *wrong = optind < argc ? "unexpected argument"
                        : packings ? (!nlogs || !ref || scene
                                          ? "--packings takes --reference and --events, no --scene" : NULL)
                        : (!scene || !nlogs ? "--scene and --events are required"
                           : ref || nvariants ? "--reference and --variant go with --packings" : NULL);
    if (!st && wrong) {
        fprintf(stderr, "jam_plan: error: %s\n", wrong);
        fputs(usage_text, stderr);
    } else if (!st && packings)
        st = protocol_packings(logs, nlogs, ref, variants, nvariants, packings);
    else if (!st) {
        for (int i = 0; i < nlogs && !st; i++) st = jam_plan_read_log(logs[i], &rs);
        if (!st) st = plan_report(stdout, scene, &rs, jobs, tsv, with_actual ? &actual : NULL);
    }
    jam_plan_runs_free(&rs);
    jam_plan_runs_free(&actual);
    free(logs);
    free(variants);
    if (!st && wrong) return jam_exit_code(JAM_ERR_USAGE);
    if (st) {
        fprintf(stderr, "jam_plan: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
