/* jam_aggregate — statistics of one (mu, p) point over its realizations
 * (pipeline/FORMATS.md §3): POINT.tsv (mean, standard error, bootstrap 95%
 * interval), CM.tsv (pooled C(m), P(m)), SC.tsv (normalised force scatter).
 * The computation lives in src/lib/point_stats.c. */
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
#include "point_stats.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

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
    "                          rattler_fraction pressure (required)\n"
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
    "      2 usage, 3 bad input (a bad option value, not a jam-stats file, wrong version,\n"
    "      truncated/corrupt, mixed mu/p_target/parameters, repeated\n"
    "      realization), 4 I/O error, 8 out of memory.\n";

static void provenance(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt)
{
    jam_tsv_comment(w, "tool: jam_aggregate");
    jam_tsv_comment(w, "code_version: %s", jam_code_version());
    for (int i = 0; i < n; i++)
        jam_tsv_input(w, "inputs", in[i], "");
    for (int i = 0; i < pt->n_dropped; i++)
        jam_tsv_input(w, "dropped", pt->dropped[i], " (not converged)");
    jam_tsv_comment(w, "analysis: weak_cut %.10g, z_min %d, nm_eps %.10g",
                    pt->weak_cut, pt->z_min, pt->nm_eps);
}

/* Split "unit, meaning" into its two parts. */
static void split_doc(const char *doc, char *unit, size_t nu, const char **meaning)
{
    const char *comma = strstr(doc, ", ");
    size_t len = comma ? (size_t)(comma - doc) : 0;
    if (len >= nu)
        len = nu - 1;
    memcpy(unit, doc, len);
    unit[len] = '\0';
    *meaning = comma ? comma + 2 : doc;
}

enum { NPOINT = 4 + 4 * JAM_PS_NX };

static void write_point(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt,
                        const jam_point_stats_params *par)
{
    static char names[NPOINT][64], docs[NPOINT][256];
    const char *np[NPOINT], *dp[NPOINT];
    provenance(w, n, in, pt);
    jam_tsv_comment(w, "bootstrap: %d replicates of the used realizations "
                    "(resampled with replacement, paired across columns), "
                    "percentile 95%% interval, gsl mt19937 seed %lu",
                    par->n_boot, par->seed);
    const char *fixed[4][2] = {
        {"mu", "1, Coulomb friction coefficient"},
        {"p_target", "E<d>, target pressure p/(E<d>)"},
        {"n_real", "1, converged realizations used"},
        {"n_dropped", "1, non-converged realizations left out (named above)"}};
    for (int k = 0; k < 4; k++) {
        snprintf(names[k], sizeof names[k], "%s", fixed[k][0]);
        snprintf(docs[k], sizeof docs[k], "%s", fixed[k][1]);
    }
    for (int j = 0; j < JAM_PS_NX; j++) {
        char unit[32];
        const char *meaning;
        split_doc(jam_point_stats_x_doc[j], unit, sizeof unit, &meaning);
        const char *x = jam_point_stats_x_name[j];
        int b = 4 + 4 * j;
        snprintf(names[b], sizeof names[b], "%s", x);
        snprintf(docs[b], sizeof docs[b], "%s, mean over used realizations of: %s",
                 unit, meaning);
        snprintf(names[b + 1], sizeof names[b + 1], "%s_se", x);
        snprintf(docs[b + 1], sizeof docs[b + 1],
                 "%s, standard error of the mean of %s (sd/sqrt(n_real); nan if n_real < 2)",
                 unit, x);
        snprintf(names[b + 2], sizeof names[b + 2], "%s_lo", x);
        snprintf(docs[b + 2], sizeof docs[b + 2],
                 "%s, bootstrap 2.5%% percentile of the mean of %s", unit, x);
        snprintf(names[b + 3], sizeof names[b + 3], "%s_hi", x);
        snprintf(docs[b + 3], sizeof docs[b + 3],
                 "%s, bootstrap 97.5%% percentile of the mean of %s", unit, x);
    }
    for (int k = 0; k < NPOINT; k++) {
        np[k] = names[k];
        dp[k] = docs[k];
    }
    jam_tsv_columns(w, NPOINT, np, dp);
    double row[NPOINT] = {pt->mu, pt->p_target, pt->n_real, pt->n_dropped};
    for (int j = 0; j < JAM_PS_NX; j++) {
        row[4 + 4 * j] = pt->x[j].mean;
        row[5 + 4 * j] = pt->x[j].se;
        row[6 + 4 * j] = pt->x[j].lo;
        row[7 + 4 * j] = pt->x[j].hi;
    }
    jam_tsv_row(w, row);
}

