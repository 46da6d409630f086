/* study.c — one study scene's realizations, costs and stamps (see study.h). */
#include "study.h"

#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>

#include "jsonl.h"
#include "parse_num.h"
#include "tsv.h"

static void make_key(double mu, double p, char key[JAM_STUDY_KEY])
{
    snprintf(key, JAM_STUDY_KEY, "%.6g|%.6g", mu, p);
}

int jam_study_key_cmp(const char *a, const char *b)
{
    double amu = NAN, ap = NAN, bmu = NAN, bp = NAN;
    sscanf(a, "%lf|%lf", &amu, &ap);
    sscanf(b, "%lf|%lf", &bmu, &bp);
    if (amu != bmu) return amu < bmu ? -1 : 1;
    if (ap != bp) return ap < bp ? -1 : 1;
    return 0;
}

const jam_study_point *jam_study_point_find(const jam_study_scene *s, const char *key)
{
    for (int i = 0; i < s->npoints; i++)
        if (strcmp(s->point[i].key, key) == 0) return &s->point[i];
    return NULL;
}

const jam_study_realization *jam_study_realization_find(const jam_study_point *pt, int r)
{
    for (int j = 0; j < pt->n; j++)
        if (pt->real[j].r == r) return &pt->real[j];
    return NULL;
}

double jam_study_param(const jam_study_point *pt, const char *name)
{
    for (int i = 0; i < pt->npar; i++)
        if (strcmp(pt->par_name[i], name) == 0) return pt->par_value[i];
    return NAN;
}

/* Summed in order and divided, not GSL's running mean (gsl_stats_mean):
 * the arithmetic of the awk scripts these tables replaced, so that the same
 * inputs keep giving the same bytes (the running mean moves the 10th digit of
 * a few values of the cost table). */
void jam_study_mean_se(const double *v, int n, double *mean, double *se)
{
    double s = 0, q = 0;
    for (int i = 0; i < n; i++) s += v[i];
    *mean = n >= 1 ? s / n : NAN;
    for (int i = 0; i < n; i++) q += (v[i] - *mean) * (v[i] - *mean);
    *se = n >= 2 ? sqrt(q / (n - 1) / n) : NAN;
}

static jam_status nomem(const char *what)
{
    return JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", what);
}

/* The point with KEY, appended (with mu, p) if new; NULL if out of memory. */
static jam_study_point *point_get(jam_study_scene *s, const char *key, double mu, double p)
{
    jam_study_point *pt = (jam_study_point *)jam_study_point_find(s, key);
    if (pt) return pt;
    jam_study_point *grown = realloc(s->point, (size_t)(s->npoints + 1) * sizeof *grown);
    if (!grown) return NULL;
    s->point = grown;
    pt = &s->point[s->npoints++];
    memset(pt, 0, sizeof *pt);
    snprintf(pt->key, sizeof pt->key, "%s", key);
    pt->mu = mu;
    pt->p_target = p;
    return pt;
}

static jam_status append_version(jam_study_scene *s, const char *comment, const char *path)
{
    size_t old = s->versions ? strlen(s->versions) : 0;
    char *grown = realloc(s->versions, old + strlen(comment) + 2);
    if (!grown) return nomem(path);
    grown[old] = '\0';
    strcat(strcat(grown, " "), comment);
    s->versions = grown;
    return JAM_OK;
}

