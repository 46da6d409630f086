/* sim_lanes.h — the vector types and lane operations of the kernels that run
 * W grains or pairs at a time (sim_kernels.c): W = 1 (scalar instructions),
 * and on x86-64 W = 2 (SSE2), 4 (AVX2), 8 (AVX-512).
 *
 * Every lane does exactly the scalar operations (IEEE add, multiply, divide,
 * sqrt, and min/max with the semantics of the scalar a < b ? a : b; no FMA),
 * so every width gives the same bits. */
#ifndef JAM_SIM_LANES_H
#define JAM_SIM_LANES_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#define VLOAD(V, p) __extension__({ V v_; memcpy(&v_, (p), sizeof v_); v_; })
#define VSTORE(p, v) __extension__({ __typeof__(v) s_ = (v); memcpy((p), &s_, sizeof s_); })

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
#endif

#endif
