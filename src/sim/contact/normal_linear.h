/* contact/normal_linear.h — normal slot, piece "linear": F_n = k_n delta,
 * stiffness k_n (the scene's k_n).
 *
 * Included once per vector width by sim_width.h (no include guard): V, FN and
 * INLINE come from there. */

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
