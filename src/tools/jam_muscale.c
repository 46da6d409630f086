/* jam_muscale — the friction scaling laws of Fig. 4 of Shundyak, van Hecke
 * & van Saarloos 2007 from the zero-pressure table (docs/FORMATS.md §6):
 * the command line of src/analysis/muscale.h, which holds the laws, the choices
 * they are fitted with (recorded in the output) and the table. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>

#include "muscale.h"
#include "parse_num.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_muscale --zero ZERO.tsv -o MUSCALE.tsv [--small-mu-max M]\n"
    "                   [--large-mu-min M] [--c-mu-max M] [--plateau-mu-min M]\n"
    "Fit the friction scaling laws of Fig. 4 to the p -> 0 values z0 and\n"
    "phi_pR0 of ZERO.tsv (one row per mu, from jam_extrapolate):\n"
    "  z = z00 - A mu^a, phi = phi00 - B mu^b      for mu <= small-mu-max\n"
    "  z00 - z = C (phi00 - phi)^c                 for mu <= c-mu-max\n"
    "  z - zinf = D (phi - phiinf)^e               for large-mu-min <= mu < plateau-mu-min\n"
    "  zinf, phiinf = weighted means over mu >= plateau-mu-min (error scaled\n"
    "  by sqrt(chi2/dof) if that exceeds 1)\n"
    "Point errors z0_se, phi_pR0_se; standard errors from the covariance,\n"
    "scaled by sqrt(chi2/dof) when that exceeds 1; the errors of z00, phi00,\n"
    "zinf, phiinf are propagated into c and e.  Points with a deviation on the\n"
    "wrong side of the limit cannot lie on a power law and are left out of (c)\n"
    "and (d) (counts recorded).  Each law's outcome is the column a_fit, b_fit,\n"
    "c_fit, inf_fit, e_fit: 1 ok, 0 no data, -1 refused (the data contradict\n"
    "its form), -2 undetermined; the reason is the comment '<law>_fit: ...'.\n"
    "  --zero FILE            zero-pressure table (FORMATS.md §5)\n"
    "  -o, --output FILE      mu-scaling table (FORMATS.md §6)\n"
    "  --small-mu-max M       default 0.1\n"
    "  --c-mu-max M           default 1\n"
    "  --large-mu-min M       default 1\n"
    "  --plateau-mu-min M     default 100\n"
    "  -h, --help             this text\n"
    "exit: 0 ok, 2 usage, 3 bad input, 4 I/O error, 5 numerical failure,\n"
    "      8 out of memory\n";

int main(int argc, char **argv)
{
    enum { O_ZERO = 256, O_SMALL, O_LARGE, O_CMAX, O_PLAT };
    static const struct option opts[] = {
        {"zero", required_argument, NULL, O_ZERO},
        {"output", required_argument, NULL, 'o'},
        {"small-mu-max", required_argument, NULL, O_SMALL},
        {"large-mu-min", required_argument, NULL, O_LARGE},
        {"c-mu-max", required_argument, NULL, O_CMAX},
        {"plateau-mu-min", required_argument, NULL, O_PLAT},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    jam_muscale_params o = jam_muscale_defaults();
    const char *zero = NULL, *out = NULL;
    jam_status st = JAM_OK;
    int c;
    while (!st && (c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case O_ZERO: zero = optarg; break;
        case 'o': out = optarg; break;
        case O_SMALL:
            st = jam_parse_option_double("--small-mu-max", optarg, 1e-300, HUGE_VAL,
                                         &o.small_mu_max);
            break;
        case O_LARGE:
            st = jam_parse_option_double("--large-mu-min", optarg, 1e-300, HUGE_VAL,
                                         &o.large_mu_min);
            break;
        case O_CMAX:
            st = jam_parse_option_double("--c-mu-max", optarg, 1e-300, HUGE_VAL,
                                         &o.c_mu_max);
            break;
        case O_PLAT:
            st = jam_parse_option_double("--plateau-mu-min", optarg, 1e-300, HUGE_VAL,
                                         &o.plateau_mu_min);
            break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!st && (!zero || !out || optind < argc)) {
        fprintf(stderr, "jam_muscale: error: %s\n",
                optind < argc ? "unexpected argument" : "--zero and -o are required");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!st) st = jam_muscale_write(zero, &o, out);
    if (st) {
        fprintf(stderr, "jam_muscale: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
