/* verify.c — a target evaluated on its table and judged; the verdict
 * table (verify.h). */
#include "verify.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------ value and error */

/* The compared quantity of a target: column A, or A - B; its error terms
 * (added in quadrature), each the larger of one or two columns, times the
 * Student-t factor of a count column when written COL*t:NCOL. */
typedef struct {
    int a, b;              /* b = -1: just A                              */
    int nterm;
    int term[8][2];
    int tcount[8];         /* -1: no t factor                             */
    int status;            /* outcome column, -1 if none                  */
} expr;

static jam_status col_of(const jam_tsv_table *tb, const char *tpath, const jam_target *t,
                         const char *name, int *c)
{
    *c = jam_tsv_table_col(tb, name);
    if (*c < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s' (targets line %ld): %s has no "
                        "column '%s'", t->f[JAM_TF_NAME], t->line, tpath, name);
    return JAM_OK;
}

static jam_status expr_build(const jam_tsv_table *tb, const char *tpath, const jam_target *t,
                             expr *e)
{
    jam_status st;
    char buf[256];
    const char *c = t->f[JAM_TF_COLUMN];
    e->b = -1;
    if (jam_tsv_table_col(tb, c) >= 0 || !strchr(c, '-')) {
        if ((st = col_of(tb, tpath, t, c, &e->a)))
            return st;
    } else {
        if (strlen(c) >= sizeof buf)
            return JAM_FAIL(JAM_ERR_INPUT, "target '%s': column too long", t->f[JAM_TF_NAME]);
        strcpy(buf, c);
        char *minus = strchr(buf, '-');
        *minus = '\0';
        if ((st = col_of(tb, tpath, t, buf, &e->a)) ||
            (st = col_of(tb, tpath, t, minus + 1, &e->b)))
            return st;
    }
    e->status = -1;
    if (strcmp(t->f[JAM_TF_STATUS], "-") != 0 &&
        (st = col_of(tb, tpath, t, t->f[JAM_TF_STATUS], &e->status)))
        return st;
    e->nterm = 0;
    if (strcmp(t->f[JAM_TF_ERROR], "-") == 0)
        return JAM_OK;
    if (strlen(t->f[JAM_TF_ERROR]) >= sizeof buf)
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s': error field too long", t->f[JAM_TF_NAME]);
    strcpy(buf, t->f[JAM_TF_ERROR]);
    char *save = NULL;
    for (char *term = strtok_r(buf, ",", &save); term; term = strtok_r(NULL, ",", &save)) {
        if (e->nterm == 8)
            return JAM_FAIL(JAM_ERR_INPUT, "target '%s': more than 8 error terms",
                            t->f[JAM_TF_NAME]);
        e->tcount[e->nterm] = -1;
        char *star = strstr(term, "*t:");
        if (star) {
            *star = '\0';
            if ((st = col_of(tb, tpath, t, star + 3, &e->tcount[e->nterm])))
                return st;
        }
        char *bar = strchr(term, '|');
        if (bar)
            *bar = '\0';
        if ((st = col_of(tb, tpath, t, term, &e->term[e->nterm][0])))
            return st;
        e->term[e->nterm][1] = -1;
        if (bar && (st = col_of(tb, tpath, t, bar + 1, &e->term[e->nterm][1])))
            return st;
        e->nterm++;
    }
    return JAM_OK;
}

static double expr_value(const jam_tsv_table *tb, const expr *e, int r)
{
    double v = jam_tsv_table_get(tb, r, e->a);
    return e->b < 0 ? v : v - jam_tsv_table_get(tb, r, e->b);
}

/* NaN if a term has no finite column; fmax takes the finite one of two. */
static double expr_error(const jam_tsv_table *tb, const expr *e, int r)
{
    if (e->nterm == 0) return NAN;   /* '-': no error bar at all */
    double s2 = 0;
    for (int k = 0; k < e->nterm; k++) {
        double v = jam_tsv_table_get(tb, r, e->term[k][0]);
        if (e->term[k][1] >= 0)
            v = fmax(v, jam_tsv_table_get(tb, r, e->term[k][1]));
        if (e->tcount[k] >= 0)
            v *= jam_verdict_t_factor(jam_tsv_table_get(tb, r, e->tcount[k]));
        s2 += v * v;
    }
    return sqrt(s2);
}