static jam_status read_realizations(const char *path, int ncols, const char *const *cols,
                                    jam_study_scene *s)
{
    struct stat sb;
    if (stat(path, &sb) != 0 || sb.st_size == 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: missing or empty (run: make SCENE=%s tables)", path,
                        s->name);
    jam_tsv_table t;
    jam_status st = jam_tsv_table_read(path, &t);
    if (st) return st;
    enum { MU, P, R, CONV, NFIXED };
    static const char *const fixed[NFIXED] = {"mu", "p_target", "realization", "converged"};
    int cf[NFIXED], *cc = calloc((size_t)ncols + 1, sizeof *cc);
    if (!cc) st = nomem(path);
    for (int k = 0; !st && k < NFIXED; k++) st = jam_tsv_table_require_col(&t, path, fixed[k], &cf[k]);
    /* "?NAME": an optional column (NaN where the table has none) */
    for (int k = 0; !st && k < ncols; k++)
        if (cols[k][0] == '?') cc[k] = jam_tsv_table_col(&t, cols[k] + 1);
        else st = jam_tsv_table_require_col(&t, path, cols[k], &cc[k]);
    for (int i = 0; !st && i < t.ncomments; i++)
        if (strncmp(t.comment[i], "code_version:", 13) == 0 ||
            strncmp(t.comment[i], "input_code_version:", 19) == 0)
            st = append_version(s, t.comment[i], path);
    for (int row = 0; !st && row < t.nrows; row++) {
        double mu = jam_tsv_table_get(&t, row, cf[MU]), p = jam_tsv_table_get(&t, row, cf[P]);
        char key[JAM_STUDY_KEY];
        make_key(mu, p, key);
        jam_study_point *pt = point_get(s, key, mu, p);
        int r = (int)jam_tsv_table_get(&t, row, cf[R]);
        jam_study_realization *grown = pt ? realloc(pt->real, (size_t)(pt->n + 1) * sizeof *grown) : NULL;
        double *v = grown ? malloc((size_t)(ncols ? ncols : 1) * sizeof *v) : NULL;
        if (!v) {
            if (grown) pt->real = grown;
            st = nomem(path);
            break;
        }
        pt->real = grown;
        if (jam_study_realization_find(pt, r)) {
            free(v);
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: realization %d listed twice at mu = %g, p = %g",
                          path, r, mu, p);
            break;
        }
        jam_study_realization *re = &pt->real[pt->n++];
        memset(re, 0, sizeof *re);
        re->r = r;
        re->converged = jam_tsv_table_get(&t, row, cf[CONV]) != 0;
        re->v = v;
        for (int k = 0; k < ncols; k++) v[k] = cc[k] < 0 ? NAN : jam_tsv_table_get(&t, row, cc[k]);
    }
    free(cc);
    jam_tsv_table_free(&t);
    return st;
}

static jam_status read_events(const char *path, jam_study_scene *s)
{
    FILE *f = fopen(path, "r");
    if (!f) return JAM_FAIL(JAM_ERR_INPUT, "%s: missing (no CPU times for scene %s)", path, s->name);
    char *line = NULL, word[64];
    size_t cap = 0;
    while (getline(&line, &cap, f) > 0) {
        double steps, mu, p, r, cpu = 0, wall = 0;
        if (!jam_jsonl_field(line, "event", word, sizeof word) || strcmp(word, "finish") != 0 ||
            !jam_jsonl_field(line, "tool", word, sizeof word) || strcmp(word, "jam_simulate") != 0 ||
            !jam_jsonl_number(line, "steps", &steps) || !jam_jsonl_number(line, "mu", &mu) ||
            !jam_jsonl_number(line, "p", &p) || !jam_jsonl_number(line, "realization", &r))
            continue;
        jam_jsonl_number(line, "cpu_s", &cpu);
        jam_jsonl_number(line, "wall_s", &wall);
        char key[JAM_STUDY_KEY];
        make_key(mu, p, key);
        const jam_study_point *pt = jam_study_point_find(s, key);
        jam_study_realization *re = pt ? (jam_study_realization *)jam_study_realization_find(pt, (int)r) : NULL;
        if (!re) continue;          /* a packing the table does not list */
        re->has_cost = 1;           /* later lines win: the last run counts */
        re->steps = steps;
        re->cpu_s = cpu;
        re->wall_s = wall;
    }
    free(line);
    fclose(f);
    return JAM_OK;
}

/* One stamp's "key = value" lines into the parameters of its point (if the
 * table has that point; a later stamp of the same point wins). */
