/* sim.c — initial states, velocity Verlet with drag and the radius
 * controller, and the stopping rule.  The force loops and the passes over the
 * grains, specialised per contact model and vector width, are in
 * sim_kernels.c. */
#include "sim.h"

#include "sim_kernels.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define CHECK_EVERY 10          /* steps between stopping-rule checks        */
#define Z_GUESS 4.0             /* contact number used only for estimates    */
#define PHI_EST 0.84

/* ---- geometry ---------------------------------------------------------- */

/* Minimum image of a coordinate difference of two wrapped positions
 * (both in [0, L), so d is in (-L, L)).  Exact, and equal to
 * d - L nearbyint(d / L) whenever |d| is not within rounding of L/2 — in
 * particular for every pair in interaction range, since L > 2 x range. */
static inline double wrap_diff(double d, double L, double hL)
{
    return d > hL ? d - L : (d < -hL ? d + L : d);
}

/* ---- set-up ----------------------------------------------------------- */

static jam_status evaluate_now(jam_sim *s);

static jam_status alloc_state(jam_sim *s, int n)
{
    s->n = n;
    /* padded: the force loop reads windows of up to 8 grains from any i */
    double **arr[] = {&s->x, &s->y, &s->vx, &s->vy, &s->w, &s->fx, &s->fy,
                      &s->tq, &s->r0, &s->invm0, &s->invI0};
    for (size_t k = 0; k < sizeof arr / sizeof *arr; k++)
        if (!(*arr[k] = calloc((size_t)n + JAM_NLIST_PAD, sizeof(double))))
            return JAM_FAIL(JAM_ERR_NOMEM, "state for %d grains", n);
    return JAM_OK;
}

void jam_sim_free(jam_sim *s)
{
    free(s->x); free(s->y); free(s->vx); free(s->vy); free(s->w);
    free(s->fx); free(s->fy); free(s->tq); free(s->r0);
    free(s->invm0); free(s->invI0);
    free(s->pair_r0i); free(s->pair_r0j); free(s->pair_rstar0); free(s->pair_mstar0);
    jam_neighbor_free(&s->nl);
    memset(s, 0, sizeof *s);
}

static void set_masses(jam_sim *s)
{
    s->r0max = 0;
    s->r0min = INFINITY;
    for (int i = 0; i < s->n; i++) {
        double R = s->r0[i], m, I;
        if (s->sc.mass_model == JAM_MASS_SPHERE) {
            m = (4.0 / 3.0) * M_PI * R * R * R;
            I = 0.4 * m * R * R;
        } else {
            m = M_PI * R * R;
            I = 0.5 * m * R * R;
        }
        s->invm0[i] = 1.0 / m;
        s->invI0[i] = 1.0 / I;
        if (R > s->r0max) s->r0max = R;
        if (R < s->r0min) s->r0min = R;
    }
}

void jam_sim_update_mass_scale(jam_sim *s)
{
    double r2 = s->rs * s->rs;
    if (s->sc.mass_model == JAM_MASS_SPHERE) {
        s->m_scale = 1.0 / (r2 * s->rs);
        s->I_scale = 1.0 / (r2 * r2 * s->rs);
    } else {
        s->m_scale = 1.0 / r2;
        s->I_scale = 1.0 / (r2 * r2);
    }
}

/* Stiffness and contact time of the smallest pair at the target pressure
 * (final units): they set the drag unit t_c and a cap on the time step. */
static void target_scales(jam_sim *s, double force_factor, double *k_out, double *tc_out)
{
    double fmean = M_PI * s->sc.p_target / (Z_GUESS * PHI_EST);
    double R = s->r0min, Rstar = 0.5 * R, k;
    if (s->sc.normal_law == JAM_LAW_HERTZ) {
        double delta = pow(1.5 * force_factor * fmean / sqrt(Rstar), 2.0 / 3.0);
        k = sqrt(Rstar * delta);
    } else {
        k = s->sc.k_n;
    }
    double m = 1.0 / s->invm0[0];
    for (int i = 0; i < s->n; i++)
        if (1.0 / s->invm0[i] < m)
            m = 1.0 / s->invm0[i];
    *k_out = k;
    *tc_out = sqrt(0.5 * m / k);
}