/* The reason the table records for column COL at row r: the comment
 * "<col> mu=<mu>: ..." (zero) or "<col>: ..." (muscale); "" if none. */
static void column_reason(const jam_tsv_table *tb, int col, int r, char *buf, size_t n)
{
    buf[0] = '\0';
    if (col < 0) return;
    char key[160];
    int cmu = jam_tsv_table_col(tb, "mu");
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 0 && cmu >= 0)
            snprintf(key, sizeof key, "%s mu=%.10g: ", tb->name[col],
                     jam_tsv_table_get(tb, r, cmu));
        else
            snprintf(key, sizeof key, "%s: ", tb->name[col]);
        for (int k = 0; k < tb->ncomments; k++)
            if (strncmp(tb->comment[k], key, strlen(key)) == 0) {
                snprintf(buf, n, "%s", tb->comment[k] + strlen(key));
                return;
            }
    }
}

/* Why row r has the number it has: the fit's recorded reason for its
 * outcome, or, when the fit had data (OUTCOME ok or law rejected) but the
 * value is missing, the reason the missing column records (the free
 * exponent of zero.tsv: "X_beta_free mu=<mu>: ..."), if it records one. */
static void row_reason(const jam_tsv_table *tb, const expr *e, int r, int outcome, char *buf,
                       size_t n)
{
    buf[0] = '\0';
    if ((outcome == JAM_OUTCOME_OK || outcome == JAM_OUTCOME_LAW_REJECTED) &&
        !isfinite(expr_value(tb, e, r))) {
        int cols[2] = {e->a, e->b};
        for (int k = 0; k < 2 && !buf[0]; k++)
            if (cols[k] >= 0 && !isfinite(jam_tsv_table_get(tb, r, cols[k])))
                column_reason(tb, cols[k], r, buf, n);
        if (buf[0]) return;
    }
    column_reason(tb, e->status, r, buf, n);
}

static jam_status row_outcome(const jam_tsv_table *tb, const char *tpath, const jam_target *t,
                              const expr *e, int r, int *outcome)
{
    *outcome = JAM_OUTCOME_OK;
    if (e->status < 0) return JAM_OK;
    double o = jam_tsv_table_get(tb, r, e->status);
    if (!(o == JAM_OUTCOME_OK || o == JAM_OUTCOME_LAW_REJECTED || o == JAM_OUTCOME_NO_DATA ||
          o == JAM_OUTCOME_UNTESTED || o == JAM_OUTCOME_REFUSED ||
          o == JAM_OUTCOME_UNDETERMINED))
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s': %s row %d: %s = %g is not an "
                        "outcome code (-2..3)", t->f[JAM_TF_NAME], tpath, r + 1,
                        t->f[JAM_TF_STATUS], o);
    *outcome = (int)o;
    return JAM_OK;
}

/* One row judged with its fit's outcome first. */
static jam_status judge_row(const jam_target *t, const jam_tsv_table *tb, const char *tpath,
                            const expr *e, int r, jam_judgement *j)
{
    int outcome;
    jam_status st = row_outcome(tb, tpath, t, e, r, &outcome);
    if (st) return st;
    char why[320];
    row_reason(tb, e, r, outcome, why, sizeof why);
    jam_verdict_judge_outcome(t->value, t->tol, expr_value(tb, e, r), expr_error(tb, e, r),
                              outcome, why, j);
    return JAM_OK;
}

static int same(double a, double b) { return fabs(a - b) <= 1e-9 * fabs(b); }

/* Rows of the extreme mu (then of the extreme p among them): the chosen row
 * or -1 with res filled in as not checked. */
