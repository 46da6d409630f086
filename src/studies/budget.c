/* budget.c — the error budget of the headline numbers (jam_budget,
 * pipeline/budget.mk); what it computes and the mapping headline -> quantity
 * -> point: budget.h.  The knob scenes come through protocol_table.h (its
 * scene reader and point row: the paired and unpaired differences, the CPU
 * per packing); the tables are written with the tsv writer (text columns as
 * jam_study_table writes them). */
#include "budget.h"

#include <errno.h>
#include <math.h>
#include <regex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse_num.h"
#include "tsv.h"
#include "version.h"

/* ---------------------------------------------------------------- mapping */

static const struct {
    const char *name;
    int q;
    jam_budget_rule rule;
} map[] = {
    {"z00", 1, JAM_BUDGET_SMALLEST_MU},
    {"phi00", 3, JAM_BUDGET_SMALLEST_MU},
    {"n_m_small_mu", 2, JAM_BUDGET_SMALLEST_MU},
    {"marginal_line", 0, JAM_BUDGET_MU_LE_0P1},
};
#define MU_MAX 0.1
/* the headlines of the curves */
static const char *const curve_head[] = {"z00", "n_m_small_mu"};
#define NCURVE 2

int jam_budget_map(const char *name, int *q, jam_budget_rule *rule)
{
    for (size_t i = 0; i < sizeof map / sizeof *map; i++)
        if (strcmp(map[i].name, name) == 0) {
            *q = map[i].q;
            *rule = map[i].rule;
            return 1;
        }
    *q = -1;
    *rule = JAM_BUDGET_UNMEASURED;
    return 0;
}

const jam_study_point *jam_budget_pick(const jam_study_scene *s, jam_budget_rule rule)
{
    /* points are in ascending mu, then p: the first of a mu is its lowest p */
    int at = -1;
    if (rule == JAM_BUDGET_SMALLEST_MU && s->npoints > 0) at = 0;
    if (rule == JAM_BUDGET_MU_LE_0P1)
        for (int i = 0; i < s->npoints; i++)
            if (s->point[i].mu <= MU_MAX * (1 + 1e-9) && (at < 0 || s->point[i].mu != s->point[at].mu)) at = i;
    return at < 0 ? NULL : &s->point[at];
}

double jam_budget_k_needed(double n, double se, double target)
{
    return isnan(n) || isnan(se) ? NAN : ceil(n * (se / target) * (se / target));
}

/* ------------------------------------------------------------------ inputs */

jam_status jam_budget_cost_read(const char *path, jam_budget_cost *c)
{
    jam_tsv_table t;
    jam_status st = jam_tsv_table_read(path, &t);
    if (st) return st;
    int cd;
    st = jam_tsv_table_require_col(&t, path, "done", &cd);
    c->cpu_done_s = NAN;
    for (int i = 0; i < t.ncomments; i++)
        if (strncmp(t.comment[i], "cpu_done_s:", 11) == 0 && !jam_parse_double(t.comment[i] + 11, &c->cpu_done_s))
            c->cpu_done_s = NAN;
    if (!st && isnan(c->cpu_done_s))
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no '# cpu_done_s: S' line (not a jam_plan --actual table?)", path);
    if (!st && t.nrows == 0) st = JAM_FAIL(JAM_ERR_INPUT, "%s: no rows", path);
    double k = HUGE_VAL, kmax = 0;
    for (int r = 0; !st && r < t.nrows; r++) {
        double d = jam_tsv_table_get(&t, r, cd);
        k = fmin(k, d);
        kmax = fmax(kmax, d);
    }
    if (!st && (k < 1 || k != floor(k)))
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: done = %g at some point (at least one realization everywhere)", path, k);
    if (!st && kmax != k)
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: done ranges %g .. %g: the CPU per realization needs every point at "
                      "the same count (a partial realization would bias it)", path, k, kmax);
    if (!st) {
        c->k = (int)k;
        c->cpu_per_real = c->cpu_done_s / k;
    }
    jam_tsv_table_free(&t);
    return st;
}

void jam_budget_verify_free(jam_budget_verify *v)
{
    free(v->h);
    v->h = NULL;
    v->n = 0;
}

