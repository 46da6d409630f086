/* sim.c — initial states, the specialised force loops, velocity Verlet with
 * drag and the radius controller, and the stopping rule. */
#include "sim.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define CHECK_EVERY 10          /* steps between stopping-rule checks        */
#define Z_GUESS 4.0             /* contact number used only for estimates    */
#define PHI_EST 0.84

/* ---- contact laws ------------------------------------------------------ */

/* Minimum image of a coordinate difference of two wrapped positions
 * (both in [0, L), so d is in (-L, L)).  Exact, and equal to
 * d - L nearbyint(d / L) whenever |d| is not within rounding of L/2 — in
 * particular for every pair in interaction range, since L > 2 x range. */
static inline double wrap_diff(double d, double L, double hL)
{
    return d > hL ? d - L : (d < -hL ? d + L : d);
}

/* The force loop, for one combination of effects.  The flags are
 * compile-time constants in each instantiation below, so an effect that is
 * off costs nothing: with FRIC = 0 no tangential history, torque or spin is
 * touched.
 *
 * Pass 1 runs over every listed pair, W pairs at a time (SSE2/AVX2/AVX-512
 * lanes, or W = 1), without compaction: it gathers both grains' state,
 * evaluates the contact law, updates the in-contact flags, the history and
 * the change count, and writes the pair's action on each grain into its two
 * force slots — exact zeros (a select, not a product) where the pair does
 * not touch.  Pass 2 adds up each grain's slots in pair order.  Every lane
 * does exactly the scalar operations (IEEE add, multiply, divide, sqrt, and
 * min/max with the semantics of the scalar a < b ? a : b; no FMA), and every
 * sum runs in pair order (the virial lane by lane), so the results are the
 * same to the last bit for every vector width.  Adding an exact zero leaves
 * a sum unchanged (sums start at +0 and never become -0), so pairs beyond
 * contact — which pairs are listed, i.e. when the list was rebuilt — change
 * nothing. */

#define BLK 64                  /* pairs per block of the force loop */

#define VLOAD(V, p) __extension__({ V v_; memcpy(&v_, (p), sizeof v_); v_; })
#define VSTORE(p, v) __extension__({ __typeof__(v) s_ = (v); memcpy((p), &s_, sizeof s_); })

/* Pass 1 for vector type V of W lanes with index vector VI; VSQRT,
 * VMIN(a, b) = a < b ? a : b and VMAX(a, b) = a > b ? a : b lane by lane,
 * VGATHER(base, ip) = base[ip[l]] lane by lane (ip: W indices in memory,
 * read as scalars), VNEAR(base, off) = base[off] for an index vector 0 <= off < W
 * (base[0 .. W) readable: the grain arrays are padded); VFLAGS(mask) = the
 * lanes as bytes 0/1 of a little-endian word (lane l in byte l). */
