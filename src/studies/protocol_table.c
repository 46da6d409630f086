/* protocol_table.c — the tables of the protocol study (jam_protocol_table,
 * `make protocol`, docs/STUDIES.md "Protocol study"); what they hold and how
 * the differences are made: protocol_table.h.  The inputs come through
 * src/studies/study.h (as jam_study_table's); means and standard errors:
 * jam_study_mean_se (GSL). */
#include "protocol_table.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_statistics_double.h>

#include "extrapolate.h"
#include "quantities.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

/* The quantities are the protocol quantities of quantities.h, in its
 * order (d z n_m phi_pR d_<rule>...: nq of them, JAM_PROTOCOL_TABLE_NQ in
 * the shipped table), and the realizations.tsv columns they read: each
 * measured one its own, each distance z and its n_m; an optional one
 * (a counting rule: older tables lack it) as "?NAME" (study.h). */
typedef struct {
    int nq;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int ncols;
    char col_name[JAM_QUANTITY_MAX][72];
    const char *cols[JAM_QUANTITY_MAX];
    int col[JAM_QUANTITY_MAX];   /* per quantity: its column (a distance: its n_m's) */
    int z;                       /* the column of z                             */
} layout;

static int column_of(layout *L, const char *name, int optional)
{
    for (int k = 0; k < L->ncols; k++)
        if (strcmp(L->cols[k] + (L->cols[k][0] == '?'), name) == 0)
            return k;
    int k = L->ncols++;
    snprintf(L->col_name[k], sizeof L->col_name[k], "%s%s", optional ? "?" : "", name);
    L->cols[k] = L->col_name[k];
    return k;
}

static const layout *quantities(void)
{
    static layout L;
    if (L.nq)
        return &L;
    int nq = jam_quantities(JAM_QT_PROTOCOL, L.q);
    for (int k = 0; k < nq; k++) {
        const jam_quantity *q = L.q[k];
        if (q->kind == JAM_Q_DISTANCE)
            L.z = column_of(&L, "z", 0);
        L.col[k] = column_of(&L, q->kind == JAM_Q_DISTANCE ? q->of : q->name, q->optional);
    }
    L.nq = nq;
    return &L;
}

int jam_protocol_table_nq(void) { return quantities()->nq; }

const char *jam_protocol_table_qname(int q)
{
    const layout *L = quantities();
    return q >= 0 && q < L->nq ? jam_quantity_protocol_name(L->q[q]) : NULL;
}

double jam_protocol_table_quantity(const jam_study_realization *x, int q)
{
    const layout *L = quantities();
    double v = x->v[L->col[q]];
    return L->q[q]->kind == JAM_Q_DISTANCE ? x->v[L->z] - 3 - v : v;
}

static int same(double a, double b) { return a == b || fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b)); }

jam_status jam_protocol_table_scene_read(const char *dir, jam_protocol_table_scene *s)
{
    s->dir = dir;
    char data[4096], name[256];
    const char *slash = strrchr(dir, '/');
    if (!slash || !slash[1] || (size_t)(slash - dir) >= sizeof data || strlen(slash + 1) >= sizeof name)
        return JAM_FAIL(JAM_ERR_USAGE, "'%s': not a scene data folder DATA/<scene>", dir);
    snprintf(data, sizeof data, "%.*s", (int)(slash - dir), dir);
    snprintf(name, sizeof name, "%s", slash + 1);
    const layout *L = quantities();
    jam_status st = jam_study_scene_read(data, name, L->ncols, L->cols, &s->st);
    if (st) return st;
    static const char *const key[4] = {"n", "omega0", "damp_initial", "damp_final"};
    double *par[4] = {&s->n, &s->omega0, &s->damp_initial, &s->damp_final};
    for (int k = 0; k < 4 && !st; k++) {
        *par[k] = s->st.npoints ? jam_study_param(&s->st.point[0], key[k]) : NAN;
        for (int i = 0; i < s->st.npoints && !st; i++) {
            double v = jam_study_param(&s->st.point[i], key[k]);
            if (isnan(v))
                st = JAM_FAIL(JAM_ERR_INPUT, "%s/points: point mu %g p %g: no %s in its stamp.txt",
                              dir, s->st.point[i].mu, s->st.point[i].p_target, key[k]);
            else if (!same(v, *par[k]))
                st = JAM_FAIL(JAM_ERR_INPUT, "%s/points: %s differs between points (one scene, one protocol)",
                              dir, key[k]);
        }
    }
    if (st) jam_study_scene_free(&s->st);
    return st;
}

