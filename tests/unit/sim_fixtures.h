/* sim_fixtures.h — helpers shared by the simulator tests: double-precision
 * asserts, hand-built packings, independent (test-side) contact laws, and a
 * scratch directory.  Everything here is computed from docs/MODEL.md ('Contact
 * law', 'Integrator', 'Protocol: the pressure controller'), not from src/, so
 * that the tests check the code against the model. */
#ifndef SIM_FIXTURES_H
#define SIM_FIXTURES_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "packing.h"
#include "packing_content.h"
#include "scene.h"
#include "sim.h"

/* cmocka compares floats only in single precision: a double version with an
 * absolute tolerance that prints both values. */
#define assert_close(a, b, tol) fx_assert_close_at((a), (b), (tol), #a, __FILE__, __LINE__)
static inline void fx_assert_close_at(double a, double b, double tol, const char *what,
                                      const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s = %.17g, expected %.17g (|diff| %.3g, tolerance %g)\n", what, a, b,
                    fabs(a - b), tol);
        _fail(file, line);
    }
}
/* Relative version: |a - b| <= rtol * |b|. */
#define assert_rel(a, b, rtol) fx_assert_close_at((a), (b), (rtol) * fabs(b), #a, __FILE__, __LINE__)

#define assert_ok(expr) do { jam_status st_ = (expr); \
        if (st_ != JAM_OK) { print_error("%s -> %s: %s\n", #expr, jam_status_name(st_), \
                                         jam_last_error()); fail(); } } while (0)

/* Sphere mass and inertia of docs/MODEL.md, 'Units and system' (rho = 1). */
static inline double fx_mass(double R) { return 4.0 / 3.0 * M_PI * R * R * R; }
static inline double fx_inertia(double R) { return 0.4 * fx_mass(R) * R * R; }

/* Hertz at E = 1, nu = 0 (E* = 1/2): F = (2/3) sqrt(R*) delta^1.5. */
static inline double fx_hertz_force(double Ri, double Rj, double delta)
{
    double Rs = Ri * Rj / (Ri + Rj);
    return 2.0 / 3.0 * sqrt(Rs) * pow(delta, 1.5);
}
/* Its integral over delta: (4/15) sqrt(R*) delta^2.5. */
static inline double fx_hertz_energy(double Ri, double Rj, double delta)
{
    double Rs = Ri * Rj / (Ri + Rj);
    return 4.0 / 15.0 * sqrt(Rs) * pow(delta, 2.5);
}
/* dF/d delta = sqrt(R* delta) = a (and k_t = k_n at nu = 0). */
static inline double fx_hertz_stiffness(double Ri, double Rj, double delta)
{
    return sqrt(Ri * Rj / (Ri + Rj) * delta);
}

static inline double fx_wrap(double d, double L) { return d - L * nearbyint(d / L); }

/* A small protocol run (N = 64, the tiny scene's stopping rule: seconds):
 * the default protocol at (mu, p). */
static inline jam_scene fx_small_protocol_scene(double mu, double p)
{
    jam_scene sc;
    jam_scene_defaults(&sc);
    sc.n = 64;
    sc.hold_steps = 500;
    sc.tol_force = 1e-4;
    sc.max_steps = 2000000;
    sc.mu = mu;
    sc.p_target = p;
    return sc;
}

/* The seed of a scene's first realization at its own (mu, p_target). */
static inline unsigned long fx_seed_of(const jam_scene *sc)
{
    return jam_scene_point_seed(sc, sc->mu, sc->p_target, 1);
}

/* Run to the stopping rule (which must hold before max_steps) and return
 * the packing's content text (packing_content.h; the caller frees it). */
static inline char *fx_content_of(jam_sim *s)
{
    while (!s->converged && s->step < s->sc.max_steps)
        assert_ok(jam_sim_advance(s, 10000));
    assert_true(s->converged);
    jam_packing pk;
    assert_ok(jam_sim_packing(s, &pk));
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    assert_ok(jam_packing_content_write(f, &pk));
    fclose(f);
    jam_packing_free(&pk);
    return text;
}

/* Scene defaults with the damping the spec tests want: none, unless the
 * test sets it.  p_target = 0: init_from uses t_c = 1 and dt_cap = 0.1. */
static inline jam_scene fx_scene(double mu)
{
    jam_scene sc;
    jam_scene_defaults(&sc);
    sc.mu = mu;
    sc.p_target = 0.0;
    sc.damp_initial = 0.0;
    sc.damp_final = 0.0;
    sc.damp_contact = 0.0;
    return sc;
}

/* A packing of n grains in an L x L box; everything else zero. */
static inline jam_packing fx_packing(int n, double L)
{
    jam_packing pk;
    assert_int_equal(jam_packing_alloc(&pk, n, 0), JAM_OK);
    pk.box = L;
    return pk;
}

static inline void fx_put(jam_packing *pk, int i, double x, double y, double r)
{
    pk->x[i] = x;
    pk->y[i] = y;
    pk->r[i] = r;
}

/* Scratch directory under $TMPDIR (unset: /tmp), removed (flat) afterwards. */
/* Two runs are in the same state, bit for bit (grains, rs, clock, stage). */
static inline int fx_same_state(const jam_sim *a, const jam_sim *b)
{
    size_t sz = sizeof(double) * (size_t)a->n;
    return a->n == b->n && a->step == b->step &&
           !memcmp(a->x, b->x, sz) && !memcmp(a->y, b->y, sz) &&
           !memcmp(a->vx, b->vx, sz) && !memcmp(a->vy, b->vy, sz) &&
           !memcmp(a->w, b->w, sz) && !memcmp(a->fx, b->fx, sz) &&
           !memcmp(a->fy, b->fy, sz) && !memcmp(a->r0, b->r0, sz) &&
           !memcmp(&a->rs, &b->rs, sizeof a->rs) && !memcmp(&a->rs_dot, &b->rs_dot, sizeof a->rs) &&
           !memcmp(&a->time, &b->time, sizeof a->time) &&
           !memcmp(&a->p_hat, &b->p_hat, sizeof a->p_hat) && a->stage == b->stage &&
           a->hold == b->hold;
}

static char fx_dir[256];

static inline int fx_setup_dir(void **state)
{
    (void)state;
    const char *tmp = getenv("TMPDIR");
    int len = snprintf(fx_dir, sizeof fx_dir, "%s/jam_test.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    return len < (int)sizeof fx_dir && mkdtemp(fx_dir) ? 0 : -1;
}

static inline int fx_count_entries(void)
{
    DIR *d = opendir(fx_dir);
    int n = 0;
    struct dirent *e;
    if (!d)
        return -1;
    while ((e = readdir(d)))
        if (e->d_name[0] != '.')
            n++;
    closedir(d);
    return n;
}

static inline int fx_teardown_dir(void **state)
{
    (void)state;
    DIR *d = opendir(fx_dir);
    if (d) {
        struct dirent *e;
        char p[600];
        while ((e = readdir(d)))
            if (e->d_name[0] != '.') {
                snprintf(p, sizeof p, "%s/%s", fx_dir, e->d_name);
                unlink(p);
            }
        closedir(d);
    }
    rmdir(fx_dir);
    return 0;
}

static inline void fx_write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

#endif