/* Largest omega^2 per unit stiffness over all grains (two smallest grains
 * in contact, with rotation when friction is on). */
static double mass_factor(const jam_sim *s)
{
    double invm = 0;
    for (int i = 0; i < s->n; i++)
        if (s->invm0[i] > invm)
            invm = s->invm0[i];
    double rot = 0;
    if (s->friction)
        rot = s->sc.mass_model == JAM_MASS_SPHERE ? 2.5 : 2.0;   /* R^2 m / I */
    return 2.0 * invm * (1.0 + rot);
}

static double step_from_stiffness(const jam_sim *s, double k)
{
    double w2 = k * s->mass_fac * s->m_scale;
    return s->sc.dt_fraction * 2.0 * M_PI / sqrt(w2);
}

/* Two grains on one centre have no contact normal (0/0). */
static jam_status check_distinct_centres(const jam_sim *s)
{
    const double L = s->L, hL = 0.5 * L;
    for (int p = 0; p < s->nl.npairs; p++) {
        const int i = s->nl.pi[p], j = s->nl.pj[p];
        const double dx = wrap_diff(s->x[j] - s->x[i], L, hL);
        const double dy = wrap_diff(s->y[j] - s->y[i], L, hL);
        if (dx * dx + dy * dy == 0.0)
            return JAM_FAIL(JAM_ERR_INPUT, "grains %d and %d have the same centre", i, j);
    }
    return JAM_OK;
}

static jam_status common_setup(jam_sim *s)
{
    set_masses(s);
    s->friction = s->sc.mu > 0;
    s->mass_fac = mass_factor(s);
    jam_status st = jam_sim_kernels_choose(s);
    if (st)
        return st;
    jam_sim_update_mass_scale(s);
    double k, tc;
    if (s->sc.p_target > 0) {
        target_scales(s, 1.0, &k, &tc);
        s->t_c = tc;
        target_scales(s, 4.0, &k, &tc);
        s->dt_cap = step_from_stiffness(s, k * s->sc.kt_ratio > k ? k * s->sc.kt_ratio : k);
    } else {
        s->t_c = 1.0;   /* no target: drag rates are per unit time */
        s->dt_cap = 0.1;   /* provisional; set from the configuration below */
    }
    /* Minimum image must see one copy of each neighbour: the box must hold
     * twice the interaction range (plus the skin, for margin) at the rs the
     * run will reach.  Inflating, rs ends near sqrt(phi / phi_guess) with phi
     * below about 0.92 for disks up to p ~ 1e-2.  Should rs still outgrow
     * the box (contact range 2 R0max rs >= L / 2), jam_sim_advance stops. */
    double rs_expect = s->rs;
    if (s->controller) {
        rs_expect = sqrt(0.92 / s->sc.phi_guess);
        if (rs_expect < 1.1)
            rs_expect = 1.1;
    }
    s->rs_limit = s->L / (4.0 * s->r0max);
    double cut = 2.0 * s->r0max * rs_expect + s->sc.skin;
    if (s->L < 2.0 * cut)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "n = %d is too small for its box (L = %.3g < 2 x interaction range %.3g)",
                        s->n, s->L, cut);
    st = jam_neighbor_init(&s->nl, s->n, s->contact.history, s->spin);
    if (!st)
        st = jam_sim_evaluate(s);
    if (!st)
        st = check_distinct_centres(s);
    if (!st && !(s->sc.p_target > 0)) {
        /* A run from a configuration has no target stiffness: bound the step
         * by the stiffest contact that can occur — the linear spring, or for
         * Hertz twice the stiffest present and at least that of a 2% overlap
         * of the smallest pair — so that a contact forming later is resolved. */
        double kt = s->sc.kt_ratio > 1 ? s->sc.kt_ratio : 1.0;
        double kref = s->sc.normal_law == JAM_LAW_HERTZ
                          ? sqrt(0.5 * s->r0min * 0.02 * s->r0min * s->rs * s->rs)
                          : s->sc.k_n;
        if (s->sc.normal_law == JAM_LAW_HERTZ && 2.0 * s->kmax > kref)
            kref = 2.0 * s->kmax;
        s->dt_cap = step_from_stiffness(s, kt * kref);
    }
    return st;
}

