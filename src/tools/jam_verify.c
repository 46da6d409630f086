/* jam_verify — compare a scene's result tables with the paper's numbers
 * (paper_targets/targets.tsv; layout and verdict rule in
 * paper_targets/README.md, the rule itself in src/lib/verdict.h).  A table
 * of verdicts (name, paper v +- t, ours x +- e, delta/sigma, verdict,
 * reason), optionally also as TSV, then the summary line
 * "verify: N passed, M failed, K unresolved, J not checked".
 *
 * --alt LABEL=ZERO.tsv,MUSCALE.tsv (repeatable) evaluates the targets of
 * the zero and muscale tables once more on other tables (the p -> 0 fits
 * over another pressure range) and prints those values and verdicts next to
 * the main ones: they show how much the range matters, they are not
 * counted. */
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
#include "verdict.h"

static const char *usage_text =
    "usage: jam_verify --targets TARGETS.tsv [--points POINTS.tsv] [--zero ZERO.tsv]\n"
    "                  [--muscale MUSCALE.tsv] [--alt LABEL=ZERO.tsv,MUSCALE.tsv]...\n"
    "                  [--tsv OUT.tsv] [--strict]\n"
    "Compare the scene tables (pipeline/FORMATS.md 4-6) with the paper's numbers.\n"
    "  -t, --targets FILE    paper_targets/targets.tsv (required)\n"
    "  -p, --points FILE     points.tsv   (targets with table = points)\n"
    "  -z, --zero FILE       zero.tsv     (table = zero)\n"
    "  -m, --muscale FILE    muscale.tsv  (table = muscale)\n"
    "  -a, --alt L=Z,M       also show zero/muscale targets on the tables Z, M\n"
    "                        (labelled L; shown, not counted; up to 4)\n"
    "  -o, --tsv FILE        write the verdict table as TSV too\n"
    "  -s, --strict          also exit 1 on UNRESOLVED or NOT CHECKED\n"
    "  -h, --help            this text\n"
    "Verdict, with ours x +- e, the paper's v +- t, sigma = sqrt(t^2 + e^2):\n"
    "  FAIL         |x - v| > 2 sigma, whatever e is, or the fit was refused\n"
    "               because the data contradict its law\n"
    "  PASS         |x - v| <= 2 sigma and e <= t\n"
    "  UNRESOLVED   |x - v| <= 2 sigma but e > t, or no error bar, or the\n"
    "               fit's exponent is not determined\n"
    "  NOT CHECKED  the scene has no data for it (no table, no row in range,\n"
    "               too few points for the fit), with the reason\n"
    "Last line: 'verify: N passed, M failed, K unresolved, J not checked'.\n"
    "exit: 0 nothing failed, 1 a target failed (or, with --strict, was\n"
    "      unresolved or not checked), 2 usage, 3 bad input (garbled targets\n"
    "      file, missing column, table that does not parse), 4 a file cannot\n"
    "      be read or written, 8 out of memory.\n";

enum { TAB_POINTS, TAB_ZERO, TAB_MUSCALE, NTAB };
static const char *const tab_name[NTAB] = {"points", "zero", "muscale"};
static const char *const tab_opt[NTAB] = {"--points", "--zero", "--muscale"};

/* The text columns of targets.tsv, in the order of this enum. */
enum { F_NAME, F_VALUE, F_TOL, F_TOL_BY, F_TABLE, F_COLUMN, F_ERROR, F_STATUS,
       F_SELECT, F_WHERE, F_HINT, NF };
static const char *const field_name[NF] = {"name", "value", "tol", "tol_by", "table",
                                           "column", "error", "status", "select",
                                           "where", "hint"};

typedef enum { SEL_ROW, SEL_ALL, SEL_WMEAN, SEL_EXTREME } sel_kind;
enum { MU_GT, MU_GE, MU_LT, MU_LE };
#define MAXCOND 4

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
    /* SEL_ALL, SEL_WMEAN: only rows whose mu meets every condition */
    int ncond, cond_op[MAXCOND];
    double cond_v[MAXCOND];
} target;

typedef struct {
    target *t;
    int n;
} target_list;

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

