/* sim_width.h — everything that runs W pairs or grains at a time: the
 * contact pieces, the force loop of every built contact model
 * (contact/pairs.h) and the integrator's passes over the grains
 * (sim_motion.h).  sim_kernels.c includes it once per vector width, after
 * defining
 *   SUF      the suffix of this width's names (w1, w2, w4, w8)
 *   ATTR     the target attribute of its functions (empty, or target("avx2"), ...)
 *   V, VI    the double and int vector types of W lanes, W their lane count
 *   VSQRT, VMIN(a, b) = a < b ? a : b, VMAX(a, b) = a > b ? a : b   lane by lane
 *   VGATHER(base, ip) = base[ip[l]] lane by lane (ip: W indices in memory)
 *   VNEAR(base, off)  = base[off] for an index vector 0 <= off < W
 *   VFLAGS(mask)      = the lanes as bytes 0/1 of a little-endian word
 * and it undefines them at the end.  It defines this width's
 * FN(force_kernels)[] (one per row of JAM_CONTACT_MODELS), FN(drifts)[2] and
 * FN(kicks)[2] (without, with the spin pass). */

#define JAM_CAT_(a, b) a##_##b
#define JAM_CAT(a, b) JAM_CAT_(a, b)
#define FN(name) JAM_CAT(name, SUF)
#define INLINE static inline __attribute__((always_inline)) ATTR
#define VM __typeof__((V){0} < (V){0})   /* lane mask: all ones or zero */

#include "contact/pieces.h"
#include "contact/pairs.h"
#include "sim_motion.h"

#undef JAM_CAT_
#undef JAM_CAT
#undef FN
#undef INLINE
#undef VM
#undef SUF
#undef ATTR
#undef V
#undef VI
#undef W
#undef VSQRT
#undef VMIN
#undef VMAX
#undef VGATHER
#undef VNEAR
#undef VFLAGS
