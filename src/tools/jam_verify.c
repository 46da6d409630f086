/* jam_verify — compare a scene's result tables with the paper's numbers
 * (paper_targets/targets.tsv; layout and verdict rule in
 * paper_targets/README.md).  One verdict line per target, then a summary
 * line "verify: N passed, M failed, K not checked".
 *
 * A target the scene cannot resolve (no such table, no row in the required
 * mu or p range, a NaN value or error, or an error bar wider than the
 * tolerance) is NOT CHECKED, never passed. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse_num.h"
#include "status.h"
#include "tsv.h"

static const char *usage_text =
    "usage: jam_verify --targets TARGETS.tsv [--points POINTS.tsv] [--zero ZERO.tsv]\n"
    "                  [--muscale MUSCALE.tsv] [--strict]\n"
    "Compare the scene tables (pipeline/FORMATS.md 4-6) with the paper's numbers.\n"
    "  -t, --targets FILE    paper_targets/targets.tsv (required)\n"
    "  -p, --points FILE     points.tsv   (targets with table = points)\n"
    "  -z, --zero FILE       zero.tsv     (table = zero)\n"
    "  -m, --muscale FILE    muscale.tsv  (table = muscale)\n"
    "  -s, --strict          also exit 1 if any target was not checked\n"
    "  -h, --help            this text\n"
    "A target whose table is not given is NOT CHECKED.  Verdict, per target\n"
    "with expected v +- tol and obtained x +- err:\n"
    "  NOT CHECKED  no table/rows/row in range, x or err is nan, or err > tol\n"
    "  PASS         |x - v| <= sqrt(tol^2 + (2 err)^2)\n"
    "  FAIL         otherwise (the line ends with the target's hint)\n"
    "Last line: 'verify: N passed, M failed, K not checked'.\n"
    "exit: 0 nothing failed, 1 a target failed (or, with --strict, was not\n"
    "      checked), 2 usage, 3 bad input (garbled targets file, missing\n"
    "      column, table that does not parse), 4 a file cannot be read,\n"
    "      8 out of memory.\n";

enum { TAB_POINTS, TAB_ZERO, TAB_MUSCALE, NTAB };
static const char *const tab_name[NTAB] = {"points", "zero", "muscale"};
static const char *const tab_opt[NTAB] = {"--points", "--zero", "--muscale"};

/* The text columns of targets.tsv, in the order of this enum. */
enum { F_NAME, F_VALUE, F_TOL, F_TOL_BY, F_TABLE, F_COLUMN, F_ERROR, F_SELECT,
       F_WHERE, F_HINT, NF };
static const char *const field_name[NF] = {"name", "value", "tol", "tol_by", "table",
                                           "column", "error", "select", "where", "hint"};

typedef enum { SEL_ROW, SEL_ALL, SEL_WMEAN, SEL_EXTREME } sel_kind;

typedef struct {
    char *f[NF];           /* the fields as written                     */
    long line;             /* line number in the targets file           */
    double value, tol;
    int table;
    sel_kind sel;
    /* SEL_EXTREME: mu_dir = -1 smallest mu (must be <= mu_lim), +1 largest
     * (must be >= mu_lim), 0 no mu choice; p_dir, p_lim likewise for p. */
    int mu_dir, p_dir;
    double mu_lim, p_lim;
    /* SEL_ALL, SEL_WMEAN: only rows with mu > mu_gt (if has_mu_gt) */
    int has_mu_gt;
    double mu_gt;
} target;

typedef struct {
    target *t;
    int n;
} target_list;

typedef enum { V_PASS, V_FAIL, V_NOTCHECKED } verdict;

/* --------------------------------------------------------- targets file */

static int split_tabs(char *line, char **field, int max)
{
    int n = 0;
    char *p = line;
    for (;;) {
        char *tab = strchr(p, '\t');
        if (n < max)
            field[n] = p;
        n++;
        if (!tab)
            break;
        *tab = '\0';
        p = tab + 1;
    }
    return n;
}

