/* jam_extract — per-packing contact statistics (docs/FORMATS.md §2):
 * weak-force cut, iterative rattler removal, z, n_m, phi_pR, phi_mR and the
 * normalised network forces, into a jam-stats HDF5 file and a one-row TSV.
 * The analysis itself lives in src/analysis/contact_stats.c. */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "parse_num.h"
#include "contact_stats.h"
#include "packing.h"
#include "relpath.h"
#include "scene.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

static const char *usage_text =
    "usage: jam_extract PACKING.h5 -o STATS.h5 [--tsv STATS.tsv] [options]\n"
    "Analyse one packing (docs/MODEL.md, 'Definitions'): contacts with\n"
    "F_n < WEAK_CUT <F_n> (mean over all contacts, before any removal) are\n"
    "broken; particles with fewer than ZMIN contacts to non-removed particles\n"
    "are removed repeatedly until nothing changes (rattlers); then N_i, N_c,\n"
    "z = 2N_c/N_i, n_m, phi_pR, phi_mR and the mobilisation m = |F_t|/(mu F_n)\n"
    "of every network contact (undefined at mu = 0: N_m = n_m = 0), and n_m\n"
    "by every counting rule: m >= 1 - eps for eps = 1e-8 1e-6 1e-4 1e-2 3e-2,\n"
    "and the jump of C(m) at m = 1 extrapolated from 0.2 <= m <= 0.9.\n"
    "  -o, --output STATS.h5   jam-stats HDF5 file (required; atomic)\n"
    "  -t, --tsv STATS.tsv     one-row table, columns of FORMATS.md 2 (atomic)\n"
    "  -r, --realization R     realization index, an integer >= 0 (default:\n"
    "                          the packing's parameter 'realization', else -1)\n"
    "  -w, --weak-cut X        relative weak-force cut (default 1e-3)\n"
    "  -z, --zmin K            rattler rule: fewer than K contacts (default 2)\n"
    "      --iso-tol T         slack of the check z >= 3 + n_m (z >= 4 at\n"
    "                          mu = 0) beyond the exact periodic-box slack\n"
    "                          2/N_i (4/N_i); default 0.005\n"
    "  -h, --help              this text\n"
    "A failed isostaticity check, m above the Coulomb cone, mu = 0 and a\n"
    "non-converged packing are reported as warnings on stderr (exit 0).\n"
    "exit: 0 ok, 2 usage, 3 bad input (a bad option value; not a jam-packing\n"
    "      file, wrong version, truncated/corrupt, bad values), 4 I/O error,\n"
    "      8 out of memory.\n"
    "On any error no output file is left behind.\n";

static void warnings(const char *in, const jam_contact_stats *st)
{
    if (!st->converged)
        fprintf(stderr, "jam_extract: warning: %s: packing did not converge "
                "(kept, flagged converged = 0)\n", in);
    if (st->n_i == 0)
        fprintf(stderr, "jam_extract: warning: %s: no interacting particles "
                "left after rattler removal (z, n_m are nan)\n", in);
    if (!st->mobilisation_defined)
        fprintf(stderr, "jam_extract: note: %s: mu = 0, mobilisation m is "
                "undefined: N_m = n_m = 0, m and ft_mu_norm are nan\n", in);
    if (st->mobilisation_defined && st->jump_why[0])
        fprintf(stderr, "jam_extract: note: %s: jump of C(m) at m = 1 undefined "
                "(jump, n_m_jump nan): %s\n", in, st->jump_why);
    if (st->n_over_cone > 0)
        fprintf(stderr, "jam_extract: warning: %s: %d network contacts have "
                "m > 1 (max m = %.12g): Coulomb condition violated\n",
                in, st->n_over_cone, st->max_m);
    if (!st->iso_ok)
        fprintf(stderr, "jam_extract: warning: %s: generalised isostaticity "
                "violated: z = %.6f < z_iso = %.6f (n_m = %.6f, N_i = %d, "
                "margin %.3g, tolerance %.3g + %s/N_i)\n", in, st->z,
                st->iso_bound, st->n_m, st->n_i, st->iso_margin, st->par.iso_tol,
                st->mobilisation_defined ? "2" : "4");
}

