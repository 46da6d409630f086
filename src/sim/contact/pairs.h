/* contact/pairs.h — the force loop, for one combination of contact pieces
 * (sim_contact.h).  The pieces are compile-time constants in each kernel
 * below, so a piece that is `none` costs nothing: with tangential none no
 * tangential history, torque or spin is touched, with rolling none no
 * rolling code runs.  Each piece reads its own parameters (the scene keys
 * it declares, s->contact.param) and its own history doubles (from
 * s->contact.history_at: one array per double in the neighbour list).
 *
 * Pass 1 runs over every listed pair, W pairs at a time (SSE2/AVX2/AVX-512
 * lanes, or W = 1), without compaction: it gathers both grains' state,
 * evaluates the contact law, updates the in-contact flags, the history and
 * the change count, and writes the pair's action on each grain into its two
 * force slots — exact zeros (a select, not a product) where the pair does
 * not touch.  Pass 2 adds up each grain's slots in pair order.  Every lane
 * does exactly the scalar operations (sim_lanes.h), and every sum runs in
 * pair order (the virial lane by lane), so the results are the same to the
 * last bit for every vector width.  Adding an exact zero leaves a sum
 * unchanged (sums start at +0 and never become -0), so pairs beyond contact
 * — which pairs are listed, i.e. when the list was rebuilt — change nothing.
 *
 * Included once per vector width by sim_width.h (no include guard), after
 * the pieces' code (contact/pieces.h): V, VI, VM, W, FN, INLINE, VSQRT, VMIN, VMAX, VGATHER,
 * VNEAR(base, off) = base[off] for an index vector 0 <= off < W (base[0 .. W)
 * readable: the grain arrays are padded) and VFLAGS(mask) = the lanes as
 * bytes 0/1 of a little-endian word (lane l in byte l) come from there. */

#ifndef JAM_PAIRS_BLOCK
#define JAM_PAIRS_BLOCK 64      /* pairs per block of the force loop */
#endif

/* What the first stage of a block leaves for the second: per pair, the
 * in-contact mask, the normal, the elastic F_n, the stiffness k and the
 * lever arms. */
typedef struct {
    long t[JAM_PAIRS_BLOCK];
    double nx[JAM_PAIRS_BLOCK], ny[JAM_PAIRS_BLOCK], fn[JAM_PAIRS_BLOCK], k[JAM_PAIRS_BLOCK];
    double ri[JAM_PAIRS_BLOCK], rj[JAM_PAIRS_BLOCK];
} FN(pairs_block);

/* The sums over contacts of one evaluation, in pair order. */
typedef struct {
    double virial, dvirial, fn_sum, delta_sum;
    V kmax;
    long changes;
    int ncon;
} FN(pairs_sums);

/* The in-contact flags of W pairs as W bytes of 0/1 (padding: 0), counting
 * the contacts and the changes. */
INLINE void FN(pairs_flags)(unsigned char *touch, VM t, FN(pairs_sums) *acc)
{
    uint64_t was = 0, now = VFLAGS(t);
    memcpy(&was, touch, W);
    memcpy(touch, &now, W);
    acc->changes += __builtin_popcountll(was ^ now);
    acc->ncon += __builtin_popcountll(now);
}

/* The velocity-dependent stage of the block of nb pairs from p0 (friction,
 * dashpots, rolling), from what the first stage left in blk: the pair's
 * action on both grains into their force and torque slots. */