/* ",mu>X,mu<=Y" after all / wmean: the rows kept. */
static int parse_mu_conditions(const char *s, target *t)
{
    char buf[256];
    if (strlen(s) >= sizeof buf) return 0;
    strcpy(buf, s);
    char *save = NULL;
    for (char *item = strtok_r(buf, ",", &save); item; item = strtok_r(NULL, ",", &save)) {
        static const struct { const char *op; int code; } ops[] = {
            {"mu>=", MU_GE}, {"mu<=", MU_LE}, {"mu>", MU_GT}, {"mu<", MU_LT}};
        int ok = 0;
        for (size_t k = 0; k < sizeof ops / sizeof ops[0] && !ok; k++) {
            size_t len = strlen(ops[k].op);
            if (strncmp(item, ops[k].op, len) != 0) continue;
            if (t->ncond == MAXCOND || !jam_parse_double(item + len, &t->cond_v[t->ncond]))
                return 0;
            t->cond_op[t->ncond++] = ops[k].code;
            ok = 1;
        }
        if (!ok) return 0;
    }
    return 1;
}

/* "min_mu<=0.01,min_p<=5e-5" and friends; returns 0 on a bad token. */
static int parse_select(const char *s, target *t)
{
    t->mu_dir = t->p_dir = 0;
    t->ncond = 0;
    if (strcmp(s, "row") == 0) { t->sel = SEL_ROW; return 1; }
    static const char *const kw[2] = {"all", "wmean"};
    for (int k = 0; k < 2; k++) {
        size_t len = strlen(kw[k]);
        if (strncmp(s, kw[k], len) != 0 || (s[len] != '\0' && s[len] != ','))
            continue;
        t->sel = k == 0 ? SEL_ALL : SEL_WMEAN;
        return s[len] == '\0' || parse_mu_conditions(s + len + 1, t);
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
                                  "status select where hint)", path, lineno, field_name[k]);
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
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: select '%s' is not row, all[,mu>X...], "
                          "wmean[,mu<=X...] or a list of min_mu<=X, max_mu>=X, min_p<=Y, "
                          "max_p>=Y", path,
                          lineno, t->f[F_SELECT]);
            break;
        }
        if (t->f[F_COLUMN][0] == '\0' || t->f[F_ERROR][0] == '\0' ||
            t->f[F_STATUS][0] == '\0') {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: empty column, error or status field "
                          "(write '-' for none)", path, lineno);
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

static jam_status col_of(const jam_tsv_table *tb, const char *tpath, const target *t,
                         const char *name, int *c)
{
    *c = jam_tsv_table_col(tb, name);
    if (*c < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s' (targets line %ld): %s has no "
                        "column '%s'", t->f[F_NAME], t->line, tpath, name);
    return JAM_OK;
}

static jam_status expr_build(const jam_tsv_table *tb, const char *tpath, const target *t,
                             expr *e)
{
    jam_status st;
    char buf[256];
    const char *c = t->f[F_COLUMN];
    e->b = -1;
    if (jam_tsv_table_col(tb, c) >= 0 || !strchr(c, '-')) {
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
    e->status = -1;
    if (strcmp(t->f[F_STATUS], "-") != 0 &&
        (st = col_of(tb, tpath, t, t->f[F_STATUS], &e->status)))
        return st;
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

/* The reason a fit recorded for its outcome: the table comment
 * "<status col>: ..." (muscale) or "<status col> mu=<mu>: ..." (zero). */
static void outcome_reason(const jam_tsv_table *tb, const expr *e, int r, char *buf,
                           size_t n)
{
    buf[0] = '\0';
    if (e->status < 0) return;
    const char *col = tb->name[e->status];
    char key[160];
    int cmu = jam_tsv_table_col(tb, "mu");
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 0 && cmu >= 0)
            snprintf(key, sizeof key, "%s mu=%.10g: ", col, jam_tsv_table_get(tb, r, cmu));
        else
            snprintf(key, sizeof key, "%s: ", col);
        for (int k = 0; k < tb->ncomments; k++)
            if (strncmp(tb->comment[k], key, strlen(key)) == 0) {
                snprintf(buf, n, "%s", tb->comment[k] + strlen(key));
                return;
            }
    }
}