void jam_protocol_table_scene_free(jam_protocol_table_scene *s) { jam_study_scene_free(&s->st); }

enum { C_N, C_INV_N, C_OMEGA0, C_DAMP_I, C_DAMP_F, C_MU, C_P, C_NREAL, C_NDROP };
#define NFIX JAM_PROTOCOL_TABLE_NFIX
/* a main-table row of nq quantities; room for any */
#define MAXQ JAM_QUANTITY_MAX
#define MAXCOLS (NFIX + 4 * MAXQ + 3)

/* Rows of one curve (mu, p) together, along the series (N, omega0, drag):
 * ascending mu, p, N, omega0, damp_final, damp_initial. */
static int cmp_rows(const void *a, const void *b)
{
    static const int key[] = {C_MU, C_P, C_N, C_OMEGA0, C_DAMP_F, C_DAMP_I};
    const double *x = a, *y = b;
    for (size_t k = 0; k < sizeof key / sizeof *key; k++)
        if (x[key[k]] != y[key[k]]) return (x[key[k]] > y[key[k]]) - (x[key[k]] < y[key[k]]);
    return 0;
}

static void fixed_columns(const char **names, const char **docs)
{
    static const char *const n[NFIX] = {"N", "inv_N", "omega0", "damp_initial", "damp_final",
                                        "mu", "p_target", "n_real", "n_dropped"};
    static const char *const d[NFIX] = {
        "1, number of grains", "1, 1/N", "1/t0, inflation rate of the radius controller",
        "1/t_c, global drag gamma*t_c while the packing forms",
        "1/t_c, global drag gamma*t_c in the quench stage (the drag of the drag series)",
        "1, Coulomb friction coefficient", "E<d>, target pressure",
        "1, converged realizations (in the means)", "1, realizations not converged (left out)"};
    for (int k = 0; k < NFIX; k++) {
        names[k] = n[k];
        docs[k] = d[k];
    }
}

static void fixed_values(const jam_protocol_table_scene *s, double *row)
{
    row[C_N] = s->n;
    row[C_INV_N] = 1 / s->n;
    row[C_OMEGA0] = s->omega0;
    row[C_DAMP_I] = s->damp_initial;
    row[C_DAMP_F] = s->damp_final;
}

void jam_protocol_table_point_row(const jam_protocol_table_scene *s, const jam_study_point *pt,
                                  const jam_study_point *rp, int unpaired, double target,
                                  double *v, double *dv, double *row)
{
    const int nq = quantities()->nq;
    fixed_values(s, row);
    row[C_MU] = pt->mu;
    row[C_P] = pt->p_target;
    int nc = 0, ncpu = 0;
    for (int q = 0; q < nq; q++) {
        nc = 0;
        for (int i = 0; i < pt->n; i++)
            if (pt->real[i].converged) v[nc++] = jam_protocol_table_quantity(&pt->real[i], q);
        jam_study_mean_se(v, nc, &row[NFIX + 2 * q], &row[NFIX + 2 * q + 1]);
    }
    row[C_NREAL] = nc;
    row[C_NDROP] = pt->n - nc;
    /* differences from the reference at the same point */
    double *diff = row + NFIX + 2 * nq;
    int npairs = 0;
    for (int q = 0; q < nq; q++) {
        double *dq = diff + 1 + 2 * q;
        int nr = 0;
        if (unpaired && rp) {
            for (int i = 0; i < rp->n; i++)
                if (rp->real[i].converged) dv[nr++] = jam_protocol_table_quantity(&rp->real[i], q);
            double mr, ser;
            jam_study_mean_se(dv, nr, &mr, &ser);
            dq[0] = row[NFIX + 2 * q] - mr;
            dq[1] = hypot(row[NFIX + 2 * q + 1], ser);
        } else if (rp) {
            for (int i = 0; i < pt->n; i++) {
                const jam_study_realization *x = &pt->real[i], *y;
                if (x->converged && (y = jam_study_realization_find(rp, x->r)) && y->converged)
                    dv[nr++] = jam_protocol_table_quantity(x, q) - jam_protocol_table_quantity(y, q);
            }
            jam_study_mean_se(dv, nr, &dq[0], &dq[1]);
            npairs = nr;
        } else
            dq[0] = dq[1] = NAN;
    }
    diff[0] = npairs;
    /* realizations for s.e.(d) <= target, at the scatter measured here */
    double se_d = row[NFIX + 1];
    double *tail = diff + 1 + 2 * nq;
    tail[0] = isnan(se_d) ? NAN : fmax(nc, ceil(nc * (se_d / target) * (se_d / target)));
    for (int i = 0; i < pt->n; i++)
        if (pt->real[i].has_cost) v[ncpu++] = pt->real[i].cpu_s;
    tail[1] = ncpu > 0 ? gsl_stats_mean(v, 1, (size_t)ncpu) : NAN;
}