/* "min_mu<=0.01,min_p<=5e-5" and friends; returns 0 on a bad token. */
static int parse_select(const char *s, target *t)
{
    t->mu_dir = t->p_dir = 0;
    t->has_mu_gt = 0;
    if (strcmp(s, "row") == 0) { t->sel = SEL_ROW; return 1; }
    /* all / wmean, optionally ",mu>X" (e.g. leave out frictionless rows) */
    static const char *const kw[2] = {"all", "wmean"};
    for (int k = 0; k < 2; k++) {
        size_t len = strlen(kw[k]);
        if (strncmp(s, kw[k], len) != 0 || (s[len] != '\0' && s[len] != ','))
            continue;
        t->sel = k == 0 ? SEL_ALL : SEL_WMEAN;
        if (s[len] == '\0')
            return 1;
        if (strncmp(s + len, ",mu>", 4) != 0 || !jam_parse_double(s + len + 4, &t->mu_gt))
            return 0;
        t->has_mu_gt = 1;
        return 1;
    }
    t->sel = SEL_EXTREME;
    char buf[256];
    if (strlen(s) >= sizeof buf)
        return 0;
    strcpy(buf, s);
    static const struct { const char *prefix; int is_p, dir; } tok[] = {
        {"min_mu<=", 0, -1}, {"max_mu>=", 0, +1}, {"min_p<=", 1, -1}, {"max_p>=", 1, +1}};
    char *save = NULL;
    int any = 0;
    for (char *item = strtok_r(buf, ",", &save); item; item = strtok_r(NULL, ",", &save)) {
        int ok = 0;
        for (size_t k = 0; k < sizeof tok / sizeof tok[0]; k++) {
            size_t len = strlen(tok[k].prefix);
            if (strncmp(item, tok[k].prefix, len) != 0)
                continue;
            double lim;
            if (!jam_parse_double(item + len, &lim))
                return 0;
            if (tok[k].is_p) {
                if (t->p_dir) return 0;
                t->p_dir = tok[k].dir; t->p_lim = lim;
            } else {
                if (t->mu_dir) return 0;
                t->mu_dir = tok[k].dir; t->mu_lim = lim;
            }
            ok = 1;
        }
        if (!ok)
            return 0;
        any = 1;
    }
    return any;
}

static void targets_free(target_list *tl)
{
    for (int i = 0; i < tl->n; i++)
        for (int k = 0; k < NF; k++)
            free(tl->t[i].f[k]);
    free(tl->t);
    tl->t = NULL;
    tl->n = 0;
}

