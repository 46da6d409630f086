/* test_hard_cases.c — the simulator on hard inputs, small systems (N = 8..128):
 * friction from 0 through 1e-6 to 1e6, pressures from 1e-7 (vanishing Hertz
 * stiffness) to 1e-2 (10% overlaps), monodisperse and very polydisperse
 * grains, heavily overlapping starts, a time step near the stability limit,
 * the smallest boxes, long runs.  Every case checks the same invariants:
 *
 *   - no NaN or Inf in the state (positions, velocities, spins, forces,
 *     torques, rs, p, dt) after every chunk of steps;
 *   - |F_t| <= mu F_n to rounding at every contact of jam_sim_packing(), all
 *     contact values finite, and the box holds twice the interaction range;
 *   - an undriven damped system (controller off: jam_sim_init_from) never
 *     gains energy;
 *   - a run ends converged with |p/p_t - 1| < tol_pressure, or flagged not
 *     converged at its step cap, or with a named error status: never a
 *     packing flagged converged that is not.
 *
 * A defect found and not yet fixed gets a test named known_bug_* that
 * asserts the correct behaviour behind JAM_KNOWN_BUGS=1 (as faults.sh does);
 * none is open at present — each test below that was one says what it was. */
#include "sim_fixtures.h"

#include <sys/resource.h>

#include <gsl/gsl_rng.h>

/* ---- helpers ------------------------------------------------------------ */

/* Small-system scene: the tiny scene's stopping rule, a step cap. */
static jam_scene hc_scene(double mu, double p)
{
    jam_scene sc;
    jam_scene_defaults(&sc);
    sc.n = 64;
    sc.mu = mu;
    sc.p_target = p;
    sc.hold_steps = 500;
    sc.tol_force = 1e-4;
    sc.max_steps = 1500000;   /* the quench stage (damp_final) is overdamped: slow soft modes */
    return sc;
}

static void assert_finite_at(int ok, const char *what, int i, const char *file, int line)
{
    if (!ok) {
        print_error("%s of grain %d is not finite\n", what, i);
        _fail(file, line);
    }
}
#define assert_state_finite(s) hc_state_finite((s), __FILE__, __LINE__)
static void hc_state_finite(const jam_sim *s, const char *file, int line)
{
    for (int i = 0; i < s->n; i++) {
        assert_finite_at(isfinite(s->x[i]) && isfinite(s->y[i]), "position", i, file, line);
        assert_finite_at(isfinite(s->vx[i]) && isfinite(s->vy[i]) && isfinite(s->w[i]),
                         "velocity/spin", i, file, line);
        assert_finite_at(isfinite(s->fx[i]) && isfinite(s->fy[i]) && isfinite(s->tq[i]),
                         "force/torque", i, file, line);
        if (!s->friction)
            assert_finite_at(s->w[i] == 0.0 && s->tq[i] == 0.0, "(mu = 0) spin/torque", i,
                             file, line);
    }
    assert_finite_at(isfinite(s->p_hat) && isfinite(s->rs) && s->rs > 0 && isfinite(s->dt) &&
                         s->dt >= 0 && isfinite(s->kmax),
                     "p, rs, dt or k_max", -1, file, line);
    for (int k = 0; k < s->nl.nhist; k++)   /* every piece's history */
        for (int p = 0; p < s->nl.npairs; p++)
            assert_finite_at(isfinite(s->nl.hist[k][p]), "contact history", p, file, line);
}

/* The written packing: finite, sorted contacts, the Coulomb cone to rounding,
 * every grain inside the box and the box at least twice the largest contact
 * distance (the minimum image sees one copy of each neighbour). */
