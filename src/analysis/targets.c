/* targets.c — reading and checking paper_targets/targets.tsv (targets.h). */
#include "targets.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse_num.h"
#include "tsv.h"

const char *const jam_targets_table_name[JAM_NTABLES] = {"points", "zero", "muscale"};
const char *const jam_targets_table_option[JAM_NTABLES] = {"--points", "--zero", "--muscale"};

static const char *const field_name[JAM_TF_N] = {"name", "value", "tol", "tol_by", "table",
                                                 "column", "error", "status", "select",
                                                 "where", "hint"};

/* ",mu>X,mu<=Y" after all / wmean: the rows kept. */
static int parse_mu_conditions(const char *s, jam_target *t)
{
    char buf[256];
    if (strlen(s) >= sizeof buf) return 0;
    strcpy(buf, s);
    char *save = NULL;
    for (char *item = strtok_r(buf, ",", &save); item; item = strtok_r(NULL, ",", &save)) {
        static const struct { const char *op; int code; } ops[] = {
            {"mu>=", JAM_MU_GE}, {"mu<=", JAM_MU_LE}, {"mu>", JAM_MU_GT}, {"mu<", JAM_MU_LT}};
        int ok = 0;
        for (size_t k = 0; k < sizeof ops / sizeof ops[0] && !ok; k++) {
            size_t len = strlen(ops[k].op);
            if (strncmp(item, ops[k].op, len) != 0) continue;
            if (t->ncond == JAM_TARGET_MAXCOND ||
                !jam_parse_double(item + len, &t->cond_v[t->ncond]))
                return 0;
            t->cond_op[t->ncond++] = ops[k].code;
            ok = 1;
        }
        if (!ok) return 0;
    }
    return 1;
}

/* "min_mu<=0.01,min_p<=5e-5" and friends; returns 0 on a bad token. */
int jam_targets_parse_select(const char *s, jam_target *t)
{
    t->mu_dir = t->p_dir = 0;
    t->ncond = 0;
    if (strcmp(s, "row") == 0) { t->sel = JAM_SELECT_ROW; return 1; }
    static const char *const kw[2] = {"all", "wmean"};
    for (int k = 0; k < 2; k++) {
        size_t len = strlen(kw[k]);
        if (strncmp(s, kw[k], len) != 0 || (s[len] != '\0' && s[len] != ','))
            continue;
        t->sel = k == 0 ? JAM_SELECT_ALL : JAM_SELECT_WMEAN;
        return s[len] == '\0' || parse_mu_conditions(s + len + 1, t);
    }
    t->sel = JAM_SELECT_EXTREME;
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

void jam_targets_free(jam_target_list *tl)
{
    for (int i = 0; i < tl->n; i++)
        for (int k = 0; k < JAM_TF_N; k++)
            free(tl->t[i].f[k]);
    free(tl->t);
    tl->t = NULL;
    tl->n = 0;
}

/* The header row: the column of each field (all required) and of the
 * optional "counted". */
static jam_status read_header(char **field, int nf, const char *path, long lineno,
                              int col[JAM_TF_N], int *col_counted)
{
    for (int k = 0; k < JAM_TF_N; k++) {
        col[k] = -1;
        for (int j = 0; j < nf; j++)
            if (strcmp(field[j], field_name[k]) == 0)
                col[k] = j;
        if (col[k] < 0)
            return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: header row lacks column '%s' "
                            "(expected: name value tol tol_by table column error "
                            "status select where hint)", path, lineno, field_name[k]);
    }
    *col_counted = -1;
    for (int j = 0; j < nf; j++)
        if (strcmp(field[j], "counted") == 0)
            *col_counted = j;
    return JAM_OK;
}

/* One target row into T (zeroed by the caller): its fields copied, then
 * checked one by one, the first bad one named. */
