/* contact/normal_hertz.h — normal slot, piece "hertz" (docs/MODEL.md,
 * 'Contact law'): E = 1, nu = 0, so E* = 1/2 and
 *     F_n = (4/3) E* sqrt(R*) delta^1.5 = (2/3) a delta,  a = sqrt(R* delta),
 * with stiffness dF_n/d delta = 2 E* a = a.  R* = rs R*0 (R*0 per pair, at rs = 1).
 *
 * Included by contact/pieces.h (no include guard): for its registration
 * alone (sim_contact.h), then once per vector width (sim_width.h), where
 * V, FN and INLINE come from. */

#ifndef JAM_PIECE_NORMAL_HERTZ
/* registration: name, doubles of history per contact, the scene keys it
 * reads (contact/pieces.h) */
#define JAM_PIECE_NORMAL_HERTZ "hertz", 0, ""
#endif

#ifdef FN   /* the code, once per vector width */

INLINE void FN(normal_hertz)(V delta, V rstar0, double rs, V *fn, V *k)
{
    const V a = VSQRT(rs * rstar0 * delta);   /* contact radius */
    *fn = (2.0 / 3.0) * a * delta;
    *k = a;
}

/* The virial pressure in units of E <d>: <d> = rs at radius scale rs. */
INLINE double FN(normal_hertz_pressure)(double p_virial, double rs)
{
    return p_virial / rs;
}

/* rs d(p_hat)/d rs from rs d(p_virial)/d rs at fixed centres. */
INLINE double FN(normal_hertz_pressure_slope)(double dp_virial, double p_hat, double rs)
{
    return dp_virial / rs - p_hat;
}

#endif