#define VMAXCOL 64
jam_status jam_budget_verify_read(const char *path, jam_budget_verify *v)
{
    memset(v, 0, sizeof *v);
    FILE *f = fopen(path, "r");
    if (!f) return JAM_FAIL(JAM_ERR_INPUT, "%s: cannot open: %s", path, strerror(errno));
    static const char *const want[] = {"name", "tol", "x", "e", "all_x", "p5e-4_x"};
    enum { NW = sizeof want / sizeof *want };
    int col[NW], ncols = 0, col_counted = -1;
    char *line = NULL, *field[VMAXCOL];
    size_t cap = 0;
    long lineno = 0;
    ssize_t len;
    jam_status st = JAM_OK;
    while (!st && (len = getline(&line, &cap, f)) >= 0) {
        lineno++;
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = '\0';
        if (line[0] == '#' || len == 0) continue;
        int nf = jam_tsv_split_tabs(line, field, VMAXCOL);
        if (!ncols) {
            if (nf > VMAXCOL) {
                st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: more than %d columns", path, lineno, VMAXCOL);
                break;
            }
            ncols = nf;
            for (int w = 0; w < NW && !st; w++) {
                col[w] = -1;
                for (int c = 0; c < nf; c++)
                    if (strcmp(field[c], want[w]) == 0) col[w] = c;
                if (col[w] < 0) st = JAM_FAIL(JAM_ERR_INPUT, "%s: required column '%s' is missing", path, want[w]);
            }
            for (int c = 0; c < nf; c++)
                if (strcmp(field[c], "counted") == 0) col_counted = c;
            continue;
        }
        if (nf != ncols) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: ragged row: %d fields, header has %d columns", path, lineno,
                          nf, ncols);
            break;
        }
        /* a verdict shown, not counted (another counting rule) is no headline */
        if (col_counted >= 0 && strcmp(field[col_counted], "no") == 0) continue;
        jam_budget_headline *g = realloc(v->h, (size_t)(v->n + 1) * sizeof *g);
        if (!g) {
            st = JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", path);
            break;
        }
        v->h = g;
        jam_budget_headline *h = &v->h[v->n];
        if (!field[col[0]][0] || strlen(field[col[0]]) >= sizeof h->name) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: empty or over-long name", path, lineno);
            break;
        }
        snprintf(h->name, sizeof h->name, "%s", field[col[0]]);
        double *dst[NW - 1] = {&h->t, &h->x, &h->e, &h->all_x, &h->p5_x};
        for (int w = 1; w < NW && !st; w++) {
            const char *s = field[col[w]];
            if (strcmp(s, "nan") == 0) *dst[w - 1] = NAN;
            else if (!jam_parse_double(s, dst[w - 1]))
                st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: column '%s': not a number: '%s'", path, lineno, want[w], s);
        }
        if (!st && !(h->t > 0))
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: %s: tol must be > 0", path, lineno, h->name);
        v->n += !st;
    }
    if (!st && !ncols) st = JAM_FAIL(JAM_ERR_INPUT, "%s: no header row", path);
    if (!st && !v->n) st = JAM_FAIL(JAM_ERR_INPUT, "%s: no headlines", path);
    free(line);
    fclose(f);
    if (st) jam_budget_verify_free(v);
    return st;
}

/* ------------------------------------------------------------------- knobs */

