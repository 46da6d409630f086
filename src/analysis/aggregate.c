/* aggregate.c — the tables of one (mu, p) point (aggregate.h). */
#include "aggregate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "version.h"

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

void jam_aggregate_write_point(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt,
                               const jam_point_stats_params *par)
{
    enum { MAXCOL = 4 + 4 * JAM_QUANTITY_MAX };
    char names[MAXCOL][64], docs[MAXCOL][256];
    const char *np[MAXCOL], *dp[MAXCOL];
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int nx = jam_quantities(JAM_QT_POINT, q), ncol = 4 + 4 * nx;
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
    for (int j = 0; j < nx; j++) {
        char unit[32];
        const char *meaning;
        split_doc(q[j]->point_doc, unit, sizeof unit, &meaning);
        const char *x = q[j]->name;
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
    for (int k = 0; k < ncol; k++) {
        np[k] = names[k];
        dp[k] = docs[k];
    }
    jam_tsv_columns(w, ncol, np, dp);
    double row[MAXCOL] = {pt->mu, pt->p_target, pt->n_real, pt->n_dropped};
    for (int j = 0; j < nx; j++) {
        row[4 + 4 * j] = pt->x[j].mean;
        row[5 + 4 * j] = pt->x[j].se;
        row[6 + 4 * j] = pt->x[j].lo;
        row[7 + 4 * j] = pt->x[j].hi;
    }
    jam_tsv_row(w, row);
}

void jam_aggregate_write_cm(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt)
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

void jam_aggregate_write_scatter(jam_tsv_writer *w, int n, char **in,
                                 const jam_point_stats *pt)
{
    provenance(w, n, in, pt);
    jam_tsv_comment(w, "samples: %ld of %ld network contacts%s", pt->n_scatter,
                    pt->scatter_total,
                    pt->n_scatter < pt->scatter_total ? " (evenly strided)" : "");
    if (pt->n_pooled > pt->scatter_total)
        jam_tsv_comment(w, "not kept: the samples of %ld network contacts (statistics "
                        "restored from a results ledger, which keeps them only where "
                        "Fig. 2a uses the point)", pt->n_pooled - pt->scatter_total);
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

jam_status jam_aggregate_run(const char *out, const char *cm, const char *sc, int n,
                             char *const *argin, const jam_point_stats_params *par,
                             jam_point_stats *pt)
{
    memset(pt, 0, sizeof *pt);
    /* The provenance lists the inputs sorted, so that, like the numbers, the
     * bytes of every output do not depend on the command-line order. */
    char **in = malloc((size_t)n * sizeof *in);
    if (!in)
        return JAM_FAIL(JAM_ERR_NOMEM, "input list");
    memcpy(in, argin, (size_t)n * sizeof *in);
    qsort(in, (size_t)n, sizeof *in, cmp_str);
    jam_tsv_writer w[3];
    const char *paths[3] = {out, cm, sc};
    memset(w, 0, sizeof w);
    jam_status s = jam_point_stats_aggregate(n, (const char *const *)in, par, pt);
    if (s) {
        free(in);
        return s;
    }
    for (int k = 0; k < 3 && !s; k++) {
        if (!paths[k])
            continue;
        if ((s = jam_tsv_open(&w[k], paths[k])) != JAM_OK)
            break;
        if (k == 0) jam_aggregate_write_point(&w[k], n, in, pt, par);
        if (k == 1) jam_aggregate_write_cm(&w[k], n, in, pt);
        if (k == 2) jam_aggregate_write_scatter(&w[k], n, in, pt);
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
    if (s) jam_point_stats_free(pt);
    free(in);
    return s;
}