static jam_status pick_extreme(const jam_tsv_table *tb, const char *tpath, const jam_target *t,
                               jam_verify_result *res, int *row)
{
    jam_status st;
    int cmu = -1, cp = -1;
    *row = -1;
    if (t->mu_dir && (st = col_of(tb, tpath, t, "mu", &cmu)))
        return st;
    if (t->p_dir && (st = col_of(tb, tpath, t, "p_target", &cp)))
        return st;
    int n = tb->nrows;
    char *cand = malloc((size_t)n + 1);
    if (!cand)
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int r = 0; r < n; r++)
        cand[r] = 1;
    int cols[2] = {cmu, cp}, dirs[2] = {t->mu_dir, t->p_dir};
    double lims[2] = {t->mu_lim, t->p_lim};
    const char *what[2] = {"mu", "p"};
    double chosen[2] = {NAN, NAN};
    for (int k = 0; k < 2; k++) {
        if (!dirs[k])
            continue;
        double best = NAN;
        for (int r = 0; r < n; r++) {
            double v = jam_tsv_table_get(tb, r, cols[k]);
            if (!cand[r] || !isfinite(v))
                continue;
            if (isnan(best) || (dirs[k] < 0 ? v < best : v > best))
                best = v;
        }
        if (isnan(best)) {
            jam_verdict_not_checked(&res->j, "no row with a finite %s", what[k]);
            free(cand);
            return JAM_OK;
        }
        int ok = dirs[k] < 0 ? best <= lims[k] * (1 + 1e-9) : best >= lims[k] * (1 - 1e-9);
        if (!ok) {
            if (k == 0)
                jam_verdict_not_checked(&res->j, "the scene has no mu %s %g (%s mu = %g)",
                                        dirs[k] < 0 ? "<=" : ">=", lims[k],
                                        dirs[k] < 0 ? "smallest" : "largest", best);
            else
                jam_verdict_not_checked(&res->j, "the scene has no p %s %g at mu = %g "
                                        "(%s p = %g)", dirs[k] < 0 ? "<=" : ">=", lims[k],
                                        chosen[0], dirs[k] < 0 ? "smallest" : "largest",
                                        best);
            free(cand);
            return JAM_OK;
        }
        chosen[k] = best;
        for (int r = 0; r < n; r++)
            if (cand[r] && !same(jam_tsv_table_get(tb, r, cols[k]), best))
                cand[r] = 0;
    }
    int nc = 0;
    for (int r = 0; r < n; r++)
        if (cand[r]) {
            if (*row < 0)
                *row = r;
            nc++;
        }
    free(cand);
    if (nc > 1)
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s': %d rows of %s match '%s' (add a p "
                        "selection, or the table has duplicate rows)", t->f[JAM_TF_NAME], nc,
                        tpath, t->f[JAM_TF_SELECT]);
    if (t->mu_dir && t->p_dir)
        snprintf(res->rows, sizeof res->rows, "mu = %g, p = %g", chosen[0], chosen[1]);
    else if (t->mu_dir)
        snprintf(res->rows, sizeof res->rows, "mu = %g", chosen[0]);
    else
        snprintf(res->rows, sizeof res->rows, "p = %g", chosen[1]);
    return JAM_OK;
}

/* Appends ", <mu>" (or "<mu>" first) of row r to the list LIST of N bytes;
 * a list that would overflow ends in "...". */
static void list_mu(char *list, size_t n, const jam_tsv_table *tb, int cmu, int r)
{
    if (cmu < 0) return;
    size_t used = strlen(list);
    char item[40];
    snprintf(item, sizeof item, "%s%g", used ? ", " : "", jam_tsv_table_get(tb, r, cmu));
    if (used + strlen(item) + 4 < n) strcat(list, item);
    else if (used + 4 < n && (used < 3 || strcmp(list + used - 3, "...") != 0))
        strcat(list, "...");
}

/* Every kept row is judged and must agree: FAIL if any row fails; else NOT
 * CHECKED if no row has data (each row's fit says no data); else UNRESOLVED
 * if any row has no value (how many and why said) or is unresolved; else
 * PASS.  The row reported is the worst of the deciding kind (largest
 * delta/sigma) among those with a value, or a failing one. */
