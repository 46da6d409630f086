/* test_verdict.c — the comparison rule of src/analysis/verdict.h at its edges,
 * the outcome codes of the fits, and the Student-t factor. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "verdict.h"

static jam_verdict v_of(double v, double t, double x, double e)
{
    jam_judgement j;
    jam_verdict_judge(v, t, x, e, &j);
    return j.v;
}

static void test_rule(void **state)
{
    (void)state;
    /* v = 3.975 +- 0.020, e = 0.015: sigma = 0.025, 2 sigma = 0.05 */
    assert_int_equal(v_of(3.975, 0.020, 4.024, 0.015), JAM_V_PASS);
    assert_int_equal(v_of(3.975, 0.020, 4.026, 0.015), JAM_V_FAIL);
    assert_int_equal(v_of(3.975, 0.020, 3.924, 0.015), JAM_V_FAIL);
    /* a large miss is a FAIL whatever our error bar */
    assert_int_equal(v_of(3.975, 0.020, 4.50, 0.021), JAM_V_FAIL);
    /* consistent but less sharp than the paper: unresolved; e = t passes */
    assert_int_equal(v_of(3.975, 0.020, 3.990, 0.021), JAM_V_UNRESOLVED);
    assert_int_equal(v_of(3.975, 0.020, 3.990, 0.020), JAM_V_PASS);
    /* a huge error bar can still not hide a miss beyond it */
    assert_int_equal(v_of(3.975, 0.020, 5.0, 0.4), JAM_V_FAIL);
    assert_int_equal(v_of(3.975, 0.020, 4.5, 0.4), JAM_V_UNRESOLVED);
    /* no error bar, or no value where the scene has data: cannot tell
     * (NOT CHECKED is only for a scene without data, said by the caller) */
    assert_int_equal(v_of(3.975, 0.020, 3.975, NAN), JAM_V_UNRESOLVED);
    assert_int_equal(v_of(3.975, 0.020, NAN, 0.01), JAM_V_UNRESOLVED);
    jam_judgement j;
    jam_verdict_judge(1.0, 0.1, 1.3, 0.1, &j);
    assert_float_equal(j.sigma, sqrt(0.02), 1e-15);
    assert_float_equal(j.dz, 0.3 / sqrt(0.02), 1e-12);
}

static void test_outcomes(void **state)
{
    (void)state;
    jam_judgement j;
    jam_verdict_judge_outcome(0.7, 0.1, 0.7, 0.01, JAM_OUTCOME_REFUSED, "turns round", &j);
    assert_int_equal(j.v, JAM_V_FAIL);
    assert_non_null(strstr(j.reason, "turns round"));
    jam_verdict_judge_outcome(0.7, 0.1, NAN, NAN, JAM_OUTCOME_UNDETERMINED, "edge", &j);
    assert_int_equal(j.v, JAM_V_UNRESOLVED);
    jam_verdict_judge_outcome(0.7, 0.1, NAN, NAN, JAM_OUTCOME_NO_DATA, "2 points", &j);
    assert_int_equal(j.v, JAM_V_NOT_CHECKED);
    assert_non_null(strstr(j.reason, "2 points"));
    jam_verdict_judge_outcome(0.7, 0.1, 0.71, 0.01, JAM_OUTCOME_UNTESTED, "2 p", &j);
    assert_int_equal(j.v, JAM_V_NOT_CHECKED);
    /* a rejected p -> 0 law: judged on the numbers, and noted */
    jam_verdict_judge_outcome(0.7, 0.1, 1.2, 0.01, JAM_OUTCOME_LAW_REJECTED, "bent", &j);
    assert_int_equal(j.v, JAM_V_FAIL);
    assert_non_null(strstr(j.reason, "note: bent"));
    jam_verdict_judge_outcome(0.7, 0.1, 0.72, 0.01, JAM_OUTCOME_OK, NULL, &j);
    assert_int_equal(j.v, JAM_V_PASS);
    /* a fit that had data and left no number: unresolved, with its reason */
    jam_verdict_judge_outcome(0.7, 0.1, NAN, 0.01, JAM_OUTCOME_OK, "ran to the edge", &j);
    assert_int_equal(j.v, JAM_V_UNRESOLVED);
    assert_string_equal(j.reason, "no value: ran to the edge");
    assert_true(isnan(j.x) && isnan(j.dz));
    jam_verdict_judge_outcome(0.7, 0.1, NAN, NAN, JAM_OUTCOME_LAW_REJECTED, "bent", &j);
    assert_int_equal(j.v, JAM_V_UNRESOLVED);
    assert_string_equal(j.reason, "no value (law rejected on every range): bent");
    jam_verdict_judge_outcome(0.7, 0.1, NAN, 0.01, JAM_OUTCOME_OK, "", &j);
    assert_string_equal(j.reason, "no value: no reason recorded");
}

static void test_t_factor(void **state)
{
    (void)state;
    /* t_{0.975,1} = 12.706, t_{0.975,2} = 4.303, t_{0.975,29} = 2.045 */
    assert_float_equal(jam_verdict_t_factor(2), 12.7062047 / 1.95996398, 1e-6);
    assert_float_equal(jam_verdict_t_factor(3), 4.30265273 / 1.95996398, 1e-6);
    assert_float_equal(jam_verdict_t_factor(30), 2.04522964 / 1.95996398, 1e-6);
    assert_true(isnan(jam_verdict_t_factor(1)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rule),
        cmocka_unit_test(test_outcomes),
        cmocka_unit_test(test_t_factor),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