static jam_status targets_read(const char *path, target_list *tl)
{
    tl->t = NULL;
    tl->n = 0;
    FILE *f = fopen(path, "r");
    if (!f)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot open for reading: %s", path,
                        strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    long lineno = 0;
    int col[NF], have_header = 0, ncols = 0, cap_t = 0;
    jam_status st = JAM_OK;
    while ((len = getline(&line, &cap, f)) != -1) {
        lineno++;
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
            line[--len] = '\0';
        if (len == 0 || line[0] == '#')
            continue;
        char *field[64];
        int nf = split_tabs(line, field, 64);
        if (nf > 64) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: more than 64 fields", path, lineno);
            break;
        }
        if (!have_header) {
            for (int k = 0; k < NF; k++) {
                col[k] = -1;
                for (int j = 0; j < nf; j++)
                    if (strcmp(field[j], field_name[k]) == 0)
                        col[k] = j;
                if (col[k] < 0) {
                    st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: header row lacks column '%s' "
                                  "(expected: name value tol tol_by table column error "
                                  "select where hint)", path, lineno, field_name[k]);
                    break;
                }
            }
            if (st)
                break;
            ncols = nf;
            have_header = 1;
            continue;
        }
        if (nf != ncols) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: %d fields, the header has %d", path,
                          lineno, nf, ncols);
            break;
        }
        if (tl->n == cap_t) {
            cap_t = cap_t ? 2 * cap_t : 32;
            target *nt = realloc(tl->t, (size_t)cap_t * sizeof *nt);
            if (!nt) {
                st = JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", path);
                break;
            }
            tl->t = nt;
        }
        target *t = &tl->t[tl->n];
        memset(t, 0, sizeof *t);
        tl->n++;
        t->line = lineno;
        for (int k = 0; k < NF; k++) {
            t->f[k] = strdup(field[col[k]]);
            if (!t->f[k]) {
                st = JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", path);
                break;
            }
        }
        if (st)
            break;
        if (t->f[F_NAME][0] == '\0') {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: empty name", path, lineno);
            break;
        }
        if (!jam_parse_double(t->f[F_VALUE], &t->value)) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: value '%s' is not a number", path,
                          lineno, t->f[F_VALUE]);
            break;
        }
        if (!jam_parse_double(t->f[F_TOL], &t->tol) || t->tol <= 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: tol '%s' is not a number > 0", path,
                          lineno, t->f[F_TOL]);
            break;
        }
        if (strcmp(t->f[F_TOL_BY], "paper") != 0 && strcmp(t->f[F_TOL_BY], "ours") != 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: tol_by '%s' is neither 'paper' nor "
                          "'ours'", path, lineno, t->f[F_TOL_BY]);
            break;
        }
        t->table = -1;
        for (int k = 0; k < NTAB; k++)
            if (strcmp(t->f[F_TABLE], tab_name[k]) == 0)
                t->table = k;
        if (t->table < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: table '%s' is not points, zero or "
                          "muscale", path, lineno, t->f[F_TABLE]);
            break;
        }
        if (!parse_select(t->f[F_SELECT], t)) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: select '%s' is not row, all[,mu>X], "
                          "wmean[,mu>X] or a list of min_mu<=X, max_mu>=X, min_p<=Y, "
                          "max_p>=Y", path,
                          lineno, t->f[F_SELECT]);
            break;
        }
        if (t->f[F_COLUMN][0] == '\0' || t->f[F_ERROR][0] == '\0') {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: empty column or error field (write "
                          "'-' for no error)", path, lineno);
            break;
        }
    }
    if (!st && ferror(f))
        st = JAM_FAIL(JAM_ERR_IO, "%s: read error: %s", path, strerror(errno));
    if (!st && !have_header)
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no header row", path);
    if (!st && tl->n == 0)
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no targets", path);
    free(line);
    fclose(f);
    if (st)
        targets_free(tl);
    return st;
}

/* ------------------------------------------------------ value and error */

/* The compared quantity of a target: column A, or A - B. */
typedef struct {
    int a, b;              /* b = -1: just A                              */
    int nterm;             /* error terms, added in quadrature            */
    int term[8][2];        /* each the larger of one or two columns       */
} expr;

static jam_status col_of(const jam_table *tb, const char *tpath, const target *t,
                         const char *name, int *c)
{
    *c = jam_table_col(tb, name);
    if (*c < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s' (targets line %ld): %s has no "
                        "column '%s'", t->f[F_NAME], t->line, tpath, name);
    return JAM_OK;
}