static jam_status judge_all(const jam_target *t, const jam_tsv_table *tb, const char *tpath,
                            const expr *e, int cmu, jam_verify_result *res)
{
    int count[4] = {0, 0, 0, 0}, nrow = 0, worst = -1, nmiss = 0;
    double worst_q = -1;
    jam_judgement j1, best = {0}, first_miss = {0};
    char miss_mu[96] = "";
    jam_status st;
    for (int r = 0; r < tb->nrows; r++) {
        if (cmu >= 0 && !jam_targets_row_kept(t, jam_tsv_table_get(tb, r, cmu)))
            continue;
        nrow++;
        if ((st = judge_row(t, tb, tpath, e, r, &j1)))
            return st;
        count[j1.v]++;
        if (!isfinite(j1.x)) {
            if (nmiss++ == 0) first_miss = j1;
            list_mu(miss_mu, sizeof miss_mu, tb, cmu, r);
            if (j1.v != JAM_V_FAIL) continue;   /* a refused fit may still be the worst */
        }
        /* rank: FAIL > UNRESOLVED > PASS, then delta/sigma */
        static const int rank[4] = {[JAM_V_PASS] = 1, [JAM_V_FAIL] = 3,
                                    [JAM_V_UNRESOLVED] = 2, [JAM_V_NOT_CHECKED] = 0};
        double q = rank[j1.v] * 1e6 + (isfinite(j1.dz) ? j1.dz : 0);
        if (q > worst_q) {
            worst_q = q;
            worst = r;
            best = j1;
        }
    }
    if (nrow == 0) {
        jam_verdict_not_checked(&res->j, "no row with mu in the range '%s'",
                                t->f[JAM_TF_SELECT]);
        return JAM_OK;
    }
    if (count[JAM_V_FAIL] > 0 || nmiss == 0) {
        res->j = best;
    } else if (count[JAM_V_NOT_CHECKED] == nrow) {
        res->j = first_miss;   /* no row has data: the scene's, not ours */
    } else {
        /* a row without a value cannot be said to agree: the rows that
         * have one must not speak for it */
        res->j = worst >= 0 ? best : first_miss;
        res->j.v = JAM_V_UNRESOLVED;
        snprintf(res->j.reason, sizeof res->j.reason, "%d of %d rows without a value%s%s%s; "
                 "the first: %.240s", nmiss, nrow, miss_mu[0] ? " (mu = " : "", miss_mu,
                 miss_mu[0] ? ")" : "", first_miss.reason);
    }
    char at[64] = "", miss[40] = "";
    if (cmu >= 0 && worst >= 0)
        snprintf(at, sizeof at, " at mu = %g", jam_tsv_table_get(tb, worst, cmu));
    if (nmiss)
        snprintf(miss, sizeof miss, "; %d without a value", nmiss);
    snprintf(res->rows, sizeof res->rows, "worst of %d rows%s; %d pass, %d fail, "
             "%d unresolved, %d not checked%s", nrow, at, count[JAM_V_PASS],
             count[JAM_V_FAIL], count[JAM_V_UNRESOLVED], count[JAM_V_NOT_CHECKED], miss);
    return JAM_OK;
}

/* Inverse-variance weighted mean of the kept rows that have a value and an
 * error; the error is scaled by sqrt(chi2/dof) when the rows scatter more
 * than their errors (Birge ratio > 1).  A row whose fit had no data (its
 * outcome says so) does not count; every other row left out (refused or
 * undetermined fit, no value, no error) is named, and when fewer than half
 * the rows with data are used, the mean cannot speak for them: UNRESOLVED. */
/* Why row R (of OUTCOME), the first with data that a weighted mean leaves
 * out, is left out: as the row's own verdict says, or no weight where only
 * its error is wrong; into WHY, prefixed with the row's mu (or number). */
static jam_status left_out_reason(const jam_target *t, const jam_tsv_table *tb,
                                  const char *tpath, const expr *e, int cmu, int r,
                                  int outcome, char *why, size_t size)
{
    jam_judgement j1;
    jam_status st = judge_row(t, tb, tpath, e, r, &j1);
    if (st) return st;
    double x = expr_value(tb, e, r), s = expr_error(tb, e, r);
    int zero_error = (outcome == JAM_OUTCOME_OK || outcome == JAM_OUTCOME_LAW_REJECTED) &&
                     isfinite(x) && isfinite(s);
    const char *reason = zero_error ? "error <= 0: no weight" : j1.reason;
    if (cmu >= 0)
        snprintf(why, size, "mu = %g: %.280s", jam_tsv_table_get(tb, r, cmu), reason);
    else
        snprintf(why, size, "row %d: %.280s", r + 1, reason);
    return JAM_OK;
}

