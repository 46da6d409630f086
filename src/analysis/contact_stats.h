/* contact_stats.h — the per-packing analysis of docs/MODEL.md, 'Definitions',
 * and its self-describing HDF5 file (format "jam-stats", version 4;
 * FORMATS.md §2).
 *
 * Order of the analysis (it matters, see docs/MODEL.md, 'Definitions'):
 *   1. <F_n>_all = mean normal force over ALL contacts of the packing;
 *   2. weak contacts: F_n < weak_cut * <F_n>_all (or F_n <= 0) are broken;
 *   3. rattlers: repeatedly remove particles with fewer than z_min remaining
 *      contacts to non-removed particles until nothing changes (the result is
 *      the z_min-core of the contact graph, independent of removal order);
 *   4. network = contacts between non-rattlers: N_i, N_c, z = 2 N_c / N_i;
 *   5. phi_pR = sum_all pi R^2 / L^2, phi_mR = sum_non-rattlers pi R^2 / L^2;
 *   6. mobilisation m = |F_t| / (mu F_n) of every network contact, N_m(eps) =
 *      #{m >= 1 - eps}, n_m = N_m(nm_eps) / N_i = (z/2)(1 - C(1-)); besides
 *      the counted n_m, every counting rule of jam_contact_stats_rule_name:
 *      n_m at each eps of jam_contact_stats_eps and n_m_jump = (z/2) jump,
 *      the jump of C(m) at m = 1 extrapolated from 0.2 <= m <= 0.9
 *      (jump_fit.h);
 *   7. generalised isostaticity check (2D): z >= z_iso, z_iso = 3 + n_m
 *      (frictional) or 4 (mu = 0), up to the exact periodic-box slack and
 *      iso_tol: in a periodic box the 2 global translations are not
 *      constraints, so counting gives z >= z_iso - s with s = 2/N_i
 *      (frictional: 2N_c - N_m >= 3N_i - 2) or s = 4/N_i (mu = 0:
 *      N_c >= 2N_i - 2).  A failed check is a flag, not an error.
 * With mu = 0 the mobilisation is undefined: m and F_t/(mu <F_n>) are NaN,
 * N_m = n_m = 0 (every eps rule too), the jump and n_m_jump are NaN, and
 * mobilisation_defined = 0. */
#ifndef JAM_CONTACT_STATS_H
#define JAM_CONTACT_STATS_H

#include <gsl/gsl_histogram.h>

#include "packing.h"
#include "quantities.h"
#include "status.h"

#define JAM_STATS_FORMAT "jam-stats"
/* 4: the summary form (/network/m_count and m_count_bins instead of the
 * contacts, samples optional, no /particles: a file restored from a
 * results ledger); 3: every dataset (/scalars too) with a Fletcher32
 * checksum; 2: the counting rules (N_m at 1e-2 and 3e-2, n_m per rule, the
 * jump) */
#define JAM_STATS_VERSION 4

/* The fixed list of "fully mobilised" tolerances whose counts N_m are
 * reported: how much the count at m = 1 depends on eps, from the rounding
 * of the cone (1e-8) to the excess just below it (1e-2, 3e-2). */
#define JAM_CS_NEPS 5
extern const double jam_contact_stats_eps[JAM_CS_NEPS];  /* 1e-8 1e-6 1e-4 1e-2 3e-2 */
extern const char *const jam_contact_stats_eps_name[JAM_CS_NEPS]; /* "1e-8", ...      */

/* The counting rules of n_m: rule k < JAM_CS_NEPS counts m >= 1 - eps_k,
 * rule JAM_CS_RULE_JUMP is (z/2) times the extrapolated jump (jump_fit.h).
 * Names "e1e-8" ... "e3e-2", "jump": table columns n_m_<rule>, and d_<rule>
 * or dml_<rule> for z - 3 - n_m_<rule>.  The counted n_m is the rule of
 * nm_eps (1e-6 by default, rule JAM_CS_RULE_COUNTED; paper_targets/README.md
 * says why); the others are shown, not counted. */
#define JAM_CS_NRULE (JAM_CS_NEPS + 1)
#define JAM_CS_RULE_JUMP JAM_CS_NEPS
#define JAM_CS_RULE_COUNTED 1
extern const char *const jam_contact_stats_rule_name[JAM_CS_NRULE];

typedef struct {
    double weak_cut;  /* broken if F_n < weak_cut * <F_n>_all; default 1e-3 */
    int z_min;        /* rattler if fewer contacts than this; default 2     */
    double nm_eps;    /* eps of n_m (m >= 1 - eps); default 1e-6            */
    double iso_tol;   /* slack of the isostaticity check; default 0.005     */
} jam_contact_stats_params;

/* The defaults above. */
jam_contact_stats_params jam_contact_stats_defaults(void);

