/* contact/normal_linear.h — normal slot, piece "linear": F_n = k_n delta,
 * stiffness k_n (the scene's k_n).
 *
 * Included by contact/pieces.h (no include guard): for its registration
 * alone (sim_contact.h), then once per vector width (sim_width.h), where
 * V, FN and INLINE come from. */

#ifndef JAM_PIECE_NORMAL_LINEAR
/* registration: name, doubles of history per contact, the scene keys it
 * reads, in the order of its parameters (contact/pieces.h) */
#define JAM_PIECE_NORMAL_LINEAR "linear", 0, "k_n"
enum { JAM_NORMAL_LINEAR_KN };
#endif

#ifdef FN   /* the code, once per vector width */

INLINE void FN(normal_linear)(V delta, double kn, V *fn, V *k)
{
    *fn = kn * delta;
    *k = (V){0} + kn;
}

/* The virial pressure in units of k_n. */
INLINE double FN(normal_linear_pressure)(double p_virial, double kn)
{
    return p_virial / kn;
}

/* rs d(p_hat)/d rs from rs d(p_virial)/d rs at fixed centres. */
INLINE double FN(normal_linear_pressure_slope)(double dp_virial, double kn)
{
    return dp_virial / kn;
}

#endif
