/* student_t.c — Student-t and normal 95% quantiles (student_t.h). */
#include "student_t.h"

#include <math.h>

#include <gsl/gsl_cdf.h>

double jam_student_t_975(double nu)
{
    return nu >= 1 ? gsl_cdf_tdist_Pinv(0.975, nu) : NAN;
}
