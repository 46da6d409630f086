/* verdict.h — the one rule by which a number of ours is compared with the
 * paper's (paper_targets/README.md, "Verdict rule").
 *
 * With x +- e ours and v +- t the paper's, sigma = sqrt(t^2 + e^2) and
 * delta = |x - v|:
 *   FAIL        delta > 2 sigma, whatever e is;
 *   PASS        delta <= 2 sigma and e <= t (ours at least as sharp);
 *   UNRESOLVED  delta <= 2 sigma but e > t (consistent, cannot tell); also
 *               no value or no error bar where the scene has data;
 *   NOT CHECKED only when the scene has no data for the target.
 * e is a standard error, or the 95% half-width / 1.96 where the tables say
 * so (X0_se of zero.tsv), so that 2 sigma is about a 95% test.
 *
 * Before the numbers, the outcome of the fit that made x (the X_fit and
 * <law>_fit columns of zero.tsv and muscale.tsv) decides:
 *   1 ok -> the rule; 2 the p -> 0 law was rejected on every range -> the
 *   rule, with that noted (the misfit is in e); either with no value ->
 *   UNRESOLVED with `why` (the reason the table gives); 0 no data and 3 too few
 *   pressures for the range rule -> NOT CHECKED; -1 refused because the data
 *   contradict the law -> FAIL; -2 exponent undetermined -> UNRESOLVED. */
#ifndef JAM_VERDICT_H
#define JAM_VERDICT_H

typedef enum {
    JAM_V_PASS = 0,
    JAM_V_FAIL,
    JAM_V_UNRESOLVED,
    JAM_V_NOT_CHECKED
} jam_verdict;

/* Outcome codes written by jam_extrapolate (X_fit) and jam_muscale
 * (<law>_fit); one vocabulary for both. */
enum {
    JAM_OUTCOME_UNDETERMINED = -2,
    JAM_OUTCOME_REFUSED = -1,
    JAM_OUTCOME_NO_DATA = 0,
    JAM_OUTCOME_OK = 1,
    JAM_OUTCOME_LAW_REJECTED = 2,
    JAM_OUTCOME_UNTESTED = 3
};

typedef struct {
    jam_verdict v;
    double x, e;          /* ours (NaN when there is none)                  */
    double delta, sigma;  /* |x - v| and sqrt(t^2 + e^2)                    */
    double dz;            /* delta / sigma                                  */
    char reason[400];
} jam_judgement;

/* The rule on numbers alone.  x NaN: UNRESOLVED (no value: the caller has
 * found data, else it says NOT CHECKED itself); e NaN or infinite:
 * UNRESOLVED (no error bar, cannot tell). */
void jam_verdict_judge(double v, double t, double x, double e, jam_judgement *j);

/* The rule with the outcome of the fit first (see above); `why` is that
 * fit's reason (may be NULL or empty). */
void jam_verdict_judge_outcome(double v, double t, double x, double e, int outcome,
                               const char *why, jam_judgement *j);

/* NOT CHECKED with a reason (printf-style). */
void jam_verdict_not_checked(jam_judgement *j, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* "PASS", "FAIL", "UNRESOLVED", "NOT CHECKED". */
const char *jam_verdict_name(jam_verdict v);

/* Student-t factor for a mean of n realizations: t_{0.975, n-1} / 1.96, the
 * factor that turns a standard error into a 95%-equivalent one (NaN for
 * n < 2). */
double jam_verdict_t_factor(double n);

#endif