#define assert_packing_ok(pk) hc_packing_ok((pk), __FILE__, __LINE__)
static void hc_packing_ok(const jam_packing *pk, const char *file, int line)
{
    if (!(pk->box > 0) || !isfinite(pk->box) || !isfinite(pk->pressure)) {
        print_error("box %g / pressure %g\n", pk->box, pk->pressure);
        _fail(file, line);
    }
    double rmax = 0;
    for (int i = 0; i < pk->n; i++) {
        assert_finite_at(isfinite(pk->x[i]) && isfinite(pk->y[i]) && pk->x[i] >= 0 &&
                             pk->y[i] >= 0 && pk->x[i] <= pk->box && pk->y[i] <= pk->box,
                         "packing position", i, file, line);
        assert_finite_at(pk->r[i] > 0 && isfinite(pk->r[i]), "packing radius", i, file, line);
        assert_finite_at(isfinite(pk->vx[i]) && isfinite(pk->vy[i]) && isfinite(pk->omega[i]),
                         "packing velocity", i, file, line);
        rmax = pk->r[i] > rmax ? pk->r[i] : rmax;
    }
    if (!(4.0 * rmax < pk->box)) {
        print_error("box %.6g < twice the interaction range 2 x %.6g: minimum image is "
                    "ambiguous\n", pk->box, 2.0 * rmax);
        _fail(file, line);
    }
    for (int c = 0; c < pk->nc; c++) {
        int ok = pk->ci[c] >= 0 && pk->ci[c] < pk->cj[c] && pk->cj[c] < pk->n &&
                 (c == 0 || pk->ci[c - 1] < pk->ci[c] ||
                  (pk->ci[c - 1] == pk->ci[c] && pk->cj[c - 1] < pk->cj[c]));
        ok = ok && isfinite(pk->fn[c]) && pk->fn[c] >= 0 && isfinite(pk->ft[c]) &&
             isfinite(pk->overlap[c]) && pk->overlap[c] >= 0;
        /* the force loop clamps F_t to [-mu F_n, mu F_n]; the packing
         * rescales both by the same factor: a few ulps */
        ok = ok && fabs(pk->ft[c]) <= pk->mu * pk->fn[c] * (1.0 + 8.0 * 2.22e-16);
        if (pk->mu == 0)
            ok = ok && pk->ft[c] == 0.0;
        if (!ok) {
            print_error("contact %d (%d,%d): F_n %.17g F_t %.17g overlap %.17g mu %g\n", c,
                        pk->ci[c], pk->cj[c], pk->fn[c], pk->ft[c], pk->overlap[c], pk->mu);
            _fail(file, line);
        }
    }
}

/* Largest mobilisation |F_t|/(mu F_n) and the fraction of contacts at the cone. */
static double max_mobilisation(const jam_packing *pk, double *at_cone)
{
    double m = 0;
    int k = 0;
    for (int c = 0; c < pk->nc; c++) {
        double mc = pk->mu > 0 && pk->fn[c] > 0 ? fabs(pk->ft[c]) / (pk->mu * pk->fn[c]) : 0;
        m = mc > m ? mc : m;
        k += mc > 1.0 - 1e-9;
    }
    if (at_cone)
        *at_cone = pk->nc ? (double)k / pk->nc : 0;
    return m;
}

typedef struct {
    jam_status st;
    int converged;
    long steps;
    double p_ratio;            /* p / p_t - 1 of the written packing */
    double dt_min, dt_max, dt_cap;
    double m_max, at_cone, mean_overlap;
    int nc;
} run_result;

/* The paper's protocol to convergence or the step cap, with every invariant
 * checked.  A run either converges (and then its packing meets the stopping
 * rule), or is flagged not converged at the cap, or stops with a named
 * numerical error. */
static run_result run_protocol(const jam_scene *sc, unsigned long seed)
{
    run_result r;
    memset(&r, 0, sizeof r);
    r.dt_min = INFINITY;
    jam_sim s;
    r.st = jam_sim_init_random(&s, sc, seed);
    if (r.st) {
        jam_sim_free(&s);
        return r;
    }
    assert_state_finite(&s);
    r.dt_cap = s.dt_cap;
    while (!s.converged && s.step < sc->max_steps) {
        long todo = sc->max_steps - s.step < 2000 ? sc->max_steps - s.step : 2000;
        r.st = jam_sim_advance(&s, todo);
        if (r.st)
            break;
        assert_state_finite(&s);
        r.dt_min = s.dt < r.dt_min ? s.dt : r.dt_min;
        r.dt_max = s.dt > r.dt_max ? s.dt : r.dt_max;
    }
    r.converged = s.converged;
    r.steps = s.step;
    if (r.st) {
        /* a numerical failure names itself; nothing is to be written */
        assert_int_equal(r.st, JAM_ERR_NUMERIC);
        assert_true(strlen(jam_last_error()) > 10);
        assert_false(s.converged);
        jam_sim_free(&s);
        return r;
    }
    jam_packing pk;
    assert_ok(jam_sim_packing(&s, &pk));
    assert_packing_ok(&pk);
    r.p_ratio = pk.pressure / sc->p_target - 1.0;
    r.nc = pk.nc;
    r.m_max = max_mobilisation(&pk, &r.at_cone);
    for (int c = 0; c < pk.nc; c++)
        r.mean_overlap += pk.overlap[c] / pk.nc;
    assert_int_equal(pk.converged, s.converged);
    if (s.converged) {
        /* the stopping rule really held on the written state */
        assert_true(fabs(r.p_ratio) < sc->tol_pressure);
        assert_true(s.last_fres < sc->tol_force);
        assert_true(s.last_tres < sc->tol_force);
        assert_true(pk.nc > 0);
    } else {
        assert_true(s.step >= sc->max_steps);
    }
    print_message("    mu %-6g p %-6g n %-3d poly %.2f dtf %.2f: %s after %ld steps, "
                  "p/p_t-1 %+.1e, nc %d, max m %.3g, dt %.3g..%.3g (cap %.3g)\n",
                  sc->mu, sc->p_target, sc->n, sc->poly_width, sc->dt_fraction,
                  s.converged ? "converged" : "NOT converged", s.step, r.p_ratio, pk.nc,
                  r.m_max, r.dt_min, r.dt_max, r.dt_cap);
    jam_packing_free(&pk);
    jam_sim_free(&s);
    return r;
}