#define DEFINE_PAIRS(SUF, ATTR, V, VI, W, VSQRT, VMIN, VMAX, VGATHER, VNEAR, VFLAGS)  \
static inline __attribute__((always_inline)) ATTR void                                 \
pairs_##SUF(jam_sim *s, const int HERTZ, const int FRIC, const int DASH)               \
{                                                                                      \
    typedef __typeof__((V){0} < (V){0}) VM;   /* lane mask: all ones or zero */       \
    jam_neighbor_list *nl = &s->nl;                                                            \
    const int np = nl->npairs, jslot = nl->jslot;                                      \
    const double L = s->L, hL = 0.5 * L, rs = s->rs;                                   \
    const double kn_lin = s->sc.k_n, kt_ratio = s->sc.kt_ratio, mu = s->sc.mu;        \
    const double dt = s->dt, zeta2 = 2.0 * s->sc.damp_contact, inv_mscale = 1.0 / s->m_scale; \
    const double *restrict x = s->x, *restrict y = s->y;                             \
    const double *restrict vx = s->vx, *restrict vy = s->vy, *restrict w = s->w;      \
    const double *restrict pr0i = s->pair_r0i, *restrict pr0j = s->pair_r0j;          \
    const double *restrict prs = s->pair_rstar0, *restrict pms = s->pair_mstar0;     \
    const int *restrict pi = nl->pi, *restrict pj = nl->pj;                           \
    double *restrict hist = nl->ft, *restrict aprev = nl->ap;                          \
    unsigned char *restrict touch = nl->touch;                                         \
    double *restrict sfx = nl->slot_fx, *restrict sfy = nl->slot_fy;                  \
    double *restrict stq = nl->slot_tq;                                                \
    const int rescale = HERTZ && FRIC && s->sc.mindlin_rescale;                        \
    const int sums = s->sums_due;                                                      \
    const V zero = (V){0};                                                             \
    VM lane;                                                                           \
    for (int l = 0; l < W; l++)                                                        \
        lane[l] = l;                                                                   \
    const int ctrl = s->controller;                                                    \
    double virial = 0, dvirial = 0, fn_sum = 0, delta_sum = 0;                         \
    V kmax = zero;                                                                     \
    long changes = 0;                                                                  \
    int ncon = 0;                                                                      \
    /* Two stages per block of BLK pairs: geometry and the normal law, then    \
     * (with friction or dashpots) the velocity-dependent part from a small    \
     * buffer; the frictionless kernels stop after the first.  (On Zen 4 the   \
     * split costs nothing measurable either way for the full kernel.) */      \
    long tb[BLK];                                                                      \
    double nxb[BLK], nyb[BLK], fnb[BLK], kb[BLK], rib[BLK], rjb[BLK];                  \
    for (int p0 = 0; p0 < np; p0 += BLK) {                                             \
        const int nb = np - p0 < BLK ? np - p0 : BLK;                                  \
        for (int b = 0; b < nb; b += W) {                                              \
            const int p = p0 + b;                                                      \
            /* The list is sorted by i and rows are short, so the i side is nearly  \
             * always a window of W grains: one load and a lane permutation. */       \
            const int i0 = pi[p], near = pi[p + W - 1] - i0 < W;                       \
            const VI o = VLOAD(VI, pi + p) - i0;                                       \
            const V xi = near ? VNEAR(x + i0, o) : VGATHER(x, pi + p);                 \
            const V yi = near ? VNEAR(y + i0, o) : VGATHER(y, pi + p);                 \
            V dx = VGATHER(x, pj + p) - xi, dy = VGATHER(y, pj + p) - yi; \
            dx = VSEL(dx > hL, dx - L, VSEL(dx < -hL, dx + L, dx));   /* wrap_diff */  \
            dy = VSEL(dy > hL, dy - L, VSEL(dy < -hL, dy + L, dy));                    \
            const V Ri = rs * VLOAD(V, pr0i + p), Rj = rs * VLOAD(V, pr0j + p);        \
            const V sum = Ri + Rj;                                                     \
            const V d2 = dx * dx + dy * dy;                                            \
            const VM t = ~(d2 >= sum * sum) & (lane < (long)(np - p));                 \
            {   /* flags as W bytes of 0/1 (padding: 0, 0) */                          \
                uint64_t was = 0, now = VFLAGS(t);                                     \
                memcpy(&was, touch + p, W);                                            \
                memcpy(touch + p, &now, W);                                            \
                changes += __builtin_popcountll(was ^ now);                            \
                ncon += __builtin_popcountll(now);                                     \
            }                                                                          \
            const V d = VSQRT(d2), delta = sum - d, invd = 1.0 / d;                    \
            const V nx = dx * invd, ny = dy * invd;                                    \
            V fn, k;                                                                   \
            if (HERTZ) {                                                               \
                const V a = VSQRT(rs * VLOAD(V, prs + p) * delta);   /* contact radius */ \
                fn = (2.0 / 3.0) * a * delta;   /* (4/3)E* sqrt(R*) d^1.5, E* = 1/2 */ \
                k = a;                          /* dF/d delta = 2 E* a */              \
            } else {                                                                   \
                fn = kn_lin * delta;                                                   \
                k = zero + kn_lin;                                                     \
            }                                                                          \
            /* the stiffest spring: k, or k_t = kt_ratio k with friction */           \
            V kf = k;                                                                  \
            if (FRIC)                                                                  \
                kf = VMAX(kt_ratio * k, k);                                            \
            kmax = VMAX(VSEL(t, kf, zero), kmax);                                      \
            const V vir = VSEL(t, d * fn, zero);                                       \
            for (int l = 0; l < W; l++)     /* in pair order */                        \
                virial += vir[l];                                                      \
            if (ctrl) {                     /* d(virial)/d rs, times rs */             \
                const V dvir = VSEL(t, d * k * sum, zero);                             \
                for (int l = 0; l < W; l++)                                            \
                    dvirial += dvir[l];                                                \
            }                                                                          \
            if (sums) {                     /* for the stopping rule only */           \
                const V fnm = VSEL(t, fn, zero), dlm = VSEL(t, delta, zero);           \
                for (int l = 0; l < W; l++) {                                          \
                    fn_sum += fnm[l];                                                  \
                    delta_sum += dlm[l];                                               \
                }                                                                      \
            }                                                                          \
            if (FRIC || DASH) {                                                        \
                VSTORE(tb + b, t);                                                     \
                VSTORE(nxb + b, nx); VSTORE(nyb + b, ny);                              \
                VSTORE(fnb + b, fn); VSTORE(kb + b, k);                                \
                VSTORE(rib + b, Ri - 0.5 * delta);   /* lever arms */                  \
                VSTORE(rjb + b, Rj - 0.5 * delta);                                     \
            } else {                                                                   \
                /* on i: -F_n n; on j the opposite */                                  \
                const V gx = VSEL(t, -fn * nx, zero), gy = VSEL(t, -fn * ny, zero);    \
                VSTORE(sfx + p, gx); VSTORE(sfy + p, gy);                              \
                VSTORE(sfx + jslot + p, -gx); VSTORE(sfy + jslot + p, -gy);            \
            }                                                                          \
        }                                                                              \
        for (int b = 0; (FRIC || DASH) && b < nb; b += W) {                            \
            const int p = p0 + b;                                                      \
            const int i0 = pi[p], near = pi[p + W - 1] - i0 < W;   /* as above */      \
            const VI o = VLOAD(VI, pi + p) - i0;                                       \
            const V vxi = near ? VNEAR(vx + i0, o) : VGATHER(vx, pi + p);              \
            const V vyi = near ? VNEAR(vy + i0, o) : VGATHER(vy, pi + p);              \
            const V wi = !FRIC ? zero : near ? VNEAR(w + i0, o) : VGATHER(w, pi + p);  \
            const V vxj = VGATHER(vx, pj + p), vyj = VGATHER(vy, pj + p);  \
            const VM t = VLOAD(VM, tb + b);                                            \
            const V nx = VLOAD(V, nxb + b), ny = VLOAD(V, nyb + b);                    \
            const V fn = VLOAD(V, fnb + b), k = VLOAD(V, kb + b);                      \
            V fnt = fn, ftt = zero, eta = zero;                                        \
            if (DASH) {                                                                \
                const V mstar = VLOAD(V, pms + p) * inv_mscale;                        \
                eta = zeta2 * VSQRT(mstar * k);                                        \
                const V vn = (vxj - vxi) * nx + (vyj - vyi) * ny;                      \
                fnt -= eta * vn;                /* opposes approach/separation */      \
            }                                                                          \
            if (FRIC) {                                                                \
                const V kt = kt_ratio * k;                                             \
                const V ri = VLOAD(V, rib + b), rj = VLOAD(V, rjb + b);                \
                const V vt = -(vxi - vxj) * ny + (vyi - vyj) * nx +                    \
                             wi * ri + VGATHER(w, pj + p) * rj;                 \
                /* Incremental Mindlin: dF_t = -k_t(a) v_t dt, with the unloading     \
                 * rescale below; the Coulomb cut uses the elastic F_n. */             \
                const V cap = mu * fn;                                                 \
                V f = VLOAD(V, hist + p);                                              \
                if (rescale) {                                                         \
                    /* Unloading (a < a_prev) scales F_t by a/a_prev, so that the      \
                     * spring energy F_t^2/(2 k_t(a)) cannot grow as k_t falls         \
                     * (LAMMPS mindlin_rescale/force).  a_prev = 0: new contact. */    \
                    const V ratio = k / VLOAD(V, aprev + p);                           \
                    f = f * VMIN(ratio, zero + 1.0);                                   \
                    VSTORE(aprev + p, VSEL(t, k, zero));                               \
                }                                                                      \
                f = f - kt * vt * dt;                                                  \
                f = VMIN(cap, f);               /* f > cap ? cap : f */                \
                f = VMAX(-cap, f);              /* f < -cap ? -cap : f */              \
                VSTORE(hist + p, VSEL(t, f, zero));   /* a lost contact forgets it */  \
                ftt = f;                                                               \
                if (DASH) {                                                            \
                    ftt -= eta * vt;                                                   \
                    ftt = VMIN(cap, ftt);                                              \
                    ftt = VMAX(-cap, ftt);                                             \
                }                                                                      \
                VSTORE(stq + p, VSEL(t, ri * ftt, zero));                              \
                VSTORE(stq + jslot + p, VSEL(t, rj * ftt, zero));                      \
            }                                                                          \
            /* on i: -F_n n + F_t t, t = (-n_y, n_x); on j the opposite */             \
            const V gx = VSEL(t, -fnt * nx - ftt * ny, zero);                          \
            const V gy = VSEL(t, -fnt * ny + ftt * nx, zero);                          \
            VSTORE(sfx + p, gx); VSTORE(sfy + p, gy);                                  \
            VSTORE(sfx + jslot + p, -gx); VSTORE(sfy + jslot + p, -gy);                \
        }                                                                              \
    }                                                                                  \
    double km = 0;                                                                     \
    for (int l = 0; l < W; l++)                                                        \
        km = kmax[l] > km ? kmax[l] : km;                                              \
    const double p_virial = virial / (2.0 * L * L);                                    \
    s->p_hat = HERTZ ? p_virial / rs : p_virial / kn_lin;                              \
    if (ctrl) {   /* rs d(p_hat)/d rs at fixed centres: the controller's stiffness */  \
        const double dp = dvirial / (2.0 * L * L);                                     \
        s->p_slope = HERTZ ? dp / rs - s->p_hat : dp / kn_lin;                         \
    }                                                                                  \
    s->kmax = km;                                                                      \
    s->ncontacts = ncon;                                                               \
    if (sums) {                                                                        \
        s->fn_sum = fn_sum;                                                            \
        s->delta_sum = delta_sum;                                                      \
    }                                                                                  \
    s->changes += changes;                                                             \
}

