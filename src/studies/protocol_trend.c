/* protocol_trend.c — see protocol_trend.h. */
#include "protocol_trend.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>

#include "quantities.h"
#include "tsv.h"
#include "version.h"

/* The quantities: the trend quantities of quantities.h (d z n_m phi_pR in
 * the shipped table), by their protocol-table names. */
#define MAXQ JAM_QUANTITY_MAX
static int trend_names(const char **name)
{
    const jam_quantity *q[MAXQ];
    int nq = jam_quantities(JAM_QT_TREND, q);
    for (int k = 0; k < nq; k++) name[k] = jam_quantity_protocol_name(q[k]);
    return nq;
}

jam_protocol_trend_fit jam_protocol_trend_fit_points(const double *x, const double *y,
                                                     const double *e, int n)
{
    jam_protocol_trend_fit f = {NAN, NAN, NAN, 0};
    double *xs = malloc((size_t)(n > 0 ? n : 1) * 3 * sizeof *xs);
    if (!xs)
        return f;
    double *ys = xs + n, *ws = ys + n;
    int m = 0;
    for (int i = 0; i < n; i++)
        if (isfinite(x[i]) && x[i] != 0 && isfinite(y[i]) && isfinite(e[i]) && e[i] > 0) {
            xs[m] = x[i];
            ys[m] = y[i];
            ws[m++] = 1.0 / (e[i] * e[i]);
        }
    f.n = m;
    double c1, cov11, sumsq;
    if (m >= 1 && gsl_fit_wmul(xs, 1, ws, 1, ys, 1, (size_t)m, &c1, &cov11, &sumsq) == 0) {
        f.slope = c1;
        f.chi2_dof = m > 1 ? sumsq / (m - 1) : NAN;
        f.slope_se = sqrt(cov11) * (m > 1 && f.chi2_dof > 1 ? sqrt(f.chi2_dof) : 1.0);
    }
    free(xs);
    return f;
}

static int same(double a, double b) { return a == b || fabs(a - b) <= 1e-12 * fabs(a); }

/* The output's column names and docs (NBUF, DBUF: room for 3 nq). */
static int trend_columns(int nq, const char *const *qname, const char **names, const char **docs,
                         char (*nbuf)[32], char (*dbuf)[200])
{
    names[0] = "mu"; docs[0] = "1, Coulomb friction coefficient";
    names[1] = "p_target"; docs[1] = "E<d>, target pressure";
    names[2] = "x_ref"; docs[2] = "the reference's value of the parameter (its row: differences all 0)";
    names[3] = "n_levels"; docs[3] = "1, variants at this point besides the reference";
    for (int q = 0; q < nq; q++) {
        const char *fn[3] = {"%s_slope", "%s_slope_se", "%s_chi2_dof"};
        const char *fd[3] = {"1, change of %s per decade of the parameter (weighted fit of the paired differences through 0)",
                             "1, its error (scaled by sqrt(chi2/dof) when that exceeds 1)",
                             "1, chi2 per degree of freedom of that fit (nan with one variant)"};
        for (int m = 0; m < 3; m++) {
            snprintf(nbuf[3 * q + m], 32, fn[m], qname[q]);
            snprintf(dbuf[3 * q + m], 200, fd[m], qname[q]);
            names[4 + 3 * q + m] = nbuf[3 * q + m];
            docs[4 + 3 * q + m] = dbuf[3 * q + m];
        }
    }
    return 4 + 3 * nq;
}

/* The input's columns: mu, p_target, x, and dq, dq_se per quantity. */
typedef struct {
    const char *in;
    jam_tsv_table t;
    int nq, cmu, cp, cx, cd[MAXQ], cde[MAXQ];
} trend_input;

static jam_status trend_read(const char *in, const char *xcol, trend_input *ti)
{
    const char *qname[MAXQ];
    ti->in = in;
    ti->nq = trend_names(qname);
    jam_status st = jam_tsv_table_read(in, &ti->t);
    if (st) return st;
    jam_tsv_table *t = &ti->t;
    st = jam_tsv_table_require_col(t, in, "mu", &ti->cmu);
    if (!st) st = jam_tsv_table_require_col(t, in, "p_target", &ti->cp);
    if (!st) st = jam_tsv_table_require_col(t, in, xcol, &ti->cx);
    for (int q = 0; q < ti->nq && !st; q++) {
        char name[32];
        snprintf(name, sizeof name, "d%s", qname[q]);
        st = jam_tsv_table_require_col(t, in, name, &ti->cd[q]);
        snprintf(name, sizeof name, "d%s_se", qname[q]);
        if (!st) st = jam_tsv_table_require_col(t, in, name, &ti->cde[q]);
    }
    if (st) jam_tsv_table_free(t);
    return st;
}