static run_result run_converged(const jam_scene *sc, unsigned long seed)
{
    run_result r = run_protocol(sc, seed);
    if (r.st)
        print_error("%s\n", jam_last_error());
    assert_int_equal(r.st, JAM_OK);
    assert_true(r.converged);
    return r;
}

/* Random centres at packing fraction phi in a periodic box: heavy overlaps
 * (phi = 1.1: the mean grain overlaps several neighbours by ~10-30%). */
static jam_packing overlapped_packing(int n, double phi, double poly, unsigned long seed)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    jam_packing pk;
    assert_ok(jam_packing_alloc(&pk, n, 0));
    double area = 0;
    for (int i = 0; i < n; i++) {
        pk.r[i] = 0.5 * (1.0 + poly * (2.0 * gsl_rng_uniform(rng) - 1.0));
        area += M_PI * pk.r[i] * pk.r[i];
    }
    pk.box = sqrt(area / phi);
    for (int i = 0; i < n; i++) {
        pk.x[i] = pk.box * gsl_rng_uniform(rng);
        pk.y[i] = pk.box * gsl_rng_uniform(rng);
    }
    gsl_rng_free(rng);
    return pk;
}

/* Mechanical energy, test side (docs/MODEL.md, 'Contact law'): kinetic +
 * normal elastic (Hertz (4/15) sqrt(R*) delta^2.5 or k_n delta^2 / 2) +
 * tangential spring F_t^2 / (2 k_t) over the touching pairs. */
static double mech_energy(const jam_sim *s, double *tangential)
{
    double u = 0, ut = 0;
    const double L = s->L;
    for (int p = 0; p < s->nl.npairs; p++) {
        if (!s->nl.touch[p])
            continue;
        int i = s->nl.pi[p], j = s->nl.pj[p];
        double dx = fx_wrap(s->x[j] - s->x[i], L), dy = fx_wrap(s->y[j] - s->y[i], L);
        double Ri = s->rs * s->r0[i], Rj = s->rs * s->r0[j];
        double delta = Ri + Rj - sqrt(dx * dx + dy * dy);
        if (delta <= 0)
            continue;
        double k;
        if (s->sc.normal_law == JAM_LAW_HERTZ) {
            u += fx_hertz_energy(Ri, Rj, delta);
            k = fx_hertz_stiffness(Ri, Rj, delta);
        } else {
            u += 0.5 * s->sc.k_n * delta * delta;
            k = s->sc.k_n;
        }
        const double *ft = jam_sim_history(s, JAM_SLOT_TANGENTIAL, JAM_MINDLIN_COULOMB_FT);
        if (ft && k > 0)
            ut += ft[p] * ft[p] / (2.0 * s->sc.kt_ratio * k);
    }
    *tangential = ut;
    return jam_sim_kinetic(s) + u + ut;
}

typedef struct {
    jam_status st;
    double e0, e_end;
    double max_step_rise;     /* max over steps of (E_k+1 - E_k) / E_k   */
    double max_over_e0;       /* max over steps of E_k / E_0             */
    double max_grains_e0;     /* the same without the tangential springs */
    double dt_first, dt_last, dt_cap;
} energy_run;

/* An undriven, damped system from a given state: the controller is off
 * (jam_sim_init_from), the global drag is on, energy checked every step. */
static energy_run relax(const jam_packing *pk, jam_scene sc, long steps, double frac_after)
{
    energy_run r;
    memset(&r, 0, sizeof r);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, pk));
    assert_false(s.controller);
    if (frac_after > 0)
        s.sc.dt_fraction = frac_after;   /* past the parser's range check */
    r.dt_cap = s.dt_cap;
    double ut;
    r.e0 = mech_energy(&s, &ut);
    double prev = r.e0;
    for (long k = 0; k < steps; k++) {
        r.st = jam_sim_advance(&s, 1);
        if (r.st)
            break;
        if (k == 0)
            r.dt_first = s.dt;
        double e = mech_energy(&s, &ut);
        if (!isfinite(e)) {
            r.st = JAM_ERR_NUMERIC;
            break;
        }
        double rise = (e - prev) / prev;
        r.max_step_rise = rise > r.max_step_rise ? rise : r.max_step_rise;
        r.max_over_e0 = e / r.e0 > r.max_over_e0 ? e / r.e0 : r.max_over_e0;
        r.max_grains_e0 = (e - ut) / r.e0 > r.max_grains_e0 ? (e - ut) / r.e0 : r.max_grains_e0;
        prev = e;
        if (k % 1000 == 999)
            assert_state_finite(&s);
    }
    r.e_end = prev;
    r.dt_last = s.dt;
    if (!r.st) {
        assert_state_finite(&s);
        jam_packing out;
        assert_ok(jam_sim_packing(&s, &out));
        assert_packing_ok(&out);
        jam_packing_free(&out);
    }
    jam_sim_free(&s);
    return r;
}