static double draw_diameter(const jam_scene *sc, gsl_rng *rng)
{
    if (sc->poly_shape == JAM_POLY_FLAT)
        return 1.0 + sc->poly_width * (2.0 * gsl_rng_uniform(rng) - 1.0);
    double d;
    do   /* truncated so that no grain is smaller than 0.2 <d> */
        d = 1.0 + gsl_ran_gaussian(rng, sc->poly_width);
    while (d < 0.2 || d > 1.8);
    return d;
}

jam_status jam_sim_init_random(jam_sim *s, const jam_scene *sc, unsigned long seed)
{
    memset(s, 0, sizeof *s);
    s->sc = *sc;
    jam_status st = alloc_state(s, sc->n);
    if (st)
        return st;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!rng)
        return JAM_FAIL(JAM_ERR_NOMEM, "random generator");
    gsl_rng_set(rng, seed);
    double dsum = 0;
    for (int i = 0; i < s->n; i++) {
        double d = draw_diameter(sc, rng);
        s->r0[i] = 0.5 * d;
        dsum += d;
    }
    double area = 0;
    for (int i = 0; i < s->n; i++) {
        s->r0[i] *= s->n / dsum;               /* mean diameter exactly 1 */
        area += M_PI * s->r0[i] * s->r0[i];
    }
    s->L = sqrt(area / sc->phi_guess);
    s->rs = sqrt(sc->phi_init / sc->phi_guess);
    s->controller = 1;
    /* Random sequential placement without overlaps (larger grains first
     * would be faster; the dilute start makes it unnecessary). */
    const double L = s->L, invL = 1.0 / L;
    for (int i = 0; i < s->n; i++) {
        long tries = 0;
        for (;;) {
            if (++tries > 100000) {
                gsl_rng_free(rng);
                return JAM_FAIL(JAM_ERR_INPUT,
                                "cannot place grain %d without overlap at phi_init = %g",
                                i, sc->phi_init);
            }
            double xi = L * gsl_rng_uniform(rng), yi = L * gsl_rng_uniform(rng);
            int ok = 1;
            for (int j = 0; j < i && ok; j++) {
                double dx = xi - s->x[j], dy = yi - s->y[j];
                dx -= L * nearbyint(dx * invL);
                dy -= L * nearbyint(dy * invL);
                double rr = s->rs * (s->r0[i] + s->r0[j]);
                ok = dx * dx + dy * dy >= rr * rr;
            }
            if (ok) {
                s->x[i] = xi;
                s->y[i] = yi;
                break;
            }
        }
    }
    set_masses(s);
    double px = 0, py = 0, mt = 0;
    for (int i = 0; i < s->n; i++) {
        s->vx[i] = gsl_ran_gaussian(rng, sc->v_init);
        s->vy[i] = gsl_ran_gaussian(rng, sc->v_init);
        double m = 1.0 / s->invm0[i];
        px += m * s->vx[i];
        py += m * s->vy[i];
        mt += m;
    }
    for (int i = 0; i < s->n; i++) {   /* no net momentum */
        s->vx[i] -= px / mt;
        s->vy[i] -= py / mt;
    }
    gsl_rng_free(rng);
    return common_setup(s);
}

jam_status jam_sim_init_from(jam_sim *s, const jam_scene *sc, const jam_packing *pk)
{
    memset(s, 0, sizeof *s);
    if (pk->n < 1)
        return JAM_FAIL(JAM_ERR_INPUT, "the configuration has no grains");
    if (!(pk->box > 0) || !isfinite(pk->box))
        return JAM_FAIL(JAM_ERR_INPUT, "box edge L = %g is not a positive finite number",
                        pk->box);
    s->sc = *sc;
    s->sc.n = pk->n;
    jam_status st = alloc_state(s, pk->n);
    if (st)
        return st;
    s->L = pk->box;
    s->rs = 1.0;
    s->controller = 0;
    for (int i = 0; i < s->n; i++) {
        if (!(pk->r[i] > 0) || !isfinite(pk->r[i]) || !isfinite(pk->x[i]) ||
            !isfinite(pk->y[i]))
            return JAM_FAIL(JAM_ERR_INPUT, "grain %d: bad radius or position", i);
        if (!isfinite(pk->vx[i]) || !isfinite(pk->vy[i]) ||
            (s->sc.mu > 0 && !isfinite(pk->omega[i])))
            return JAM_FAIL(JAM_ERR_INPUT, "grain %d: non-finite velocity", i);
        s->x[i] = pk->x[i] - s->L * floor(pk->x[i] / s->L);
        s->y[i] = pk->y[i] - s->L * floor(pk->y[i] / s->L);
        s->r0[i] = pk->r[i];
        s->vx[i] = pk->vx[i];
        s->vy[i] = pk->vy[i];
        s->w[i] = s->sc.mu > 0 ? pk->omega[i] : 0.0;
    }
    return common_setup(s);
}