/* a where the mask m is set, else b (bit select: exact, NaN-safe) */
#define VSEL(m, a, b)                                                                  \
    ((__typeof__(a))(((__typeof__(m))(a) & (m)) | ((__typeof__(m))(b) & ~(m))))

/* W = 1: one-lane vectors, scalar instructions. */
typedef double jam_v1d __attribute__((vector_size(8)));
typedef int jam_v1i __attribute__((vector_size(4)));
#define V1_SQRT(a) ((jam_v1d){sqrt((a)[0])})
#define V1_MIN(a, b) ((jam_v1d){(a)[0] < (b)[0] ? (a)[0] : (b)[0]})
#define V1_MAX(a, b) ((jam_v1d){(a)[0] > (b)[0] ? (a)[0] : (b)[0]})
#define V1_GATHER(base, idx) ((jam_v1d){(base)[(idx)[0]]})
/* lanes of a mask as bytes 0/1 of a little-endian word, for W <= 4 */
#define LANE_FLAGS(m) __extension__({                                                 \
    uint64_t f_ = 0;                                                                   \
    for (int l_ = 0; l_ < (int)(sizeof(m) / 8); l_++)                                  \
        f_ |= (uint64_t)((m)[l_] & 1) << (8 * l_);                                     \
    f_; })
