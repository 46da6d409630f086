/* jam_protocol_trend — d = z - 3 - n_m, z, n_m and phi_+R per decade of a
 * protocol parameter (`make protocol`: the inflation rate omega0, the
 * drag), from a paired table of jam_protocol_table.  The model and its
 * caveats: src/studies/protocol_trend.h. */
#include <getopt.h>
#include <stdio.h>

#include "protocol_trend.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_protocol_trend -o OUT.tsv --x COLUMN TABLE.tsv\n"
    "Per (mu, p) of TABLE (a paired jam_protocol_table table, e.g. rate.tsv):\n"
    "the change of d, z, n_m and phi_pR per decade of COLUMN (omega0,\n"
    "damp_final), a weighted least-squares line through 0 of the paired\n"
    "differences from the reference (its row: every difference exactly 0)\n"
    "against log10(COLUMN / its reference value); error scaled by\n"
    "sqrt(chi2/dof) when that exceeds 1.\n"
    "  -o, --output OUT   the table (written atomically)\n"
    "  -x, --x COLUMN     the parameter's column in TABLE\n"
    "exit: 0 ok, 2 usage, 3 bad input (names the file and the problem),\n"
    "      4 I/O error, 8 out of memory; nothing is written on error\n";

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"output", required_argument, NULL, 'o'}, {"x", required_argument, NULL, 'x'},
        {"help", no_argument, NULL, 'h'},         {NULL, 0, NULL, 0},
    };
    const char *out = NULL, *xcol = NULL;
    int c;
    while ((c = getopt_long(argc, argv, "o:x:h", opts, NULL)) != -1) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'x': xcol = optarg; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!out || !xcol || optind != argc - 1) {
        fprintf(stderr, "jam_protocol_trend: error: %s\n",
                !out ? "missing -o OUT" : !xcol ? "missing --x COLUMN" : "expected one TABLE");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    jam_status st = jam_protocol_trend_write(argv[optind], xcol, out);
    if (st) {
        fprintf(stderr, "jam_protocol_trend: error (%s): %s\n", jam_status_name(st), jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
