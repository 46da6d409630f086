/* jam_study_table — the tables of the protocol studies (pipeline/cost.mk):
 *   jam_study_table cost    [-b DIR] -o OUT.tsv SERIES:SCENE:REF...
 *   jam_study_table damping [-b DIR] -o OUT.tsv REF_SCENE [SCENE...]
 * Scenes are read by study.c (realizations, last finish event per packing,
 * stamps); this file is the two tables' columns and arithmetic. */
#include <getopt.h>
#include <math.h>
#include <regex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"
#include "study.h"
#include "tsv.h"

static const char *usage_text =
    "usage: jam_study_table cost    [-b DIR] -o OUT.tsv SERIES:SCENE:REF...\n"
    "       jam_study_table damping [-b DIR] -o OUT.tsv REF_SCENE [SCENE...]\n"
    "Reads DIR/SCENE/realizations.tsv, events.jsonl and points/*/*/stamp.txt\n"
    "of every scene named (DIR default: build).\n"
    "cost: one row per level SERIES:SCENE:REF and per (mu, p) point of SCENE;\n"
    "  d* columns are paired by realization: X(SCENE, r) - X(REF, r) over the\n"
    "  realizations converged in both (the cost scenes share seeds).\n"
    "damping: one row per scene and point; d* columns are the difference of\n"
    "  the means from REF_SCENE's at that point, s.e. in quadrature (unpaired).\n"
    "Means and s.e. over converged realizations; cost over every packing with\n"
    "a jam_simulate finish event (that time was spent).\n"
    "exit: 0 ok, 2 usage, 3 bad input (names the file and the problem),\n"
    "      4 I/O error, 8 out of memory\n";

/* realizations.tsv columns each table reads, in this order */
enum { Z, NM, PHI, RAT, NC, NM6, NCOLS };
static const char *const cols[NCOLS] = {"z", "n_m", "phi_pR", "rattler_fraction", "N_c", "N_m_1e-6"};
#define COST_NCOLS 3   /* z, n_m, phi_pR */

static void put(FILE *f, double x)
{
    if (isnan(x)) fputs("\tnan", f);
    else fprintf(f, "\t%.10g", x);
}
static void put_mean_se(FILE *f, const double *v, int n)
{
    double m, se;
    jam_study_mean_se(v, n, &m, &se);
    put(f, m);
    put(f, se);
}

/* ------------------------------------------------------------------ cost */

static const char *const cost_doc =
    "col series: -, the series a level belongs to (tol: stopping rule; dt: time step)\n"
    "col level: -, the scene of this level\n"
    "col reference: -, the scene it is compared with (d* columns)\n"
    "col mu: 1, Coulomb friction coefficient\n"
    "col p_target: E<d>, target pressure\n"
    "col tol_force: F_mean, stopping rule: max net force\n"
    "col tol_ke: F_mean delta, stopping rule: KE per grain\n"
    "col hold_steps: steps, stopping rule: steps all criteria must hold\n"
    "col dt_fraction: 1, time step / shortest contact period\n"
    "col n_real: 1, converged realizations\n"
    "col n_dropped: 1, realizations that did not converge (not in the means)\n"
    "col X, X_se (X = z, n_m, phi_pR): mean and standard error over converged realizations\n"
    "col cpu_s, cpu_s_se: s, CPU seconds per packing (jam_simulate finish events), mean and s.e.\n"
    "col wall_s: s, wall seconds per packing, mean\n"
    "col steps, steps_se: steps, time steps per packing, mean and s.e.\n"
    "col n_paired: 1, realizations converged in both level and reference\n"
    "col dX, dX_se (X = z, n_m, phi_pR): mean and s.e. of X(level, r) - X(reference, r) over paired r";
static const char *const cost_header =
    "series\tlevel\treference\tmu\tp_target\ttol_force\ttol_ke\thold_steps\tdt_fraction\t"
    "n_real\tn_dropped\tz\tz_se\tn_m\tn_m_se\tphi_pR\tphi_pR_se\tcpu_s\tcpu_s_se\twall_s\t"
    "steps\tsteps_se\tn_paired\tdz\tdz_se\tdn_m\tdn_m_se\tdphi_pR\tdphi_pR_se";