/* ---- integration ------------------------------------------------------ */

static jam_status rebuild(jam_sim *s)
{
    jam_status st = jam_neighbor_build(&s->nl, s->x, s->y, s->r0, s->rs, s->r0max,
                                    s->L, s->sc.skin * s->rs);
    s->disp = 0.0;
    return st;
}

/* Per-pair constants of the force loop (both radii, the reduced radius and
 * mass at rs = 1), read in order instead of gathered and divided each step;
 * renewed after every list build, wherever it happened. */
static jam_status pair_constants(jam_sim *s)
{
    jam_neighbor_list *nl = &s->nl;
    if (!nl->rebuilt && s->pair_cap >= nl->cap)
        return JAM_OK;
    if (s->pair_cap < nl->cap) {
        double **arr[] = {&s->pair_r0i, &s->pair_r0j, &s->pair_rstar0, &s->pair_mstar0};
        for (size_t k = 0; k < 4; k++) {
            double *q = realloc(*arr[k], (size_t)nl->cap * sizeof *q);
            if (!q)
                return JAM_FAIL(JAM_ERR_NOMEM, "pair constants for %d pairs", nl->cap);
            *arr[k] = q;
        }
        s->pair_cap = nl->cap;
    }
    for (int p = 0; p < nl->npairs + JAM_NLIST_PAD; p++) {
        const int i = nl->pi[p], j = nl->pj[p];
        s->pair_r0i[p] = s->r0[i];
        s->pair_r0j[p] = s->r0[j];
        s->pair_rstar0[p] = s->r0[i] * s->r0[j] / (s->r0[i] + s->r0[j]);
        s->pair_mstar0[p] = 1.0 / (s->invm0[i] + s->invm0[j]);
    }
    nl->rebuilt = 0;
    return JAM_OK;
}

static jam_status forces(jam_sim *s)
{
    jam_status st = pair_constants(s);
    if (!st)
        s->forces(s);
    return st;
}

/* Largest move of any grain since the last list build (minimum image). */
static double max_disp(const jam_sim *s)
{
    const double L = s->L, hL = 0.5 * L;
    double dmax2 = 0.0;
    for (int i = 0; i < s->n; i++) {
        double dx = wrap_diff(s->x[i] - s->nl.x0[i], L, hL);
        double dy = wrap_diff(s->y[i] - s->nl.y0[i], L, hL);
        double d2 = dx * dx + dy * dy;
        dmax2 = d2 > dmax2 ? d2 : dmax2;
    }
    return sqrt(dmax2);
}

/* Forces at the current state.  The step is set to 0 meanwhile, so the
 * tangential history is not advanced: evaluating twice changes nothing. */
jam_status jam_sim_evaluate(jam_sim *s)
{
    double dt = s->dt;
    s->dt = 0.0;
    s->sums_due = 1;
    jam_status st = evaluate_now(s);
    s->dt = dt;
    return st;
}

static jam_status evaluate_now(jam_sim *s)
{
    if (jam_neighbor_stale(&s->nl, s->x, s->y, s->rs, s->r0max, s->L)) {
        jam_status st = rebuild(s);
        if (st)
            return st;
    } else {
        s->disp = max_disp(s);
    }
    return forces(s);
}

/* Evaluation inside the integrator: s->disp bounds every grain's move since
 * the last build, so the list is tested for staleness only when the bound
 * says it may be stale.  Results do not depend on when the list is rebuilt,
 * only that it is rebuilt before a pair outside it can touch. */