/* The output row of the (mu, p) of input row R (ROW: 4 + 3 nq values),
 * marking its rows in DONE; X (3 n values) and ROWS (n) are scratch. */
static jam_status trend_point(const trend_input *ti, const char *xcol, int r, int *done,
                              double *x, int *rows, double *row)
{
    const jam_tsv_table *t = &ti->t;
    const int n = t->nrows, nq = ti->nq;
    double mu = jam_tsv_table_get(t, r, ti->cmu), p = jam_tsv_table_get(t, r, ti->cp);
    int ref = -1, nref = 0, nr = 0;
    for (int k = r; k < n; k++) {
        if (!same(jam_tsv_table_get(t, k, ti->cmu), mu) || !same(jam_tsv_table_get(t, k, ti->cp), p))
            continue;
        done[k] = 1;
        int is_ref = 1;
        for (int q = 0; q < nq; q++)
            is_ref = is_ref && jam_tsv_table_get(t, k, ti->cd[q]) == 0 &&
                     jam_tsv_table_get(t, k, ti->cde[q]) == 0;
        if (is_ref) ref = k, nref++;
        else rows[nr++] = k;   /* at most n: rows has n entries */
    }
    if (nref != 1)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: mu = %g, p = %g: %d reference rows (all differences 0), "
                        "expected 1 (a paired jam_protocol_table table?)", ti->in, mu, p, nref);
    double xref = jam_tsv_table_get(t, ref, ti->cx);
    row[0] = mu, row[1] = p, row[2] = xref, row[3] = nr;
    for (int k = 0; k < nr; k++) {
        double xv = jam_tsv_table_get(t, rows[k], ti->cx);
        if (!(xv > 0) || !(xref > 0))
            return JAM_FAIL(JAM_ERR_INPUT, "%s: %s = %g: the parameter must be positive (decades)",
                            ti->in, xcol, xv > 0 ? xref : xv);
        x[k] = log10(xv / xref);
    }
    for (int q = 0; q < nq; q++) {
        double *y = x + n, *e = y + n;
        for (int k = 0; k < nr; k++) {
            y[k] = jam_tsv_table_get(t, rows[k], ti->cd[q]);
            e[k] = jam_tsv_table_get(t, rows[k], ti->cde[q]);
        }
        jam_protocol_trend_fit f = jam_protocol_trend_fit_points(x, y, e, nr);
        row[4 + 3 * q] = f.slope;
        row[5 + 3 * q] = f.slope_se;
        row[6 + 3 * q] = f.chi2_dof;
    }
    return JAM_OK;
}

jam_status jam_protocol_trend_write(const char *in, const char *xcol, const char *out)
{
    trend_input ti = {0};
    jam_status st = trend_read(in, xcol, &ti);
    if (st)
        return st;
    enum { MAXC = 4 + 3 * MAXQ };
    const char *names[MAXC], *docs[MAXC], *qname[MAXQ];
    char nbuf[3 * MAXQ][32], dbuf[3 * MAXQ][200];
    trend_names(qname);
    const int nc = trend_columns(ti.nq, qname, names, docs, nbuf, dbuf);
    int n = ti.t.nrows;
    double *x = malloc((size_t)(n ? n : 1) * 3 * sizeof *x);
    int *done = calloc((size_t)(n ? n : 1), sizeof *done);
    int *rows = malloc((size_t)(n ? n : 1) * sizeof *rows);   /* a point's variants */
    if (!x || !done || !rows) st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    jam_tsv_writer w = {0};
    if (!st) st = jam_tsv_open(&w, out);
    if (!st) {
        jam_tsv_comment(&w, "tool: jam_protocol_trend");
        jam_tsv_comment(&w, "code_version: %s", jam_code_version());
        jam_tsv_input(&w, "inputs", in, "");
        jam_tsv_comment(&w, "parameter: %s (per decade: log10 of it over the reference's)", xcol);
        jam_tsv_columns(&w, nc, names, docs);
    }
    for (int r = 0; r < n && !st; r++) {
        if (done[r]) continue;
        double row[MAXC];
        if (!(st = trend_point(&ti, xcol, r, done, x, rows, row))) jam_tsv_row(&w, row);
    }
    if (w.f) {
        if (st) jam_tsv_abort(&w);
        else st = jam_tsv_commit(&w);
    }
    free(x);
    free(done);
    free(rows);
    jam_tsv_table_free(&ti.t);
    return st;
}