INLINE void FN(pairs_dynamic)(jam_sim *s, const FN(pairs_block) *blk, int p0, int nb,
                              const int HERTZ, const int FRIC, const int DASH, const int ROLL)
{
    jam_neighbor_list *nl = &s->nl;
    const int jslot = nl->jslot;
    const double rs = s->rs, dt = s->dt, inv_mscale = 1.0 / s->m_scale;
    /* each piece's parameters, in the order its registration declares them */
    const jam_sim_contact *cm = &s->contact;
    const double *pt = cm->param[JAM_SLOT_TANGENTIAL], *pr = cm->param[JAM_SLOT_ROLLING];
    const double kt_ratio = pt[JAM_MINDLIN_COULOMB_KT_RATIO], mu = pt[JAM_MINDLIN_COULOMB_MU];
    const double mu_r = pr[JAM_ROLLING_ELASTIC_PLASTIC_MU];
    const double kr_ratio = pr[JAM_ROLLING_ELASTIC_PLASTIC_KR_RATIO];
    const double zeta2 = 2.0 * cm->param[JAM_SLOT_DAMPING][JAM_DAMPING_DASHPOT_ZETA];
    /* the rescale follows a contact radius that changes: Hertz only */
    const int rescale = HERTZ && FRIC && pt[JAM_MINDLIN_COULOMB_RESCALE] != 0;
    /* each piece's history doubles, from the index the registry gave it */
    const int ht = cm->history_at[JAM_SLOT_TANGENTIAL], hr = cm->history_at[JAM_SLOT_ROLLING];
    double *restrict hist = FRIC ? nl->hist[ht + JAM_MINDLIN_COULOMB_FT] : NULL;
    double *restrict aprev = FRIC ? nl->hist[ht + JAM_MINDLIN_COULOMB_APREV] : NULL;
    double *restrict theta_r = ROLL ? nl->hist[hr] : NULL;
    const double *restrict vx = s->vx, *restrict vy = s->vy, *restrict w = s->w;
    const double *restrict prs = s->pair_rstar0, *restrict pms = s->pair_mstar0;
    const int *restrict pi = nl->pi, *restrict pj = nl->pj;
    double *restrict sfx = nl->slot_fx, *restrict sfy = nl->slot_fy;
    double *restrict stq = nl->slot_tq;
    const V zero = (V){0};
    for (int b = 0; b < nb; b += W) {
        const int p = p0 + b;
        const int i0 = pi[p], near = pi[p + W - 1] - i0 < W;   /* as in the first stage */
        const VI o = VLOAD(VI, pi + p) - i0;
        const V vxi = near ? VNEAR(vx + i0, o) : VGATHER(vx, pi + p);
        const V vyi = near ? VNEAR(vy + i0, o) : VGATHER(vy, pi + p);
        const V wi = !FRIC ? zero : near ? VNEAR(w + i0, o) : VGATHER(w, pi + p);
        const V vxj = VGATHER(vx, pj + p), vyj = VGATHER(vy, pj + p);
        const VM t = VLOAD(VM, blk->t + b);
        const V nx = VLOAD(V, blk->nx + b), ny = VLOAD(V, blk->ny + b);
        const V fn = VLOAD(V, blk->fn + b), k = VLOAD(V, blk->k + b);
        V fnt = fn, ftt = zero, eta = zero;
        if (DASH) {
            const V mstar = VLOAD(V, pms + p) * inv_mscale;
            eta = FN(damping_dashpot_eta)(mstar, k, zeta2);
            const V vn = (vxj - vxi) * nx + (vyj - vyi) * ny;
            fnt = FN(damping_dashpot_normal)(fnt, eta, vn);
        }
        if (FRIC) {
            const V ri = VLOAD(V, blk->ri + b), rj = VLOAD(V, blk->rj + b);
            const V vt = -(vxi - vxj) * ny + (vyi - vyj) * nx +
                         wi * ri + VGATHER(w, pj + p) * rj;
            const V cap = mu * fn;   /* the Coulomb cut uses the elastic F_n */
            ftt = FN(tangential_mindlin_coulomb)(hist + p, aprev + p, t, k, vt, cap,
                                                 kt_ratio, dt, rescale);
            if (DASH)
                ftt = FN(damping_dashpot_tangential)(ftt, eta, vt, cap);
            if (ROLL) {   /* a couple: M on i, -M on j */
                const V rstar = rs * VLOAD(V, prs + p);
                const V kr = kr_ratio * k * rstar * rstar;
                const V mr = FN(rolling_elastic_plastic)(theta_r + p, t, kr,
                                                         wi - VGATHER(w, pj + p),
                                                         mu_r * rstar * fn, dt);
                VSTORE(stq + p, VSEL(t, ri * ftt + mr, zero));
                VSTORE(stq + jslot + p, VSEL(t, rj * ftt - mr, zero));
            } else {
                VSTORE(stq + p, VSEL(t, ri * ftt, zero));
                VSTORE(stq + jslot + p, VSEL(t, rj * ftt, zero));
            }
        }
        /* on i: -F_n n + F_t t, t = (-n_y, n_x); on j the opposite */
        const V gx = VSEL(t, -fnt * nx - ftt * ny, zero);
        const V gy = VSEL(t, -fnt * ny + ftt * nx, zero);
        VSTORE(sfx + p, gx); VSTORE(sfy + p, gy);
        VSTORE(sfx + jslot + p, -gx); VSTORE(sfy + jslot + p, -gy);
    }
}

/* The evaluation's results from its sums: pressure (and its slope, with
 * the controller), the stiffest spring, the contact and change counts. */