static jam_status evaluate_step(jam_sim *s)
{
    const jam_neighbor_list *nl = &s->nl;
    double growth = 2.0 * fabs(s->rs - nl->rs0) * s->r0max;
    if (2.0 * s->disp + growth >= 0.999 * nl->skin_abs) {
        s->disp = max_disp(s);
        if (2.0 * s->disp + growth >= 0.999 * nl->skin_abs) {
            jam_status st = rebuild(s);
            if (st)
                return st;
        }
    }
    return forces(s);
}

double jam_sim_kinetic(const jam_sim *s)
{
    double ke = 0;
    for (int i = 0; i < s->n; i++) {
        ke += (s->vx[i] * s->vx[i] + s->vy[i] * s->vy[i]) / (s->invm0[i] * s->m_scale);
        if (s->friction)
            ke += s->w[i] * s->w[i] / (s->invI0[i] * s->I_scale);
    }
    return 0.5 * ke;
}

/* The global drag gamma*t_c of the current damping stage (stage 3, after
 * drag_off, has none). */
static double stage_drag(const jam_sim *s)
{
    switch (s->stage) {
    case 0: return s->sc.damp_initial;
    case 1: return s->sc.damp_final;
    case 2: return s->sc.damp_settle;
    default: return 0.0;
    }
}

/* Global drag DAMP over a half step h is applied exactly, v *= exp(-gamma h)
 * (stable for any h); returns 1 (no drag) when it is off. */
static double drag_factor(const jam_sim *s, double damp, double h)
{
    return damp > 0 ? exp(-damp / s->t_c * h) : 1.0;
}


/* The settling stage's contact dashpot (settle_contact > 0) replaces the
 * scene's from here on: the run's own copy of the scene changes, and the
 * force loop with a dashpot piece is chosen in place of the one without. */
jam_status jam_sim_enter_settle(jam_sim *s)
{
    if (s->sc.settle_contact <= 0)
        return JAM_OK;
    s->sc.damp_contact = s->sc.settle_contact;
    return jam_sim_kernels_choose(s);
}

/* The paper's controller: rs'' = -4 w0 rs' - w0^2 (p/p_t - 1) rs. */
static double controller_accel(const jam_sim *s)
{
    double w0 = s->sc.omega0;
    return -4.0 * w0 * s->rs_dot - w0 * w0 * (s->p_hat / s->sc.p_target - 1.0) * s->rs;
}

/* The largest acceleration of any grain, the drag included (a rattler that
 * drifts freely has none): max over i of |F_i/m_i - gamma v_i| and, with
 * friction, R_i |tau_i/I_i - gamma w_i|.  In simulation units, equal to the
 * final reduced units to O(rs - 1). */
static double max_acceleration(const jam_sim *s)
{
    const double gamma = stage_drag(s) / s->t_c;
    double amax2 = 0, rmax = 0;
    for (int i = 0; i < s->n; i++) {
        double im = s->invm0[i] * s->m_scale;
        double ax = s->fx[i] * im - gamma * s->vx[i];
        double ay = s->fy[i] * im - gamma * s->vy[i];
        double a2 = ax * ax + ay * ay;
        if (a2 > amax2) amax2 = a2;
        if (s->friction) {
            double alpha = s->tq[i] * s->invI0[i] * s->I_scale - gamma * s->w[i];
            double ar = fabs(alpha) * s->rs * s->r0[i];
            if (ar > rmax) rmax = ar;
        }
    }
    double amax = sqrt(amax2);
    return amax > rmax ? amax : rmax;
}

/* The scene's stopping rule at this check, without the hold. */
static int stop_criteria_hold(jam_sim *s, double ke_per, double fmean, double dmean)
{
    int ok = s->ncontacts > 0 && (s->stage || s->sc.damp_final <= 0);
    if (s->sc.stop_rule == JAM_STOP_ACCEL) {
        s->last_accel = max_acceleration(s);
        ok = ok && s->last_accel < s->sc.tol_accel;
    } else {
        ok = ok && s->changes == 0 && s->last_fres < s->sc.tol_force &&
             s->last_tres < s->sc.tol_force && ke_per < s->sc.tol_ke * fmean * dmean;
    }
    /* A grain's acceleration does not see a slow common inflation: the
     * controller's own rate is checked under either rule. */
    if (s->controller)
        ok = ok && fabs(s->p_hat / s->sc.p_target - 1.0) < s->sc.tol_pressure &&
             fabs(s->rs_dot) / s->rs < s->sc.tol_rs;
    return ok;
}

