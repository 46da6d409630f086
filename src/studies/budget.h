/* budget.h — the error budget of the headline numbers (jam_budget,
 * `make budget`, pipeline/budget.mk): for each headline of a jam_verify
 * table, how large the statistical error is at the realizations the scene
 * has run and how many it would need, how far the p -> 0 fit range moves it,
 * and how much each protocol knob (time step, stopping rule, N) moves it, at
 * what CPU; and the data of the accuracy-cost figure (figures/budget.gp).
 *
 * Inputs.
 *   VERIFY.tsv  a jam_verify table: per headline (column name) the paper's
 *               error bar t (tol), our value x and its error e at K
 *               realizations, and x on the other p ranges (all_x, p5e-4_x).
 *   COST.tsv    `jam_plan --actual` of the same scene: "# cpu_done_s: S" and
 *               a done column (packings per point).  K = the smallest done;
 *               every row must have done == K (a partial realization would
 *               bias the CPU per realization), else JAM_ERR_INPUT naming the
 *               file.  CPU per realization of the whole grid C = S / K.
 *   knobs       KNOB:SETTING:DIR:REF_DIR[:unpaired], DIR and REF_DIR scene
 *               data folders DATA/<scene> read by
 *               jam_protocol_table_scene_read (realizations.tsv, stamps,
 *               events.jsonl).  The effect of a setting is DIR - REF_DIR at
 *               one point (below), by jam_protocol_table_point_row: paired
 *               by realization (mean and s.e. of the per-realization
 *               differences over the realizations converged in both), or
 *               with :unpaired the difference of the means, s.e. in
 *               quadrature (scenes of different N).  cpu_ratio = mean CPU
 *               per packing of DIR / that of REF_DIR at that point.
 *
 * Mapping (fixed; jam_budget_map): headline -> quantity of a packing ->
 * point of the knob's scene (its REF_DIR must have the same point):
 *   z00 -> z, phi00 -> phi_pR, n_m_small_mu -> n_m: the smallest mu of the
 *        knob scene, its lowest p;
 *   marginal_line -> d = z - 3 - n_m: the largest mu <= 0.1, its lowest p;
 *   every other headline: not measured by these knobs (knob rows with NaN
 *        effect and measured 0).
 *
 * Rows of the budget table, per headline (verify order):
 *   realizations K   effect NaN, effect_se = e, cpu_h = C K / 3600,
 *                    k_needed = ceil(K (e / t)^2), k_needed_third =
 *                    ceil(K (3 e / t)^2) (assuming e ~ 1/sqrt(K));
 *   fit_range all, p5e-4   effect = all_x - x, p5e-4_x - x; effect_se NaN
 *                    (the same packings as x: not independent);
 *   one per knob     effect, effect_se, n_pairs, cpu_s, cpu_ratio;
 *                    k_needed(_third) = ceil(n (effect_se / t)^2) (t/3),
 *                    n = n_pairs, or unpaired the setting's converged
 *                    realizations at the point.
 *   Every row: resolved = effect_se <= t/3; bound = |effect| + 2 effect_se;
 *   below_bar = 1 if bound <= t, 0 if |effect| - 2 effect_se > t (resolved
 *   and too big), -1 otherwise (unresolved); NaN where an input is NaN.
 *   measured = 1 if effect or effect_se is a number.
 *
 * Curves (headlines z00 and n_m_small_mu): total error against CPU for
 * K = 1..JAM_BUDGET_KMAX realizations of the grid, per way to spend it.
 * Knob specs whose SETTING is "default" are the grid's own setting measured
 * against a better reference; each gives the systematic term
 * s_i = sqrt(effect_i^2 + effect_se_i^2).  Per way w:
 *   stat(K) = e sqrt(K0 / K) sqrt(N_from / N_to)   (K0 = K of COST.tsv; N the
 *             stamps' n of the scene the grid moves from and to: self-
 *             averaging, 1 for knobs that keep N)
 *   sys     = sqrt(sum of the s_i of w's settings)
 *   total   = sqrt(stat^2 + sys^2);  cpu_h = K C f / 3600
 * and the ways:
 *   realizations           the default settings: f = 1, sys over every s_i;
 *   "KNOB REF" per default spec i: the reference instead: f = 1/cpu_ratio_i,
 *                          sys without s_i, N_from/N_to = n(DIR_i)/n(REF_i);
 *   "KNOB SETTING" per other spec j (DIR != REF_DIR): if a default spec i of
 *                          the same knob exists, j replaces it: f = cpu_s_j /
 *                          cpu_s_i, s_i replaced by s_j, N from DIR_i to
 *                          DIR_j; else the grid runs REF_j's setting (e.g. N
 *                          1000) and moves to DIR_j: f = cpu_ratio_j, s_j
 *                          added, N from REF_j to DIR_j. */