static jam_status judge_wmean(const jam_target *t, const jam_tsv_table *tb, const char *tpath,
                              const expr *e, int cmu, jam_verify_result *res)
{
    double sw = 0, swx = 0;
    int used = 0, ndata = 0, nleft = 0;
    char left_mu[96] = "", first_why[320] = "";
    jam_status st;
    for (int pass = 0; pass < 2; pass++) {
        double mean = pass ? swx / sw : 0, chi2 = 0;
        for (int r = 0; r < tb->nrows; r++) {
            if (cmu >= 0 && !jam_targets_row_kept(t, jam_tsv_table_get(tb, r, cmu)))
                continue;
            int outcome;
            if ((st = row_outcome(tb, tpath, t, e, r, &outcome)))
                return st;
            if (outcome == JAM_OUTCOME_NO_DATA || outcome == JAM_OUTCOME_UNTESTED)
                continue;
            double x = expr_value(tb, e, r), s = expr_error(tb, e, r);
            int usable = (outcome == JAM_OUTCOME_OK || outcome == JAM_OUTCOME_LAW_REJECTED) &&
                         isfinite(x) && isfinite(s) && s > 0;
            if (pass == 0) {
                ndata++;
                if (!usable) {
                    if (nleft++ == 0 && (st = left_out_reason(t, tb, tpath, e, cmu, r, outcome,
                                                              first_why, sizeof first_why)))
                        return st;
                    list_mu(left_mu, sizeof left_mu, tb, cmu, r);
                    continue;
                }
                sw += 1.0 / (s * s);
                swx += x / (s * s);
                used++;
            } else if (usable) {
                chi2 += (x - mean) * (x - mean) / (s * s);
            }
        }
        if (pass == 0 && ndata == 0) {
            jam_verdict_not_checked(&res->j, "no row with data (each fit's outcome: no "
                                    "data)");
            return JAM_OK;
        }
        if (pass == 0 && used == 0) {
            jam_verdict_judge(t->value, t->tol, NAN, NAN, &res->j);
            snprintf(res->j.reason, sizeof res->j.reason, "none of the %d rows with data "
                     "has a value and an error > 0, the first: %s", ndata, first_why);
            snprintf(res->rows, sizeof res->rows, "weighted mean of 0 of %d rows", ndata);
            return JAM_OK;
        }
        if (pass == 1) {
            double birge = used > 1 && chi2 / (used - 1) > 1 ? sqrt(chi2 / (used - 1)) : 1;
            jam_verdict_judge(t->value, t->tol, mean, birge / sqrt(sw), &res->j);
            size_t n = strlen(res->j.reason);
            if (2 * used < ndata) {
                res->j.v = JAM_V_UNRESOLVED;
                snprintf(res->j.reason, sizeof res->j.reason, "only %d of %d rows with "
                         "data have a value (fewer than half), the first left out: %s",
                         used, ndata, first_why);
            } else if (nleft) {
                snprintf(res->j.reason + n, sizeof res->j.reason - n, "; %d of %d rows "
                         "left out, the first: %s", nleft, ndata, first_why);
            }
            snprintf(res->rows, sizeof res->rows, "weighted mean of %d of %d rows, "
                     "chi2/dof %.3g%s%s%s", used, ndata,
                     used > 1 ? chi2 / (used - 1) : NAN,
                     birge > 1 ? " (error scaled by its root)" : "",
                     nleft ? "; left out mu = " : "", left_mu);
        }
    }
    return JAM_OK;
}