static jam_scene relax_scene(double mu, int law)
{
    jam_scene sc;
    jam_scene_defaults(&sc);
    sc.mu = mu;
    sc.p_target = 0.0;     /* t_c = 1, dt cap 0.1 */
    sc.normal_law = law;
    sc.k_n = 1.0;
    sc.damp_initial = 0.05;
    sc.damp_final = 0.05;
    return sc;
}

/* ---- friction extremes ---------------------------------------------------- */

/* mu = 1e3 and 1e6: the cone never binds (m << 1), the tangential springs do
 * not stiffen the step (dt stays at the frictional cap of mu = 1). */
static void test_friction_huge(void **state)
{
    (void)state;
    jam_scene sc = hc_scene(1.0, 1e-4);
    run_result ref = run_converged(&sc, 11);
    double mus[] = {1e3, 1e6};
    for (int k = 0; k < 2; k++) {
        sc = hc_scene(mus[k], 1e-4);
        run_result r = run_converged(&sc, 11);
        assert_true(r.m_max < 0.1);                 /* far from the cone */
        assert_true(r.dt_min >= 0.5 * ref.dt_min);
        assert_true(r.dt_max <= r.dt_cap);
    }
    /* linear springs: the same (p in units of k_n; 1e-4 converges slowly) */
    sc = hc_scene(1e6, 1e-3);
    sc.normal_law = JAM_LAW_LINEAR;
    run_result r = run_converged(&sc, 12);
    assert_true(r.m_max < 0.1);
}

/* mu = 1e-3, 1e-6: most contacts slide at the cone, never beyond it; mu = 0:
 * no tangential force, no spin. */
static void test_friction_tiny(void **state)
{
    (void)state;
    double mus[] = {1e-3, 1e-6, 0.0};
    for (int k = 0; k < 3; k++) {
        jam_scene sc = hc_scene(mus[k], 1e-4);
        run_result r = run_converged(&sc, 21);
        if (mus[k] > 0) {
            assert_true(r.m_max <= 1.0 + 1e-12);
            assert_true(r.at_cone > 0.2);
        } else {
            assert_true(r.m_max == 0.0);
        }
    }
}

/* ---- pressure extremes ----------------------------------------------------- */

static void test_pressure_extremes(void **state)
{
    (void)state;
    /* 1e-2: overlaps of several percent of a diameter */
    for (int f = 0; f < 2; f++) {
        jam_scene sc = hc_scene(f ? 1.0 : 0.0, 1e-2);
        run_result r = run_converged(&sc, 31);
        assert_true(r.mean_overlap > 0.02);
    }
    /* 5e-6: soft contacts, long contact periods */
    for (int f = 0; f < 2; f++) {
        jam_scene sc = hc_scene(f ? 1.0 : 0.0, 5e-6);
        run_result r = run_converged(&sc, 32);
        assert_true(r.mean_overlap < 1e-3);
    }
}

/* 1e-7 with friction: the Hertz stiffness sqrt(delta) nearly vanishes; the
 * run either converges or is flagged at its cap, never a silent failure. */
static void test_pressure_vanishing_stiffness(void **state)
{
    (void)state;
    jam_scene sc = hc_scene(1.0, 1e-7);
    sc.max_steps = 300000;
    run_result r = run_protocol(&sc, 33);
    assert_int_equal(r.st, JAM_OK);
    assert_true(r.dt_max <= r.dt_cap);
    assert_true(fabs(r.p_ratio) < 0.01);
}

/* ---- polydispersity --------------------------------------------------------- */

static void test_polydispersity(void **state)
{
    (void)state;
    for (int f = 0; f < 2; f++) {
        jam_scene sc = hc_scene(f ? 0.5 : 0.0, 1e-4);
        sc.poly_width = 0.0;              /* monodisperse: crystallises */
        run_converged(&sc, 41);
        sc.poly_width = 0.5;              /* diameters 0.5 .. 1.5 <d> */
        run_converged(&sc, 42);
    }
    jam_scene sc = hc_scene(0.1, 1e-4);
    sc.poly_shape = JAM_POLY_GAUSSIAN;   /* sigma 0.3 needs up to 1.3e6 steps: 0.2 */
    sc.poly_width = 0.2;
    run_converged(&sc, 43);
}

/* ---- system size -------------------------------------------------------------- */