static jam_status run(const char *in, const char *out, const char *tsv,
                      const jam_contact_stats_params *par, int have_real, long real)
{
    jam_packing pk;
    jam_contact_stats st;
    memset(&st, 0, sizeof st);

    jam_status s = jam_packing_read(in, &pk);
    if (s)
        return s;
    if (!have_real) {
        const char *v = jam_packing_meta_get(&pk.meta, "realization");
        real = -1;
        if (v && !jam_parse_long(v, &real)) {
            s = JAM_FAIL(JAM_ERR_INPUT, "%s: parameter realization = '%s' is not "
                         "an integer", in, v);
            goto done;
        }
    }
    s = jam_contact_stats_analyse(&pk, par, real, in, &st);
    if (s)
        goto done;
    /* The table is committed first and the HDF5 file (the Make target) last,
     * and the table is removed again if the HDF5 file cannot be written: a
     * kill or an error never leaves the target without its table. */
    if (tsv && (s = jam_contact_stats_write_tsv(tsv, in, jam_code_version(), &st)) != JAM_OK)
        goto done;
    /* the packing as seen from the statistics' folder: not where the data
     * folder lies (FORMATS.md 2) */
    char in_rel[PATH_MAX];
    s = jam_contact_stats_write(out, &st, jam_relpath(in, out, in_rel, sizeof in_rel));
    if (s) {
        if (tsv)
            unlink(tsv);
        goto done;
    }
    warnings(in, &st);
done:
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
    return s;
}

int main(int argc, char **argv)
{
    enum { OPT_ISO_TOL = 1000 };
    static const struct option opts[] = {
        {"output", required_argument, NULL, 'o'},
        {"tsv", required_argument, NULL, 't'},
        {"realization", required_argument, NULL, 'r'},
        {"weak-cut", required_argument, NULL, 'w'},
        {"zmin", required_argument, NULL, 'z'},
        {"iso-tol", required_argument, NULL, OPT_ISO_TOL},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    /* Library code reports errors as values; GSL must not abort instead. */
    gsl_set_error_handler_off();
    jam_contact_stats_params par = jam_contact_stats_defaults();
    const char *out = NULL, *tsv = NULL;
    int have_real = 0;
    long real = -1, zmin = 0;
    double num = 0;
    jam_status st = JAM_OK;
    int c;
    while ((c = getopt_long(argc, argv, "o:t:r:w:z:h", opts, NULL)) != -1) {
        switch (c) {
        case 'o': out = optarg; break;
        case 't': tsv = optarg; break;
        /* a bad number is bad input (exit 3), named with its option */
        case 'r':
            st = jam_scene_parse_arg("--realization", "realization", optarg, &num);
            real = (long)num;
            have_real = 1;
            break;
        case 'w': st = jam_parse_option_double("--weak-cut", optarg, 0, HUGE_VAL, &par.weak_cut); break;
        case 'z':
            st = jam_parse_option_long("--zmin", optarg, 0, 64, &zmin);
            par.z_min = (int)zmin;
            break;
        case OPT_ISO_TOL: st = jam_parse_option_double("--iso-tol", optarg, 0, HUGE_VAL, &par.iso_tol); break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
        if (st) {
            fprintf(stderr, "jam_extract: error: %s\n", jam_last_error());
            return jam_exit_code(st);
        }
    }
    const char *why = NULL;
    if (!out)
        why = "missing -o STATS.h5";
    else if (optind >= argc)
        why = "no input packing";
    else if (argc - optind > 1)
        why = "exactly one input packing expected";
    else if (strcmp(out, argv[optind]) == 0 || (tsv && strcmp(tsv, argv[optind]) == 0) ||
             (tsv && strcmp(tsv, out) == 0))
        why = "input and outputs must be different files";
    if (why) {
        fprintf(stderr, "jam_extract: error: %s\n", why);
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    st = run(argv[optind], out, tsv, &par, have_real, real);
    if (st) {
        fprintf(stderr, "jam_extract: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
