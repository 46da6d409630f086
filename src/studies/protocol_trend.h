/* protocol_trend.h — how fast d = z - 3 - n_m, z, n_m and phi_pR change with
 * a protocol parameter, per decade of it (`make protocol`: d per decade of
 * the inflation rate omega0 and of the drag; the tool is
 * jam_protocol_trend, docs/STUDIES.md "Protocol study").
 *
 * Input: a main table of jam_protocol_table (protocol_table.h), paired:
 * each variant row carries the differences dq = q(variant) - q(reference)
 * with their standard errors at its (mu, p).  The reference's own row is the
 * one whose four differences and errors are all exactly 0 (a paired
 * difference with itself); there must be exactly one per (mu, p).
 *
 * Model, per (mu, p) and quantity q: dq = s * log10(x / x_ref) through the
 * origin (the reference has dq = 0 by construction), x the column named
 * (omega0, damp_final), weighted least squares with weights 1/dq_se^2
 * (gsl_fit_wmul).  s is the change of q per decade of x; its error is the
 * fit's sqrt(cov), scaled by sqrt(chi2/dof) when that exceeds 1 (the
 * scatter about the line is then larger than the errors say).  The
 * variants share the reference's realizations, so their differences are
 * correlated through it; the fit treats them as independent (the error is
 * somewhat optimistic: docs/STUDIES.md says so).  A variant with a zero or
 * non-finite error is left out (a quantity that never varies, e.g. n_m = 0
 * everywhere): s is then NaN if fewer than one variant is left. */
#ifndef JAM_PROTOCOL_TREND_H
#define JAM_PROTOCOL_TREND_H

#include "status.h"

/* The quantities: those of src/analysis/quantities.h marked .trend, by
 * their protocol-table names (d z n_m phi_pR in the shipped table: the
 * count here; test_quantities checks it). */
#define JAM_PROTOCOL_TREND_NQ 4

typedef struct {
    double slope, slope_se, chi2_dof;
    int n;                        /* variants in the fit */
} jam_protocol_trend_fit;

/* The fit of N points (x = log10 decades from the reference, y = dq, e =
 * its s.e.): see the model above. */
jam_protocol_trend_fit jam_protocol_trend_fit_points(const double *x, const double *y,
                                                     const double *e, int n);

/* Read IN (a jam_protocol_table main table), fit against column XCOL, write
 * OUT atomically: one row per (mu, p) in the input's order of first
 * appearance: mu, p_target, x_ref, n_levels, then per quantity its slope,
 * slope_se and chi2_dof.  A missing column, a (mu, p) without exactly one
 * reference row or a non-positive x is JAM_ERR_INPUT naming IN. */
jam_status jam_protocol_trend_write(const char *in, const char *xcol, const char *out);

#endif