static jam_status check_stop(jam_sim *s)
{
    double ke = jam_sim_kinetic(s);
    double fres = 0, tres = 0;
    for (int i = 0; i < s->n; i++) {
        double f2 = s->fx[i] * s->fx[i] + s->fy[i] * s->fy[i];
        if (f2 > fres) fres = f2;
        if (s->friction && fabs(s->tq[i]) > tres) tres = fabs(s->tq[i]);
    }
    fres = sqrt(fres);
    double fmean = s->ncontacts ? s->fn_sum / s->ncontacts : 0;
    double dmean = s->ncontacts ? s->delta_sum / s->ncontacts : 0;
    double ke_per = ke / s->n;
    s->last_ke = ke_per;
    s->last_fres = fmean > 0 ? fres / fmean : INFINITY;
    s->last_tres = fmean > 0 ? tres / (fmean * 0.5 * s->rs) : INFINITY;
    s->last_fmean = fmean;
    /* The quench stage starts once the packing has nearly stopped; energies
     * here are in simulation units, equal to final ones to O(rs - 1). */
    if (!s->stage && ke_per < s->sc.damp_switch_ke * s->sc.p_target)
        s->stage = 1;
    /* The settling stage: once the controller has held the pressure, what is
     * left is the slow relaxation at fixed p, overdamped at the default drag
     * (docs/PERFORMANCE.md, the trace); a weaker drag relaxes it faster. */
    if (s->stage == 1 && s->sc.settle_hold > 0 && s->controller) {
        int held = fabs(s->p_hat / s->sc.p_target - 1.0) < s->sc.tol_pressure;
        s->p_hold = held ? s->p_hold + CHECK_EVERY : 0;
        if (s->p_hold >= s->sc.settle_hold) {
            s->stage = 2;
            jam_status st = jam_sim_enter_settle(s);
            if (st)
                return st;
        }
    }
    int ok = stop_criteria_hold(s, ke_per, fmean, dmean);
    s->hold = ok ? s->hold + CHECK_EVERY : 0;
    s->changes = 0;
    if (s->hold >= s->sc.hold_steps) {
        /* drag_off: the packing is made; without the drag it must come to
         * rest again under its contact dashpots alone. */
        if (s->sc.drag_off && s->stage != 3) {
            s->stage = 3;
            s->hold = 0;
        } else {
            s->converged = 1;
        }
    }
    return JAM_OK;
}

/* The step: the bound from the stiffest contact, and the controller's.  The
 * controller is integrated explicitly like the grains; linearised about the
 * target it is an oscillator rs'' = -Omega_c^2 (rs - rs*) with
 * Omega_c^2 = w0^2 (rs dp/drs) / p_t, which grows like p^(-1/3) for Hertz (at
 * p = 1e-7, Omega_c ~ 10/t0 against a contact step ~ 0.3 t0: unstable
 * without this bound, which only bites below p ~ 1e-6 at the defaults). */
static void choose_dt(jam_sim *s)
{
    double dt = s->dt_cap;
    if (s->kmax > 0) {
        double d = step_from_stiffness(s, s->kmax);
        if (d < dt)
            dt = d;
    }
    if (s->controller && s->p_slope > 0) {
        double w2 = s->sc.omega0 * s->sc.omega0 * s->p_slope / s->sc.p_target;
        double d = s->sc.controller_dt / sqrt(w2);
        if (d < dt)
            dt = d;
    }
    s->dt = dt;
}