DEFINE_PAIRS(w1, , jam_v1d, jam_v1i, 1, V1_SQRT, V1_MIN, V1_MAX, V1_GATHER, V1_GATHER,
             LANE_FLAGS)

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define JAM_X86_SIMD 1
typedef double jam_v2d __attribute__((vector_size(16)));
typedef double jam_v4d __attribute__((vector_size(32)));
typedef double jam_v8d __attribute__((vector_size(64)));
typedef int jam_v2i __attribute__((vector_size(8)));
typedef int jam_v4i __attribute__((vector_size(16)));
typedef int jam_v8i __attribute__((vector_size(32)));
/* Element loads beat the hardware gathers here (AMD Zen 4: about 4 ns per
 * 8-lane vgatherdpd, 0.3 ns per element load). */
#define V2_GATHER(base, idx) ((jam_v2d){(base)[(idx)[0]], (base)[(idx)[1]]})
#define V4_GATHER(base, idx)                                                           \
    ((jam_v4d){(base)[(idx)[0]], (base)[(idx)[1]], (base)[(idx)[2]], (base)[(idx)[3]]})
#define V8_GATHER(base, idx)                                                           \
    ((jam_v8d){(base)[(idx)[0]], (base)[(idx)[1]], (base)[(idx)[2]], (base)[(idx)[3]], \
               (base)[(idx)[4]], (base)[(idx)[5]], (base)[(idx)[6]], (base)[(idx)[7]]})