static jam_status row_outcome(const jam_tsv_table *tb, const char *tpath, const target *t,
                              const expr *e, int r, int *outcome)
{
    *outcome = JAM_OUTCOME_OK;
    if (e->status < 0) return JAM_OK;
    double o = jam_tsv_table_get(tb, r, e->status);
    if (!(o == JAM_OUTCOME_OK || o == JAM_OUTCOME_LAW_REJECTED || o == JAM_OUTCOME_NO_DATA ||
          o == JAM_OUTCOME_UNTESTED || o == JAM_OUTCOME_REFUSED ||
          o == JAM_OUTCOME_UNDETERMINED))
        return JAM_FAIL(JAM_ERR_INPUT, "target '%s': %s row %d: %s = %g is not an "
                        "outcome code (-2..3)", t->f[F_NAME], tpath, r + 1,
                        t->f[F_STATUS], o);
    *outcome = (int)o;
    return JAM_OK;
}

/* One row judged with its fit's outcome first. */
static jam_status judge_row(const target *t, const jam_tsv_table *tb, const char *tpath,
                            const expr *e, int r, jam_judgement *j)
{
    int outcome;
    jam_status st = row_outcome(tb, tpath, t, e, r, &outcome);
    if (st) return st;
    char why[320];
    outcome_reason(tb, e, r, why, sizeof why);
    jam_verdict_judge_outcome(t->value, t->tol, expr_value(tb, e, r), expr_error(tb, e, r),
                              outcome, why, j);
    return JAM_OK;
}

/* ---------------------------------------------------------------- judge */

typedef struct {
    jam_judgement j;
    char rows[200];       /* which rows it used                           */
} result;

static int same(double a, double b) { return fabs(a - b) <= 1e-9 * fabs(b); }

static int row_kept(const target *t, double mu)
{
    for (int k = 0; k < t->ncond; k++) {
        double v = t->cond_v[k];
        int ok = t->cond_op[k] == MU_GT ? mu > v : t->cond_op[k] == MU_GE ? mu >= v
               : t->cond_op[k] == MU_LT ? mu < v : mu <= v;
        if (!ok) return 0;
    }
    return 1;
}

/* Rows of the extreme mu (then of the extreme p among them): the chosen row
 * or -1 with res filled in as not checked. */
static jam_status pick_extreme(const jam_tsv_table *tb, const char *tpath, const target *t,
                               result *res, int *row)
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

/* Every kept row must agree: FAIL if any row fails, else UNRESOLVED if any
 * is unresolved, else PASS if any passes; the row reported is the worst of
 * the deciding kind (largest delta/sigma). */
static jam_status judge_all(const target *t, const jam_tsv_table *tb, const char *tpath,
                            const expr *e, int cmu, result *res)
{
    int count[4] = {0, 0, 0, 0}, nrow = 0, worst = -1;
    double worst_q = -1;
    jam_judgement j1, best = {0};
    jam_status st;
    for (int r = 0; r < tb->nrows; r++) {
        if (cmu >= 0 && !row_kept(t, jam_tsv_table_get(tb, r, cmu)))
            continue;
        nrow++;
        if ((st = judge_row(t, tb, tpath, e, r, &j1)))
            return st;
        count[j1.v]++;
        /* rank: FAIL > UNRESOLVED > PASS > NOT CHECKED, then delta/sigma */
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
                                t->f[F_SELECT]);
        return JAM_OK;
    }
    res->j = best;
    char at[64] = "";
    if (cmu >= 0)
        snprintf(at, sizeof at, " at mu = %g", jam_tsv_table_get(tb, worst, cmu));
    snprintf(res->rows, sizeof res->rows, "worst of %d rows%s; %d pass, %d fail, "
             "%d unresolved, %d not checked", nrow, at, count[JAM_V_PASS],
             count[JAM_V_FAIL], count[JAM_V_UNRESOLVED], count[JAM_V_NOT_CHECKED]);
    return JAM_OK;
}

/* Inverse-variance weighted mean of the kept rows that have a value and an
 * error; the error is scaled by sqrt(chi2/dof) when the rows scatter more
 * than their errors (Birge ratio > 1). */