jam_status jam_sim_advance(jam_sim *s, long nsteps)
{
    if (nsteps <= 0 || s->converged)
        return JAM_OK;
    /* The state may have been changed since the last evaluation: start the
     * move bound from the true displacements. */
    if (s->nl.builds == 0) {
        jam_status st = rebuild(s);
        if (st)
            return st;
    } else {
        s->disp = max_disp(s);
    }
    jam_status st;
    /* Rounding in x + dt v: a few ulps of L per step, added to the bound. */
    const double ulp_move = 8.0 * s->L * 2.220446049250313e-16;
    for (long k = 0; k < nsteps && !s->converged; k++) {
        choose_dt(s);
        const double h = 0.5 * s->dt;
        const double damp = stage_drag(s);
        const int use_drag = damp > 0;
        const double f = drag_factor(s, damp, h);
        if (s->controller)
            s->rs_dot += h * controller_accel(s);
        double vmax = s->drift(s, f, h, use_drag);
        s->disp += s->dt * vmax + ulp_move;
        if (s->controller) {
            s->rs += s->dt * s->rs_dot;
            jam_sim_update_mass_scale(s);
        }
        s->sums_due = (s->step + 1) % CHECK_EVERY == 0;
        st = evaluate_step(s);
        if (st)
            return st;
        s->kick(s, f, h, use_drag);
        if (s->controller)
            s->rs_dot += h * controller_accel(s);
        s->time += s->dt;
        s->step++;
        if (s->step % CHECK_EVERY == 0) {
            if (!isfinite(s->p_hat) || !isfinite(s->rs) || !(s->rs > 0))
                return JAM_FAIL(JAM_ERR_NUMERIC,
                                "step %ld: state became non-finite (p = %g, rs = %g)",
                                s->step, s->p_hat, s->rs);
            if (s->rs >= s->rs_limit)
                return JAM_FAIL(JAM_ERR_INPUT,
                                "step %ld: the grains grew past the box's range (rs = %.4g > "
                                "%.4g): n = %d is too small for phi_guess = %g",
                                s->step, s->rs, s->rs_limit, s->n, s->sc.phi_guess);
            st = check_stop(s);
            if (st)
                return st;
            if (!isfinite(s->last_ke))
                return JAM_FAIL(JAM_ERR_NUMERIC, "step %ld: kinetic energy non-finite", s->step);
        }
    }
    return JAM_OK;
}

/* ---- output ----------------------------------------------------------- */

double *jam_sim_history(const jam_sim *s, jam_contact_slot slot, int k)
{
    const int has = jam_sim_contact_piece_history(slot, s->contact.piece[slot]);
    return k >= 0 && k < has ? s->nl.hist[s->contact.history_at[slot] + k] : NULL;
}

jam_status jam_sim_packing(const jam_sim *s, jam_packing *pk)
{
    int nc = 0;
    for (int p = 0; p < s->nl.npairs; p++)
        nc += s->nl.touch[p];
    jam_status st = jam_packing_alloc(pk, s->n, nc);
    if (st)
        return st;
    const double rs = s->rs, inv = 1.0 / rs, L = s->L, invL = 1.0 / L;
    /* Hertz forces scale as length^2, linear ones as length. */
    const double fscale = s->sc.normal_law == JAM_LAW_HERTZ ? inv * inv : inv;
    const double *ft = jam_sim_history(s, JAM_SLOT_TANGENTIAL, JAM_MINDLIN_COULOMB_FT);
    pk->box = L * inv;
    for (int i = 0; i < s->n; i++) {
        pk->x[i] = s->x[i] * inv;
        pk->y[i] = s->y[i] * inv;
        pk->r[i] = s->r0[i];
        pk->vx[i] = s->vx[i];
        pk->vy[i] = s->vy[i];
        pk->omega[i] = s->w[i] * rs;
    }
    int c = 0;
    for (int p = 0; p < s->nl.npairs; p++) {
        if (!s->nl.touch[p])
            continue;
        int i = s->nl.pi[p], j = s->nl.pj[p];
        double dx = s->x[j] - s->x[i], dy = s->y[j] - s->y[i];
        dx -= L * nearbyint(dx * invL);
        dy -= L * nearbyint(dy * invL);
        double Ri = rs * s->r0[i], Rj = rs * s->r0[j];
        double d = sqrt(dx * dx + dy * dy), delta = Ri + Rj - d;
        double fn = s->sc.normal_law == JAM_LAW_HERTZ
                        ? (2.0 / 3.0) * sqrt(Ri * Rj / (Ri + Rj) * delta) * delta
                        : s->sc.k_n * delta;
        pk->ci[c] = i;
        pk->cj[c] = j;
        pk->fn[c] = fn * fscale;
        pk->ft[c] = ft ? ft[p] * fscale : 0.0;
        pk->overlap[c] = delta * inv;
        c++;
    }
    pk->mu = s->sc.mu;
    pk->p_target = s->sc.p_target;
    pk->pressure = s->p_hat;
    pk->converged = s->converged;
    pk->steps = s->step;
    return JAM_OK;
}