jam_status jam_verify_evaluate(const jam_target *t, const jam_tsv_table *tb, const char *tpath,
                           jam_verify_result *res)
{
    memset(res, 0, sizeof *res);
    res->shown_only = t->shown_only;
    if (!tb) {
        jam_verdict_not_checked(&res->j, "no %s table given (%s)", jam_targets_table_name[t->table],
                                jam_targets_table_option[t->table]);
        return JAM_OK;
    }
    expr e;
    jam_status st = expr_build(tb, tpath, t, &e);
    if (st)
        return st;
    if (tb->nrows == 0) {
        jam_verdict_not_checked(&res->j, "%s has no rows", tpath);
        return JAM_OK;
    }
    int cmu = -1;
    if (t->ncond && (st = col_of(tb, tpath, t, "mu", &cmu)))
        return st;
    switch (t->sel) {
    case JAM_SELECT_ROW:
        if (tb->nrows != 1)
            return JAM_FAIL(JAM_ERR_INPUT, "target '%s': select 'row' needs a one-row "
                            "table, %s has %d rows", t->f[JAM_TF_NAME], tpath, tb->nrows);
        return judge_row(t, tb, tpath, &e, 0, &res->j);
    case JAM_SELECT_EXTREME: {
        int r;
        if ((st = pick_extreme(tb, tpath, t, res, &r)))
            return st;
        return r >= 0 ? judge_row(t, tb, tpath, &e, r, &res->j) : JAM_OK;
    }
    case JAM_SELECT_WMEAN:
        if (cmu < 0) cmu = jam_tsv_table_col(tb, "mu");   /* names the rows left out */
        return judge_wmean(t, tb, tpath, &e, cmu, res);
    case JAM_SELECT_ALL:
        if (cmu < 0) cmu = jam_tsv_table_col(tb, "mu");
        return judge_all(t, tb, tpath, &e, cmu, res);
    }
    return JAM_OK;
}

static void fmt_ours(char *buf, size_t n, const jam_judgement *j)
{
    if (!isfinite(j->x)) snprintf(buf, n, "-");
    else if (isfinite(j->e)) snprintf(buf, n, "%.5g ± %.3g", j->x, j->e);
    else snprintf(buf, n, "%.5g ± ?", j->x);
}

/* Target i's line, then its values on the other ranges. */
static void print_line(FILE *out, const jam_target *t, int i, const jam_verify_result *res,
                       int nalt, const jam_verify_tables *alt,
                       const jam_verify_result *const *ares)
{
    char ours[64], paper[64], dz[16];
    fmt_ours(ours, sizeof ours, &res->j);
    snprintf(paper, sizeof paper, "%s ± %s", t->f[JAM_TF_VALUE], t->f[JAM_TF_TOL]);
    if (isfinite(res->j.dz)) snprintf(dz, sizeof dz, "%.2f", res->j.dz);
    else snprintf(dz, sizeof dz, "-");
    fprintf(out, "%-18s %-16s %-6s %-20s %6s  %-11s  %s", t->f[JAM_TF_NAME], paper,
            t->f[JAM_TF_TOL_BY], ours, dz, jam_verdict_name(res->j.v), res->j.reason);
    if (res->rows[0]) fprintf(out, " [%s]", res->rows);
    if (t->shown_only) fprintf(out, "  (shown, not counted)");
    else if (res->j.v == JAM_V_FAIL) fprintf(out, " hint: %s", t->f[JAM_TF_HINT]);
    fputc('\n', out);
    if (t->table == JAM_TABLE_POINTS || nalt == 0) return;
    fprintf(out, "%-18s", "");
    for (int a = 0; a < nalt; a++) {
        const jam_judgement *aj = &ares[a][i].j;
        char o[64];
        fmt_ours(o, sizeof o, aj);
        fprintf(out, "%s %s: %s %s", a ? ";" : "  range", alt[a].label, o,
                jam_verdict_name(aj->v));
    }
    fprintf(out, "  (shown, not counted)\n");
}

void jam_verify_print(FILE *out, const jam_target_list *tl, const jam_verify_result *res,
                      int nalt, const jam_verify_tables *alt,
                      const jam_verify_result *const *ares)
{
    fprintf(out, "%-18s %-16s %-6s %-20s %6s  %-11s  %s\n", "name", "paper v ± t", "tol",
            "ours x ± e", "Δ/σ", "verdict", "reason [rows]");
    for (int i = 0; i < tl->n; i++)
        print_line(out, &tl->t[i], i, &res[i], nalt, alt, ares);
}

void jam_verify_count(int n, const jam_verify_result *res, int count[4])
{
    for (int v = 0; v < 4; v++) count[v] = 0;
    for (int i = 0; i < n; i++)
        if (!res[i].shown_only) count[res[i].j.v]++;
}

/* The verdict table as TSV: text columns, tab-free reasons. */
static void tsv_text(FILE *f, const char *s)
{
    for (; *s; s++) fputc(*s == '\t' || *s == '\n' ? ' ' : *s, f);
}

