/* mulaw.h — the friction scaling laws of Fig. 4 (Shundyak, van Hecke & van
 * Saarloos 2007) fitted to the p -> 0 values, each with a verdict on
 * whether the data could be fitted at all (docs/FORMATS.md §6):
 *
 *   small mu:  X(mu) = X00 - A mu^a           (jam_mulaw_small_mu; fits a, b)
 *   relation:  dy = C dx^k between deviations  (jam_mulaw_offset;   fits c, e)
 *   plateau:   weighted mean of the mu >= mu_min points (jam_mulaw_plateau)
 *
 * Every law reports one of four outcomes, so that "the data contradict the
 * law" is never confused with "there are no data":
 *   JAM_LAW_OK            fitted; standard errors from the covariance,
 *                         scaled by sqrt(chi2/dof) when that exceeds 1 (a
 *                         scatter larger than the point errors widens the
 *                         error bar; a smaller one does not shrink it);
 *   JAM_LAW_NO_DATA       fewer points than the law needs (3 for a free
 *                         exponent, 2 for a relation, 1 for a plateau);
 *   JAM_LAW_REFUSED       the data contradict the law's form: a series that
 *                         is not monotonic (3 sigma), an amplitude of the
 *                         wrong sign, fewer than 2 points on the side of the
 *                         limit the law needs;
 *   JAM_LAW_UNDETERMINED  the law's form is not contradicted but its
 *                         exponent is not determined (chi2 falls towards the
 *                         edge of the search range, the solver fails).
 * The reason is one line in `why`. */
#ifndef JAM_MULAW_H
#define JAM_MULAW_H

#include "fits.h"
#include "status.h"

typedef enum {
    JAM_LAW_UNDETERMINED = -2,
    JAM_LAW_REFUSED = -1,
    JAM_LAW_NO_DATA = 0,
    JAM_LAW_OK = 1
} jam_mulaw_status;

typedef struct {
    jam_mulaw_status status;
    char why[320];
    jam_fit fit;      /* par/se as in fits.h; se already Birge-scaled       */
    double birge;     /* the factor applied to the covariance's se (>= 1)   */
} jam_mulaw;

/* Search range of the small-mu exponents. */
#define JAM_LAW_EXP_LO 0.05
#define JAM_LAW_EXP_HI 5.0
/* A step against the expected trend beyond this many sigma is a turn. */
#define JAM_LAW_MONO_NSIGMA 3.0

/* X(mu) = X00 - A mu^a over the m points given (mu ascending or not).
 * par = {X00, -A, a} as jam_fit_power_free. `what` names X in messages. */
jam_status jam_mulaw_small_mu(int m, const double *mu, const double *y,
                            const double *sy, const char *what, jam_mulaw *out);

/* dy = C dx^k with dx = sign (x0 - x), dy = sign (y0 - y) (fits.h,
 * jam_fit_offset_power); when mono_sign != 0 the two series must also be
 * monotonic in t (mono_sign = +1 increasing, -1 decreasing) first. */
jam_status jam_mulaw_offset(int m, const double *t, const double *x, const double *sx,
                          const double *y, const double *sy, double x0, double sx0,
                          double y0, double sy0, int sign, int mono_sign,
                          const char *what, int *used, jam_mulaw *out);

/* Weighted mean of m >= 1 values. */
jam_status jam_mulaw_plateau(int m, const double *y, const double *sy,
                           const char *what, jam_mulaw *out);

/* "OK", "no data", "refused", "undetermined". */
const char *jam_mulaw_status_name(jam_mulaw_status s);

#endif