static jam_status read_target(char **field, const int col[JAM_TF_N], int col_counted,
                              const char *path, long lineno, jam_target *t)
{
    t->line = lineno;
    for (int k = 0; k < JAM_TF_N; k++) {
        t->f[k] = strdup(field[col[k]]);
        if (!t->f[k])
            return JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", path);
    }
    if (col_counted >= 0) {
        const char *c = field[col_counted];
        if (strcmp(c, "yes") != 0 && strcmp(c, "no") != 0)
            return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: counted '%s' is neither 'yes' nor 'no'",
                            path, lineno, c);
        t->shown_only = strcmp(c, "no") == 0;
    }
    if (t->f[JAM_TF_NAME][0] == '\0')
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: empty name", path, lineno);
    if (!jam_parse_double(t->f[JAM_TF_VALUE], &t->value))
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: value '%s' is not a number", path,
                        lineno, t->f[JAM_TF_VALUE]);
    if (!jam_parse_double(t->f[JAM_TF_TOL], &t->tol) || t->tol <= 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: tol '%s' is not a number > 0", path,
                        lineno, t->f[JAM_TF_TOL]);
    if (strcmp(t->f[JAM_TF_TOL_BY], "paper") != 0 && strcmp(t->f[JAM_TF_TOL_BY], "ours") != 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: tol_by '%s' is neither 'paper' nor "
                        "'ours'", path, lineno, t->f[JAM_TF_TOL_BY]);
    t->table = -1;
    for (int k = 0; k < JAM_NTABLES; k++)
        if (strcmp(t->f[JAM_TF_TABLE], jam_targets_table_name[k]) == 0)
            t->table = k;
    if (t->table < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: table '%s' is not points, zero or "
                        "muscale", path, lineno, t->f[JAM_TF_TABLE]);
    if (!jam_targets_parse_select(t->f[JAM_TF_SELECT], t))
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: select '%s' is not row, all[,mu>X...], "
                        "wmean[,mu<=X...] or a list of min_mu<=X, max_mu>=X, min_p<=Y, "
                        "max_p>=Y", path,
                        lineno, t->f[JAM_TF_SELECT]);
    if (t->f[JAM_TF_COLUMN][0] == '\0' || t->f[JAM_TF_ERROR][0] == '\0' ||
        t->f[JAM_TF_STATUS][0] == '\0')
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: empty column, error or status field "
                        "(write '-' for none)", path, lineno);
    return JAM_OK;
}

/* A zeroed target at the end of TL, its array grown when full. */
static jam_status append_target(jam_target_list *tl, int *cap_t, const char *path)
{
    if (tl->n == *cap_t) {
        int cap = *cap_t ? 2 * *cap_t : 32;
        jam_target *nt = realloc(tl->t, (size_t)cap * sizeof *nt);
        if (!nt)
            return JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", path);
        tl->t = nt;
        *cap_t = cap;
    }
    memset(&tl->t[tl->n], 0, sizeof tl->t[0]);
    tl->n++;
    return JAM_OK;
}

jam_status jam_targets_read(const char *path, jam_target_list *tl)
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
    int col[JAM_TF_N], col_counted = -1, have_header = 0, ncols = 0, cap_t = 0;
    jam_status st = JAM_OK;
    while (!st && (len = getline(&line, &cap, f)) != -1) {
        lineno++;
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
            line[--len] = '\0';
        if (len == 0 || line[0] == '#')
            continue;
        char *field[64];
        int nf = jam_tsv_split_tabs(line, field, 64);
        if (nf > 64) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: more than 64 fields", path, lineno);
        } else if (!have_header) {
            st = read_header(field, nf, path, lineno, col, &col_counted);
            ncols = nf;
            have_header = 1;
        } else if (nf != ncols) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: %d fields, the header has %d", path,
                          lineno, nf, ncols);
        } else if (!(st = append_target(tl, &cap_t, path))) {
            st = read_target(field, col, col_counted, path, lineno, &tl->t[tl->n - 1]);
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
        jam_targets_free(tl);
    return st;
}

int jam_targets_row_kept(const jam_target *t, double mu)
{
    for (int k = 0; k < t->ncond; k++) {
        double v = t->cond_v[k];
        int ok = t->cond_op[k] == JAM_MU_GT ? mu > v : t->cond_op[k] == JAM_MU_GE ? mu >= v
               : t->cond_op[k] == JAM_MU_LT ? mu < v : mu <= v;
        if (!ok) return 0;
    }
    return 1;
}
