/* extrapolate.h — the zero-pressure table of a scene (docs/FORMATS.md
 * §5; the lines of Fig. 3d-f and the black squares of Fig. 1 of Shundyak,
 * van Hecke & van Saarloos 2007): for each mu and each X in {z, n_m,
 * phi_pR, phi_mR, dml}, dml = z - 3 - n_m per packing (the distance from
 * the generalised isostaticity line),
 *   X(p) = X0 + amp p^beta, beta fixed by the contact law (Hertz: z, n_m,
 *   phi_mR, dml 1/3, phi_pR 2/3; linear springs 1/2),
 * fitted over the converged realizations with the range rule and error
 * bars of p0fit.h; X_beta_free, the same law with the exponent free on the
 * same range, checks beta (NaN with its reason when the data do not pick
 * one).  The abscissa is the target pressure p_target
 * (the controller holds the measured one to 1e-4 of it, and the point and
 * realization tables are keyed by it).
 *
 * The bootstrap of each (mu, X) has its own generator stream, derived from
 * the base seed, X and the bits of mu, so that a point's numbers do not
 * change when other mu are added to the scene or taken out. */
#ifndef JAM_EXTRAPOLATE_H
#define JAM_EXTRAPOLATE_H

#include <stddef.h>

#include "quantities.h"
#include "status.h"
#include "tsv.h"

/* The extrapolated quantities: the zero quantities of quantities.h, in its
 * order: four measured per packing, then dml; then n_m by every counting
 * rule of contact_stats.h (n_m_e1e-8 ... n_m_jump) and the distance to the
 * marginal line by each (dml_e1e-8 ... dml_jump, z - 3 - n_m_<rule> per
 * packing), from JAM_EX_RULE_NM and JAM_EX_RULE_DML on.  The rule columns
 * (the optional quantities) are optional in the realization table (tables
 * made before the rules): without one, its fits are "no data", with the
 * reason; a rule value that is NaN in a converged realization (the jump at
 * mu = 0 or with too few contacts) makes that mu's fit "no data" likewise,
 * where the other quantities refuse a NaN.  The counts and positions here
 * are those of the shipped table (test_quantities checks them); the table
 * written has the table's. */
#define JAM_EXTRAPOLATE_NRULE 6
#define JAM_EXTRAPOLATE_NX (5 + 2 * JAM_EXTRAPOLATE_NRULE)
enum { JAM_EX_Z, JAM_EX_NM, JAM_EX_PHIP, JAM_EX_PHIM, JAM_EX_DML, JAM_EX_RULE_NM,
       JAM_EX_RULE_DML = JAM_EX_RULE_NM + JAM_EXTRAPOLATE_NRULE };
/* The name of quantity X (NULL past the end). */
const char *jam_extrapolate_x_name(int x);

/* The column of quantity X with suffix SUFFIX ("0", "0_se", "_amp", ...):
 * X SUFFIX, with a '_' between where X ends in a digit and SUFFIX begins
 * with one, so that n_m_e1e-2 + "0" reads n_m_e1e-2_0, never n_m_e1e-20.
 * Writes at most n bytes into buf. */
void jam_extrapolate_col_name(char *buf, size_t n, const char *x, const char *suffix);

#define JAM_EXTRAPOLATE_DEFAULT_SEED 20070101UL   /* fixed: reproducible */
#define JAM_EXTRAPOLATE_BETA_FREE_LO 0.02          /* search range of beta_free */
#define JAM_EXTRAPOLATE_BETA_FREE_HI 5.0

typedef struct {
    int linear;            /* 0 Hertz, 1 linear springs (the exponents)       */
    int all_pressures;     /* 1: every pressure; 0: the range rule            */
    long boot;             /* bootstrap resamples (>= 2)                      */
    unsigned long seed;    /* base seed of the bootstrap streams              */
    double p_max;          /* only points with p_target <= p_max (INFINITY)   */
} jam_extrapolate_params;

jam_extrapolate_params jam_extrapolate_defaults(void);

