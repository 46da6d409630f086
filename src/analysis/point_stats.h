/* point_stats.h — statistics of one (mu, p) point over its realizations
 * (docs/FORMATS.md §3): mean, standard error and bootstrap 95% interval
 * of the per-packing scalars, the pooled mobilisation distribution C(m),
 * P(m), and the normalised force scatter of Fig. 2a.
 *
 * Only converged packings are used; the others are counted in n_dropped and
 * named in `dropped`, never silently ignored.  All inputs must share mu,
 * p_target and the analysis parameters (weak_cut, z_min, nm_eps). */
#ifndef JAM_POINT_STATS_H
#define JAM_POINT_STATS_H

#include <gsl/gsl_histogram.h>
#include <gsl/gsl_rng.h>

#include "quantities.h"
#include "status.h"

#define JAM_PS_DEFAULT_BOOT 2000
#define JAM_PS_DEFAULT_SEED 2007UL   /* mt19937; fixed so outputs are stable */
#define JAM_PS_DEFAULT_BINS 200

typedef struct {
    int n_boot;            /* bootstrap replicates (>= 1), default 2000      */
    unsigned long seed;    /* gsl mt19937 seed, default 2007                 */
    int nbins;             /* regular bins of C(m), P(m) on [0,1]; 200       */
    long scatter_max;      /* cap on scatter samples; 0 = every contact      */
} jam_point_stats_params;

jam_point_stats_params jam_point_stats_defaults(void);

/* The aggregated scalars: the point quantities of quantities.h, in
 * POINT.tsv order (z n_m phi_pR phi_mR rattler_fraction pressure, then n_m by
 * every counting rule of contact_stats.h, n_m_e1e-8 ... n_m_e3e-2, n_m_jump,
 * from index JAM_PS_X_RULE0 on).  JAM_PS_NX is their number in the shipped
 * table (test_quantities checks it); a point holds nx of them. */
#define JAM_PS_X_RULE0 6
#define JAM_PS_NX (JAM_PS_X_RULE0 + 6)

typedef struct {
    double mean;   /* over the n values                                     */
    double se;     /* sample sd (n - 1) / sqrt(n); NaN if n < 2              */
    double lo, hi; /* bootstrap percentile interval: 2.5% and 97.5% of the
                      means of n_boot resamples (with replacement) of the n
                      realizations; NaN if n = 0 or any value is NaN        */
} jam_point_stats_summary;

/* Summaries of nx quantities x[j][0..n-1] measured on the same n
 * realizations.  Each bootstrap replicate resamples realization indices once
 * and uses them for every quantity (paired), so the RNG stream, and hence
 * every interval, does not depend on nx or on NaNs. */
jam_status jam_point_stats_summarise(int n, int nx, const double *const *x, int n_boot,
                            gsl_rng *r, jam_point_stats_summary *out);

typedef struct {
    double mu, p_target;
    double weak_cut, nm_eps;  /* analysis parameters shared by the inputs  */
    int z_min;
    int n_inputs, n_real, n_dropped;
    char **dropped;           /* n_dropped paths of non-converged inputs    */
    char **used;              /* n_real paths, in the order used            */
    int mobilisation_defined; /* 0 if mu = 0                                */
    int nx;                   /* quantities (jam_quantities(JAM_QT_POINT)) */
    jam_point_stats_summary x[JAM_QUANTITY_MAX];

    /* Pooled mobilisation of every network contact of every used packing,
     * on the grid of jam_contact_stats_mhist_alloc(nbins, nm_eps). */
    gsl_histogram *mhist;
    long n_pooled;            /* network contacts pooled                    */
    long n_m_pooled;          /* of which m >= 1 - nm_eps                   */
    /* Scatter samples F_n/<F_n>, F_t/(mu <F_n>), per-packing normalisation. */
    long n_scatter, scatter_total;
    double *sc_fn, *sc_ft;
} jam_point_stats;

/* Read the jam-stats files, check that they agree, and aggregate.  Inputs
 * are ordered by (realization, path) first, so the result does not depend
 * on the command-line order.  Errors name the offending file. */
jam_status jam_point_stats_aggregate(int n, const char *const *paths,
                            const jam_point_stats_params *par, jam_point_stats *pt);
void jam_point_stats_free(jam_point_stats *pt);

/* One row of CM.tsv per histogram bin k (0 <= k < bins): m = upper edge of
 * the bin (the last prints as 1), C = fraction of pooled contacts below it
 * (cumulative through bin k, so C = 1 on the last row and C = 1 - N_m/N_c on
 * the row m = 1 - nm_eps), P = density in the bin (count / (N_c width)); the
 * last bin has width nm_eps and holds the fully mobilised contacts. */
int jam_point_stats_cm_rows(const jam_point_stats *pt);
void jam_point_stats_cm_row(const jam_point_stats *pt, int k, double *m, double *c, double *p);

#endif
