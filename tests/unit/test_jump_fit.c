/* test_jump_fit.c — the extrapolated jump of C(m) at m = 1 (src/analysis/jump_fit.h)
 * on hand-built contact lists with a known answer: a flat part plus a mass at
 * m = 1 plus an excess just below the cone (the excess belongs to the jump:
 * the line is fitted on 0.2 <= m <= 0.9 only), a flat part that does not
 * start at C = 0, NaN entries skipped, and the undefined cases (no finite m,
 * fewer than 10 contacts in the window) as NaN with their reason. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_jump_fit"
#include "test_tmpdir.h"

#include "jump_fit.h"

/* nf values spread evenly over [0, 1) at the midpoints (i + 1/2) / nf, so that
 * with nf a multiple of 200 the count below every grid point k/200 is exactly
 * k nf / 200: C is exactly linear on the grid. */
static int flat(double *m, int nf)
{
    for (int i = 0; i < nf; i++)
        m[i] = (i + 0.5) / nf;
    return nf;
}

static void test_flat_mass_and_excess(void **state)
{
    (void)state;
    /* 1000 flat, 300 at m = 1, 50 at 0.995 (the excess below the cone) */
    static double m[1350];
    int n = flat(m, 1000);
    for (int i = 0; i < 300; i++) m[n++] = 1.0;
    for (int i = 0; i < 50; i++) m[n++] = 0.995;
    jam_jump_fit f;
    assert_int_equal(jam_jump_fit_run(m, n, &f), JAM_OK);
    assert_null(f.why);
    assert_int_equal(f.n_finite, 1350);
    assert_int_equal(f.n_window, 700);         /* (i + 0.5)/1000 in [0.2, 0.9]: i = 200..899 */
    assert_close(f.c1, 1000.0 / 1350, 1e-12);
    assert_close(f.c0, 0.0, 1e-12);
    assert_close(f.jump, 350.0 / 1350, 1e-12);  /* mass plus excess, not the mass alone */
}

static void test_offset_and_nan(void **state)
{
    (void)state;
    /* 200 at m = 0.05 (below the window) raise C by 200/1500 everywhere in it;
     * NaN entries count nowhere */
    static double m[1510];
    int n = flat(m, 1000);
    for (int i = 0; i < 200; i++) m[n++] = 0.05;
    for (int i = 0; i < 300; i++) m[n++] = 1.0;
    for (int i = 0; i < 10; i++) m[n++] = NAN;
    jam_jump_fit f;
    assert_int_equal(jam_jump_fit_run(m, n, &f), JAM_OK);
    assert_null(f.why);
    assert_int_equal(f.n_finite, 1500);
    assert_close(f.c0, 200.0 / 1500, 1e-12);
    assert_close(f.c1, 1000.0 / 1500, 1e-12);
    assert_close(f.jump, 300.0 / 1500, 1e-12);
}

static void test_undefined(void **state)
{
    (void)state;
    jam_jump_fit f;
    double none[3] = {NAN, NAN, NAN};
    assert_int_equal(jam_jump_fit_run(none, 3, &f), JAM_OK);   /* mu = 0 */
    assert_true(isnan(f.jump) && isnan(f.c0) && isnan(f.c1));
    assert_non_null(f.why);
    assert_non_null(strstr(f.why, "mu = 0"));
    assert_int_equal(jam_jump_fit_run(none, 0, &f), JAM_OK);   /* no contact */
    assert_non_null(f.why);
    /* 9 contacts in the window (and many outside it): too few */
    double m[60];
    int n = 0;
    for (int i = 0; i < 9; i++) m[n++] = 0.2 + 0.7 * i / 8;   /* 0.2 and 0.9 are inside */
    for (int i = 0; i < 30; i++) m[n++] = 1.0;
    for (int i = 0; i < 20; i++) m[n++] = 0.1;
    assert_int_equal(jam_jump_fit_run(m, n, &f), JAM_OK);
    assert_int_equal(f.n_window, 9);
    assert_true(isnan(f.jump));
    assert_non_null(strstr(f.why, "fewer than 10"));
    m[n++] = 0.5;                                             /* the tenth: defined */
    assert_int_equal(jam_jump_fit_run(m, n, &f), JAM_OK);
    assert_null(f.why);
    assert_true(isfinite(f.jump));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flat_mass_and_excess),
        cmocka_unit_test(test_offset_and_nan),
        cmocka_unit_test(test_undefined),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