static void cost_row(FILE *f, const char *ser, const jam_study_scene *s, const jam_study_scene *ref,
                     const jam_study_point *pt, const jam_study_point *rp)
{
    int n = pt->n, nc = 0, nt = 0, m = 0;
    double x[COST_NCOLS][n + 1], d[COST_NCOLS][n + 1], cpu[n + 1], steps[n + 1], wall = 0;
    for (int j = 0; j < n; j++) {
        const jam_study_realization *re = &pt->real[j], *rr = jam_study_realization_find(rp, re->r);
        if (re->converged) {
            for (int k = 0; k < COST_NCOLS; k++) x[k][nc] = re->v[k];
            nc++;
        }
        if (re->has_cost) {
            cpu[nt] = re->cpu_s;
            steps[nt++] = re->steps;
            wall += re->wall_s;
        }
        if (re->converged && rr && rr->converged) {
            for (int k = 0; k < COST_NCOLS; k++) d[k][m] = re->v[k] - rr->v[k];
            m++;
        }
    }
    fprintf(f, "%s\t%s\t%s", ser, s->name, ref->name);
    put(f, pt->mu);
    put(f, pt->p_target);
    static const char *const par[] = {"tol_force", "tol_ke", "hold_steps", "dt_fraction"};
    for (int k = 0; k < 4; k++) put(f, jam_study_param(pt, par[k]));
    fprintf(f, "\t%d\t%d", nc, n - nc);
    for (int k = 0; k < COST_NCOLS; k++) put_mean_se(f, x[k], nc);
    put_mean_se(f, cpu, nt);
    put(f, nt ? wall / nt : NAN);
    put_mean_se(f, steps, nt);
    fprintf(f, "\t%d", m);
    for (int k = 0; k < COST_NCOLS; k++) put_mean_se(f, d[k], m);
    fputc('\n', f);
}

/* Rows by series (in order of first mention), then point (ascending mu,
 * then p, over the union of the series' levels), then level in the order
 * given, so that one (series, point) curve is a run of consecutive rows. */
static void cost_rows(FILE *f, int na, char ser[][256], jam_study_scene **lv, jam_study_scene **rf)
{
    for (int a = 0; a < na; a++) {
        int first = 1;
        for (int b = 0; b < a; b++) first &= strcmp(ser[a], ser[b]) != 0;
        if (!first) continue;
        const char *last = NULL;   /* the smallest point key above `last`, each in turn */
        for (;;) {
            const char *next = NULL;
            for (int b = a; b < na; b++)
                for (int i = 0; strcmp(ser[b], ser[a]) == 0 && i < lv[b]->npoints; i++) {
                    const char *k = lv[b]->point[i].key;
                    if ((!last || jam_study_key_cmp(k, last) > 0) && (!next || jam_study_key_cmp(k, next) < 0))
                        next = k;
                }
            if (!next) break;
            for (int b = a; b < na; b++) {
                const jam_study_point *pt = strcmp(ser[b], ser[a]) ? NULL : jam_study_point_find(lv[b], next);
                if (pt) cost_row(f, ser[b], lv[b], rf[b], pt, jam_study_point_find(rf[b], next));
            }
            last = next;
        }
    }
}

/* ------------------------------------------------------------------ damping */

static const char *const damping_doc =
    "col variant: -, the scene without its damping_ prefix\n"
    "col mu: 1, Coulomb friction coefficient\n"
    "col p_target: E<d>, target pressure\n"
    "col damp_initial, damp_final: 1/t_c, global drag gamma*t_c while forming / in the quench stage\n"
    "col damp_switch_ke: p, quench stage once KE/N < damp_switch_ke * p_target\n"
    "col n_real, n_dropped: 1, converged realizations / not converged (not in the means)\n"
    "col X, X_se: mean and standard error over converged realizations of\n"
    "  z (contact number), n_m (N_m/N_i), f_m (N_m/N_c: fraction of network contacts at the\n"
    "  Coulomb cap, m >= 1 - 1e-6), phi_pR, iso (z - 3 - n_m: distance above the marginal line),\n"
    "  rattler_fraction\n"
    "col n_collapsed: 1, converged realizations with f_m < 0.02 (no jump at m = 1)\n"
    "col n_m_min, n_m_max: 1, smallest and largest n_m of a converged realization\n"
    "col cpu_s, cpu_s_se: s, CPU seconds per packing (jam_simulate finish events)\n"
    "col steps, steps_se: steps, time steps per packing\n"
    "col dX, dX_se (X = z, n_m, f_m, phi_pR): mean X minus that of the reference at the same point";
