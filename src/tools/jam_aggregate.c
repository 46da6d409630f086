/* jam_aggregate — statistics of one (mu, p) point over its realizations
 * (docs/FORMATS.md §3): POINT.tsv (mean, standard error, bootstrap 95%
 * interval), CM.tsv (pooled C(m), P(m)), SC.tsv (normalised force scatter).
 * The computation lives in src/analysis/point_stats.c, the tables in
 * src/analysis/aggregate.c. */
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "aggregate.h"
#include "parse_num.h"
#include "point_stats.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_aggregate -o POINT.tsv [--cm CM.tsv] [--scatter SC.tsv]\n"
    "                     [options] STATS.h5...\n"
    "Aggregate the jam-stats files of one (mu, p) point. Only converged\n"
    "packings are used; the others are counted (n_dropped) and named on\n"
    "stderr and in POINT.tsv. All inputs must share mu, p_target and the\n"
    "analysis parameters. Inputs are ordered by (realization, path), so the\n"
    "outputs do not depend on the command-line order.\n"
    "  -o, --output POINT.tsv  one row: mu p_target n_real n_dropped, then X X_se\n"
    "                          X_lo X_hi for X in z n_m phi_pR phi_mR\n"
    "                          rattler_fraction pressure, and n_m by every\n"
    "                          counting rule: n_m_e1e-8 n_m_e1e-6 n_m_e1e-4\n"
    "                          n_m_e1e-2 n_m_e3e-2 n_m_jump (required)\n"
    "  -c, --cm CM.tsv         pooled C(m) and P(m): m C P\n"
    "  -s, --scatter SC.tsv    fn ft_mu samples of every network contact\n"
    "  -b, --bootstrap B       bootstrap replicates (default 2000)\n"
    "  -S, --seed S            gsl mt19937 seed of the bootstrap (default 2007)\n"
    "      --bins N            regular bins of C(m), P(m) on [0,1] (default 200;\n"
    "                          the last one is split at 1 - nm_eps)\n"
    "      --scatter-max M     keep at most M scatter samples, evenly strided\n"
    "                          over all packings (default 0: all)\n"
    "  -h, --help              this text\n"
    "All outputs are written atomically; on error none is left behind.\n"
    "exit: 0 ok (also when every input is dropped: the row is then nan),\n"
    "      2 usage, 3 bad input (a bad option value, not a jam-stats file, wrong"
    " version,\n"
    "      truncated/corrupt, mixed mu/p_target/parameters, repeated\n"
    "      realization), 4 I/O error, 8 out of memory.\n";

/* What the outputs hold that a reader of the log should know. */
static void notes(int n, const jam_point_stats *pt)
{
    for (int i = 0; i < pt->n_dropped; i++)
        fprintf(stderr, "jam_aggregate: note: dropped %s (not converged)\n", pt->dropped[i]);
    if (pt->n_real == 0)
        fprintf(stderr, "jam_aggregate: warning: no converged realization among "
                "%d inputs (mu = %g, p = %g): statistics are nan\n", n, pt->mu, pt->p_target);
    if (!pt->mobilisation_defined)
        fprintf(stderr, "jam_aggregate: note: mu = 0, mobilisation undefined: "
                "C, P and ft_mu are nan\n");
}

/* What is wrong with the files named: the output OUT (required), the
 * optional CM and SC, the NIN inputs IN; NULL when nothing is. */
static const char *wrong_files(const char *out, const char *cm, const char *sc, int nin,
                               char **in)
{
    if (!out) return "missing -o POINT.tsv";
    if (nin <= 0) return "no input stats files";
    if ((cm && (!strcmp(cm, out) || (sc && !strcmp(cm, sc)))) || (sc && !strcmp(sc, out)))
        return "the outputs must be different files";
    for (int i = 0; i < nin; i++)
        if (!strcmp(in[i], out) || (cm && !strcmp(in[i], cm)) || (sc && !strcmp(in[i], sc)))
            return "an output is also an input";
    return NULL;
}

int main(int argc, char **argv)
{
    enum { OPT_BINS = 1000, OPT_SCMAX };
    static const struct option opts[] = {
        {"output", required_argument, NULL, 'o'},
        {"cm", required_argument, NULL, 'c'},
        {"scatter", required_argument, NULL, 's'},
        {"bootstrap", required_argument, NULL, 'b'},
        {"seed", required_argument, NULL, 'S'},
        {"bins", required_argument, NULL, OPT_BINS},
        {"scatter-max", required_argument, NULL, OPT_SCMAX},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    gsl_set_error_handler_off();   /* errors are values, GSL must not abort */
    jam_point_stats_params par = jam_point_stats_defaults();
    const char *out = NULL, *cm = NULL, *sc = NULL;
    long v = 0;
    jam_status st = JAM_OK;
    int c;
    while ((c = getopt_long(argc, argv, "o:c:s:b:S:h", opts, NULL)) != -1) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'c': cm = optarg; break;
        case 's': sc = optarg; break;
        /* a bad number is bad input (exit 3), named with its option */
        case 'b':
            st = jam_parse_option_long("--bootstrap", optarg, 1, 10000000, &v);
            par.n_boot = (int)v;
            break;
        case 'S':
            st = jam_parse_option_long("--seed", optarg, 0, LONG_MAX, &v);
            par.seed = (unsigned long)v;
            break;
        case OPT_BINS:
            st = jam_parse_option_long("--bins", optarg, 2, 100000, &v);
            par.nbins = (int)v;
            break;
        case OPT_SCMAX:
            st = jam_parse_option_long("--scatter-max", optarg, 0, LONG_MAX, &v);
            par.scatter_max = v;
            break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
        if (st) {
            fprintf(stderr, "jam_aggregate: error: %s\n", jam_last_error());
            return jam_exit_code(st);
        }
    }
    const char *why = wrong_files(out, cm, sc, argc - optind, argv + optind);
    if (why) {
        fprintf(stderr, "jam_aggregate: error: %s\n", why);
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    jam_point_stats pt;
    st = jam_aggregate_run(out, cm, sc, argc - optind, argv + optind, &par, &pt);
    if (!st) {
        notes(argc - optind, &pt);
        jam_point_stats_free(&pt);
    }
    if (st) {
        fprintf(stderr, "jam_aggregate: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
