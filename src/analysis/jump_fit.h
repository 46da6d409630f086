/* jump_fit.h — the jump of C(m) at m = 1, by a rule fixed before any data
 * were looked at (docs/MODEL.md, 'Definitions'; issue 21): the way a reader
 * of the paper's Fig. 2b sees "C(m) linear, with a clear jump at m = 1".
 *
 * Rule.  C(x) = #{contacts with m < x} / #{contacts} (the empirical
 * cumulative distribution of the network contacts' mobilisation, strictly
 * below x, as the cm.tsv rows are) is evaluated on the fixed grid
 * x_k = k / 200, k = 40 ... 180 (0.2 <= x <= 0.9: the bin edges of cm.tsv at
 * its default 200 bins, 141 points), a straight line C_fit(x) = c0 + c1 x is
 * fitted to those points by unweighted least squares (gsl_fit_linear), and
 * jump = 1 - C_fit(1-) = 1 - c0 - c1.
 *
 * Why the grid, not the contact values: the grid is fixed in advance and the
 * same for every packing and for the pooled curve of Fig. 2b, so the rule
 * reads C(m) exactly as the figure draws it; abscissae at the contact values
 * would weight each region of m by its own density, i.e. by the data.  The
 * points of a cumulative distribution are correlated, so the least-squares
 * errors mean nothing here: the error of a jump comes from the scatter over
 * realizations, never from this fit.
 *
 * The jump is not clamped to [0, 1]: where C is not linear on the window it
 * says so by being odd.  It is NaN, with the reason, when the mobilisation is
 * undefined (no finite m: mu = 0) or fewer than JAM_JUMP_FIT_MIN contacts lie
 * in the window (the line would be set by a handful of contacts). */
#ifndef JAM_JUMP_FIT_H
#define JAM_JUMP_FIT_H

#include "status.h"

#define JAM_JUMP_FIT_GRID 200   /* grid step 1/200                        */
#define JAM_JUMP_FIT_K_LO 40    /* first grid point: m = 0.2              */
#define JAM_JUMP_FIT_K_HI 180   /* last grid point: m = 0.9               */
#define JAM_JUMP_FIT_MIN 10     /* contacts needed with 0.2 <= m <= 0.9   */

typedef struct {
    double jump;       /* 1 - C_fit(1-); NaN if undefined (why says so)      */
    double c0, c1;     /* the fitted line C_fit(m) = c0 + c1 m (NaN likewise) */
    int n_finite;      /* contacts with a finite m                           */
    int n_window;      /* of which 0.2 <= m <= 0.9                           */
    const char *why;   /* NULL, or why the jump is NaN (a static string)     */
} jam_jump_fit;

/* The jump of the n mobilisations m (NaN entries skipped).  An undefined
 * jump is an outcome (NaN and a reason), not an error; JAM_ERR_NOMEM only. */
jam_status jam_jump_fit_run(const double *m, int n, jam_jump_fit *out);

#endif