/* a window of W doubles, permuted: AVX2 moves 32-bit halves, AVX-512 lanes */
#define V4_NEAR(base, off) __extension__({                                             \
    __m256i q_ = _mm256_slli_epi64(_mm256_cvtepu32_epi64((__m128i)(off)), 1);          \
    q_ = _mm256_or_si256(q_, _mm256_slli_epi64(_mm256_add_epi64(q_, _mm256_set1_epi64x(1)), 32)); \
    (jam_v4d)_mm256_permutevar8x32_ps(_mm256_loadu_ps((const float *)(base)), q_); })
#define V8_NEAR(base, off)                                                             \
    ((jam_v8d)_mm512_permutexvar_pd(_mm512_cvtepi32_epi64((__m256i)(off)), _mm512_loadu_pd(base)))
/* AVX-512: one byte per 64-bit lane (vpmovqb) */
#define V8_FLAGS(m) __extension__({                                                    \
    uint64_t f_;                                                                       \
    __m128i b_ = _mm512_cvtepi64_epi8((__m512i)(m) & _mm512_set1_epi64(1));            \
    memcpy(&f_, &b_, 8);                                                               \
    f_; })

DEFINE_PAIRS(w2, , jam_v2d, jam_v2i, 2, _mm_sqrt_pd, _mm_min_pd, _mm_max_pd, V2_GATHER,
             V2_GATHER, LANE_FLAGS)
DEFINE_PAIRS(w4, __attribute__((target("avx2"))), jam_v4d, jam_v4i, 4, _mm256_sqrt_pd,
             _mm256_min_pd, _mm256_max_pd, V4_GATHER, V4_NEAR, LANE_FLAGS)
DEFINE_PAIRS(w8, __attribute__((target("avx512f"))), jam_v8d, jam_v8i, 8, _mm512_sqrt_pd,
             _mm512_min_pd, _mm512_max_pd, V8_GATHER, V8_NEAR, V8_FLAGS)
#endif

/* Pass 2: each grain's force (and torque) is the sum of its slots in pair
 * order, starting from +0. */
static inline __attribute__((always_inline)) void
sum_slots(jam_sim *s, const int FRIC)
{
    const jam_neighbor_list *nl = &s->nl;
    const int *restrict start = nl->adj_start, *restrict adj = nl->adj;
    const double *restrict sfx = nl->slot_fx, *restrict sfy = nl->slot_fy;
    const double *restrict stq = nl->slot_tq;
    double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;
    for (int m = 0; m < s->n; m++) {
        double ax = 0.0, ay = 0.0, at = 0.0;
        for (int e = start[m]; e < start[m + 1]; e++) {
            const int q = adj[e];
            ax += sfx[q];
            ay += sfy[q];
            if (FRIC)
                at += stq[q];
        }
        fx[m] = ax;
        fy[m] = ay;
        if (FRIC)
            tq[m] = at;
    }
}

