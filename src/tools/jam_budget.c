/* jam_budget — the error budget of the headline numbers (`make budget`,
 * pipeline/budget.mk): per headline of a jam_verify table its statistical
 * error and the realizations it needs, the shift of the p -> 0 fit range,
 * and the shift and CPU of each protocol knob measured on study scenes;
 * --curves also the accuracy-cost curves (figures/budget.gp).  What it
 * computes, the mapping and every formula: src/studies/budget.h. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

#include "budget.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_budget -o BUDGET.tsv [--curves CURVES.tsv] --verify VERIFY.tsv\n"
    "                  --scene-cost COST.tsv KNOB:SETTING:DIR:REF_DIR[:unpaired]...\n"
    "The error budget of the headlines of VERIFY.tsv (jam_verify), one row per\n"
    "(headline, knob, setting):\n"
    "  realizations K   the error e at the K realizations of COST.tsv (jam_plan\n"
    "                   --actual of the same scene; every point must have done K),\n"
    "                   the CPU-hours, the realizations for e <= t and e <= t/3\n"
    "                   (t: the paper's error bar; e ~ 1/sqrt(K))\n"
    "  fit_range        all_x - x, p5e-4_x - x (the other p -> 0 ranges)\n"
    "  KNOB SETTING     DIR - REF_DIR (scene data folders DATA/<scene>) at one\n"
    "                   point, paired by realization (or :unpaired: difference of\n"
    "                   means, s.e. in quadrature); CPU per packing DIR / REF_DIR\n"
    "Mapping headline -> quantity -> point of the knob scene:\n"
    "  z00 -> z, phi00 -> phi_pR, n_m_small_mu -> n_m: smallest mu, its lowest p\n"
    "  marginal_line -> d = z - 3 - n_m: largest mu <= 0.1, its lowest p\n"
    "  any other headline: not measured by the knobs (measured 0, effect nan)\n"
    "resolved: effect_se <= t/3; bound |effect| + 2 effect_se; below_bar 1 if\n"
    "bound <= t, 0 if |effect| - 2 effect_se > t, -1 unresolved.\n"
    "  -o, --output OUT        the budget table (written atomically)\n"
    "      --curves OUT        total error against CPU-hours for z00 and\n"
    "                          n_m_small_mu, K = 1..30, one block per way to\n"
    "                          spend the CPU (SETTING 'default': the grid's own\n"
    "                          setting against its reference)\n"
    "      --verify FILE       the jam_verify table (name tol x e all_x p5e-4_x)\n"
    "      --scene-cost FILE   its scene's jam_plan --actual table\n"
    "Reads DIR/realizations.tsv, DIR/points/*/*/stamp.txt, DIR/events.jsonl.\n"
    "exit: 0 ok, 2 usage, 3 bad input (names the file and the problem),\n"
    "      4 I/O error, 8 out of memory; nothing is written on error\n";

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"output", required_argument, NULL, 'o'}, {"curves", required_argument, NULL, 'c'},
        {"verify", required_argument, NULL, 'v'}, {"scene-cost", required_argument, NULL, 's'},
        {"help", no_argument, NULL, 'h'},         {NULL, 0, NULL, 0},
    };
    const char *out = NULL, *curves = NULL;
    jam_budget b = {0};
    int c;
    while ((c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'c': curves = optarg; break;
        case 'v': b.verify_path = optarg; break;
        case 's': b.cost_path = optarg; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    const char *missing = !out ? "missing -o OUT" : !b.verify_path ? "missing --verify VERIFY.tsv"
                        : !b.cost_path ? "missing --scene-cost COST.tsv" : NULL;
    if (missing) {
        fprintf(stderr, "jam_budget: error: %s\n", missing);
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    b.nk = argc - optind;
    b.knob = calloc((size_t)(b.nk ? b.nk : 1), sizeof *b.knob);
    jam_status st = b.knob ? JAM_OK : JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int i = 0; i < b.nk && !st; i++) st = jam_budget_knob_parse(argv[optind + i], &b.knob[i]);
    if (st == JAM_ERR_USAGE) {
        fprintf(stderr, "jam_budget: error: %s\n", jam_last_error());
        fputs(usage_text, stderr);
        free(b.knob);
        return jam_exit_code(st);
    }
    /* every input read and every effect made before a byte is written */
    if (!st) st = jam_budget_verify_read(b.verify_path, &b.verify);
    if (!st) st = jam_budget_cost_read(b.cost_path, &b.cost);
    for (int i = 0; i < b.nk && !st; i++) st = jam_budget_knob_read(&b.knob[i]);
    if (!st) st = jam_budget_effects(&b);
    /* both tables or neither: the curves (one more check) first */
    if (!st && curves) st = jam_budget_write_curves(curves, &b);
    if (!st) {
        st = jam_budget_write(out, &b);
        if (st && curves) remove(curves);
    }
    jam_budget_free(&b);
    free(b.knob);
    if (st) {
        fprintf(stderr, "jam_budget: error (%s): %s\n", jam_status_name(st), jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