/* The point table (points.tsv) and the realization table
 * (realizations.tsv), with the columns used; the paths name them in
 * messages. */
typedef struct {
    const char *points_path, *reals_path;
    jam_tsv_table pt, rt;
    int p_mu, p_p, p_nreal;                       /* point table columns       */
    int r_mu, r_p, r_conv, r_z;                   /* realization table         */
    int r_x[JAM_QUANTITY_MAX];   /* per quantity, its column (a distance: its
                                    n_m's; -1: an optional column absent)    */
} jam_extrapolate_input;

/* Read both tables and find their columns (mu, p_target, n_real and X, X_se
 * in the point table; mu, p_target, converged and X per realization).
 * JAM_ERR_INPUT: a missing column, no points, a mu that is negative or not
 * finite; JAM_ERR_IO: unreadable.  On error nothing is left allocated. */
jam_status jam_extrapolate_input_read(const char *points, const char *reals,
                                      jam_extrapolate_input *in);
void jam_extrapolate_input_free(jam_extrapolate_input *in);

/* The distinct mu of the point table, ascending, into *mus (malloc'd). */
jam_status jam_extrapolate_mus(const jam_extrapolate_input *in, double **mus, int *nmu);

/* Everything about one mu: its points with p_target <= p_max (sorted by p)
 * and, for each, the rows of its converged realizations. */
typedef struct {
    int np;
    int *prow;        /* row in the point table             */
    double *p;        /* p_target                            */
    int *nr;          /* converged realizations per point    */
    int **rrow;       /* their rows in the realization table */
} jam_extrapolate_group;

/* JAM_ERR_INPUT: p_target <= 0, two rows of one (mu, p), a point without a
 * converged realization, a point whose n_real differs from the count of
 * its converged realizations (the tables are not from one run), a
 * converged realization with a value that is not finite. */
jam_status jam_extrapolate_group_build(const jam_extrapolate_input *in, double p_max,
                                       double mu, jam_extrapolate_group *g);
void jam_extrapolate_group_free(jam_extrapolate_group *g);

/* The per-mu generator seed (splitmix64 of mu's bits and the base). */
unsigned long jam_extrapolate_mu_seed(unsigned long base, double mu);

/* Output columns: mu, n_p, then per X the suffixes below. */
enum { JAM_EX_S_X0, JAM_EX_S_SE, JAM_EX_S_SE_FIT, JAM_EX_S_SE_BOOT, JAM_EX_S_AMP,
       JAM_EX_S_AMP_SE, JAM_EX_S_BETA, JAM_EX_S_NP, JAM_EX_S_PHI, JAM_EX_S_DOF, JAM_EX_S_LOF,
       JAM_EX_S_FIT, JAM_EX_S_BFREE, JAM_EX_S_BFREE_SE, JAM_EX_NPERX };
#define JAM_EXTRAPOLATE_NCOL (2 + JAM_EXTRAPOLATE_NX * JAM_EX_NPERX)
/* The column suffix of S ("0", "0_se", ..., "_beta_free_se"; NULL past the
 * end): quantity X's column is jam_extrapolate_col_name(X, suffix). */
const char *jam_extrapolate_suffix(int s);
/* Column of quantity x, suffix s, in a row. */
static inline int jam_extrapolate_col(int x, int s) { return 2 + x * JAM_EX_NPERX + s; }

/* One output row (JAM_EXTRAPOLATE_NCOL values) for MU; each fit's reason
 * goes to W as the comment "X_fit mu=MU: ...", and "X_beta_free mu=MU: ..."
 * for a fit with data but no free exponent (W NULL: not written).  A
 * series that cannot be extrapolated is a row with its outcome, not an
 * error. */
jam_status jam_extrapolate_mu(const jam_extrapolate_input *in, const jam_extrapolate_params *par,
                              double mu, jam_tsv_writer *w, double *row);

/* The whole table: POINTS and REALS in, OUT written atomically (nothing
 * left on error). */
jam_status jam_extrapolate_write(const char *points, const char *reals,
                                 const jam_extrapolate_params *par, const char *out);

#endif
