/* verdict.c — the comparison rule (see verdict.h). */
#include "verdict.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "student_t.h"

#define Z975 JAM_STUDENT_T_Z975

const char *jam_verdict_name(jam_verdict v)
{
    switch (v) {
    case JAM_V_PASS: return "PASS";
    case JAM_V_FAIL: return "FAIL";
    case JAM_V_UNRESOLVED: return "UNRESOLVED";
    default: return "NOT CHECKED";
    }
}

double jam_verdict_t_factor(double n)
{
    return n >= 2 ? jam_student_t_975(n - 1) / Z975 : NAN;
}

/* A verdict with no number to compare: the outcome alone decides. */
static void vwithout_value(jam_judgement *j, jam_verdict v, const char *fmt, va_list ap)
{
    memset(j, 0, sizeof *j);
    j->v = v;
    j->x = j->e = j->delta = j->sigma = j->dz = NAN;
    vsnprintf(j->reason, sizeof j->reason, fmt, ap);
}

static void without_value(jam_judgement *j, jam_verdict v, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void without_value(jam_judgement *j, jam_verdict v, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vwithout_value(j, v, fmt, ap);
    va_end(ap);
}

void jam_verdict_not_checked(jam_judgement *j, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vwithout_value(j, JAM_V_NOT_CHECKED, fmt, ap);
    va_end(ap);
}

void jam_verdict_judge(double v, double t, double x, double e, jam_judgement *j)
{
    memset(j, 0, sizeof *j);
    j->x = x;
    j->e = e;
    j->delta = fabs(x - v);
    if (!isfinite(x)) {
        /* the caller found the row, so the scene has data here: a missing
         * number is not a missing scene (NOT CHECKED is the caller's, for
         * no table, no row in range, no data for the fit) */
        without_value(j, JAM_V_UNRESOLVED, "no value: cannot tell");
        return;
    }
    if (!isfinite(e) || e < 0) {
        j->v = JAM_V_UNRESOLVED;
        j->sigma = j->dz = NAN;
        snprintf(j->reason, sizeof j->reason, "no error bar: cannot tell");
        return;
    }
    j->sigma = sqrt(t * t + e * e);
    j->dz = j->delta / j->sigma;
    if (j->delta > 2 * j->sigma) {
        j->v = JAM_V_FAIL;
        snprintf(j->reason, sizeof j->reason, "|x - v| = %.3g > 2 sigma = %.3g",
                 j->delta, 2 * j->sigma);
    } else if (e <= t) {
        j->v = JAM_V_PASS;
        snprintf(j->reason, sizeof j->reason, "|x - v| = %.3g <= 2 sigma = %.3g, "
                 "e <= t", j->delta, 2 * j->sigma);
    } else {
        j->v = JAM_V_UNRESOLVED;
        snprintf(j->reason, sizeof j->reason, "consistent (|x - v| = %.3g <= 2 sigma = "
                 "%.3g) but e = %.3g > t = %.3g", j->delta, 2 * j->sigma,
                 e, t);
    }
}

void jam_verdict_judge_outcome(double v, double t, double x, double e, int outcome,
                               const char *why, jam_judgement *j)
{
    const char *w = why && *why ? why : "no reason recorded";
    switch (outcome) {
    case JAM_OUTCOME_OK:
    case JAM_OUTCOME_LAW_REJECTED: {
        /* a fit that had data but left no number: its reason says why */
        if (!isfinite(x)) {
            without_value(j, JAM_V_UNRESOLVED, "no value%s: %s",
                          outcome == JAM_OUTCOME_OK ? "" : " (law rejected on every range)", w);
            return;
        }
        jam_verdict_judge(v, t, x, e, j);
        if (outcome == JAM_OUTCOME_OK) return;
        size_t n = strlen(j->reason);
        snprintf(j->reason + n, sizeof j->reason - n, "; note: %s", w);
        return;
    }
    case JAM_OUTCOME_REFUSED:
        without_value(j, JAM_V_FAIL, "fit refused, the data contradict its law: %s", w);
        return;
    case JAM_OUTCOME_UNDETERMINED:
        without_value(j, JAM_V_UNRESOLVED, "not determined by the data: %s", w);
        return;
    case JAM_OUTCOME_NO_DATA:
    case JAM_OUTCOME_UNTESTED:
        without_value(j, JAM_V_NOT_CHECKED, "no data: %s", w);
        return;
    default:
        without_value(j, JAM_V_NOT_CHECKED, "unknown fit outcome %d", outcome);
    }
}