INLINE void FN(pairs_results)(jam_sim *s, const FN(pairs_sums) *acc, const int HERTZ,
                              const int sums)
{
    const double L = s->L, rs = s->rs;
    const double kn_lin = s->contact.param[JAM_SLOT_NORMAL][JAM_NORMAL_LINEAR_KN];
    double km = 0;
    for (int l = 0; l < W; l++)
        km = acc->kmax[l] > km ? acc->kmax[l] : km;
    const double p_virial = acc->virial / (2.0 * L * L);
    s->p_hat = HERTZ ? FN(normal_hertz_pressure)(p_virial, rs)
                     : FN(normal_linear_pressure)(p_virial, kn_lin);
    if (s->controller) {   /* rs d(p_hat)/d rs at fixed centres: the controller's stiffness */
        const double dp = acc->dvirial / (2.0 * L * L);
        s->p_slope = HERTZ ? FN(normal_hertz_pressure_slope)(dp, s->p_hat, rs)
                           : FN(normal_linear_pressure_slope)(dp, kn_lin);
    }
    s->kmax = km;
    s->ncontacts = acc->ncon;
    if (sums) {
        s->fn_sum = acc->fn_sum;
        s->delta_sum = acc->delta_sum;
    }
    s->changes += acc->changes;
}

INLINE void FN(pairs)(jam_sim *s, const int NORMAL, const int TANGENTIAL, const int DAMPING,
                      const int ROLLING)
{
    const int HERTZ = NORMAL == JAM_NORMAL_HERTZ;
    const int FRIC = TANGENTIAL == JAM_TANGENTIAL_MINDLIN_COULOMB;
    const int DASH = DAMPING == JAM_DAMPING_DASHPOT;
    const int ROLL = ROLLING == JAM_ROLLING_ELASTIC_PLASTIC;
    enum { BLK = JAM_PAIRS_BLOCK };
    jam_neighbor_list *nl = &s->nl;
    const int np = nl->npairs, jslot = nl->jslot;
    const double L = s->L, hL = 0.5 * L, rs = s->rs;
    const jam_sim_contact *cm = &s->contact;
    const double kn_lin = cm->param[JAM_SLOT_NORMAL][JAM_NORMAL_LINEAR_KN];
    const double kt_ratio = cm->param[JAM_SLOT_TANGENTIAL][JAM_MINDLIN_COULOMB_KT_RATIO];
    const double *restrict x = s->x, *restrict y = s->y;
    const double *restrict pr0i = s->pair_r0i, *restrict pr0j = s->pair_r0j;
    const double *restrict prs = s->pair_rstar0;
    const int *restrict pi = nl->pi, *restrict pj = nl->pj;
    double *restrict sfx = nl->slot_fx, *restrict sfy = nl->slot_fy;
    const int sums = s->sums_due, ctrl = s->controller;
    const V zero = (V){0};
    VM lane;
    for (int l = 0; l < W; l++)
        lane[l] = l;
    FN(pairs_sums) acc = {.kmax = zero};
    /* Two stages per block of BLK pairs: geometry and the normal law, then
     * (with friction or dashpots) the velocity-dependent part from a small
     * buffer; the frictionless kernels stop after the first.  (On Zen 4 the
     * split costs nothing measurable either way for the full kernel.) */
    FN(pairs_block) blk;
    for (int p0 = 0; p0 < np; p0 += BLK) {
        const int nb = np - p0 < BLK ? np - p0 : BLK;
        for (int b = 0; b < nb; b += W) {
            const int p = p0 + b;
            /* The list is sorted by i and rows are short, so the i side is nearly
             * always a window of W grains: one load and a lane permutation. */
            const int i0 = pi[p], near = pi[p + W - 1] - i0 < W;
            const VI o = VLOAD(VI, pi + p) - i0;
            const V xi = near ? VNEAR(x + i0, o) : VGATHER(x, pi + p);
            const V yi = near ? VNEAR(y + i0, o) : VGATHER(y, pi + p);
            V dx = VGATHER(x, pj + p) - xi, dy = VGATHER(y, pj + p) - yi;
            dx = VSEL(dx > hL, dx - L, VSEL(dx < -hL, dx + L, dx));   /* wrap_diff */
            dy = VSEL(dy > hL, dy - L, VSEL(dy < -hL, dy + L, dy));
            const V Ri = rs * VLOAD(V, pr0i + p), Rj = rs * VLOAD(V, pr0j + p);
            const V sum = Ri + Rj;
            const V d2 = dx * dx + dy * dy;
            const VM t = ~(d2 >= sum * sum) & (lane < (long)(np - p));
            FN(pairs_flags)(nl->touch + p, t, &acc);
            const V d = VSQRT(d2), delta = sum - d, invd = 1.0 / d;
            const V nx = dx * invd, ny = dy * invd;
            V fn, k;
            if (HERTZ)
                FN(normal_hertz)(delta, VLOAD(V, prs + p), rs, &fn, &k);
            else
                FN(normal_linear)(delta, kn_lin, &fn, &k);
            const V kf = FRIC ? FN(tangential_mindlin_coulomb_stiffest)(k, kt_ratio) : k;
            acc.kmax = VMAX(VSEL(t, kf, zero), acc.kmax);
            const V vir = VSEL(t, d * fn, zero);
            for (int l = 0; l < W; l++)     /* in pair order */
                acc.virial += vir[l];
            if (ctrl) {                     /* d(virial)/d rs, times rs */
                const V dvir = VSEL(t, d * k * sum, zero);
                for (int l = 0; l < W; l++)
                    acc.dvirial += dvir[l];
            }
            if (sums) {                     /* for the stopping rule only */
                const V fnm = VSEL(t, fn, zero), dlm = VSEL(t, delta, zero);
                for (int l = 0; l < W; l++) {
                    acc.fn_sum += fnm[l];
                    acc.delta_sum += dlm[l];
                }
            }
            if (FRIC || DASH) {
                VSTORE(blk.t + b, t);
                VSTORE(blk.nx + b, nx); VSTORE(blk.ny + b, ny);
                VSTORE(blk.fn + b, fn); VSTORE(blk.k + b, k);
                VSTORE(blk.ri + b, Ri - 0.5 * delta);   /* lever arms */
                VSTORE(blk.rj + b, Rj - 0.5 * delta);
            } else {
                /* on i: -F_n n; on j the opposite */
                const V gx = VSEL(t, -fn * nx, zero), gy = VSEL(t, -fn * ny, zero);
                VSTORE(sfx + p, gx); VSTORE(sfy + p, gy);
                VSTORE(sfx + jslot + p, -gx); VSTORE(sfy + jslot + p, -gy);
            }
        }
        if (FRIC || DASH)
            FN(pairs_dynamic)(s, &blk, p0, nb, HERTZ, FRIC, DASH, ROLL);
    }
    FN(pairs_results)(s, &acc, HERTZ, sums);
}