typedef struct {
    /* analysis parameters used (written as root attributes) */
    jam_contact_stats_params par;

    /* from the packing */
    double mu, p_target, pressure;
    int converged;
    long realization;          /* -1 if unknown                              */
    int n;                     /* N: all particles                           */
    int nc_all;                /* contacts in the packing file               */

    /* step 2 */
    double mean_fn_all;        /* <F_n> over all nc_all contacts (NaN if 0)  */
    int n_weak;                /* contacts taken as broken                   */
    /* step 3-4 */
    int rattler_rounds;        /* removal sweeps that removed something      */
    int n_i, n_c, n_rattlers;
    double z;                  /* 2 n_c / n_i (NaN if n_i = 0)               */
    double rattler_fraction;   /* 1 - n_i / n                                */
    /* step 5 */
    double phi_pR, phi_mR;
    /* step 6 */
    int mobilisation_defined;  /* 0 when mu = 0                              */
    double mean_fn;            /* <F_n> over the n_c network contacts        */
    int n_m_count[JAM_CS_NEPS];/* N_m at jam_contact_stats_eps[k]                       */
    int n_m_nm;                /* N_m at par.nm_eps                          */
    double n_m;                /* n_m_nm / n_i                               */
    double n_m_rule[JAM_CS_NRULE]; /* n_m by each counting rule (above)      */
    double jump;               /* 1 - C_fit(1-) (jump_fit.h); NaN: jump_why  */
    char jump_why[96];         /* "" or why the jump is NaN                  */
    int n_over_cone;           /* network contacts with m > 1 + 1e-9         */
    double max_m;              /* largest m (NaN if undefined or none)       */
    /* step 7 */
    double iso_bound;          /* z_iso: 3 + n_m, or 4 at mu = 0             */
    double iso_margin;         /* z - iso_bound                              */
    int iso_ok;                /* iso_margin >= -(s + iso_tol); 1 if n_i = 0 */

    /* per network contact (length n_c), in packing contact order */
    int *net_index;            /* index into the packing's contact arrays    */
    double *m;                 /* |F_t| / (mu F_n)                           */
    double *fn_norm;           /* F_n / mean_fn                              */
    double *ft_mu_norm;        /* signed F_t / (mu mean_fn)                  */
    /* per particle (length n) */
    unsigned char *rattler;    /* 1 if removed                               */

    /* The summary form of a statistics file restored from a results ledger
     * (src/studies/ledger.h): the mobilisations only as counts on the grid of
     * jam_contact_stats_mhist_alloc(m_count_bins, par.nm_eps), m_count_bins
     * + 1 of them; then net_index, m and rattler are NULL, and fn_norm,
     * ft_mu_norm too unless the record kept the Fig. 2a samples.  NULL and 0
     * in a file jam_extract wrote. */
    double *m_count;
    int m_count_bins;
} jam_contact_stats;

/* Analyse one packing.  `name` (the input file, may be NULL) names the input
 * in error messages.  realization is copied into st (pass -1 if unknown).
 * On failure *st is left empty. */
jam_status jam_contact_stats_analyse(const jam_packing *pk, const jam_contact_stats_params *par,
                          long realization, const char *name,
                          jam_contact_stats *st);
void jam_contact_stats_free(jam_contact_stats *st);

/* The per-packing table row of FORMATS.md §2 (also the /scalars names):
 * the stats quantities of quantities.h, in its order.  JAM_CS_NCOLS is their
 * number in the shipped table (the ledger's records are laid out by it;
 * test_quantities checks it); jam_contact_stats_ncols() is the table's, and
 * a row has room for that many. */
#define JAM_CS_NCOLS (20 + JAM_CS_NRULE + 1)
int jam_contact_stats_ncols(void);
const char *jam_contact_stats_col_name(int k);   /* NULL past the end */
void jam_contact_stats_row(const jam_contact_stats *st, double *row);
/* The inverse: the scalars of ST from a row (counts checked: JAM_ERR_INPUT
 * naming the column). */
jam_status jam_contact_stats_set_row(jam_contact_stats *st, const double *row);
/* The value of quantity Q (quantities.h) of a packing. */
double jam_contact_stats_value(const jam_contact_stats *st, const jam_quantity *q);

/* The /diagnostics attributes, by name: integer ones first. */
#define JAM_CS_NDIAG 10
#define JAM_CS_NDIAG_INT 6
extern const char *const jam_contact_stats_diag_name[JAM_CS_NDIAG];
void jam_contact_stats_diag(const jam_contact_stats *st, double v[JAM_CS_NDIAG]);
void jam_contact_stats_set_diag(jam_contact_stats *st, const double v[JAM_CS_NDIAG]);
/* and the one string attribute: jump_why, "" where the jump is found */
#define JAM_CS_DIAG_JUMP_REASON "jump_reason"

/* The one-row table of FORMATS.md 2 (jam_extract --tsv), written and
 * committed atomically; INPUT names the packing as the table's
 * provenance, CODE_VERSION the code that analysed it. */
jam_status jam_contact_stats_write_tsv(const char *path, const char *input,
                                       const char *code_version, const jam_contact_stats *st);

/* HDF5 file.  jam_contact_stats_write is atomic (PATH.tmp.<pid>, fsync, rename) and
 * reproducible (no object times).  `input` is recorded as provenance (the
 * packing path; may be NULL).  jam_contact_stats_read refuses other formats and
 * versions, naming the file and what it found; on failure *st is empty. */
jam_status jam_contact_stats_write(const char *path, const jam_contact_stats *st,
                        const char *input);
jam_status jam_contact_stats_read(const char *path, jam_contact_stats *st);

/* The fixed mobilisation grid.  nbins regular bins of width 1/nbins on
 * [0, 1), except that the last regular bin ends at 1 - eps, followed by one
 * bin [1 - eps, 1] that holds exactly the fully mobilised contacts (values
 * above 1, i.e. rounding past the cone, are counted there too).  So the
 * cumulative count up to the edge 1 - eps is N_c - N_m(eps): the jump of
 * C(m) at m = 1 is one bin of its own.  nbins >= 2, 0 < eps < 1/nbins. */
jam_status jam_contact_stats_mhist_alloc(int nbins, double eps, gsl_histogram **h);
/* Add the finite values of m (NaN skipped). */
void jam_contact_stats_mhist_add(gsl_histogram *h, const double *m, int n);
/* Upper edge of bin k as it should be printed (the last one prints as 1). */
double jam_contact_stats_mhist_upper(const gsl_histogram *h, size_t k);

#endif