#define KERNEL_W(name, SUF, ATTR, H, F, D)                                             \
    static ATTR void name##_##SUF(jam_sim *s)                                          \
    {                                                                                  \
        pairs_##SUF(s, H, F, D);                                                       \
        sum_slots(s, F);                                                               \
    }
#ifdef JAM_X86_SIMD
#define KERNEL(name, H, F, D)                                                          \
    KERNEL_W(name, w1, , H, F, D)                                                      \
    KERNEL_W(name, w2, , H, F, D)                                                      \
    KERNEL_W(name, w4, __attribute__((target("avx2"))), H, F, D)                       \
    KERNEL_W(name, w8, __attribute__((target("avx512f"))), H, F, D)                    \
    static const jam_force_fn name[4] = {name##_w1, name##_w2, name##_w4, name##_w8};
#else
#define KERNEL(name, H, F, D)                                                          \
    KERNEL_W(name, w1, , H, F, D)                                                      \
    static const jam_force_fn name[4] = {name##_w1, name##_w1, name##_w1, name##_w1};
#endif
KERNEL(forces_hertz, 1, 0, 0)
KERNEL(forces_hertz_fric, 1, 1, 0)
KERNEL(forces_hertz_dash, 1, 0, 1)
KERNEL(forces_hertz_fric_dash, 1, 1, 1)
KERNEL(forces_linear, 0, 0, 0)
KERNEL(forces_linear_fric, 0, 1, 0)
KERNEL(forces_linear_dash, 0, 0, 1)
KERNEL(forces_linear_fric_dash, 0, 1, 1)

/* Grain i moved by more than a box length in one step: finish wrapping it
 * (rare: only a blown-up run does, and the checks stop it). */
static void wrap_far(jam_sim *s, int i)
{
    const double L = s->L;
    double *c[2] = {&s->x[i], &s->y[i]};
    for (int k = 0; k < 2; k++) {
        double v = *c[k];
        if (!isfinite(v))
            continue;   /* left non-finite: the integrator reports it */
        v -= L * floor(v / L);
        *c[k] = v >= L || v < 0.0 ? 0.0 : v;
    }
}

/* The two passes over the grains of a step, W grains at a time (the grain
 * arrays are padded to whole vectors with zeros, which stay zero).  Each
 * lane does exactly the scalar operations, so every width gives the same
 * bits.
 *
 * First half: drag over h, half kick, drift over dt with wrapping into
 * [0, L); returns the largest speed, which bounds the move of every grain.
 * Second half: half kick, then drag over h.  Global drag over h is applied
 * exactly, v *= f = exp(-gamma h) (stable for any h). */
#define DEFINE_MOTION(SUF, ATTR, V, W)                                                 \
static ATTR double drag_kick_drift_##SUF(jam_sim *s, double f, double h, int use_drag) \
{                                                                                      \
    typedef __typeof__((V){0} < (V){0}) VM;                                            \
    const int n = s->n;                                                                \
    const double L = s->L, dt = s->dt;                                                 \
    const double ms = s->m_scale * h, Is = s->I_scale * h;                             \
    double *restrict x = s->x, *restrict y = s->y;                                     \
    double *restrict vx = s->vx, *restrict vy = s->vy, *restrict w = s->w;            \
    const double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;    \
    const double *restrict invm0 = s->invm0, *restrict invI0 = s->invI0;              \
    const V zero = (V){0};                                                             \
    V v2max = zero;                                                                    \
    for (int i = 0; i < n; i += W) {                                                   \
        V ux = VLOAD(V, vx + i), uy = VLOAD(V, vy + i);                                \
        if (use_drag) {                                                                \
            ux *= f;                                                                   \
            uy *= f;                                                                   \
        }                                                                              \
        const V im = ms * VLOAD(V, invm0 + i);                                         \
        ux += im * VLOAD(V, fx + i);                                                   \
        uy += im * VLOAD(V, fy + i);                                                   \
        VSTORE(vx + i, ux);                                                            \
        VSTORE(vy + i, uy);                                                            \
        const V v2 = ux * ux + uy * uy;                                                \
        v2max = VSEL(v2 > v2max, v2, v2max);                                           \
        V xi = VLOAD(V, x + i) + dt * ux, yi = VLOAD(V, y + i) + dt * uy;             \
        /* one box length back (a move is far below L), then rounding at the edge */ \
        xi = VSEL(xi < 0.0, xi + L, VSEL(xi >= L, xi - L, xi));                        \
        yi = VSEL(yi < 0.0, yi + L, VSEL(yi >= L, yi - L, yi));                        \
        xi = VSEL(xi >= L, zero, xi);                                                  \
        yi = VSEL(yi >= L, zero, yi);                                                  \
        const VM bad = (xi < 0.0) | (yi < 0.0) | (xi >= L) | (yi >= L);                \
        VSTORE(x + i, xi);                                                             \
        VSTORE(y + i, yi);                                                             \
        for (int l = 0; l < W; l++)                                                    \
            if (bad[l])   /* a move of more than L: only a blown-up state */           \
                wrap_far(s, i + l);                                                    \
    }                                                                                  \
    if (s->friction)                                                                   \
        for (int i = 0; i < n; i += W) {                                               \
            V u = VLOAD(V, w + i);                                                     \
            if (use_drag)                                                              \
                u *= f;                                                                \
            VSTORE(w + i, u + Is * VLOAD(V, invI0 + i) * VLOAD(V, tq + i));            \
        }                                                                              \
    double m = 0.0;                                                                    \
    for (int l = 0; l < W; l++)                                                        \
        m = v2max[l] > m ? v2max[l] : m;                                               \
    return sqrt(m);                                                                    \
}                                                                                      \
                                                                                       \
static ATTR void kick_drag_##SUF(jam_sim *s, double f, double h, int use_drag)         \
{                                                                                      \
    const int n = s->n;                                                                \
    const double ms = s->m_scale * h, Is = s->I_scale * h;                             \
    double *restrict vx = s->vx, *restrict vy = s->vy, *restrict w = s->w;            \
    const double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;    \
    const double *restrict invm0 = s->invm0, *restrict invI0 = s->invI0;              \
    for (int i = 0; i < n; i += W) {                                                   \
        const V im = ms * VLOAD(V, invm0 + i);                                         \
        V ux = VLOAD(V, vx + i) + im * VLOAD(V, fx + i);                               \
        V uy = VLOAD(V, vy + i) + im * VLOAD(V, fy + i);                               \
        if (use_drag) {                                                                \
            ux *= f;                                                                   \
            uy *= f;                                                                   \
        }                                                                              \
        VSTORE(vx + i, ux);                                                            \
        VSTORE(vy + i, uy);                                                            \
    }                                                                                  \
    if (s->friction)                                                                   \
        for (int i = 0; i < n; i += W) {                                               \
            V u = VLOAD(V, w + i) + Is * VLOAD(V, invI0 + i) * VLOAD(V, tq + i);       \
            if (use_drag)                                                              \
                u *= f;                                                                \
            VSTORE(w + i, u);                                                          \
        }                                                                              \
}

DEFINE_MOTION(w1, , jam_v1d, 1)
#ifdef JAM_X86_SIMD
DEFINE_MOTION(w2, , jam_v2d, 2)
DEFINE_MOTION(w4, __attribute__((target("avx2"))), jam_v4d, 4)
DEFINE_MOTION(w8, __attribute__((target("avx512f"))), jam_v8d, 8)
#endif

/* Widest kernel here: 0..3 for W = 1, 2 (SSE2), 4 (AVX2), 8 (AVX-512).
 * JAM_SIMD=1|2|4|8 in the environment caps it (for tests: every width gives
 * the same bits). */
static int simd_level(void)
{
    int level = 0;
#ifdef JAM_X86_SIMD
    level = 1;
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2"))
        level = 2;
    if (__builtin_cpu_supports("avx512f"))
        level = 3;
#endif
    const char *e = getenv("JAM_SIMD");
    if (e && *e) {
        int cap = atoi(e), lv = cap >= 8 ? 3 : cap >= 4 ? 2 : cap >= 2 ? 1 : 0;
        if (lv < level)
            level = lv;
    }
    return level;
}

static void choose_kernel(jam_sim *s)
{
#ifdef JAM_X86_SIMD
    static const jam_drift_fn drift_fns[4] = {drag_kick_drift_w1, drag_kick_drift_w2,
                                              drag_kick_drift_w4, drag_kick_drift_w8};
    static const jam_kick_fn kick_fns[4] = {kick_drag_w1, kick_drag_w2, kick_drag_w4,
                                            kick_drag_w8};
#else
    static const jam_drift_fn drift_fns[4] = {drag_kick_drift_w1, drag_kick_drift_w1,
                                              drag_kick_drift_w1, drag_kick_drift_w1};
    static const jam_kick_fn kick_fns[4] = {kick_drag_w1, kick_drag_w1, kick_drag_w1,
                                            kick_drag_w1};
#endif
    static const struct { const jam_force_fn *fn; const char *name; } K[2][2][2] = {
        {{{forces_linear, "linear"}, {forces_linear_dash, "linear+dashpot"}},
         {{forces_linear_fric, "linear+coulomb"}, {forces_linear_fric_dash, "linear+coulomb+dashpot"}}},
        {{{forces_hertz, "hertz"}, {forces_hertz_dash, "hertz+dashpot"}},
         {{forces_hertz_fric, "hertz+mindlin-coulomb"}, {forces_hertz_fric_dash, "hertz+mindlin-coulomb+dashpot"}}},
    };
    int h = s->sc.normal_law == JAM_LAW_HERTZ, f = s->friction, d = s->sc.damp_contact > 0;
    int level = simd_level();
    s->forces = K[h][f][d].fn[level];
    s->drift = drift_fns[level];
    s->kick = kick_fns[level];
    s->force_kernel = K[h][f][d].name;   /* the same for every vector width */
    s->simd = 1 << level;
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
    choose_kernel(s);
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
    jam_status st = jam_neighbor_init(&s->nl, s->n, s->friction);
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

/* Global drag over a half step h is applied exactly, v *= exp(-gamma h)
 * (stable for any h); returns 1 (no drag) when it is off. */
static double drag_factor(const jam_sim *s, double h)
{
    double damp = s->stage ? s->sc.damp_final : s->sc.damp_initial;
    return damp > 0 ? exp(-damp / s->t_c * h) : 1.0;
}


/* The paper's controller: rs'' = -4 w0 rs' - w0^2 (p/p_t - 1) rs. */
static double controller_accel(const jam_sim *s)
{
    double w0 = s->sc.omega0;
    return -4.0 * w0 * s->rs_dot - w0 * w0 * (s->p_hat / s->sc.p_target - 1.0) * s->rs;
}

static void check_stop(jam_sim *s)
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
    int ok = s->ncontacts > 0 && s->changes == 0 &&
             s->last_fres < s->sc.tol_force && s->last_tres < s->sc.tol_force &&
             ke_per < s->sc.tol_ke * fmean * dmean &&
             (s->stage || s->sc.damp_final <= 0);
    if (s->controller)
        ok = ok && fabs(s->p_hat / s->sc.p_target - 1.0) < s->sc.tol_pressure &&
             fabs(s->rs_dot) / s->rs < s->sc.tol_rs;
    s->hold = ok ? s->hold + CHECK_EVERY : 0;
    s->changes = 0;
    if (s->hold >= s->sc.hold_steps)
        s->converged = 1;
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
        const double damp = s->stage ? s->sc.damp_final : s->sc.damp_initial;
        const int use_drag = damp > 0;
        const double f = drag_factor(s, h);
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
            check_stop(s);
            if (!isfinite(s->last_ke))
                return JAM_FAIL(JAM_ERR_NUMERIC, "step %ld: kinetic energy non-finite", s->step);
        }
    }
    return JAM_OK;
}

/* ---- output ----------------------------------------------------------- */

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
        pk->ft[c] = s->friction ? s->nl.ft[p] * fscale : 0.0;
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
