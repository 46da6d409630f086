/* test_student_t.c — the 95% quantiles of src/analysis/student_t.h against
 * tabulated values (t tables to 9 digits; z_{0.975} = sqrt(2) erfinv(0.95)),
 * the normal limit, a fractional nu, and NaN below one degree of freedom. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "student_t.h"

static void test_quantiles(void **state)
{
    (void)state;
    assert_float_equal(jam_student_t_975(1), 12.706204736, 1e-8);
    assert_float_equal(jam_student_t_975(2), 4.302652730, 1e-8);
    assert_float_equal(jam_student_t_975(4), 2.776445105, 1e-8);
    assert_float_equal(jam_student_t_975(30), 2.042272456, 1e-8);
    /* between its integer neighbours, and towards the normal quantile */
    double t = jam_student_t_975(2.5);
    assert_true(t < jam_student_t_975(2) && t > jam_student_t_975(3));
    assert_float_equal(jam_student_t_975(1e7), JAM_STUDENT_T_Z975, 1e-6);
    /* z_{0.975}: the normal cdf there is 0.975 */
    assert_float_equal(0.5 * erfc(-JAM_STUDENT_T_Z975 / sqrt(2)), 0.975, 1e-15);
    assert_true(isnan(jam_student_t_975(0.5)));
    assert_true(isnan(jam_student_t_975(NAN)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_quantiles)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
