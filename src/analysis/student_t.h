/* student_t.h — the two quantiles every error bar of the analysis is made
 * of: the two-sided 95% normal quantile z_{0.975} (a Gaussian-equivalent
 * standard error is a 95% half-width / z_{0.975}) and Student's t_{0.975,
 * nu}, for an estimate whose standard error has nu degrees of freedom (the
 * p -> 0 fits, p0fit.h; the free exponent, extrapolate.h; the t factor of
 * a mean of realizations, verdict.h). */
#ifndef JAM_STUDENT_T_H
#define JAM_STUDENT_T_H

#define JAM_STUDENT_T_Z975 1.959963984540054   /* two-sided 95% normal quantile */

/* t_{0.975, nu} for nu >= 1 (GSL's quantile; nu need not be an integer);
 * NaN for nu < 1 or NaN. */
double jam_student_t_975(double nu);

#endif
