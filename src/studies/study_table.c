/* study_table.c — the tables of the protocol studies (jam_study_table,
 * pipeline/cost.mk): columns, arithmetic and row order; what the columns
 * mean: study_table.h and the docs below (written into each table).  The
 * scenes come through src/studies/study.h. */
#include "study_table.h"

#include <math.h>
#include <string.h>

/* short names of a realization's columns (v[]) and of the damping quantities */
#define Z JAM_STUDY_TABLE_Z
#define NM JAM_STUDY_TABLE_N_M
#define PHI JAM_STUDY_TABLE_PHI_PR
#define RAT JAM_STUDY_TABLE_RATTLERS
#define NC JAM_STUDY_TABLE_N_C
#define NM6 JAM_STUDY_TABLE_N_M6
#define NQ JAM_STUDY_TABLE_NQ

const char *const jam_study_table_cols[JAM_STUDY_TABLE_NCOLS] = {
    "z", "n_m", "phi_pR", "rattler_fraction", "N_c", "N_m_1e-6"};
#define COST_NCOLS 3   /* the first three: z, n_m, phi_pR */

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

const char *const jam_study_table_cost_doc =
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
const char *const jam_study_table_cost_header =
    "series\tlevel\treference\tmu\tp_target\ttol_force\ttol_ke\thold_steps\tdt_fraction\t"
    "n_real\tn_dropped\tz\tz_se\tn_m\tn_m_se\tphi_pR\tphi_pR_se\tcpu_s\tcpu_s_se\twall_s\t"
    "steps\tsteps_se\tn_paired\tdz\tdz_se\tdn_m\tdn_m_se\tdphi_pR\tdphi_pR_se";

void jam_study_table_cost_row(FILE *f, const char *ser, const jam_study_scene *s,
                              const jam_study_scene *ref, const jam_study_point *pt,
                              const jam_study_point *rp)
{
    int n = pt->n, nc = 0, nt = 0, m = 0;
    double x[COST_NCOLS][n + 1], d[COST_NCOLS][n + 1], cpu[n + 1], steps[n + 1], wall = 0;
    for (int j = 0; j < n; j++) {
        const jam_study_realization *re = &pt->real[j], *rr = rp ? jam_study_realization_find(rp, re->r) : NULL;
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

void jam_study_table_cost_rows(FILE *f, int na, const char *const *ser, jam_study_scene *const *lv,
                               jam_study_scene *const *rf)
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
                if (pt) jam_study_table_cost_row(f, ser[b], lv[b], rf[b], pt, jam_study_point_find(rf[b], next));
            }
            last = next;
        }
    }
}

/* ------------------------------------------------------------------ damping */

const char *const jam_study_table_damping_doc =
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
const char *const jam_study_table_damping_header =
    "variant\tmu\tp_target\tdamp_initial\tdamp_final\tdamp_switch_ke\tn_real\tn_dropped\t"
    "z\tz_se\tn_m\tn_m_se\tf_m\tf_m_se\tphi_pR\tphi_pR_se\tiso\tiso_se\t"
    "rattler_fraction\trattler_fraction_se\tn_collapsed\tn_m_min\tn_m_max\t"
    "cpu_s\tcpu_s_se\tsteps\tsteps_se\tdz\tdz_se\tdn_m\tdn_m_se\tdf_m\tdf_m_se\tdphi_pR\tdphi_pR_se";

#define DZ JAM_STUDY_TABLE_Q_Z   /* the damping quantities, in column order */
#define DNM JAM_STUDY_TABLE_Q_N_M
#define DFM JAM_STUDY_TABLE_Q_F_M
#define DPHI JAM_STUDY_TABLE_Q_PHI_PR
#define DISO JAM_STUDY_TABLE_Q_ISO
#define DRAT JAM_STUDY_TABLE_Q_RATTLERS

void jam_study_table_damping_summary(const jam_study_point *pt, double mean[NQ], double se[NQ],
                                     double counts[4])
{
    int n = pt->n, nc = 0, nz = 0;
    double x[NQ][n + 1], lo = NAN, hi = NAN;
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
    for (int k = 0; k < NQ; k++) jam_study_mean_se(x[k], nc, &mean[k], &se[k]);
    if (counts) counts[0] = nz, counts[1] = nc, counts[2] = lo, counts[3] = hi;
}

void jam_study_table_damping_row(FILE *f, const jam_study_scene *s, const jam_study_point *pt,
                                 const jam_study_scene *ref, const jam_study_point *rp)
{
    double mean[NQ], se[NQ], c[4], rmean[NQ], rse[NQ];
    jam_study_table_damping_summary(pt, mean, se, c);
    if (rp) jam_study_table_damping_summary(rp, rmean, rse, NULL);
    const char *v = strncmp(s->name, "damping_", 8) == 0 ? s->name + 8 : s->name;
    fprintf(f, "%s", v);
    put(f, pt->mu);
    put(f, pt->p_target);
    static const char *const par[] = {"damp_initial", "damp_final", "damp_switch_ke"};
    for (int k = 0; k < 3; k++) put(f, jam_study_param(pt, par[k]));
    fprintf(f, "\t%d\t%d", (int)c[1], pt->n - (int)c[1]);
    for (int k = 0; k < NQ; k++) put(f, mean[k]), put(f, se[k]);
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

void jam_study_table_damping_rows(FILE *f, int na, jam_study_scene *const *lv,
                                  jam_study_scene *const *rf)
{
    for (int a = 0; a < na; a++)
        for (int i = 0; i < lv[a]->npoints; i++)
            jam_study_table_damping_row(f, lv[a], &lv[a]->point[i], rf[a],
                                        jam_study_point_find(rf[a], lv[a]->point[i].key));
}