/* The main table's column names and docs (into NBUF, DBUF: room for
 * 4 MAXQ of each); returns how many. */
static int main_columns(int unpaired, const char **names, const char **docs,
                        char (*nbuf)[32], char (*dbuf)[160])
{
    const layout *L = quantities();
    fixed_columns(names, docs);
    int k = NFIX, b = 0;
    for (int q = 0; q < L->nq; q++, b += 2) {
        const char *qname = jam_quantity_protocol_name(L->q[q]);
        snprintf(nbuf[b], 32, "%s", qname);
        snprintf(dbuf[b], 160, "%s, mean over converged realizations", L->q[q]->protocol_doc);
        snprintf(nbuf[b + 1], 32, "%s_se", qname);
        snprintf(dbuf[b + 1], 160, "1, standard error of %s", qname);
        names[k] = nbuf[b]; docs[k++] = dbuf[b];
        names[k] = nbuf[b + 1]; docs[k++] = dbuf[b + 1];
    }
    names[k] = "n_pairs";
    docs[k++] = unpaired ? "1, 0: differences of means (--unpaired)"
                         : "1, realizations converged in both this scene and the reference";
    for (int q = 0; q < L->nq; q++, b += 2) {
        const char *qname = jam_quantity_protocol_name(L->q[q]);
        snprintf(nbuf[b], 32, "d%s", qname);
        snprintf(dbuf[b], 160, "1, %s minus the reference's at the same (mu, p): %s",
                 qname, unpaired ? "difference of the means" : "mean of the paired differences");
        snprintf(nbuf[b + 1], 32, "d%s_se", qname);
        snprintf(dbuf[b + 1], 160, "1, its standard error (%s)",
                 unpaired ? "quadrature" : "of the paired differences");
        names[k] = nbuf[b]; docs[k++] = dbuf[b];
        names[k] = nbuf[b + 1]; docs[k++] = dbuf[b + 1];
    }
    names[k] = "n_real_needed";
    docs[k++] = "1, realizations for s.e.(d) <= d_se_target at this scatter (at least n_real)";
    names[k] = "cpu_s";
    docs[k++] = "s, mean CPU per packing (last jam_simulate finish event; nan: none)";
    return k;
}

jam_status jam_protocol_table_write(const char *out, const jam_protocol_table_scene *sc, int ns,
                                    int unpaired, double target)
{
    const char *names[MAXCOLS], *docs[MAXCOLS];
    char nbuf[4 * MAXQ][32], dbuf[4 * MAXQ][160];
    const int ncols = main_columns(unpaired, names, docs, nbuf, dbuf);
    int maxreal = 1, maxrows = 0;   /* one row per point */
    for (int i = 0; i < ns; i++)
        for (int j = 0; j < sc[i].st.npoints; j++, maxrows++)
            maxreal = sc[i].st.point[j].n > maxreal ? sc[i].st.point[j].n : maxreal;
    double *v = malloc((size_t)maxreal * sizeof *v), *dv = malloc((size_t)maxreal * sizeof *dv);
    double *rows = malloc((size_t)(maxrows ? maxrows : 1) * ncols * sizeof *rows);
    jam_tsv_writer w = {0};
    jam_status st = (!v || !dv || !rows) ? JAM_FAIL(JAM_ERR_NOMEM, "out of memory") : JAM_OK;
    if (!st) st = jam_tsv_open(&w, out);
    if (!st) {
        jam_tsv_comment(&w, "tool: jam_protocol_table");
        jam_tsv_comment(&w, "code_version: %s", jam_code_version());
        for (int i = 0; i < ns; i++) jam_tsv_input(&w, i ? "inputs" : "reference", sc[i].dir, "/realizations.tsv");
        jam_tsv_comment(&w, "differences: %s", unpaired ? "unpaired" : "paired by realization");
        jam_tsv_comment(&w, "d_se_target: %.10g", target);
        jam_tsv_columns(&w, ncols, names, docs);
        int nrows = 0;
        for (int i = 0; i < ns; i++)
            for (int j = 0; j < sc[i].st.npoints; j++) {
                const jam_study_point *pt = &sc[i].st.point[j];
                jam_protocol_table_point_row(&sc[i], pt, jam_study_point_find(&sc[0].st, pt->key),
                                             unpaired, target, v, dv, rows + (size_t)nrows++ * ncols);
            }
        qsort(rows, (size_t)nrows, ncols * sizeof *rows, cmp_rows);
        for (int r = 0; r < nrows; r++) jam_tsv_row(&w, rows + (size_t)r * ncols);
        st = jam_tsv_commit(&w);
    }
    free(v);
    free(dv);
    free(rows);
    return st;
}