static jam_status expr_build(const jam_table *tb, const char *tpath, const target *t,
                             expr *e)
{
    jam_status st;
    char buf[256];
    const char *c = t->f[F_COLUMN];
    e->b = -1;
    if (jam_table_col(tb, c) >= 0 || !strchr(c, '-')) {
        if ((st = col_of(tb, tpath, t, c, &e->a)))
            return st;
    } else {
        if (strlen(c) >= sizeof buf)
            return JAM_FAIL(JAM_ERR_INPUT, "target '%s': column too long", t->f[F_NAME]);
        strcpy(buf, c);
        char *minus = strchr(buf, '-');
        *minus = '\0';
        if ((st = col_of(tb, tpath, t, buf, &e->a)) ||
            (st = col_of(tb, tpath, t, minus + 1, &e->b)))
            return st;
    }
    e->nterm = 0;
    if (strcmp(t->f[F_ERROR], "-") == 0)
        return JAM_OK;
    if (strlen(t->f[F_ERROR]) >= sizeof buf)
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s': error field too long", t->f[F_NAME]);
    strcpy(buf, t->f[F_ERROR]);
    char *save = NULL;
    for (char *term = strtok_r(buf, ",", &save); term; term = strtok_r(NULL, ",", &save)) {
        if (e->nterm == 8)
            return JAM_FAIL(JAM_ERR_INPUT, "target '%s': more than 8 error terms",
                            t->f[F_NAME]);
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

static double expr_value(const jam_table *tb, const expr *e, int r)
{
    double v = jam_table_get(tb, r, e->a);
    return e->b < 0 ? v : v - jam_table_get(tb, r, e->b);
}

/* NaN if a term has no finite column; fmax takes the finite one of two. */
static double expr_error(const jam_table *tb, const expr *e, int r)
{
    double s2 = 0;
    for (int k = 0; k < e->nterm; k++) {
        double v = jam_table_get(tb, r, e->term[k][0]);
        if (e->term[k][1] >= 0)
            v = fmax(v, jam_table_get(tb, r, e->term[k][1]));
        s2 += v * v;
    }
    return sqrt(s2);
}

/* ---------------------------------------------------------------- judge */

typedef struct {
    verdict v;
    double x, err, diff, bound;
    char reason[256];     /* why not checked, or the comparison           */
    char rows[160];       /* which rows it used                           */
} result;

static void judge(const target *t, double x, double err, result *res)
{
    res->x = x;
    res->err = err;
    res->diff = fabs(x - t->value);
    res->bound = sqrt(t->tol * t->tol + 4.0 * err * err);
    if (!isfinite(x)) {
        res->v = V_NOTCHECKED;
        snprintf(res->reason, sizeof res->reason, "value is nan: not computed for this scene");
    } else if (!isfinite(err)) {
        res->v = V_NOTCHECKED;
        snprintf(res->reason, sizeof res->reason, "no error bar (nan)");
    } else if (err > t->tol) {
        res->v = V_NOTCHECKED;
        snprintf(res->reason, sizeof res->reason,
                 "error bar %.3g > tolerance %.3g: the scene cannot resolve it", err, t->tol);
    } else if (res->diff <= res->bound) {
        res->v = V_PASS;
        snprintf(res->reason, sizeof res->reason, "|diff| %.3g <= %.3g", res->diff,
                 res->bound);
    } else {
        res->v = V_FAIL;
        snprintf(res->reason, sizeof res->reason, "|diff| %.3g > %.3g", res->diff,
                 res->bound);
    }
}

static void not_checked(result *res, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void not_checked(result *res, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    res->v = V_NOTCHECKED;
    res->x = res->err = NAN;
    vsnprintf(res->reason, sizeof res->reason, fmt, ap);
    va_end(ap);
}

static int same(double a, double b) { return fabs(a - b) <= 1e-9 * fabs(b); }

/* Rows of the extreme mu (then of the extreme p among them): the chosen row
 * or -1 with res filled in as not checked. */
static jam_status pick_extreme(const jam_table *tb, const char *tpath, const target *t,
                               result *res, int *row)
{
    jam_status st;
    int cmu = -1, cp = -1;
    *row = -1;
    if (t->mu_dir && (st = col_of(tb, tpath, t, "mu", &cmu)))
        return st;
    if (t->p_dir && (st = col_of(tb, tpath, t, "p_target", &cp)))
        return st;
    /* candidates: all rows, narrowed by mu then by p */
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
            double v = jam_table_get(tb, r, cols[k]);
            if (!cand[r] || !isfinite(v))
                continue;
            if (isnan(best) || (dirs[k] < 0 ? v < best : v > best))
                best = v;
        }
        if (isnan(best)) {
            not_checked(res, "no row with a finite %s", what[k]);
            free(cand);
            return JAM_OK;
        }
        int ok = dirs[k] < 0 ? best <= lims[k] * (1 + 1e-9) : best >= lims[k] * (1 - 1e-9);
        if (!ok) {
            if (k == 0)
                not_checked(res, "the scene has no mu %s %g (%s mu = %g)",
                            dirs[k] < 0 ? "<=" : ">=", lims[k],
                            dirs[k] < 0 ? "smallest" : "largest", best);
            else
                not_checked(res, "the scene has no p %s %g at mu = %g (%s p = %g)",
                            dirs[k] < 0 ? "<=" : ">=", lims[k], chosen[0],
                            dirs[k] < 0 ? "smallest" : "largest", best);
            free(cand);
            return JAM_OK;
        }
        chosen[k] = best;
        for (int r = 0; r < n; r++)
            if (cand[r] && !same(jam_table_get(tb, r, cols[k]), best))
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
                        "selection, or the table has duplicate rows)", t->f[F_NAME], nc,
                        tpath, t->f[F_SELECT]);
    if (t->mu_dir && t->p_dir)
        snprintf(res->rows, sizeof res->rows, "mu = %g, p = %g", chosen[0], chosen[1]);
    else if (t->mu_dir)
        snprintf(res->rows, sizeof res->rows, "mu = %g", chosen[0]);
    else
        snprintf(res->rows, sizeof res->rows, "p = %g", chosen[1]);
    return JAM_OK;
}

static jam_status evaluate(const target *t, const jam_table *tb, const char *tpath,
                           result *res)
{
    memset(res, 0, sizeof *res);
    res->x = res->err = NAN;
    if (!tb) {
        not_checked(res, "no %s table given (%s)", tab_name[t->table], tab_opt[t->table]);
        return JAM_OK;
    }
    expr e;
    jam_status st = expr_build(tb, tpath, t, &e);
    if (st)
        return st;
    if (tb->nrows == 0) {
        not_checked(res, "%s has no rows", tpath);
        return JAM_OK;
    }
    int cgt = -1;
    if (t->has_mu_gt && (st = col_of(tb, tpath, t, "mu", &cgt)))
        return st;
    /* rows left out by ",mu>X" */
#define SKIP_ROW(r) (cgt >= 0 && !(jam_table_get(tb, (r), cgt) > t->mu_gt))
    switch (t->sel) {
    case SEL_ROW:
        if (tb->nrows != 1)
            return JAM_FAIL(JAM_ERR_INPUT, "target '%s': select 'row' needs a one-row "
                            "table, %s has %d rows", t->f[F_NAME], tpath, tb->nrows);
        judge(t, expr_value(tb, &e, 0), expr_error(tb, &e, 0), res);
        return JAM_OK;
    case SEL_EXTREME: {
        int r;
        if ((st = pick_extreme(tb, tpath, t, res, &r)))
            return st;
        if (r >= 0)
            judge(t, expr_value(tb, &e, r), expr_error(tb, &e, r), res);
        return JAM_OK;
    }
    case SEL_WMEAN: {
        double sw = 0, swx = 0;
        int used = 0;
        for (int r = 0; r < tb->nrows; r++) {
            if (SKIP_ROW(r))
                continue;
            double x = expr_value(tb, &e, r), s = expr_error(tb, &e, r);
            if (!isfinite(x) || !isfinite(s) || s <= 0)
                continue;
            sw += 1.0 / (s * s);
            swx += x / (s * s);
            used++;
        }
        if (used == 0) {
            not_checked(res, "no row with a finite value and error > 0");
            return JAM_OK;
        }
        judge(t, swx / sw, 1.0 / sqrt(sw), res);
        snprintf(res->rows, sizeof res->rows, "weighted mean of %d of %d rows", used,
                 tb->nrows);
        return JAM_OK;
    }
    case SEL_ALL: {
        int npass = 0, nfail = 0, nnc = 0, nrow = 0, worst = -1;
        double worst_q = -1;
        result r1, first_nc;
        int cmu = jam_table_col(tb, "mu");
        for (int r = 0; r < tb->nrows; r++) {
            if (SKIP_ROW(r))
                continue;
            nrow++;
            judge(t, expr_value(tb, &e, r), expr_error(tb, &e, r), &r1);
            if (r1.v == V_NOTCHECKED) {
                if (nnc++ == 0)
                    first_nc = r1;
                continue;
            }
            r1.v == V_PASS ? npass++ : nfail++;
            /* the worst row: any failure beats any pass, then |diff|/bound */
            double q = r1.diff / r1.bound + (r1.v == V_FAIL ? 1e6 : 0);
            if (q > worst_q) {
                worst_q = q;
                worst = r;
                *res = r1;
            }
        }
        if (nrow == 0) {
            not_checked(res, "no row with mu > %g", t->mu_gt);
            return JAM_OK;
        }
        if (worst < 0) {
            *res = first_nc;
            snprintf(res->rows, sizeof res->rows, "none of %d rows resolvable", nrow);
            return JAM_OK;
        }
        char at[64] = "";
        if (cmu >= 0)
            snprintf(at, sizeof at, " at mu = %g", jam_table_get(tb, worst, cmu));
        snprintf(res->rows, sizeof res->rows, "worst of %d rows%s; %d pass, %d fail, "
                 "%d unresolved", nrow, at, npass, nfail, nnc);
        return JAM_OK;
    }
    }
#undef SKIP_ROW
    return JAM_OK;
}

/* ----------------------------------------------------------------- main */

static const char *verdict_name(verdict v)
{
    return v == V_PASS ? "PASS" : v == V_FAIL ? "FAIL" : "NOT CHECKED";
}

static void print_line(const target *t, const result *res)
{
    char obt[64];
    if (isfinite(res->x))
        snprintf(obt, sizeof obt, "%.6g ± %.2g", res->x, res->err);
    else if (!isnan(res->x))
        snprintf(obt, sizeof obt, "%g", res->x);
    else
        snprintf(obt, sizeof obt, "-");
    char exp[64];
    snprintf(exp, sizeof exp, "%s ± %s (%s)", t->f[F_VALUE], t->f[F_TOL], t->f[F_TOL_BY]);
    printf("%-20s expected %-24s obtained %-22s %s (%s) [%s %s%s%s; %s]", t->f[F_NAME],
           exp, obt, verdict_name(res->v), res->reason, t->f[F_TABLE], t->f[F_COLUMN],
           res->rows[0] ? ", " : "", res->rows, t->f[F_WHERE]);
    if (res->v == V_FAIL)
        printf(" hint: %s", t->f[F_HINT]);
    putchar('\n');
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"targets", required_argument, NULL, 't'},
        {"points", required_argument, NULL, 'p'},
        {"zero", required_argument, NULL, 'z'},
        {"muscale", required_argument, NULL, 'm'},
        {"strict", no_argument, NULL, 's'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *targets_path = NULL, *path[NTAB] = {NULL, NULL, NULL};
    int strict = 0, c;
    while ((c = getopt_long(argc, argv, "t:p:z:m:sh", opts, NULL)) != -1) {
        switch (c) {
        case 't': targets_path = optarg; break;
        case 'p': path[TAB_POINTS] = optarg; break;
        case 'z': path[TAB_ZERO] = optarg; break;
        case 'm': path[TAB_MUSCALE] = optarg; break;
        case 's': strict = 1; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!targets_path || optind < argc) {
        fprintf(stderr, "jam_verify: error: %s\n",
                !targets_path ? "missing --targets FILE" : "unexpected argument");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }

    target_list tl;
    jam_table tab[NTAB];
    int loaded[NTAB] = {0, 0, 0};
    jam_status st = targets_read(targets_path, &tl);
    if (st) {
        fprintf(stderr, "jam_verify: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    for (int k = 0; k < NTAB && !st; k++) {
        if (!path[k])
            continue;
        st = jam_table_read(path[k], &tab[k]);
        if (!st)
            loaded[k] = 1;
    }
    int npass = 0, nfail = 0, nnc = 0;
    if (!st) {
        printf("jam_verify: %d targets from %s\n", tl.n, targets_path);
        /* Evaluate all before printing, so that a bad-input error prints no
         * partial verdict list that could be mistaken for a result. */
        result *res = calloc((size_t)tl.n, sizeof *res);
        if (!res)
            st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
        for (int i = 0; i < tl.n && !st; i++) {
            const target *t = &tl.t[i];
            st = evaluate(t, loaded[t->table] ? &tab[t->table] : NULL, path[t->table],
                          &res[i]);
        }
        for (int i = 0; i < tl.n && !st; i++) {
            print_line(&tl.t[i], &res[i]);
            res[i].v == V_PASS ? npass++ : res[i].v == V_FAIL ? nfail++ : nnc++;
        }
        free(res);
    }
    for (int k = 0; k < NTAB; k++)
        if (loaded[k])
            jam_table_free(&tab[k]);
    targets_free(&tl);
    if (st) {
        fprintf(stderr, "jam_verify: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    printf("verify: %d passed, %d failed, %d not checked\n", npass, nfail, nnc);
    return (nfail > 0 || (strict && nnc > 0)) ? 1 : 0;
}
