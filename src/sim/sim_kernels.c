/* sim_kernels.c — the force loop of every built contact model and the
 * integrator's passes over the grains, once per vector width (sim_width.h),
 * and the choice among them (sim_kernels.h). */
#include "sim_kernels.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sim_lanes.h"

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

#define SUF w1
#define ATTR
#define V jam_v1d
#define VI jam_v1i
#define W 1
#define VSQRT V1_SQRT
#define VMIN V1_MIN
#define VMAX V1_MAX
#define VGATHER V1_GATHER
#define VNEAR V1_GATHER
#define VFLAGS LANE_FLAGS
#include "sim_width.h"

#ifdef JAM_X86_SIMD
#define SUF w2
#define ATTR
#define V jam_v2d
#define VI jam_v2i
#define W 2
#define VSQRT _mm_sqrt_pd
#define VMIN _mm_min_pd
#define VMAX _mm_max_pd
#define VGATHER V2_GATHER
#define VNEAR V2_GATHER
#define VFLAGS LANE_FLAGS
#include "sim_width.h"

#define SUF w4
#define ATTR __attribute__((target("avx2")))
#define V jam_v4d
#define VI jam_v4i
#define W 4
#define VSQRT _mm256_sqrt_pd
#define VMIN _mm256_min_pd
#define VMAX _mm256_max_pd
#define VGATHER V4_GATHER
#define VNEAR V4_NEAR
#define VFLAGS LANE_FLAGS
#include "sim_width.h"

#define SUF w8
#define ATTR __attribute__((target("avx512f")))
#define V jam_v8d
#define VI jam_v8i
#define W 8
#define VSQRT _mm512_sqrt_pd
#define VMIN _mm512_min_pd
#define VMAX _mm512_max_pd
#define VGATHER V8_GATHER
#define VNEAR V8_NEAR
#define VFLAGS V8_FLAGS
#include "sim_width.h"
#endif

/* Widest kernel here: 0..3 for W = 1, 2 (SSE2), 4 (AVX2), 8 (AVX-512).
 * JAM_SIMD=1|2|4|8 in the environment caps it. */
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

/* Each width's kernels, by level (without SIMD every level is W = 1). */
#ifdef JAM_X86_SIMD
#define BY_LEVEL(name) {name##_w1, name##_w2, name##_w4, name##_w8}
#else
#define BY_LEVEL(name) {name##_w1, name##_w1, name##_w1, name##_w1}
#endif
static const jam_force_fn *const FORCE_KERNELS[4] = BY_LEVEL(force_kernels);
static const jam_drift_fn *const DRIFTS[4] = BY_LEVEL(drifts);
static const jam_kick_fn *const KICKS[4] = BY_LEVEL(kicks);

jam_status jam_sim_kernels_choose(jam_sim *s)
{
    jam_status st = jam_sim_contact_for_scene(&s->sc, &s->contact);
    if (st)
        return st;
    const int level = simd_level();
    const int spin = s->contact.piece[JAM_SLOT_TANGENTIAL] != JAM_TANGENTIAL_NONE;
    s->forces = FORCE_KERNELS[level][s->contact.row];
    s->drift = DRIFTS[level][spin];
    s->kick = KICKS[level][spin];
    s->spin = spin;
    jam_sim_contact_name(&s->contact, s->force_kernel, sizeof s->force_kernel);
    s->simd = 1 << level;
    return JAM_OK;
}