/* zero table rows: ascending mu, then N */
static int cmp_zero_rows(const void *a, const void *b)
{
    const double *x = a, *y = b;
    if (x[2] != y[2]) return (x[2] > y[2]) - (x[2] < y[2]);
    return (x[0] > y[0]) - (x[0] < y[0]);
}

/* a value of an optional column: NaN where the table has none (col -1) */
static double cell(const jam_tsv_table *t, int r, int col)
{
    return col < 0 ? NAN : jam_tsv_table_get(t, r, col);
}

#define NZF 4
#define MAXSCENES 64
/* the zero table: N inv_N mu d_fit, X0 X0_se dX0 dX0_se per quantity,
 * omega0 damp_final */
static int nzcols_of(int nq) { return NZF + 4 * nq + 2; }

/* The columns of one scene's zero.tsv T (read from PATH): mu, then X0 and
 * X0_se of each quantity (1 + 2q, 2 + 2q; -1 where an optional one is
 * absent), then dml_fit (1 + 2 nq). */
static jam_status zero_input_columns(const char *path, const jam_tsv_table *t, int *col)
{
    const layout *L = quantities();
    jam_status st = jam_tsv_table_require_col(t, path, "mu", &col[0]);
    for (int q = 0; q < L->nq && !st; q++) {
        char name[64], se[64];
        jam_extrapolate_col_name(name, sizeof name, L->q[q]->name, "0");
        jam_extrapolate_col_name(se, sizeof se, L->q[q]->name, "0_se");
        if (L->q[q]->optional) {   /* -1, NaN below */
            col[1 + 2 * q] = jam_tsv_table_col(t, name);
            col[2 + 2 * q] = jam_tsv_table_col(t, se);
            continue;
        }
        st = jam_tsv_table_require_col(t, path, name, &col[1 + 2 * q]);
        if (!st) st = jam_tsv_table_require_col(t, path, se, &col[2 + 2 * q]);
    }
    if (!st) st = jam_tsv_table_require_col(t, path, "dml_fit", &col[1 + 2 * L->nq]);
    return st;
}

/* The zero table's column names and docs (NBUF, DBUF: room for 4 MAXQ). */
static int zero_columns(const char **names, const char **docs, char (*nbuf)[40],
                        char (*dbuf)[160])
{
    const layout *L = quantities();
    static const char *const zf[NZF] = {"N", "inv_N", "mu", "d_fit"};
    static const char *const zfd[NZF] = {"1, number of grains", "1, 1/N", "1, Coulomb friction coefficient",
                                         "1, dml_fit of zero.tsv: 1 ok, 2 law rejected, 3 untested, 0 no data"};
    for (int k = 0; k < NZF; k++) {
        names[k] = zf[k];
        docs[k] = zfd[k];
    }
    int k = NZF;
    for (int q = 0; q < L->nq; q++) {
        const char *fmt_n[4] = {"%s", "%s_se", "d%s", "d%s_se"};
        const char *fmt_d[4] = {"1, p -> 0 limit of %s (zero.tsv, jam_extrapolate)",
                                "1, its error (zero.tsv's %s_se)",
                                "1, %s minus the reference's at the same mu",
                                "1, its error (quadrature of the %s_se)"};
        char x0[32];   /* X0, or X_0 where X ends in a digit (d_e1e-2_0) */
        jam_extrapolate_col_name(x0, sizeof x0, jam_quantity_protocol_name(L->q[q]), "0");
        for (int m = 0; m < 4; m++, k++) {
            int b = 4 * q + m;
            snprintf(nbuf[b], 40, fmt_n[m], x0);
            snprintf(dbuf[b], 160, fmt_d[m], x0);
            names[k] = nbuf[b];
            docs[k] = dbuf[b];
        }
    }
    names[k] = "omega0"; docs[k++] = "1/t0, inflation rate of the radius controller";
    names[k] = "damp_final"; docs[k++] = "1/t_c, global drag in the quench stage";
    return k;
}

