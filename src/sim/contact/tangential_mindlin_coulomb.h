/* contact/tangential_mindlin_coulomb.h — tangential slot, piece
 * "mindlin-coulomb" (docs/MODEL.md, 'Contact law'): the incremental
 * tangential spring dF_t = -k_t v_t dt with k_t = kt_ratio k, k the normal
 * piece's stiffness (Mindlin at nu = 0 for hertz: k_t = a; a constant spring
 * for linear), cut at the Coulomb bound mu F_n with the elastic F_n.
 * The piece keeps per-pair history (F_t, and a_prev for the rescale) and
 * gives the grains torques, hence a spin pass in the integrator.
 *
 * Included by contact/pieces.h (no include guard): for its registration
 * alone (sim_contact.h), then once per vector width (sim_width.h), where
 * V, VM, FN and INLINE come from. */

#ifndef JAM_PIECE_TANGENTIAL_MINDLIN_COULOMB
/* registration: name, doubles of history per contact (F_t, then a_prev), the
 * scene keys it reads, in the order of its parameters (contact/pieces.h) */
#define JAM_PIECE_TANGENTIAL_MINDLIN_COULOMB "mindlin-coulomb", 2, "mu kt_ratio mindlin_rescale"
enum { JAM_MINDLIN_COULOMB_FT, JAM_MINDLIN_COULOMB_APREV };   /* its history */
enum { JAM_MINDLIN_COULOMB_MU, JAM_MINDLIN_COULOMB_KT_RATIO, JAM_MINDLIN_COULOMB_RESCALE };
#endif

#ifdef FN   /* the code, once per vector width */

/* The stiffest spring of the contact, for the step bound. */
INLINE V FN(tangential_mindlin_coulomb_stiffest)(V k, double kt_ratio)
{
    return VMAX(kt_ratio * k, k);
}

/* The new elastic F_t of W pairs (history at hist, a_prev at aprev; t: the
 * lanes in contact; vt: the tangential velocity at the contact point; cap =
 * mu F_n).  A lost contact forgets its history. */
INLINE V FN(tangential_mindlin_coulomb)(double *hist, double *aprev, VM t, V k, V vt, V cap,
                                        double kt_ratio, double dt, int rescale)
{
    const V zero = (V){0};
    const V kt = kt_ratio * k;
    V f = VLOAD(V, hist);
    if (rescale) {
        /* Unloading (a < a_prev) scales F_t by a/a_prev, so that the spring
         * energy F_t^2/(2 k_t(a)) cannot grow as k_t falls (LAMMPS
         * mindlin_rescale/force).  a_prev = 0: new contact. */
        const V ratio = k / VLOAD(V, aprev);
        f = f * VMIN(ratio, zero + 1.0);
        VSTORE(aprev, VSEL(t, k, zero));
    }
    f = f - kt * vt * dt;
    f = VMIN(cap, f);               /* f > cap ? cap : f */
    f = VMAX(-cap, f);              /* f < -cap ? -cap : f */
    VSTORE(hist, VSEL(t, f, zero));
    return f;
}

#endif
