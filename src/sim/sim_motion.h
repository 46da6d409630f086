/* sim_motion.h — the two passes over the grains of a step, W grains at a
 * time (the grain arrays are padded to whole vectors with zeros, which stay
 * zero).  Each lane does exactly the scalar operations, so every width gives
 * the same bits.  The spin pass is a compile-time choice: a model without a
 * tangential piece has no torques, and its kernels have no spin code.
 *
 * First half: drag over h, half kick, drift over dt with wrapping into
 * [0, L); returns the largest speed, which bounds the move of every grain.
 * Second half: half kick, then drag over h.  Global drag over h is applied
 * exactly, v *= f = exp(-gamma h) (stable for any h).
 *
 * Included once per vector width by sim_width.h (no include guard): V, VM,
 * W, FN, INLINE and ATTR come from there; wrap_far from sim_kernels.c. */

INLINE double FN(drag_kick_drift)(jam_sim *s, double f, double h, int use_drag, const int SPIN)
{
    const int n = s->n;
    const double L = s->L, dt = s->dt;
    const double ms = s->m_scale * h, Is = s->I_scale * h;
    double *restrict x = s->x, *restrict y = s->y;
    double *restrict vx = s->vx, *restrict vy = s->vy, *restrict w = s->w;
    const double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;
    const double *restrict invm0 = s->invm0, *restrict invI0 = s->invI0;
    const V zero = (V){0};
    V v2max = zero;
    for (int i = 0; i < n; i += W) {
        V ux = VLOAD(V, vx + i), uy = VLOAD(V, vy + i);
        if (use_drag) {
            ux *= f;
            uy *= f;
        }
        const V im = ms * VLOAD(V, invm0 + i);
        ux += im * VLOAD(V, fx + i);
        uy += im * VLOAD(V, fy + i);
        VSTORE(vx + i, ux);
        VSTORE(vy + i, uy);
        const V v2 = ux * ux + uy * uy;
        v2max = VSEL(v2 > v2max, v2, v2max);
        V xi = VLOAD(V, x + i) + dt * ux, yi = VLOAD(V, y + i) + dt * uy;
        /* one box length back (a move is far below L), then rounding at the edge */
        xi = VSEL(xi < 0.0, xi + L, VSEL(xi >= L, xi - L, xi));
        yi = VSEL(yi < 0.0, yi + L, VSEL(yi >= L, yi - L, yi));
        xi = VSEL(xi >= L, zero, xi);
        yi = VSEL(yi >= L, zero, yi);
        const VM bad = (xi < 0.0) | (yi < 0.0) | (xi >= L) | (yi >= L);
        VSTORE(x + i, xi);
        VSTORE(y + i, yi);
        for (int l = 0; l < W; l++)
            if (bad[l])   /* a move of more than L: only a blown-up state */
                wrap_far(s, i + l);
    }
    if (SPIN)
        for (int i = 0; i < n; i += W) {
            V u = VLOAD(V, w + i);
            if (use_drag)
                u *= f;
            VSTORE(w + i, u + Is * VLOAD(V, invI0 + i) * VLOAD(V, tq + i));
        }
    double m = 0.0;
    for (int l = 0; l < W; l++)
        m = v2max[l] > m ? v2max[l] : m;
    return sqrt(m);
}

INLINE void FN(kick_drag)(jam_sim *s, double f, double h, int use_drag, const int SPIN)
{
    const int n = s->n;
    const double ms = s->m_scale * h, Is = s->I_scale * h;
    double *restrict vx = s->vx, *restrict vy = s->vy, *restrict w = s->w;
    const double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;
    const double *restrict invm0 = s->invm0, *restrict invI0 = s->invI0;
    for (int i = 0; i < n; i += W) {
        const V im = ms * VLOAD(V, invm0 + i);
        V ux = VLOAD(V, vx + i) + im * VLOAD(V, fx + i);
        V uy = VLOAD(V, vy + i) + im * VLOAD(V, fy + i);
        if (use_drag) {
            ux *= f;
            uy *= f;
        }
        VSTORE(vx + i, ux);
        VSTORE(vy + i, uy);
    }
    if (SPIN)
        for (int i = 0; i < n; i += W) {
            V u = VLOAD(V, w + i) + Is * VLOAD(V, invI0 + i) * VLOAD(V, tq + i);
            if (use_drag)
                u *= f;
            VSTORE(w + i, u);
        }
}

static ATTR double FN(drift_translate)(jam_sim *s, double f, double h, int use_drag)
{
    return FN(drag_kick_drift)(s, f, h, use_drag, 0);
}
static ATTR double FN(drift_spin)(jam_sim *s, double f, double h, int use_drag)
{
    return FN(drag_kick_drift)(s, f, h, use_drag, 1);
}
static ATTR void FN(kick_translate)(jam_sim *s, double f, double h, int use_drag)
{
    FN(kick_drag)(s, f, h, use_drag, 0);
}
static ATTR void FN(kick_spin)(jam_sim *s, double f, double h, int use_drag)
{
    FN(kick_drag)(s, f, h, use_drag, 1);
}
/* [0]: translation only; [1]: with the spin pass */
static const jam_drift_fn FN(drifts)[2] = {FN(drift_translate), FN(drift_spin)};
static const jam_kick_fn FN(kicks)[2] = {FN(kick_translate), FN(kick_spin)};