static const char *const damping_header =
    "variant\tmu\tp_target\tdamp_initial\tdamp_final\tdamp_switch_ke\tn_real\tn_dropped\t"
    "z\tz_se\tn_m\tn_m_se\tf_m\tf_m_se\tphi_pR\tphi_pR_se\tiso\tiso_se\t"
    "rattler_fraction\trattler_fraction_se\tn_collapsed\tn_m_min\tn_m_max\t"
    "cpu_s\tcpu_s_se\tsteps\tsteps_se\tdz\tdz_se\tdn_m\tdn_m_se\tdf_m\tdf_m_se\tdphi_pR\tdphi_pR_se";

enum { DZ, DNM, DFM, DPHI, DISO, DRAT, DNX };   /* the summarised quantities */

/* Means and s.e. of the DNX quantities of a point's converged realizations;
 * with counts (may be NULL) [n_collapsed, n_real, n_m_min, n_m_max]. */
static void damping_summary(const jam_study_point *pt, double mean[DNX], double se[DNX], double *counts)
{
    int n = pt->n, nc = 0, nz = 0;
    double x[DNX][n + 1], lo = NAN, hi = NAN;
    for (int j = 0; j < n; j++) {
        const double *v = pt->real[j].v;
        if (!pt->real[j].converged) continue;
        double fm = v[NC] > 0 ? v[NM6] / v[NC] : NAN;
        x[DZ][nc] = v[Z], x[DNM][nc] = v[NM], x[DFM][nc] = fm, x[DPHI][nc] = v[PHI];
        x[DISO][nc] = v[Z] - 3 - v[NM], x[DRAT][nc] = v[RAT];
        nz += fm < 0.02;
        if (isnan(lo) || v[NM] < lo) lo = v[NM];
        if (isnan(hi) || v[NM] > hi) hi = v[NM];
        nc++;
    }
    for (int k = 0; k < DNX; k++) jam_study_mean_se(x[k], nc, &mean[k], &se[k]);
    if (counts) counts[0] = nz, counts[1] = nc, counts[2] = lo, counts[3] = hi;
}

static void damping_row(FILE *f, const jam_study_scene *s, const jam_study_point *pt,
                        const jam_study_scene *ref, const jam_study_point *rp)
{
    double mean[DNX], se[DNX], c[4], rmean[DNX], rse[DNX];
    damping_summary(pt, mean, se, c);
    if (rp) damping_summary(rp, rmean, rse, NULL);
    const char *v = strncmp(s->name, "damping_", 8) == 0 ? s->name + 8 : s->name;
    fprintf(f, "%s", v);
    put(f, pt->mu);
    put(f, pt->p_target);
    static const char *const par[] = {"damp_initial", "damp_final", "damp_switch_ke"};
    for (int k = 0; k < 3; k++) put(f, jam_study_param(pt, par[k]));
    fprintf(f, "\t%d\t%d", (int)c[1], pt->n - (int)c[1]);
    for (int k = 0; k < DNX; k++) put(f, mean[k]), put(f, se[k]);
    fprintf(f, "\t%d", (int)c[0]);
    put(f, c[2]);
    put(f, c[3]);
    double cpu[pt->n + 1], steps[pt->n + 1];
    int nt = 0;
    for (int j = 0; j < pt->n; j++)
        if (pt->real[j].has_cost) cpu[nt] = pt->real[j].cpu_s, steps[nt++] = pt->real[j].steps;
    put_mean_se(f, cpu, nt);
    put_mean_se(f, steps, nt);
    for (int k = DZ; k <= DPHI; k++) {
        int self = s == ref;
        put(f, self ? 0 : rp ? mean[k] - rmean[k] : NAN);
        put(f, self ? 0 : rp ? sqrt(se[k] * se[k] + rse[k] * rse[k]) : NAN);
    }
    fputc('\n', f);
}

/* ------------------------------------------------------------------ main */

static int fail(jam_status st)
{
    fprintf(stderr, "jam_study_table: error: %s\n", jam_last_error());
    return jam_exit_code(st);
}

/* The scene NAME among the nsc loaded, loaded now if new. */
static jam_status scene(const char *dir, const char *name, jam_study_scene *sc, int *nsc,
                        jam_study_scene **out)
{
    for (int i = 0; i < *nsc; i++)
        if (strcmp(sc[i].name, name) == 0) return *out = &sc[i], JAM_OK;
    jam_status st = jam_study_scene_read(dir, name, NCOLS, cols, &sc[*nsc]);
    if (!st) *out = &sc[(*nsc)++];
    return st;
}