/* Row R of scene S's zero table T (columns COL) against the reference's
 * T0 (columns COL0), into ROW. */
static void zero_row(const jam_protocol_table_scene *s, const jam_tsv_table *t, const int *col,
                     int r, const jam_tsv_table *t0, const int *col0, double *row)
{
    const int nq = quantities()->nq;
    double mu = jam_tsv_table_get(t, r, col[0]);
    int rr = -1;
    for (int x = 0; x < t0->nrows; x++)
        if (same(jam_tsv_table_get(t0, x, col0[0]), mu)) rr = x;
    row[0] = s->n;
    row[1] = 1 / s->n;
    row[2] = mu;
    row[3] = jam_tsv_table_get(t, r, col[1 + 2 * nq]);
    for (int q = 0; q < nq; q++) {
        double x0 = cell(t, r, col[1 + 2 * q]);
        double se = cell(t, r, col[2 + 2 * q]);
        double *o = row + NZF + 4 * q;
        o[0] = x0;
        o[1] = se;
        o[2] = rr < 0 ? NAN : x0 - cell(t0, rr, col0[1 + 2 * q]);
        o[3] = rr < 0 ? NAN : hypot(se, cell(t0, rr, col0[2 + 2 * q]));
    }
    int nz = nzcols_of(nq);
    row[nz - 2] = s->omega0;
    row[nz - 1] = s->damp_final;
}

jam_status jam_protocol_table_write_zero(const char *out, const jam_protocol_table_scene *sc, int ns)
{
    jam_tsv_table *t = calloc((size_t)ns, sizeof *t);
    if (!t) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    int nread = 0, col[MAXSCENES][2 * MAXQ + 2];
    char path[MAXSCENES][4096];
    jam_status st = ns > MAXSCENES ? JAM_FAIL(JAM_ERR_USAGE, "--zero: at most 64 scenes") : JAM_OK;
    for (int i = 0; i < ns && !st; i++) {
        snprintf(path[i], sizeof path[i], "%s/zero.tsv", sc[i].dir);
        if ((st = jam_tsv_table_read(path[i], &t[i]))) break;
        nread++;
        st = zero_input_columns(path[i], &t[i], col[i]);
    }
    const char *names[NZF + 4 * MAXQ + 2], *docs[NZF + 4 * MAXQ + 2];
    char nbuf[4 * MAXQ][40], dbuf[4 * MAXQ][160];
    const int nz = zero_columns(names, docs, nbuf, dbuf);
    jam_tsv_writer w = {0};
    int maxrows = 0;
    for (int i = 0; i < nread; i++) maxrows += t[i].nrows;
    double *rows = st ? NULL : malloc((size_t)(maxrows ? maxrows : 1) * nz * sizeof *rows);
    if (!st && !rows) st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    if (!st) st = jam_tsv_open(&w, out);
    if (!st) {
        jam_tsv_comment(&w, "tool: jam_protocol_table");
        jam_tsv_comment(&w, "code_version: %s", jam_code_version());
        for (int i = 0; i < ns; i++) jam_tsv_input(&w, i ? "inputs" : "reference", path[i], "");
        jam_tsv_columns(&w, nz, names, docs);
        int nrows = 0;
        for (int i = 0; i < ns; i++)
            for (int r = 0; r < t[i].nrows; r++)
                zero_row(&sc[i], &t[i], col[i], r, &t[0], col[0], rows + (size_t)nrows++ * nz);
        qsort(rows, (size_t)nrows, nz * sizeof *rows, cmp_zero_rows);
        for (int r = 0; r < nrows; r++) jam_tsv_row(&w, rows + (size_t)r * nz);
        st = jam_tsv_commit(&w);
    }
    for (int i = 0; i < nread; i++) jam_tsv_table_free(&t[i]);
    free(t);
    free(rows);
    return st;
}