jam_status jam_verify_write_tsv(const char *path, const jam_target_list *tl,
                                const jam_verify_result *res, int nalt,
                                const jam_verify_tables *alt,
                                const jam_verify_result *const *ares)
{
    jam_tsv_writer w;
    jam_status st = jam_tsv_open(&w, path);
    if (st) return st;
    jam_tsv_comment(&w, "tool: jam_verify");
    jam_tsv_comment(&w, "rule: paper_targets/README.md (verdict rule)");
    /* text columns: the header and rows are written here, the writer only
     * provides the temporary, the comments and the commit */
    FILE *f = w.f;
    fprintf(f, "name\tvalue\ttol\ttol_by\tx\te\tdelta_over_sigma\tverdict\treason\trows\t"
            "counted");
    for (int a = 0; a < nalt; a++)
        fprintf(f, "\t%s_x\t%s_e\t%s_verdict", alt[a].label, alt[a].label, alt[a].label);
    fputc('\n', f);
    for (int i = 0; i < tl->n; i++) {
        const jam_target *t = &tl->t[i];
        const jam_judgement *j = &res[i].j;
        fprintf(f, "%s\t%s\t%s\t%s\t%.10g\t%.10g\t%.4g\t%s\t", t->f[JAM_TF_NAME],
                t->f[JAM_TF_VALUE], t->f[JAM_TF_TOL], t->f[JAM_TF_TOL_BY], j->x, j->e, j->dz,
                jam_verdict_name(j->v));
        tsv_text(f, j->reason);
        fputc('\t', f);
        tsv_text(f, res[i].rows);
        fputs(t->shown_only ? "\tno" : "\tyes", f);
        for (int a = 0; a < nalt; a++) {
            const jam_judgement *aj = &ares[a][i].j;
            if (t->table == JAM_TABLE_POINTS)
                fprintf(f, "\tnan\tnan\t-");
            else
                fprintf(f, "\t%.10g\t%.10g\t%s", aj->x, aj->e, jam_verdict_name(aj->v));
        }
        fputc('\n', f);
    }
    return jam_tsv_commit(&w);
}

/* ------------------------------------------------------------ table sets */

jam_status jam_verify_tables_parse_alt(const char *arg, jam_verify_tables *s)
{
    memset(s, 0, sizeof *s);
    const char *eq = strchr(arg, '='), *comma = eq ? strchr(eq, ',') : NULL;
    if (!eq || !comma || eq == arg || comma == eq + 1 || !comma[1])
        return JAM_FAIL(JAM_ERR_USAGE, "--alt '%s': expected LABEL=ZERO.tsv,MUSCALE.tsv",
                        arg);
    s->label = strndup(arg, (size_t)(eq - arg));
    s->path[JAM_TABLE_ZERO] = strndup(eq + 1, (size_t)(comma - eq - 1));
    s->path[JAM_TABLE_MUSCALE] = strdup(comma + 1);
    s->owned = 1;
    if (!s->label || !s->path[JAM_TABLE_ZERO] || !s->path[JAM_TABLE_MUSCALE])
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    return JAM_OK;
}

jam_status jam_verify_tables_load(jam_verify_tables *s)
{
    for (int k = 0; k < JAM_NTABLES; k++) {
        if (!s->path[k]) continue;
        jam_status st = jam_tsv_table_read(s->path[k], &s->tab[k]);
        if (st) return st;
        s->loaded[k] = 1;
    }
    return JAM_OK;
}

void jam_verify_tables_free(jam_verify_tables *s)
{
    for (int k = 0; k < JAM_NTABLES; k++)
        if (s->loaded[k]) jam_tsv_table_free(&s->tab[k]);
    if (s->owned) {
        free((char *)s->label);
        for (int k = 0; k < JAM_NTABLES; k++) free((char *)s->path[k]);
    }
}

jam_status jam_verify_evaluate_all(const jam_target_list *tl, const jam_verify_tables *s,
                                   jam_verify_result *res)
{
    for (int i = 0; i < tl->n; i++) {
        const jam_target *t = &tl->t[i];
        jam_status st = jam_verify_evaluate(t, s->loaded[t->table] ? &s->tab[t->table] : NULL,
                                 s->path[t->table], &res[i]);
        if (st) return st;
    }
    return JAM_OK;
}