/* N = 2..7 cannot hold twice the interaction range at the default phi_guess
 * and width: a named input error, not a crash, from the bare constructor and
 * through the protocol.  The first N that fits (8..10, by the largest grain
 * drawn) runs to convergence, and so do 16 and 128. */
static void test_system_size(void **state)
{
    (void)state;
    int first = 0;
    for (int n = 2; n <= 12 && !first; n++) {
        jam_scene sc = hc_scene(0.5, 1e-3);
        sc.n = n;
        jam_sim s;
        jam_status st = jam_sim_init_random(&s, &sc, 51);
        jam_sim_free(&s);
        if (st == JAM_OK) {
            first = n;
            break;
        }
        assert_int_equal(st, JAM_ERR_INPUT);
        assert_non_null(strstr(jam_last_error(), "too small for its box"));
        run_result r = run_protocol(&sc, 51);
        assert_int_equal(r.st, JAM_ERR_INPUT);
    }
    print_message("    first N that fits: %d\n", first);
    assert_true(first >= 8 && first <= 10);
    int sizes[] = {first, 16, 128};
    for (int k = 0; k < 3; k++) {
        jam_scene sc = hc_scene(0.5, 1e-3);
        sc.n = sizes[k];
        run_converged(&sc, 51);
    }
}

/* ---- undriven damped systems: energy ----------------------------------------- */

/* A heavily overlapping start relaxed with the controller off:
 * E = KE + U_n + F_t^2/(2 k_t) is a Lyapunov function of the damped
 * integrator, for linear springs (constant k_t) and for Hertz-Mindlin
 * (k_t = a; with the unloading rescale F_t <- F_t a/a_prev the spring energy
 * shrinks with a — before it, F_t^2/(2a) rose by up to 13% per step at
 * mu = 1e6): it may not rise by more than rounding in any step.  Also the
 * grains' energy KE + U_n, which any non-negative spring energy bounds, stays
 * below E_0 (the springs start unloaded), and the total decays. */
static void test_overlapped_start_energy(void **state)
{
    (void)state;
    jam_packing pk = overlapped_packing(64, 1.1, 0.2, 61);
    double lin_mu[] = {0.0, 1e-3, 1.0, 1e6};
    for (int k = 0; k < 4; k++) {
        energy_run r = relax(&pk, relax_scene(lin_mu[k], JAM_LAW_LINEAR), 10000, 0);
        print_message("    linear mu %-6g: E %.4g -> %.4g, max step rise %.2e\n", lin_mu[k],
                      r.e0, r.e_end, r.max_step_rise);
        assert_int_equal(r.st, JAM_OK);
        assert_true(r.max_step_rise <= 1e-12);
        assert_true(r.e_end < 0.3 * r.e0);
    }
    double hz_mu[] = {0.0, 1e-6};
    for (int k = 0; k < 2; k++) {
        energy_run r = relax(&pk, relax_scene(hz_mu[k], JAM_LAW_HERTZ), 10000, 0);
        print_message("    hertz mu %-6g: E %.4g -> %.4g, max step rise %.2e\n", hz_mu[k],
                      r.e0, r.e_end, r.max_step_rise);
        assert_int_equal(r.st, JAM_OK);
        assert_true(r.max_step_rise <= 1e-12);
        assert_true(r.e_end < 0.3 * r.e0);
    }
    double hm_mu[] = {1e-3, 1.0, 1e3, 1e6};
    for (int k = 0; k < 4; k++) {
        energy_run r = relax(&pk, relax_scene(hm_mu[k], JAM_LAW_HERTZ), 10000, 0);
        print_message("    hertz-mindlin mu %-6g: E %.4g -> %.4g, max E/E0 %.4g, without "
                      "F_t^2/2k_t %.4g, max step rise %.2e\n", hm_mu[k], r.e0, r.e_end,
                      r.max_over_e0, r.max_grains_e0, r.max_step_rise);
        assert_int_equal(r.st, JAM_OK);
        assert_true(r.max_step_rise <= 1e-12);
        assert_true(r.max_grains_e0 <= 1.0);
        assert_true(r.e_end < 0.3 * r.e0);
    }
    jam_packing_free(&pk);
}

/* ---- the time step near its stability limit ------------------------------------ */

/* dt = dt_fraction x (shortest pair period) is chosen every step from the
 * stiffest contact, under a cap set by the target-pressure stiffness.  From
 * a heavily overlapping start (contacts far stiffer than at the target
 * p_t = 1e-6) the adaptive guard must act: dt starts far below the cap and
 * grows as the overlaps relax, and the damped system does not heat up.
 * Without the guard — the fixed step the target stiffness would give (the
 * fraction raised past the parser's range so that the cap always binds) — the
 * same state gains energy by orders of magnitude. */
