/* contact/damping_dashpot.h — damping slot, piece "dashpot" (docs/MODEL.md,
 * 'Contact law'): a viscous force -eta v along the normal and, with a
 * tangential piece, along the tangent, eta = 2 zeta sqrt(m* k) with zeta the
 * scene's damp_contact, m* the pair's reduced mass and k the normal
 * stiffness.  The damped tangential force stays within the Coulomb bound.
 *
 * Included by contact/pieces.h (no include guard): for its registration
 * alone (sim_contact.h), then once per vector width (sim_width.h), where
 * V, FN and INLINE come from. */

#ifndef JAM_PIECE_DAMPING_DASHPOT
/* registration: name, doubles of history per contact, the scene keys it
 * reads, in the order of its parameters (contact/pieces.h) */
#define JAM_PIECE_DAMPING_DASHPOT "dashpot", 0, "damp_contact"
enum { JAM_DAMPING_DASHPOT_ZETA };
#endif

#ifdef FN   /* the code, once per vector width */

INLINE V FN(damping_dashpot_eta)(V mstar, V k, double zeta2)   /* zeta2 = 2 zeta */
{
    return zeta2 * VSQRT(mstar * k);
}

/* The normal force with its dashpot; vn > 0: the grains separate. */
INLINE V FN(damping_dashpot_normal)(V fn, V eta, V vn)
{
    return fn - eta * vn;        /* opposes approach/separation */
}

INLINE V FN(damping_dashpot_tangential)(V ft, V eta, V vt, V cap)
{
    ft -= eta * vt;
    ft = VMIN(cap, ft);
    return VMAX(-cap, ft);
}

#endif
