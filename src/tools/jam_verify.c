/* jam_verify — compare a scene's result tables with the paper's numbers
 * (paper_targets/targets.tsv; layout and verdict rule in
 * paper_targets/README.md, the rule itself in src/analysis/verdict.h).  A table
 * of verdicts (name, paper v +- t, ours x +- e, delta/sigma, verdict,
 * reason), optionally also as TSV, then the summary line
 * "verify: N passed, M failed, K unresolved, J not checked".
 *
 * --alt LABEL=ZERO.tsv,MUSCALE.tsv (repeatable) evaluates the targets of
 * the zero and muscale tables once more on other tables (the p -> 0 fits
 * over another pressure range) and prints those values and verdicts next to
 * the main ones: they show how much the range matters, they are not
 * counted.  The targets file: src/analysis/targets.h; evaluation and the
 * table: src/analysis/verify.h. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"
#include "targets.h"
#include "verify.h"

static const char *usage_text =
    "usage: jam_verify --targets TARGETS.tsv [--points POINTS.tsv] [--zero ZERO.tsv]\n"
    "                  [--muscale MUSCALE.tsv] [--alt LABEL=ZERO.tsv,MUSCALE.tsv]...\n"
    "                  [--tsv OUT.tsv] [--strict]\n"
    "Compare the scene tables (docs/FORMATS.md 4-6) with the paper's numbers.\n"
    "  -t, --targets FILE    paper_targets/targets.tsv (required)\n"
    "  -p, --points FILE     points.tsv   (targets with table = points)\n"
    "  -z, --zero FILE       zero.tsv     (table = zero)\n"
    "  -m, --muscale FILE    muscale.tsv  (table = muscale)\n"
    "  -a, --alt L=Z,M       also show zero/muscale targets on the tables Z, M\n"
    "                        (labelled L; shown, not counted; up to 4)\n"
    "  -o, --tsv FILE        write the verdict table as TSV too\n"
    "  -s, --strict          also exit 1 on UNRESOLVED or NOT CHECKED\n"
    "  -h, --help            this text\n"
    "Verdict, with ours x +- e, the paper's v +- t, sigma = sqrt(t^2 + e^2):\n"
    "  FAIL         |x - v| > 2 sigma, whatever e is, or the fit was refused\n"
    "               because the data contradict its law\n"
    "  PASS         |x - v| <= 2 sigma and e <= t\n"
    "  UNRESOLVED   |x - v| <= 2 sigma but e > t, or no error bar, or the\n"
    "               fit's exponent is not determined\n"
    "  NOT CHECKED  the scene has no data for it (no table, no row in range,\n"
    "               too few points for the fit), with the reason\n"
    "A target with counted = no in TARGETS.tsv (the marginal line under the\n"
    "counting rules of n_m other than the counted one) is judged and printed,\n"
    "marked '(shown, not counted)', and left out of the counts and the exit.\n"
    "Last line: 'verify: N passed, M failed, K unresolved, J not checked'\n"
    "(counted targets only).\n"
    "exit: 0 nothing failed, 1 a target failed (or, with --strict, was\n"
    "      unresolved or not checked), 2 usage, 3 bad input (garbled targets\n"
    "      file, missing column, table that does not parse), 4 a file cannot\n"
    "      be read or written, 8 out of memory.\n";

/* The command line. */
typedef struct {
    const char *targets_path, *tsv_path;
    jam_verify_tables main_set, alt[JAM_VERIFY_MAXALT];
    int nalt, strict;
} verify_args;

static void free_alts(verify_args *a)
{
    for (int k = 0; k < a->nalt; k++) jam_verify_tables_free(&a->alt[k]);
}