static void test_dt_near_limit(void **state)
{
    (void)state;
    jam_packing pk = overlapped_packing(64, 1.1, 0.2, 71);
    for (int f = 0; f < 2; f++) {
        jam_scene sc = relax_scene(f ? 1.0 : 0.0, JAM_LAW_HERTZ);
        sc.p_target = 1e-6;       /* the cap comes from this; controller stays off */
        sc.dt_fraction = 0.15;
        energy_run r = relax(&pk, sc, 10000, 0);
        print_message("    guard on,  mu %g, dt_fraction 0.15: dt %.3g -> %.3g (cap %.3g), "
                      "E %.4g -> %.4g, max E/E0 %.3g, max step rise %.2e\n", sc.mu, r.dt_first,
                      r.dt_last, r.dt_cap, r.e0, r.e_end, r.max_over_e0, r.max_step_rise);
        assert_int_equal(r.st, JAM_OK);
        assert_true(r.dt_first < 0.5 * r.dt_cap);       /* the guard acts ...      */
        assert_true(r.dt_last > 1.2 * r.dt_first);      /* ... and adapts          */
        assert_true(r.max_grains_e0 <= 1.0);            /* no heating              */
        assert_true(r.e_end < 0.3 * r.e0);
        /* near the limit Verlet's energy error is O((w dt)^2): bounded
         * oscillation, not growth */
        assert_true(r.max_step_rise < 0.2);

        energy_run nog = relax(&pk, sc, 2000, 100.0);
        print_message("    guard off, mu %g: dt %.3g fixed, E %.4g -> %.4g, max E/E0 %.3g (%s)\n",
                      sc.mu, nog.dt_first, nog.e0, nog.e_end, nog.max_over_e0,
                      jam_status_name(nog.st));
        assert_true(nog.st == JAM_ERR_NUMERIC || nog.max_over_e0 > 10.0);
    }
    jam_packing_free(&pk);

    /* the protocol at the top of the parser's range converges ... */
    jam_scene sc = hc_scene(0.1, 1e-3);
    sc.dt_fraction = 0.15;
    run_converged(&sc, 72);
    /* ... and the parser refuses anything beyond it */
    assert_int_equal(jam_scene_set(&sc, "dt_fraction", "0.2"), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "out of range"));
}

/* ---- long runs -------------------------------------------------------------------- */

/* A stopping rule that can never hold: the run goes to its cap and says so,
 * with the pressure on target all the same; then the converged packing of a
 * normal run relaxed 1e5 further steps from rest: nothing drifts, nothing
 * heats up, nothing becomes non-finite. */
static void test_long_runs(void **state)
{
    (void)state;
    jam_scene sc = hc_scene(0.3, 1e-4);
    sc.tol_force = 1e-14;
    sc.tol_ke = 1e-20;
    sc.max_steps = 150000;
    run_result r = run_protocol(&sc, 81);
    assert_int_equal(r.st, JAM_OK);
    assert_false(r.converged);
    assert_int_equal(r.steps, sc.max_steps);
    assert_true(fabs(r.p_ratio) < 1e-3);

    sc = hc_scene(0.3, 1e-4);
    jam_sim s;
    assert_ok(jam_sim_init_random(&s, &sc, 82));
    while (!s.converged && s.step < sc.max_steps)
        assert_ok(jam_sim_advance(&s, 5000));
    assert_true(s.converged);
    jam_packing pk;
    assert_ok(jam_sim_packing(&s, &pk));
    jam_sim_free(&s);
    for (int i = 0; i < pk.n; i++)
        pk.vx[i] = pk.vy[i] = pk.omega[i] = 0.0;
    jam_scene rs = relax_scene(0.3, JAM_LAW_HERTZ);
    rs.p_target = 1e-4;
    energy_run er = relax(&pk, rs, 100000, 0);
    print_message("    long relax: E %.4g -> %.4g, max E/E0 %.6f (without F_t^2/2k_t %.6f)\n",
                  er.e0, er.e_end, er.max_over_e0, er.max_grains_e0);
    assert_int_equal(er.st, JAM_OK);
    assert_true(er.max_grains_e0 <= 1.0 + 1e-9);
    jam_packing_free(&pk);
}

/* ---- bad input files ------------------------------------------------------------- */

/* A packing file with a NaN or Inf anywhere is refused by the reader, naming
 * the file, the dataset and the row; nothing is handed on. */