static void write_cm(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt)
{
    provenance(w, n, in, pt);
    jam_tsv_comment(w, "pooled: %ld network contacts of %d used realizations, "
                    "%ld with m >= 1 - nm_eps", pt->n_pooled, pt->n_real, pt->n_m_pooled);
    if (!pt->mobilisation_defined)
        jam_tsv_comment(w, "mobilisation undefined at mu = 0: C and P are nan");
    jam_tsv_comment(w, "grid: %d regular bins on [0, 1), the last one ending at "
                    "1 - nm_eps, then one bin [1 - nm_eps, 1] of the fully "
                    "mobilised contacts (m above 1 by rounding counted there)",
                    jam_point_stats_cm_rows(pt) - 1);
    const char *names[3] = {"m", "C", "P"};
    const char *docs[3] = {
        "1, upper edge of the bin of mobilisation m = |F_t|/(mu F_n); the row "
            "m = 1 - nm_eps closes the non-mobilised part, the row m = 1 the "
            "fully mobilised bin",
        "1, cumulative distribution: fraction of pooled network contacts with "
            "mobilisation below m (C = 1 - N_m/N_c at m = 1 - nm_eps, 1 at m = 1)",
        "1, probability density of m in the bin ending at m (the last bin has "
            "width nm_eps, so its P is the mobilised fraction / nm_eps)"};
    jam_tsv_columns(w, 3, names, docs);
    for (int k = 0; k < jam_point_stats_cm_rows(pt); k++) {
        double row[3];
        jam_point_stats_cm_row(pt, k, &row[0], &row[1], &row[2]);
        jam_tsv_row(w, row);
    }
}

static void write_scatter(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt)
{
    provenance(w, n, in, pt);
    jam_tsv_comment(w, "samples: %ld of %ld network contacts%s", pt->n_scatter,
                    pt->scatter_total,
                    pt->n_scatter < pt->scatter_total ? " (evenly strided)" : "");
    const char *names[2] = {"fn", "ft_mu"};
    const char *docs[2] = {
        "1, F_n / <F_n>, <F_n> over the network contacts of the same packing",
        "1, signed F_t / (mu <F_n>) (nan at mu = 0); the Coulomb cone is |ft_mu| = fn"};
    jam_tsv_columns(w, 2, names, docs);
    for (long k = 0; k < pt->n_scatter; k++) {
        double row[2] = {pt->sc_fn[k], pt->sc_ft[k]};
        jam_tsv_row(w, row);
    }
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static jam_status run(const char *out, const char *cm, const char *sc, int n,
                      char **argin, const jam_point_stats_params *par)
{
    /* The provenance lists the inputs sorted, so that, like the numbers, the
     * bytes of every output do not depend on the command-line order. */
    char **in = malloc((size_t)n * sizeof *in);
    if (!in)
        return JAM_FAIL(JAM_ERR_NOMEM, "input list");
    memcpy(in, argin, (size_t)n * sizeof *in);
    qsort(in, (size_t)n, sizeof *in, cmp_str);
    jam_point_stats pt;
    jam_tsv_writer w[3];
    const char *paths[3] = {out, cm, sc};
    memset(w, 0, sizeof w);
    jam_status s = jam_point_stats_aggregate(n, (const char *const *)in, par, &pt);
    if (s) {
        free(in);
        return s;
    }
    for (int k = 0; k < 3 && !s; k++) {
        if (!paths[k])
            continue;
        if ((s = jam_tsv_open(&w[k], paths[k])) != JAM_OK)
            break;
        if (k == 0) write_point(&w[k], n, in, &pt, par);
        if (k == 1) write_cm(&w[k], n, in, &pt);
        if (k == 2) write_scatter(&w[k], n, in, &pt);
    }
    /* Commit only when all are staged; if a later commit fails, remove the
     * earlier ones so that no partial set of outputs is left. */
    int committed = 0;
    for (int k = 0; k < 3 && !s; k++) {
        if (!paths[k])
            continue;
        if ((s = jam_tsv_commit(&w[k])) != JAM_OK)
            for (int q = 0; q < k; q++)
                if (paths[q] && (committed & (1 << q)))
                    unlink(paths[q]);
        committed |= 1 << k;
    }
    for (int k = 0; k < 3; k++)
        if (w[k].tmp)
            jam_tsv_abort(&w[k]);
    if (!s) {
        for (int i = 0; i < pt.n_dropped; i++)
            fprintf(stderr, "jam_aggregate: note: dropped %s (not converged)\n",
                    pt.dropped[i]);
        if (pt.n_real == 0)
            fprintf(stderr, "jam_aggregate: warning: no converged realization among "
                    "%d inputs (mu = %g, p = %g): statistics are nan\n", n, pt.mu,
                    pt.p_target);
        if (!pt.mobilisation_defined)
            fprintf(stderr, "jam_aggregate: note: mu = 0, mobilisation undefined: "
                    "C, P and ft_mu are nan\n");
    }
    jam_point_stats_free(&pt);
    free(in);
    return s;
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
    const char *why = NULL;
    if (!out)
        why = "missing -o POINT.tsv";
    else if (optind >= argc)
        why = "no input stats files";
    else if ((cm && (!strcmp(cm, out) || (sc && !strcmp(cm, sc)))) ||
             (sc && !strcmp(sc, out)))
        why = "the outputs must be different files";
    for (int i = optind; i < argc && !why; i++)
        if (!strcmp(argv[i], out) || (cm && !strcmp(argv[i], cm)) ||
            (sc && !strcmp(argv[i], sc)))
            why = "an output is also an input";
    if (why) {
        fprintf(stderr, "jam_aggregate: error: %s\n", why);
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    st = run(out, cm, sc, argc - optind, argv + optind, &par);
    if (st) {
        fprintf(stderr, "jam_aggregate: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