static jam_status judge_wmean(const target *t, const jam_tsv_table *tb, const char *tpath,
                              const expr *e, int cmu, result *res)
{
    double sw = 0, swx = 0;
    int used = 0;
    jam_status st;
    for (int pass = 0; pass < 2; pass++) {
        double mean = pass ? swx / sw : 0, chi2 = 0;
        for (int r = 0; r < tb->nrows; r++) {
            if (cmu >= 0 && !row_kept(t, jam_tsv_table_get(tb, r, cmu)))
                continue;
            int outcome;
            if ((st = row_outcome(tb, tpath, t, e, r, &outcome)))
                return st;
            if (outcome != JAM_OUTCOME_OK && outcome != JAM_OUTCOME_LAW_REJECTED)
                continue;
            double x = expr_value(tb, e, r), s = expr_error(tb, e, r);
            if (!isfinite(x) || !isfinite(s) || s <= 0)
                continue;
            if (pass == 0) {
                sw += 1.0 / (s * s);
                swx += x / (s * s);
                used++;
            } else {
                chi2 += (x - mean) * (x - mean) / (s * s);
            }
        }
        if (pass == 0 && used == 0) {
            jam_verdict_not_checked(&res->j, "no row with a value and an error > 0");
            return JAM_OK;
        }
        if (pass == 1) {
            double birge = used > 1 && chi2 / (used - 1) > 1 ? sqrt(chi2 / (used - 1)) : 1;
            jam_verdict_judge(t->value, t->tol, mean, birge / sqrt(sw), &res->j);
            snprintf(res->rows, sizeof res->rows, "weighted mean of %d of %d rows, "
                     "chi2/dof %.3g%s", used, tb->nrows,
                     used > 1 ? chi2 / (used - 1) : NAN,
                     birge > 1 ? " (error scaled by its root)" : "");
        }
    }
    return JAM_OK;
}

static jam_status evaluate(const target *t, const jam_tsv_table *tb, const char *tpath,
                           result *res)
{
    memset(res, 0, sizeof *res);
    if (!tb) {
        jam_verdict_not_checked(&res->j, "no %s table given (%s)", tab_name[t->table],
                                tab_opt[t->table]);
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
    case SEL_ROW:
        if (tb->nrows != 1)
            return JAM_FAIL(JAM_ERR_INPUT, "target '%s': select 'row' needs a one-row "
                            "table, %s has %d rows", t->f[F_NAME], tpath, tb->nrows);
        return judge_row(t, tb, tpath, &e, 0, &res->j);
    case SEL_EXTREME: {
        int r;
        if ((st = pick_extreme(tb, tpath, t, res, &r)))
            return st;
        return r >= 0 ? judge_row(t, tb, tpath, &e, r, &res->j) : JAM_OK;
    }
    case SEL_WMEAN:
        return judge_wmean(t, tb, tpath, &e, cmu, res);
    case SEL_ALL:
        if (cmu < 0) cmu = jam_tsv_table_col(tb, "mu");
        return judge_all(t, tb, tpath, &e, cmu, res);
    }
    return JAM_OK;
}

/* ----------------------------------------------------------------- output */

#define MAXALT 4
typedef struct {
    const char *label, *path[NTAB];
    int owned;             /* label and paths allocated (--alt), freed with it */
    jam_tsv_table tab[NTAB];
    int loaded[NTAB];
} table_set;

static void fmt_ours(char *buf, size_t n, const jam_judgement *j)
{
    if (!isfinite(j->x)) snprintf(buf, n, "-");
    else if (isfinite(j->e)) snprintf(buf, n, "%.5g ± %.3g", j->x, j->e);
    else snprintf(buf, n, "%.5g ± ?", j->x);
}

/* ares[a] points at this target's result on alternative a. */
static void print_line(const target *t, const result *res, int nalt,
                       const table_set *alt, const result *const *ares)
{
    char ours[64], paper[64], dz[16];
    fmt_ours(ours, sizeof ours, &res->j);
    snprintf(paper, sizeof paper, "%s ± %s", t->f[F_VALUE], t->f[F_TOL]);
    if (isfinite(res->j.dz)) snprintf(dz, sizeof dz, "%.2f", res->j.dz);
    else snprintf(dz, sizeof dz, "-");
    printf("%-18s %-16s %-6s %-20s %6s  %-11s  %s", t->f[F_NAME], paper, t->f[F_TOL_BY],
           ours, dz, jam_verdict_name(res->j.v), res->j.reason);
    if (res->rows[0]) printf(" [%s]", res->rows);
    if (res->j.v == JAM_V_FAIL) printf(" hint: %s", t->f[F_HINT]);
    putchar('\n');
    if (t->table == TAB_POINTS || nalt == 0) return;
    printf("%-18s", "");
    for (int a = 0; a < nalt; a++) {
        const jam_judgement *aj = &ares[a][0].j;
        char o[64];
        fmt_ours(o, sizeof o, aj);
        printf("%s %s: %s %s", a ? ";" : "  range", alt[a].label, o, jam_verdict_name(aj->v));
    }
    printf("  (shown, not counted)\n");
}