static void test_reader_refuses_non_finite(void **state)
{
    (void)state;
    char path[300];
    snprintf(path, sizeof path, "%s/bad.h5", fx_dir);
    jam_packing pk = fx_packing(3, 10.0);
    for (int i = 0; i < 3; i++)
        fx_put(&pk, i, 2.0 + 3.0 * i, 3.0, 0.5);
    assert_ok(jam_packing_alloc_contacts(&pk, 1));
    pk.ci[0] = 0;
    pk.cj[0] = 1;
    pk.fn[0] = 1e-3;
    pk.overlap[0] = 1e-2;
    struct { double *at; const char *name; } cases[] = {
        {&pk.vx[1], "/particles/grains/velocity"}, {&pk.omega[2], "/particles/grains/omega"},
        {&pk.y[2], "/particles/grains/position"},  {&pk.r[0], "/particles/grains/radius"},
        {&pk.fn[0], "/contacts/normal_force"},     {&pk.ft[0], "/contacts/tangential_force"},
        {&pk.overlap[0], "/contacts/overlap"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        double keep = *cases[k].at;
        *cases[k].at = k % 2 ? INFINITY : NAN;
        assert_ok(jam_packing_write(path, &pk));
        jam_packing in;
        assert_int_equal(jam_packing_read(path, &in), JAM_ERR_INPUT);
        assert_non_null(strstr(jam_last_error(), path));
        assert_non_null(strstr(jam_last_error(), cases[k].name));
        assert_non_null(strstr(jam_last_error(), "non-finite"));
        assert_null(in.x);   /* left empty */
        *cases[k].at = keep;
    }
    assert_ok(jam_packing_write(path, &pk));   /* and the clean one reads */
    jam_packing in;
    assert_ok(jam_packing_read(path, &in));
    assert_int_equal(in.n, 3);
    jam_packing_free(&in);
    jam_packing_free(&pk);
}

/* neighbor.c, jam_neighbor_build: a sparse box (2 grains, L = 1e6) has
 * floor(L / cut) = 869565 cells a side; squared in int that overflowed (UBSan:
 * "signed integer overflow: 869565 * 869565"), and the wrapped product still
 * asked for >= 2.3e8 cells for two grains (peak RSS 0.9-7 GB).  The grid is
 * capped at a few cells per grain (here: all pairs), so the run stays finite
 * and small. */
static void test_sparse_huge_box_grid_capped(void **state)
{
    (void)state;
    jam_scene sc = relax_scene(0.0, JAM_LAW_HERTZ);
    jam_packing pk = fx_packing(2, 1e6);
    fx_put(&pk, 0, 10.0, 10.0, 0.5);
    fx_put(&pk, 1, 10.9, 10.0, 0.5);
    struct rusage ru0, ru1;
    getrusage(RUSAGE_SELF, &ru0);
    jam_sim s;
    assert_ok(jam_sim_init_from(&s, &sc, &pk));
    assert_ok(jam_sim_advance(&s, 100));
    assert_state_finite(&s);
    getrusage(RUSAGE_SELF, &ru1);
    print_message("    peak RSS %ld -> %ld MB\n", ru0.ru_maxrss / 1024, ru1.ru_maxrss / 1024);
    assert_true(ru1.ru_maxrss - ru0.ru_maxrss < 100 * 1024);   /* kB */
    jam_sim_free(&s);
    jam_packing_free(&pk);
}

/* The radius controller at vanishing pressure.  Linearised, it is an
 * oscillator of frequency Omega_c = w0 sqrt(rs dp/drs / p_t), ~ 11/t0 at
 * p_t = 1e-7, while the contact step is ~ 0.3 t0: integrated explicitly at
 * that step rs rang with growing amplitude and was driven through zero
 * ("state became non-finite (p = -0, rs = -0.098)", every seed, also at 1e-8
 * with mu = 1).  The step now also obeys Omega_c dt <= controller_dt: the
 * pressure must be held at its target, the state finite. */
static void test_controller_stiff_low_pressure(void **state)
{
    (void)state;
    const struct { double mu, p; } cases[] = {{0.0, 1e-7}, {0.0, 1e-8}, {1.0, 1e-8}};
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        jam_scene sc = hc_scene(cases[c].mu, cases[c].p);
        sc.max_steps = 300000;
        for (unsigned long seed = 1; seed <= 2; seed++) {
            run_result r = run_protocol(&sc, seed);
            print_message("    mu = %g, p = %g, seed %lu: %s, %ld steps, p/p_t - 1 = %.2g\n",
                          cases[c].mu, cases[c].p, seed, r.converged ? "converged" : "at the cap",
                          r.steps, r.p_ratio);
            assert_int_equal(r.st, JAM_OK);
            assert_true(fabs(r.p_ratio) < 0.01);
        }
    }
}

/* The box must hold twice the interaction range at the largest rs of the
 * run, and rs ends near sqrt(phi / phi_guess): 1.6-1.7 at phi_guess = 0.3
 * (in range).  The check assumed rs <= 1.1, so N = 3 and 4 passed it and grew
 * until grains overlapped through two periodic images at once.  Now such
 * runs are refused up front, or stopped (as bad input) if rs outgrows the
 * bound. */