/* Read the command line into A: -1 when it is good, else the exit code. */
static int read_args(int argc, char **argv, verify_args *a)
{
    static const struct option opts[] = {
        {"targets", required_argument, NULL, 't'},
        {"points", required_argument, NULL, 'p'},
        {"zero", required_argument, NULL, 'z'},
        {"muscale", required_argument, NULL, 'm'},
        {"alt", required_argument, NULL, 'a'},
        {"tsv", required_argument, NULL, 'o'},
        {"strict", no_argument, NULL, 's'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    memset(a, 0, sizeof *a);
    int c;
    jam_status st = JAM_OK;
    while (!st && (c = getopt_long(argc, argv, "t:p:z:m:a:o:sh", opts, NULL)) != -1) {
        switch (c) {
        case 't': a->targets_path = optarg; break;
        case 'p': a->main_set.path[JAM_TABLE_POINTS] = optarg; break;
        case 'z': a->main_set.path[JAM_TABLE_ZERO] = optarg; break;
        case 'm': a->main_set.path[JAM_TABLE_MUSCALE] = optarg; break;
        case 'a':
            if (a->nalt == JAM_VERIFY_MAXALT)
                st = JAM_FAIL(JAM_ERR_USAGE, "--alt: at most %d", JAM_VERIFY_MAXALT);
            else   /* counted: freed by free_alts */
                st = jam_verify_tables_parse_alt(optarg, &a->alt[a->nalt++]);
            break;
        case 'o': a->tsv_path = optarg; break;
        case 's': a->strict = 1; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (st) {
        fprintf(stderr, "jam_verify: error: %s\n", jam_last_error());
        free_alts(a);
        return jam_exit_code(st);
    }
    if (!a->targets_path || optind < argc) {
        fprintf(stderr, "jam_verify: error: %s\n",
                !a->targets_path ? "missing --targets FILE" : "unexpected argument");
        fputs(usage_text, stderr);
        free_alts(a);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    return -1;
}

/* Every target judged on the main tables and on each --alt set: the table
 * on stdout (and as TSV), the counted verdicts into COUNT. */
static jam_status verify(verify_args *a, int count[4])
{
    jam_target_list tl = {0};
    jam_verify_result *res[1 + JAM_VERIFY_MAXALT] = {0};
    const int nalt = a->nalt;
    jam_status st = jam_targets_read(a->targets_path, &tl);
    if (!st) st = jam_verify_tables_load(&a->main_set);
    for (int k = 0; k < nalt && !st; k++) st = jam_verify_tables_load(&a->alt[k]);
    for (int k = 0; k <= nalt && !st; k++)
        if (!(res[k] = calloc((size_t)tl.n, sizeof *res[k])))
            st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    /* Evaluate all before printing, so that a bad-input error prints no
     * partial verdict list that could be mistaken for a result. */
    if (!st) st = jam_verify_evaluate_all(&tl, &a->main_set, res[0]);
    for (int k = 0; k < nalt && !st; k++)
        st = jam_verify_evaluate_all(&tl, &a->alt[k], res[1 + k]);
    const jam_verify_result *const *ares = (const jam_verify_result *const *)(res + 1);
    if (!st && a->tsv_path)
        st = jam_verify_write_tsv(a->tsv_path, &tl, res[0], nalt, a->alt, ares);
    if (!st) {
        printf("jam_verify: %d targets from %s\n", tl.n, a->targets_path);
        jam_verify_print(stdout, &tl, res[0], nalt, a->alt, ares);
        jam_verify_count(tl.n, res[0], count);
    }
    for (int k = 0; k <= nalt; k++) free(res[k]);
    jam_verify_tables_free(&a->main_set);
    free_alts(a);
    jam_targets_free(&tl);
    return st;
}

int main(int argc, char **argv)
{
    verify_args a;
    int rc = read_args(argc, argv, &a);
    if (rc >= 0) return rc;
    int count[4] = {0, 0, 0, 0};
    jam_status st = verify(&a, count);
    if (st) {
        fprintf(stderr, "jam_verify: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    printf("verify: %d passed, %d failed, %d unresolved, %d not checked\n",
           count[JAM_V_PASS], count[JAM_V_FAIL], count[JAM_V_UNRESOLVED],
           count[JAM_V_NOT_CHECKED]);
    int bad = count[JAM_V_FAIL] > 0 ||
              (a.strict && (count[JAM_V_UNRESOLVED] > 0 || count[JAM_V_NOT_CHECKED] > 0));
    return bad ? 1 : 0;
}