#ifndef JAM_BUDGET_H
#define JAM_BUDGET_H

#include "protocol_table.h"
#include "status.h"

#define JAM_BUDGET_KMAX 30
#define JAM_BUDGET_NAME 64

/* which point of a knob's scene a headline is measured at */
typedef enum { JAM_BUDGET_UNMEASURED, JAM_BUDGET_SMALLEST_MU, JAM_BUDGET_MU_LE_0P1 } jam_budget_rule;

/* The mapping of headline NAME: its quantity q (jam_protocol_table_quantity:
 * 0 d, 1 z, 2 n_m, 3 phi_pR) and rule; returns 0 (q = -1, rule UNMEASURED)
 * for a headline the knobs do not measure. */
int jam_budget_map(const char *name, int *q, jam_budget_rule *rule);
/* The point RULE picks in S: the smallest mu (or the largest mu <= 0.1),
 * the lowest p there; NULL if none. */
const jam_study_point *jam_budget_pick(const jam_study_scene *s, jam_budget_rule rule);
/* ceil(n (se / target)^2); NaN if n or se is NaN. */
double jam_budget_k_needed(double n, double se, double target);

typedef struct {
    int k;                 /* realizations every point has                */
    double cpu_done_s;     /* CPU of the done packings                    */
    double cpu_per_real;   /* cpu_done_s / k                               */
} jam_budget_cost;
jam_status jam_budget_cost_read(const char *path, jam_budget_cost *c);

typedef struct {
    char name[JAM_BUDGET_NAME];
    double t, x, e, all_x, p5_x;   /* tol, x, e, all_x, p5e-4_x of VERIFY */
} jam_budget_headline;
typedef struct {
    int n;
    jam_budget_headline *h;
} jam_budget_verify;
/* A missing file, a missing column (name tol x e all_x p5e-4_x), a ragged
 * row or a field that is no number ("nan" is one) is JAM_ERR_INPUT naming
 * the file.  Rows with counted = no (shown, not counted) are skipped. */
jam_status jam_budget_verify_read(const char *path, jam_budget_verify *v);
void jam_budget_verify_free(jam_budget_verify *v);

typedef struct {
    char knob[JAM_BUDGET_NAME], setting[JAM_BUDGET_NAME];
    char dir[4096], ref_dir[4096];
    int unpaired;
    jam_protocol_table_scene s, r;   /* DIR and REF_DIR, once read        */
    int loaded;
} jam_budget_knob;
/* KNOB:SETTING:DIR:REF_DIR[:unpaired]; KNOB and SETTING of [A-Za-z0-9_.+-],
 * KNOB not "realizations" or "fit_range"; else JAM_ERR_USAGE. */
jam_status jam_budget_knob_parse(const char *arg, jam_budget_knob *k);
jam_status jam_budget_knob_read(jam_budget_knob *k);
void jam_budget_knob_free(jam_budget_knob *k);

typedef struct {
    int measured;
    double mu, p_target, n_pairs, n_real, effect, effect_se, cpu_s, ref_cpu_s, cpu_ratio;
} jam_budget_effect;
/* The effect of knob K on headline NAME (all NaN, measured 0, where the
 * mapping measures nothing or DIR has no point of the rule); REF_DIR without
 * DIR's point is JAM_ERR_INPUT naming both. */
jam_status jam_budget_knob_effect(const jam_budget_knob *k, const char *name, jam_budget_effect *ef);

typedef struct {
    jam_budget_verify verify;
    jam_budget_cost cost;
    const char *verify_path, *cost_path;
    int nk;
    jam_budget_knob *knob;
    jam_budget_effect *effect;   /* [headline * nk + knob], by jam_budget_effects */
} jam_budget;
jam_status jam_budget_effects(jam_budget *b);
void jam_budget_free(jam_budget *b);   /* verify, knobs, effects */

typedef struct {
    char name[2 * JAM_BUDGET_NAME + 8];
    double cpu_factor, stat_scale, sys;
} jam_budget_way;
/* The ways of headline H (index into b->verify) into W (room for 1 + nk):
 * the count. */
int jam_budget_ways(const jam_budget *b, int h, jam_budget_way *w);

/* The budget table / the curves into OUT, atomically.  Curves: JAM_ERR_INPUT
 * if VERIFY lacks z00 or n_m_small_mu. */
jam_status jam_budget_write(const char *out, const jam_budget *b);
jam_status jam_budget_write_curves(const char *out, const jam_budget *b);

#endif
