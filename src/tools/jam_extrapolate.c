/* jam_extrapolate — p -> 0 extrapolation per friction coefficient
 * (docs/FORMATS.md §5; the lines of Fig. 3d-f and the black squares of
 * Fig. 1 of Shundyak, van Hecke & van Saarloos 2007): the command line of
 * src/analysis/extrapolate.h, which holds the model, the exponents, the
 * grouping of the realizations and the table. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "extrapolate.h"
#include "parse_num.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_extrapolate --points POINTS.tsv --realizations REAL.tsv -o ZERO.tsv\n"
    "                       [--law hertz|linear] [--range rule|all] [--p-max P]\n"
    "                       [--boot N] [--seed S]\n"
    "Extrapolate z, n_m, phi_pR, phi_mR and dml = z - 3 - n_m, and n_m_<rule>,\n"
    "dml_<rule> for every counting rule of n_m (e1e-8 e1e-6 e1e-4 e1e-2 e3e-2\n"
    "jump; X0 is written X_0 where X ends in a digit) to p -> 0 for every\n"
    "mu of POINTS.tsv: X(p) = X0 + amp p^beta, beta fixed by the law (hertz 1/3,\n"
    "phi_pR 2/3; linear 1/2), least squares over the converged realizations of\n"
    "REAL.tsv (src/analysis/p0fit.h).  X0_se is the 95% half-width / 1.96, the larger\n"
    "of the Student-t least-squares error and the bootstrap over realizations.\n"
    "  --points FILE        scene point table (FORMATS.md §3/§4)\n"
    "  --realizations FILE  scene per-packing table (FORMATS.md §2/§4)\n"
    "  -o, --output FILE    zero-pressure table (FORMATS.md §5)\n"
    "  --law hertz|linear   contact law of the scene (default hertz)\n"
    "  --range rule|all     rule (default): the longest run of lowest pressures\n"
    "                       (>= 3) whose lack-of-fit p-value is >= 0.01; all:\n"
    "                       every pressure\n"
    "  --p-max P            only points with p_target <= P are candidates\n"
    "  --boot N             bootstrap resamples (default 1000; >= 2)\n"
    "  --seed S             mt19937 base seed (default 20070101); each mu and X\n"
    "                       gets its own stream derived from S and mu\n"
    "  -h, --help           this text\n"
    "A series that cannot be extrapolated (no data, law rejected, untested) is\n"
    "written with its outcome in X_fit and its reason as a comment, never as\n"
    "a failure of the tool.\n"
    "exit: 0 ok, 2 usage, 3 bad input, 4 I/O error, 5 numerical failure,\n"
    "      8 out of memory\n";

int main(int argc, char **argv)
{
    enum { O_POINTS = 256, O_REALS, O_LAW, O_RANGE, O_BOOT, O_SEED, O_PMAX };
    static const struct option opts[] = {
        {"points", required_argument, NULL, O_POINTS},
        {"realizations", required_argument, NULL, O_REALS},
        {"output", required_argument, NULL, 'o'},
        {"law", required_argument, NULL, O_LAW},
        {"range", required_argument, NULL, O_RANGE},
        {"boot", required_argument, NULL, O_BOOT},
        {"seed", required_argument, NULL, O_SEED},
        {"p-max", required_argument, NULL, O_PMAX},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    jam_extrapolate_params o = jam_extrapolate_defaults();
    const char *points = NULL, *reals = NULL, *out = NULL;
    jam_status st = JAM_OK;
    long lv;
    int c;
    while (!st && (c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case O_POINTS: points = optarg; break;
        case O_REALS: reals = optarg; break;
        case 'o': out = optarg; break;
        case O_LAW:
            if (strcmp(optarg, "hertz") == 0) o.linear = 0;
            else if (strcmp(optarg, "linear") == 0) o.linear = 1;
            else st = JAM_FAIL(JAM_ERR_USAGE, "--law must be hertz or linear, not '%s'",
                               optarg);
            break;
        case O_RANGE:
            if (strcmp(optarg, "rule") == 0) o.all_pressures = 0;
            else if (strcmp(optarg, "all") == 0) o.all_pressures = 1;
            else st = JAM_FAIL(JAM_ERR_USAGE, "--range must be rule or all, not '%s'",
                               optarg);
            break;
        case O_BOOT:
            st = jam_parse_option_long("--boot", optarg, 2, 100000000, &o.boot);
            break;
        case O_SEED:
            st = jam_parse_option_long("--seed", optarg, 0, 4294967295L, &lv);
            o.seed = (unsigned long)lv;
            break;
        case O_PMAX:
            st = jam_parse_option_double("--p-max", optarg, 1e-300, HUGE_VAL, &o.p_max);
            break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!st && (!points || !reals || !out || optind < argc)) {
        fprintf(stderr, "jam_extrapolate: error: %s\n",
                optind < argc ? "unexpected argument"
                              : "--points, --realizations and -o are required");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!st) st = jam_extrapolate_write(points, reals, &o, out);
    if (st) {
        fprintf(stderr, "jam_extrapolate: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