static void test_box_check_covers_growth(void **state)
{
    (void)state;
    for (int n = 3; n <= 6; n++) {
        jam_scene sc = hc_scene(0.0, 1e-3);
        sc.n = n;
        sc.phi_guess = 0.3;
        sc.phi_init = 0.1;
        sc.max_steps = 100000;
        run_result r = run_protocol(&sc, 1);   /* asserts L > 4 r_max if it runs */
        assert_true(r.st == JAM_ERR_INPUT || r.st == JAM_OK);
    }
}

/* jam_sim_init_from refuses states it cannot simulate, naming the problem:
 * no grains (target_scales read past an empty array), a NaN box (passed
 * `L < 2 cut`), two grains on one centre (normal 0/0: NaN forces that
 * --evaluate returned as OK), NaN velocities. */
static void test_init_from_refuses_unusable(void **state)
{
    (void)state;
    jam_scene sc = relax_scene(0.5, JAM_LAW_HERTZ);
    jam_sim s;
    int bad = 0;
    jam_packing pk = fx_packing(3, 10.0);
    for (int i = 0; i < 3; i++)
        fx_put(&pk, i, 2.0 + 3.0 * i, 3.0, 0.5);
    pk.x[1] = pk.x[0];                          /* coincident centres */
    jam_status st = jam_sim_init_from(&s, &sc, &pk);
    if (!(st == JAM_ERR_INPUT && strstr(jam_last_error(), "same centre"))) {
        print_error("coincident centres: %s, F_x = %g\n", jam_status_name(st), s.fx[0]);
        bad = 1;
    }
    jam_sim_free(&s);
    pk.x[1] = 5.0;
    pk.vx[2] = NAN;                             /* NaN velocity */
    if ((st = jam_sim_init_from(&s, &sc, &pk)) != JAM_ERR_INPUT) {
        print_error("NaN velocity: %s\n", jam_status_name(st));
        bad = 1;
    }
    jam_sim_free(&s);
    pk.vx[2] = 0.0;
    pk.box = NAN;                               /* NaN box */
    if ((st = jam_sim_init_from(&s, &sc, &pk)) != JAM_ERR_INPUT) {
        print_error("NaN box: %s\n", jam_status_name(st));
        bad = 1;
    }
    jam_sim_free(&s);
    jam_packing_free(&pk);
    pk = fx_packing(0, 10.0);                   /* no grains, p_target > 0 (ASan aborts here) */
    sc.p_target = 1e-3;
    if ((st = jam_sim_init_from(&s, &sc, &pk)) != JAM_ERR_INPUT) {
        print_error("no grains: %s\n", jam_status_name(st));
        bad = 1;
    }
    jam_sim_free(&s);
    jam_packing_free(&pk);
    assert_false(bad);
}

/* The adaptive step bounds the frequency of one isolated pair
 * (w^2 = k_max 2/m_min (1 + rotation)), but a grain pressed by z stiff
 * contacts has modes up to ~z/2 times stiffer.  Friction adds the rotational
 * factor 3.5 and hides it; frictionless Hertz from a heavily overlapping
 * start at dt_fraction = 0.2 (then inside the parser's range) gained energy
 * 40-50x in 3000 damped steps for 3 of 5 seeds (0.18: none).  The range now
 * ends at 0.15: at its top no seed may gain energy. */
static void test_dt_fraction_top_of_range(void **state)
{
    (void)state;
    for (unsigned long seed = 1; seed <= 5; seed++) {
        jam_packing pk = overlapped_packing(64, 1.1, 0.2, seed);
        jam_scene sc = relax_scene(0.0, JAM_LAW_HERTZ);
        sc.p_target = 1e-6;
        assert_ok(jam_scene_set(&sc, "dt_fraction", "0.15"));
        energy_run r = relax(&pk, sc, 3000, 0);
        print_message("    seed %lu: max E/E0 %.3g\n", seed, r.max_over_e0);
        assert_true(r.max_over_e0 <= 1.0);
        jam_packing_free(&pk);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_friction_huge),
        cmocka_unit_test(test_friction_tiny),
        cmocka_unit_test(test_pressure_extremes),
        cmocka_unit_test(test_pressure_vanishing_stiffness),
        cmocka_unit_test(test_polydispersity),
        cmocka_unit_test(test_system_size),
        cmocka_unit_test(test_overlapped_start_energy),
        cmocka_unit_test(test_dt_near_limit),
        cmocka_unit_test(test_long_runs),
        cmocka_unit_test_setup_teardown(test_reader_refuses_non_finite, fx_setup_dir,
                                        fx_teardown_dir),
        cmocka_unit_test(test_sparse_huge_box_grid_capped),
        cmocka_unit_test(test_controller_stiff_low_pressure),
        cmocka_unit_test(test_box_check_covers_growth),
        cmocka_unit_test(test_init_from_refuses_unusable),
        cmocka_unit_test(test_dt_fraction_top_of_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