jam_status jam_budget_knob_parse(const char *arg, jam_budget_knob *k)
{
    memset(k, 0, sizeof *k);
    char buf[8300], *part[6];
    if (strlen(arg) >= sizeof buf) return JAM_FAIL(JAM_ERR_USAGE, "knob spec '%.40s...': too long", arg);
    strcpy(buf, arg);
    int n = 0;
    for (char *p = buf; n < 6;) {
        part[n++] = p;
        char *c = strchr(p, ':');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    regex_t re;
    regcomp(&re, "^[A-Za-z0-9_.+-]+$", REG_EXTENDED | REG_NOSUB);
    int ok = (n == 4 || (n == 5 && strcmp(part[4], "unpaired") == 0)) && regexec(&re, part[0], 0, NULL, 0) == 0 &&
             regexec(&re, part[1], 0, NULL, 0) == 0 && part[2][0] && part[3][0] &&
             !strpbrk(part[2], "\t\n") && !strpbrk(part[3], "\t\n") &&
             strlen(part[0]) < sizeof k->knob && strlen(part[1]) < sizeof k->setting &&
             strlen(part[2]) < sizeof k->dir && strlen(part[3]) < sizeof k->ref_dir;
    regfree(&re);
    if (!ok)
        return JAM_FAIL(JAM_ERR_USAGE, "knob spec '%s' is not KNOB:SETTING:DIR:REF_DIR[:unpaired]", arg);
    if (strcmp(part[0], "realizations") == 0 || strcmp(part[0], "fit_range") == 0)
        return JAM_FAIL(JAM_ERR_USAGE, "knob spec '%s': knob '%s' is one of the table's own rows", arg, part[0]);
    strcpy(k->knob, part[0]);
    strcpy(k->setting, part[1]);
    strcpy(k->dir, part[2]);
    strcpy(k->ref_dir, part[3]);
    k->unpaired = n == 5;
    return JAM_OK;
}

jam_status jam_budget_knob_read(jam_budget_knob *k)
{
    jam_status st = jam_protocol_table_scene_read(k->dir, &k->s);
    if (st) return st;
    if ((st = jam_protocol_table_scene_read(k->ref_dir, &k->r))) {
        jam_protocol_table_scene_free(&k->s);
        return st;
    }
    k->loaded = 1;
    return JAM_OK;
}

void jam_budget_knob_free(jam_budget_knob *k)
{
    if (!k->loaded) return;
    jam_protocol_table_scene_free(&k->s);
    jam_protocol_table_scene_free(&k->r);
    k->loaded = 0;
}


jam_status jam_budget_knob_effect(const jam_budget_knob *k, const char *name, jam_budget_effect *ef)
{
    *ef = (jam_budget_effect){0, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
    int q;
    jam_budget_rule rule;
    const jam_study_point *pt = jam_budget_map(name, &q, &rule) ? jam_budget_pick(&k->s.st, rule) : NULL;
    if (!pt) return JAM_OK;
    const jam_study_point *rp = jam_study_point_find(&k->r.st, pt->key);
    if (!rp)
        return JAM_FAIL(JAM_ERR_INPUT, "%s has no point mu = %g, p = %g of %s (%s %s, headline %s)", k->ref_dir,
                        pt->mu, pt->p_target, k->dir, k->knob, k->setting, name);
    int n = pt->n > rp->n ? pt->n : rp->n;
    double *v = malloc((size_t)(n ? n : 1) * sizeof *v), *dv = malloc((size_t)(n ? n : 1) * sizeof *dv);
    if (!v || !dv) {
        free(v);
        free(dv);
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    }
    double row[JAM_PROTOCOL_TABLE_NCOLS], rrow[JAM_PROTOCOL_TABLE_NCOLS];
    jam_protocol_table_point_row(&k->s, pt, rp, k->unpaired, 1, v, dv, row);
    jam_protocol_table_point_row(&k->r, rp, NULL, 0, 1, v, dv, rrow);
    free(v);
    free(dv);
    ef->mu = pt->mu;
    ef->p_target = pt->p_target;
    ef->n_pairs = row[JAM_PROTOCOL_TABLE_COL_N_PAIRS];
    ef->n_real = row[JAM_PROTOCOL_TABLE_COL_N_REAL];
    ef->effect = row[JAM_PROTOCOL_TABLE_COL_DIFF(q)];
    ef->effect_se = row[JAM_PROTOCOL_TABLE_COL_DIFF_SE(q)];
    ef->cpu_s = row[JAM_PROTOCOL_TABLE_COL_CPU];
    ef->ref_cpu_s = rrow[JAM_PROTOCOL_TABLE_COL_CPU];
    ef->cpu_ratio = ef->cpu_s / ef->ref_cpu_s;
    ef->measured = !isnan(ef->effect) || !isnan(ef->effect_se);
    return JAM_OK;
}

jam_status jam_budget_effects(jam_budget *b)
{
    size_t n = (size_t)b->verify.n * (size_t)(b->nk ? b->nk : 1);
    b->effect = malloc(n * sizeof *b->effect);
    if (!b->effect) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    jam_status st = JAM_OK;
    for (int h = 0; h < b->verify.n && !st; h++)
        for (int i = 0; i < b->nk && !st; i++)
            st = jam_budget_knob_effect(&b->knob[i], b->verify.h[h].name, &b->effect[(size_t)h * b->nk + i]);
    return st;
}

void jam_budget_free(jam_budget *b)
{
    jam_budget_verify_free(&b->verify);
    for (int i = 0; b->knob && i < b->nk; i++) jam_budget_knob_free(&b->knob[i]);
    free(b->effect);
    b->effect = NULL;
}

/* ------------------------------------------------------------------- table */

static void put(FILE *f, double x)
{
    if (isnan(x)) fputs("\tnan", f);
    else fprintf(f, "\t%.10g", x);
}

static const char *basename_of(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

static void provenance(jam_tsv_writer *w, const jam_budget *b)
{
    jam_tsv_comment(w, "tool: jam_budget");
    jam_tsv_comment(w, "code_version: %s", jam_code_version());
    /* As given, not relative to the output: they are published results of
     * the repository (results/<scene>/), while the output lies in a data
     * folder that may be anywhere; a path from one to the other would name
     * the machine's folders. */
    jam_tsv_comment(w, "verify: %s", b->verify_path);
    jam_tsv_comment(w, "scene_cost: %s", b->cost_path);
    jam_tsv_comment(w, "realizations: %d (smallest done of scene_cost)", b->cost.k);
    jam_tsv_comment(w, "cpu_per_realization_s: %.10g (cpu_done_s / realizations)", b->cost.cpu_per_real);
    for (int i = 0; i < b->nk; i++) {
        char key[2 * JAM_BUDGET_NAME + 16];
        snprintf(key, sizeof key, "knob %s %s", b->knob[i].knob, b->knob[i].setting);
        jam_tsv_input(w, key, b->knob[i].dir, "");
        jam_tsv_input(w, "  against", b->knob[i].ref_dir, b->knob[i].unpaired ? " (unpaired)" : " (paired)");
    }
    jam_tsv_comment(w, "mapping: z00 -> z, phi00 -> phi_pR, n_m_small_mu -> n_m at the smallest mu of the knob "
                       "scene, its lowest p; marginal_line -> d = z - 3 - n_m at the largest mu <= 0.1, its "
                       "lowest p; the other headlines are not measured by the knobs (measured 0)");
}

enum { B_T, B_MEASURED, B_MU, B_P, B_NPAIRS, B_EFFECT, B_SE, B_RESOLVED, B_BOUND, B_BELOW, B_CPU, B_RATIO,
       B_CPUH, B_KN, B_KN3, B_NNUM };

static void judge(double t, double *v)
{
    double e = v[B_EFFECT], se = v[B_SE];
    v[B_MEASURED] = !isnan(e) || !isnan(se);
    v[B_RESOLVED] = isnan(se) ? NAN : se <= t / 3;
    v[B_BOUND] = fabs(e) + 2 * se;
    v[B_BELOW] = isnan(v[B_BOUND]) ? NAN : v[B_BOUND] <= t ? 1 : fabs(e) - 2 * se > t ? 0 : -1;
}

static void budget_row(FILE *f, const char *head, const char *knob, const char *setting, const char *ref,
                       const double *v)
{
    fprintf(f, "%s\t%s\t%s\t%s", head, knob, setting, ref);
    for (int c = 0; c < B_NNUM; c++) put(f, v[c]);
    fputc('\n', f);
}

jam_status jam_budget_write(const char *out, const jam_budget *b)
{
    static const char *const names[4 + B_NNUM] = {
        "headline", "knob", "setting", "reference", "t", "measured", "mu", "p_target", "n_pairs", "effect",
        "effect_se", "resolved", "bound", "below_bar", "cpu_s", "cpu_ratio", "cpu_h", "k_needed",
        "k_needed_third"};
    static const char *const docs[4 + B_NNUM] = {
        "-, the headline (name of VERIFY.tsv)",
        "-, what is varied: realizations, fit_range, or a knob spec's KNOB",
        "-, realizations: K; fit_range: all, p5e-4 (the other p -> 0 range); a knob: its SETTING",
        "-, the scene the knob setting is compared with (basename of REF_DIR); - for none",
        "1, the paper's error bar of the headline (tol of VERIFY.tsv)",
        "1, 1 if effect or effect_se is a number; 0: not measured (no mapping, or no such point)",
        "1, Coulomb friction coefficient of the point the knob is measured at (mapping: # mapping)",
        "E<d>, its target pressure",
        "1, realizations converged in both DIR and REF_DIR; 0 unpaired",
        "1, shift of the headline's quantity: knob DIR - REF_DIR at the point (paired: mean of the "
        "per-realization differences; unpaired: difference of means); fit_range: all_x - x or p5e-4_x - x; "
        "realizations: nan",
        "1, standard error of effect (paired: of the differences; unpaired: quadrature); realizations: e at "
        "K; fit_range: nan (the same packings as x, not independent)",
        "1, 1 if effect_se <= t/3",
        "1, |effect| + 2 effect_se: what the setting may shift the headline by",
        "1, 1 if bound <= t; 0 if |effect| - 2 effect_se > t (resolved and too big); -1 unresolved",
        "s, mean CPU per packing of DIR at the point (last jam_simulate finish events)",
        "1, cpu_s / that of REF_DIR at the same point",
        "h, realizations rows: CPU of the grid at K realizations, cpu_per_realization_s * K / 3600",
        "1, realizations (knob: pairs, unpaired realizations per scene) for effect_se <= t: ceil(n "
        "(effect_se/t)^2), n = K, n_pairs or the setting's converged realizations; assumes se ~ 1/sqrt(n)",
        "1, the same for effect_se <= t/3"};
    jam_tsv_writer w;
    jam_status st = jam_tsv_open(&w, out);
    if (st) return st;
    provenance(&w, b);
    jam_tsv_columns(&w, 4 + B_NNUM, names, docs);
    int K = b->cost.k;
    for (int h = 0; h < b->verify.n; h++) {
        const jam_budget_headline *hd = &b->verify.h[h];
        double v[B_NNUM];
        char kbuf[32];
        for (int c = 0; c < B_NNUM; c++) v[c] = NAN;
        v[B_T] = hd->t;
        v[B_SE] = hd->e;
        v[B_CPUH] = b->cost.cpu_per_real * K / 3600;
        v[B_KN] = jam_budget_k_needed(K, hd->e, hd->t);
        v[B_KN3] = jam_budget_k_needed(K, hd->e, hd->t / 3);
        judge(hd->t, v);
        snprintf(kbuf, sizeof kbuf, "%d", K);
        budget_row(w.f, hd->name, "realizations", kbuf, "-", v);
        for (int r = 0; r < 2; r++) {
            for (int c = 0; c < B_NNUM; c++) v[c] = NAN;
            v[B_T] = hd->t;
            v[B_EFFECT] = (r ? hd->p5_x : hd->all_x) - hd->x;
            judge(hd->t, v);
            budget_row(w.f, hd->name, "fit_range", r ? "p5e-4" : "all", "-", v);
        }
        for (int i = 0; i < b->nk; i++) {
            const jam_budget_effect *ef = &b->effect[(size_t)h * b->nk + i];
            const jam_budget_knob *k = &b->knob[i];
            double n = k->unpaired ? ef->n_real : ef->n_pairs;
            for (int c = 0; c < B_NNUM; c++) v[c] = NAN;
            v[B_T] = hd->t;
            v[B_MU] = ef->mu;
            v[B_P] = ef->p_target;
            v[B_NPAIRS] = ef->n_pairs;
            v[B_EFFECT] = ef->effect;
            v[B_SE] = ef->effect_se;
            v[B_CPU] = ef->cpu_s;
            v[B_RATIO] = ef->cpu_ratio;
            v[B_KN] = jam_budget_k_needed(n, ef->effect_se, hd->t);
            v[B_KN3] = jam_budget_k_needed(n, ef->effect_se, hd->t / 3);
            judge(hd->t, v);
            budget_row(w.f, hd->name, k->knob, k->setting, basename_of(k->ref_dir), v);
        }
    }
    return jam_tsv_commit(&w);
}

/* ------------------------------------------------------------------ curves */

static double term(const jam_budget_effect *ef) { return hypot(ef->effect, ef->effect_se); }
static int is_default(const jam_budget_knob *k) { return strcmp(k->setting, "default") == 0; }

/* the sum of the default terms squared, leaving out knob SKIP (-1: none) */
static double sys2(const jam_budget *b, const jam_budget_effect *ef, int skip)
{
    double s = 0;
    for (int i = 0; i < b->nk; i++)
        if (i != skip && is_default(&b->knob[i])) s += term(&ef[i]) * term(&ef[i]);
    return s;
}

int jam_budget_ways(const jam_budget *b, int h, jam_budget_way *w)
{
    const jam_budget_effect *ef = &b->effect[(size_t)h * b->nk];
    int nw = 0;
    w[nw++] = (jam_budget_way){"realizations", 1, 1, sqrt(sys2(b, ef, -1))};
    for (int i = 0; i < b->nk; i++) {
        const jam_budget_knob *k = &b->knob[i];
        if (!is_default(k)) continue;
        jam_budget_way *x = &w[nw++];
        snprintf(x->name, sizeof x->name, "%.63s %.63s", k->knob, basename_of(k->ref_dir));
        x->cpu_factor = 1 / ef[i].cpu_ratio;
        x->stat_scale = sqrt(k->s.n / k->r.n);
        x->sys = sqrt(sys2(b, ef, i));
    }
    for (int j = 0; j < b->nk; j++) {
        const jam_budget_knob *k = &b->knob[j];
        if (is_default(k) || strcmp(k->dir, k->ref_dir) == 0) continue;
        int d = -1;   /* the default spec of the same knob, if any */
        for (int i = 0; i < b->nk && d < 0; i++)
            if (is_default(&b->knob[i]) && strcmp(b->knob[i].knob, k->knob) == 0) d = i;
        jam_budget_way *x = &w[nw++];
        snprintf(x->name, sizeof x->name, "%s %s", k->knob, k->setting);
        double sj = term(&ef[j]);
        if (d >= 0) {
            x->cpu_factor = ef[j].cpu_s / ef[d].cpu_s;
            x->stat_scale = sqrt(b->knob[d].s.n / k->s.n);
            x->sys = sqrt(sys2(b, ef, d) + sj * sj);
        } else {
            x->cpu_factor = ef[j].cpu_ratio;
            x->stat_scale = sqrt(k->r.n / k->s.n);
            x->sys = sqrt(sys2(b, ef, -1) + sj * sj);
        }
    }
    return nw;
}

jam_status jam_budget_write_curves(const char *out, const jam_budget *b)
{
    int hix[NCURVE];
    for (int c = 0; c < NCURVE; c++) {
        hix[c] = -1;
        for (int h = 0; h < b->verify.n; h++)
            if (strcmp(b->verify.h[h].name, curve_head[c]) == 0) hix[c] = h;
        if (hix[c] < 0)
            return JAM_FAIL(JAM_ERR_INPUT, "%s: no headline %s (the curves need it)", b->verify_path, curve_head[c]);
    }
    static const char *const names[] = {"headline", "way", "K", "cpu_factor", "cpu_h", "stat", "sys", "total", "t"};
    static const char *const docs[] = {
        "-, the headline (z00, n_m_small_mu)",
        ("-, how the CPU is spent: realizations (the default settings), KNOB REF (a default setting replaced "
         "by its reference), KNOB SETTING (another setting)"),
        "1, realizations of the grid",
        "1, CPU of the way per CPU of the default grid (budget.h)",
        "h, K * cpu_per_realization_s * cpu_factor / 3600",
        "1, statistical error e sqrt(K0/K) sqrt(N_from/N_to) (K0: realizations of VERIFY)",
        "1, systematic error: quadrature sum of sqrt(effect^2 + effect_se^2) of the way's settings",
        "1, sqrt(stat^2 + sys^2)",
        "1, the paper's error bar"};
    enum { NC = sizeof names / sizeof *names };
    jam_budget_way *w = malloc((size_t)(1 + b->nk) * sizeof *w);
    if (!w) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    jam_tsv_writer wr;
    jam_status st = jam_tsv_open(&wr, out);
    if (st) {
        free(w);
        return st;
    }
    provenance(&wr, b);
    jam_tsv_comment(&wr, "blocks: one per (headline, way), separated by a blank line");
    jam_tsv_columns(&wr, NC, names, docs);
    int first = 1;
    for (int c = 0; c < NCURVE; c++) {
        const jam_budget_headline *hd = &b->verify.h[hix[c]];
        int nw = jam_budget_ways(b, hix[c], w);
        for (int i = 0; i < nw; i++, first = 0) {
            if (!first) fputc('\n', wr.f);
            for (int K = 1; K <= JAM_BUDGET_KMAX; K++) {
                double stat = hd->e * sqrt((double)b->cost.k / K) * w[i].stat_scale;
                fprintf(wr.f, "%s\t%s\t%d", hd->name, w[i].name, K);
                put(wr.f, w[i].cpu_factor);
                put(wr.f, K * b->cost.cpu_per_real * w[i].cpu_factor / 3600);
                put(wr.f, stat);
                put(wr.f, w[i].sys);
                put(wr.f, hypot(stat, w[i].sys));
                put(wr.f, hd->t);
                fputc('\n', wr.f);
            }
        }
    }
    free(w);
    return jam_tsv_commit(&wr);
}