int main(int argc, char **argv)
{
    const char *dir = "build", *out = NULL;
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0))
        return fputs(usage_text, stdout), 0;
    int cost = argc > 1 && strcmp(argv[1], "cost") == 0;
    if (argc < 2 || (!cost && strcmp(argv[1], "damping") != 0)) {
        fputs(usage_text, stderr);
        return 2;
    }
    int c;
    optind = 2;
    while ((c = getopt(argc, argv, "b:o:h")) != -1) {
        if (c == 'b') dir = optarg;
        else if (c == 'o') out = optarg;
        else return fputs(usage_text, c == 'h' ? stdout : stderr), c == 'h' ? 0 : 2;
    }
    int na = argc - optind;
    char **arg = argv + optind;
    if (!out || na < 1) return fputs(usage_text, stderr), 2;
    regex_t re;
    regcomp(&re, cost ? "^[A-Za-z0-9_.-]+:[A-Za-z0-9_.-]+:[A-Za-z0-9_.-]+$" : "^[A-Za-z0-9_.-]+$",
            REG_EXTENDED | REG_NOSUB);
    for (int a = 0; a < na; a++)
        if (regexec(&re, arg[a], 0, NULL, 0) != 0) {
            regfree(&re);
            return fail(JAM_FAIL(JAM_ERR_INPUT, "argument '%s' is not %s", arg[a],
                                 cost ? "SERIES:SCENE:REF" : "a scene name"));
        }
    regfree(&re);

    /* every scene is read, and every level checked, before a byte is written */
    jam_study_scene *sc = calloc((size_t)(2 * na), sizeof *sc), *lv[na], *rf[na];
    char ser[na][256];
    int nsc = 0;
    jam_status st = sc ? JAM_OK : JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int a = 0; !st && a < na; a++) {
        char lname[256] = "", rname[256] = "";
        if (cost) sscanf(arg[a], "%255[^:]:%255[^:]:%255s", ser[a], lname, rname);
        st = scene(dir, cost ? lname : arg[a], sc, &nsc, &lv[a]);
        if (!st) st = scene(dir, cost ? rname : arg[0], sc, &nsc, &rf[a]);
        for (int i = 0; !st && cost && i < lv[a]->npoints; i++)
            if (!jam_study_point_find(rf[a], lv[a]->point[i].key))
                st = JAM_FAIL(JAM_ERR_INPUT, "reference %s has no point mu|p = %s of %s",
                              rname, lv[a]->point[i].key, lname);
    }
    jam_tsv_writer w;
    if (!st) st = jam_tsv_open(&w, out);
    if (st) {
        for (int i = 0; i < nsc; i++) jam_study_scene_free(&sc[i]);
        free(sc);
        return fail(st);
    }
    jam_tsv_comment(&w, "tool: jam_study_table %s", argv[1]);
    jam_tsv_comment(&w, "build: %s", dir);
    char joined[8192] = "";
    for (int a = 0; a < na; a++)
        snprintf(joined + strlen(joined), sizeof joined - strlen(joined), "%s%s", a ? " " : "", arg[a]);
    jam_tsv_comment(&w, "%s: %s", cost ? "levels" : "scenes", joined);
    if (!cost) jam_tsv_comment(&w, "reference: %s", arg[0]);
    /* provenance: cost names each scene once (level, then reference, in
     * order), damping each argument */
    char named[2 * na];
    memset(named, 0, sizeof named);
    for (int a = 0; a < na; a++)
        for (int j = 0; j < (cost ? 2 : 1); j++) {
            const jam_study_scene *s = j ? rf[a] : lv[a];
            if (cost && named[s - sc]++) continue;
            jam_tsv_comment(&w, "scene %s:%s", s->name, s->versions ? s->versions : "");
        }
    jam_tsv_comment(&w, "%s", cost ? cost_doc : damping_doc);
    fprintf(w.f, "%s\n", cost ? cost_header : damping_header);
    if (cost)
        cost_rows(w.f, na, ser, lv, rf);
    else
        for (int a = 0; a < na; a++)
            for (int i = 0; i < lv[a]->npoints; i++)
                damping_row(w.f, lv[a], &lv[a]->point[i], rf[a],
                            jam_study_point_find(rf[a], lv[a]->point[i].key));
    st = jam_tsv_commit(&w);
    for (int i = 0; i < nsc; i++) jam_study_scene_free(&sc[i]);
    free(sc);
    return st ? fail(st) : 0;
}