static jam_status read_stamp(const char *path, jam_study_scene *s)
{
    FILE *f = fopen(path, "r");
    if (!f) return JAM_FAIL(JAM_ERR_IO, "%s: cannot read", path);
    char *line = NULL, **name = NULL;
    double *value = NULL;
    size_t cap = 0;
    int n = 0;
    jam_status st = JAM_OK;
    while (!st && getline(&line, &cap, f) > 0) {
        line[strcspn(line, "\n")] = '\0';
        char *eq = strstr(line, " = ");
        if (!eq) continue;
        *eq = '\0';
        char **gn = realloc(name, (size_t)(n + 1) * sizeof *gn);
        if (gn) name = gn;
        double *gv = gn ? realloc(value, (size_t)(n + 1) * sizeof *gv) : NULL;
        if (gv) value = gv;
        if (!gv || !(name[n] = strdup(line))) { st = nomem(path); break; }
        if (!jam_parse_double(eq + 3, &value[n])) value[n] = NAN;   /* e.g. normal_law = hertz */
        n++;
    }
    free(line);
    fclose(f);
    jam_study_point probe = {.npar = n, .par_name = name, .par_value = value};
    double mu = jam_study_param(&probe, "mu"), p = jam_study_param(&probe, "p_target");
    char key[JAM_STUDY_KEY];
    make_key(mu, p, key);
    jam_study_point *pt = st ? NULL : (jam_study_point *)jam_study_point_find(s, key);
    if (!st && (isnan(mu) || isnan(p)))
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no 'mu = ' or 'p_target = ' line", path);
    if (pt && !st) {
        for (int i = 0; i < pt->npar; i++) free(pt->par_name[i]);
        free(pt->par_name);
        free(pt->par_value);
        pt->npar = n;
        pt->par_name = name;
        pt->par_value = value;
        return JAM_OK;
    }
    for (int i = 0; i < n; i++) free(name[i]);
    free(name);
    free(value);
    return st;
}

static jam_status read_stamps(const char *dir, jam_study_scene *s)
{
    char pattern[4200];
    snprintf(pattern, sizeof pattern, "%s/points/*/*/stamp.txt", dir);
    glob_t g;
    if (glob(pattern, 0, NULL, &g) != 0) {
        globfree(&g);
        return JAM_FAIL(JAM_ERR_INPUT, "%s: none (no parameters for scene %s)", pattern, s->name);
    }
    jam_status st = JAM_OK;
    for (size_t i = 0; !st && i < g.gl_pathc; i++) st = read_stamp(g.gl_pathv[i], s);
    globfree(&g);
    return st;
}

static int point_cmp(const void *a, const void *b)
{
    return jam_study_key_cmp(((const jam_study_point *)a)->key, ((const jam_study_point *)b)->key);
}

jam_status jam_study_scene_read(const char *dir, const char *name, int ncols,
                                const char *const *cols, jam_study_scene *s)
{
    memset(s, 0, sizeof *s);
    s->ncols = ncols;
    char sdir[4096], path[4200];
    if (snprintf(sdir, sizeof sdir, "%s/%s", dir, name) >= (int)sizeof sdir)
        return JAM_FAIL(JAM_ERR_INPUT, "%s/%s: path too long", dir, name);
    if (!(s->name = strdup(name))) return nomem(name);
    snprintf(path, sizeof path, "%s/realizations.tsv", sdir);
    jam_status st = read_realizations(path, ncols, cols, s);
    /* the ledger's records first (packings restored from it ran elsewhere),
     * then this folder's runs, whose later lines win */
    snprintf(path, sizeof path, "%s/ledger_events.jsonl", sdir);
    if (!st && access(path, F_OK) == 0) st = read_events(path, s);
    if (!st) {
        snprintf(path, sizeof path, "%s/events.jsonl", sdir);
        st = read_events(path, s);
    }
    if (!st) st = read_stamps(sdir, s);
    /* keys are distinct, so the order is total and qsort's instability moot */
    if (!st) qsort(s->point, (size_t)s->npoints, sizeof *s->point, point_cmp);
    if (st) jam_study_scene_free(s);
    return st;
}

void jam_study_scene_free(jam_study_scene *s)
{
    for (int i = 0; i < s->npoints; i++) {
        jam_study_point *pt = &s->point[i];
        for (int j = 0; j < pt->n; j++) free(pt->real[j].v);
        free(pt->real);
        for (int k = 0; k < pt->npar; k++) free(pt->par_name[k]);
        free(pt->par_name);
        free(pt->par_value);
    }
    free(s->point);
    free(s->name);
    free(s->versions);
    memset(s, 0, sizeof *s);
}