/* The verdict table as TSV: text columns, tab-free reasons. */
static void tsv_text(FILE *f, const char *s)
{
    for (; *s; s++) fputc(*s == '\t' || *s == '\n' ? ' ' : *s, f);
}

static jam_status write_tsv(const char *path, const target_list *tl, result *const *res,
                            int nalt, const table_set *alt, result *const *ares)
{
    jam_tsv_writer w;
    jam_status st = jam_tsv_open(&w, path);
    if (st) return st;
    jam_tsv_comment(&w, "tool: jam_verify");
    jam_tsv_comment(&w, "rule: paper_targets/README.md (verdict rule)");
    /* text columns: the header and rows are written here, the writer only
     * provides the temporary, the comments and the commit */
    FILE *f = w.f;
    fprintf(f, "name\tvalue\ttol\ttol_by\tx\te\tdelta_over_sigma\tverdict\treason\trows");
    for (int a = 0; a < nalt; a++)
        fprintf(f, "\t%s_x\t%s_e\t%s_verdict", alt[a].label, alt[a].label, alt[a].label);
    fputc('\n', f);
    for (int i = 0; i < tl->n; i++) {
        const target *t = &tl->t[i];
        const jam_judgement *j = &res[0][i].j;
        fprintf(f, "%s\t%s\t%s\t%s\t%.10g\t%.10g\t%.4g\t%s\t", t->f[F_NAME], t->f[F_VALUE],
                t->f[F_TOL], t->f[F_TOL_BY], j->x, j->e, j->dz, jam_verdict_name(j->v));
        tsv_text(f, j->reason);
        fputc('\t', f);
        tsv_text(f, res[0][i].rows);
        for (int a = 0; a < nalt; a++) {
            const jam_judgement *aj = &ares[a][i].j;
            if (t->table == TAB_POINTS)
                fprintf(f, "\tnan\tnan\t-");
            else
                fprintf(f, "\t%.10g\t%.10g\t%s", aj->x, aj->e, jam_verdict_name(aj->v));
        }
        fputc('\n', f);
    }
    return jam_tsv_commit(&w);
}

/* ----------------------------------------------------------------- main */

static jam_status parse_alt(const char *arg, table_set *s)
{
    memset(s, 0, sizeof *s);
    const char *eq = strchr(arg, '='), *comma = eq ? strchr(eq, ',') : NULL;
    if (!eq || !comma || eq == arg || comma == eq + 1 || !comma[1])
        return JAM_FAIL(JAM_ERR_USAGE, "--alt '%s': expected LABEL=ZERO.tsv,MUSCALE.tsv",
                        arg);
    s->label = strndup(arg, (size_t)(eq - arg));
    s->path[TAB_ZERO] = strndup(eq + 1, (size_t)(comma - eq - 1));
    s->path[TAB_MUSCALE] = strdup(comma + 1);
    s->owned = 1;
    if (!s->label || !s->path[TAB_ZERO] || !s->path[TAB_MUSCALE])
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    return JAM_OK;
}

static jam_status load_set(table_set *s)
{
    for (int k = 0; k < NTAB; k++) {
        if (!s->path[k]) continue;
        jam_status st = jam_tsv_table_read(s->path[k], &s->tab[k]);
        if (st) return st;
        s->loaded[k] = 1;
    }
    return JAM_OK;
}

static void free_set(table_set *s)
{
    for (int k = 0; k < NTAB; k++)
        if (s->loaded[k]) jam_tsv_table_free(&s->tab[k]);
    if (s->owned) {
        free((char *)s->label);
        for (int k = 0; k < NTAB; k++) free((char *)s->path[k]);
    }
}