/* Pass 2: each grain's force (and, with a tangential piece, torque) is the
 * sum of its slots in pair order, starting from +0. */
INLINE void FN(sum_slots)(jam_sim *s, const int TORQUE)
{
    const jam_neighbor_list *nl = &s->nl;
    const int *restrict start = nl->adj_start, *restrict adj = nl->adj;
    const double *restrict sfx = nl->slot_fx, *restrict sfy = nl->slot_fy;
    const double *restrict stq = nl->slot_tq;
    double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;
    for (int m = 0; m < s->n; m++) {
        double ax = 0.0, ay = 0.0, at = 0.0;
        for (int e = start[m]; e < start[m + 1]; e++) {
            const int q = adj[e];
            ax += sfx[q];
            ay += sfy[q];
            if (TORQUE)
                at += stq[q];
        }
        fx[m] = ax;
        fy[m] = ay;
        if (TORQUE)
            tq[m] = at;
    }
}

/* One kernel per row of JAM_CONTACT_MODELS, and the table of them in the
 * registry's order. */
#define JAM_PAIRS_KERNEL(N, T, D, R)                                                   \
    static ATTR void FN(forces_##N##_##T##_##D##_##R)(jam_sim *s)                      \
    {                                                                                  \
        FN(pairs)(s, JAM_NORMAL_##N, JAM_TANGENTIAL_##T, JAM_DAMPING_##D, JAM_ROLLING_##R); \
        FN(sum_slots)(s, JAM_TANGENTIAL_##T != JAM_TANGENTIAL_NONE);                   \
    }
JAM_CONTACT_MODELS(JAM_PAIRS_KERNEL)
#undef JAM_PAIRS_KERNEL
#define JAM_PAIRS_ENTRY(N, T, D, R) FN(forces_##N##_##T##_##D##_##R),
static const jam_force_fn FN(force_kernels)[] = {JAM_CONTACT_MODELS(JAM_PAIRS_ENTRY)};
#undef JAM_PAIRS_ENTRY
