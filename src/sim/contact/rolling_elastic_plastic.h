/* contact/rolling_elastic_plastic.h — rolling slot, piece "elastic-plastic"
 * (docs/MODEL.md, 'Rolling resistance'): a rolling spring on the relative
 * rolling angle theta_r, d theta_r / dt = w_i - w_j (the spins' difference:
 * zero for a pair turning as one rigid body), with the torque on grain i
 *     M = -k_r theta_r,  k_r = kr_ratio k R*^2,  capped at |M| <= mu_roll R* F_n
 * (k the normal piece's stiffness, R* the reduced radius, F_n the elastic
 * normal force); on grain j the opposite, -M, so the pair's angular momentum
 * is kept.  At the cap the spring slips: theta_r is set to -M/k_r, and the
 * torque stays mu_roll R* F_n while the pair keeps rolling (the constant-
 * torque rolling friction of the plastic regime; Ai et al., Powder Technol.
 * 206, 269 (2011), model C).  One history double: theta_r.  mu_roll = 0
 * chooses the piece `none` (sim_contact.c): no code of this file runs.
 *
 * Included by contact/pieces.h (no include guard): for its registration
 * alone (sim_contact.h), then once per vector width (sim_width.h), where
 * V, VM, FN and INLINE come from. */

#ifndef JAM_PIECE_ROLLING_ELASTIC_PLASTIC
/* registration: name, doubles of history per contact (theta_r), the scene
 * keys it reads, in the order of its parameters (contact/pieces.h) */
#define JAM_PIECE_ROLLING_ELASTIC_PLASTIC "elastic-plastic", 1, "mu_roll kr_ratio"
enum { JAM_ROLLING_ELASTIC_PLASTIC_MU, JAM_ROLLING_ELASTIC_PLASTIC_KR_RATIO };
#endif

#ifdef FN   /* the code, once per vector width */

/* The rolling torque on grain i of W pairs (on j: its opposite); theta at
 * hist: their rolling angles; t: the lanes in contact; wrel = w_i - w_j;
 * kr: the spring; cap = mu_roll R* F_n.  A lost contact forgets its angle. */
INLINE V FN(rolling_elastic_plastic)(double *hist, VM t, V kr, V wrel, V cap, double dt)
{
    const V zero = (V){0};
    V theta = VLOAD(V, hist) + wrel * dt;
    const V m = -kr * theta;
    V mc = VMIN(cap, m);
    mc = VMAX(-cap, mc);
    theta = VSEL(mc != m, -mc / kr, theta);   /* slipped: the spring at the cap */
    VSTORE(hist, VSEL(t, theta, zero));
    return mc;
}

#endif