static jam_status evaluate_set(const target_list *tl, const table_set *s, result *res)
{
    for (int i = 0; i < tl->n; i++) {
        const target *t = &tl->t[i];
        jam_status st = evaluate(t, s->loaded[t->table] ? &s->tab[t->table] : NULL,
                                 s->path[t->table], &res[i]);
        if (st) return st;
    }
    return JAM_OK;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"targets", required_argument, NULL, 't'},
        {"points", required_argument, NULL, 'p'},
        {"zero", required_argument, NULL, 'z'},
        {"muscale", required_argument, NULL, 'm'},
        {"alt", required_argument, NULL, 'a'},
        {"tsv", required_argument, NULL, 'o'},
        {"strict", no_argument, NULL, 's'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *targets_path = NULL, *tsv_path = NULL;
    table_set main_set = {0}, alt[MAXALT];
    int nalt = 0, strict = 0, c;
    jam_status st = JAM_OK;
    while (!st && (c = getopt_long(argc, argv, "t:p:z:m:a:o:sh", opts, NULL)) != -1) {
        switch (c) {
        case 't': targets_path = optarg; break;
        case 'p': main_set.path[TAB_POINTS] = optarg; break;
        case 'z': main_set.path[TAB_ZERO] = optarg; break;
        case 'm': main_set.path[TAB_MUSCALE] = optarg; break;
        case 'a':
            if (nalt == MAXALT) st = JAM_FAIL(JAM_ERR_USAGE, "--alt: at most %d", MAXALT);
            else st = parse_alt(optarg, &alt[nalt++]);   /* counted: freed below */
            break;
        case 'o': tsv_path = optarg; break;
        case 's': strict = 1; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (st) {
        fprintf(stderr, "jam_verify: error: %s\n", jam_last_error());
        for (int a = 0; a < nalt; a++) free_set(&alt[a]);
        return jam_exit_code(st);
    }
    if (!targets_path || optind < argc) {
        fprintf(stderr, "jam_verify: error: %s\n",
                !targets_path ? "missing --targets FILE" : "unexpected argument");
        fputs(usage_text, stderr);
        for (int a = 0; a < nalt; a++) free_set(&alt[a]);
        return jam_exit_code(JAM_ERR_USAGE);
    }

    target_list tl = {0};
    result *res[1 + MAXALT] = {0};
    int count[4] = {0, 0, 0, 0};
    st = targets_read(targets_path, &tl);
    if (!st) st = load_set(&main_set);
    for (int a = 0; a < nalt && !st; a++) st = load_set(&alt[a]);
    for (int a = 0; a <= nalt && !st; a++)
        if (!(res[a] = calloc((size_t)tl.n, sizeof *res[a])))
            st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    /* Evaluate all before printing, so that a bad-input error prints no
     * partial verdict list that could be mistaken for a result. */
    if (!st) st = evaluate_set(&tl, &main_set, res[0]);
    for (int a = 0; a < nalt && !st; a++) st = evaluate_set(&tl, &alt[a], res[1 + a]);
    if (!st && tsv_path) st = write_tsv(tsv_path, &tl, res, nalt, alt, res + 1);
    if (!st) {
        printf("jam_verify: %d targets from %s\n", tl.n, targets_path);
        printf("%-18s %-16s %-6s %-20s %6s  %-11s  %s\n", "name", "paper v ± t", "tol",
               "ours x ± e", "Δ/σ", "verdict", "reason [rows]");
        for (int i = 0; i < tl.n; i++) {
            const result *ai[MAXALT];
            for (int a = 0; a < nalt; a++) ai[a] = &res[1 + a][i];
            print_line(&tl.t[i], &res[0][i], nalt, alt, ai);
            count[res[0][i].j.v]++;
        }
    }
    for (int a = 0; a <= nalt; a++) free(res[a]);
    free_set(&main_set);
    for (int a = 0; a < nalt; a++) free_set(&alt[a]);
    targets_free(&tl);
    if (st) {
        fprintf(stderr, "jam_verify: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    printf("verify: %d passed, %d failed, %d unresolved, %d not checked\n",
           count[JAM_V_PASS], count[JAM_V_FAIL], count[JAM_V_UNRESOLVED],
           count[JAM_V_NOT_CHECKED]);
    int bad = count[JAM_V_FAIL] > 0 ||
              (strict && (count[JAM_V_UNRESOLVED] > 0 || count[JAM_V_NOT_CHECKED] > 0));
    return bad ? 1 : 0;
}
