/* neighbor.h — Verlet pair list built from a cell grid, carrying the
 * per-pair contact history (the in-contact flag and as many doubles as the
 * contact pieces declare, sim_contact.h), and the per-grain index of its
 * pairs that the force loop sums over.
 *
 * Pairs are kept sorted by (i, j), i < j.  Each grain's forces are summed
 * over its pairs in that order, and pairs beyond contact add exact zeros, so
 * results do not depend on when the list is rebuilt — which is what makes
 * resumed runs bit-identical.
 *
 * Every per-pair array holds JAM_NLIST_PAD entries past npairs: the force
 * loop runs over whole vectors.  The padding pairs repeat the last pair;
 * their flags, history and slots are scratch. */
#ifndef JAM_NEIGHBOR_H
#define JAM_NEIGHBOR_H

#include "status.h"

#define JAM_NLIST_PAD 8
#define JAM_NLIST_HISTORY_MAX 8   /* history doubles per pair, at most */

typedef struct {
    int npairs, cap;        /* cap >= npairs + JAM_NLIST_PAD */
    int *pi, *pj;
    /* history double k of pair p is hist[k][p], k < nhist: one array per
     * double, so the force loop loads W pairs' values as one vector */
    int nhist;
    double *hist[JAM_NLIST_HISTORY_MAX];
    unsigned char *touch;   /* 1 if the pair overlapped at the last evaluation */
    /* The action of pair p on grain i is kept in slot p, on grain j in slot
     * jslot + p (force x, y and, with torques, torque); grain m's slots, in
     * pair order, are adj[adj_start[m] .. adj_start[m + 1]). */
    int torques;
    int jslot;
    double *slot_fx, *slot_fy, *slot_tq;
    int *adj_start, *adj;
    /* state at the last build, for the rebuild test */
    double *x0, *y0;
    double rs0, skin_abs;
    long builds;
    int rebuilt;            /* set by every build; cleared by the user of the list */
    /* scratch */
    int n, *head, *next, *cand, ncand_cap, slot_cap, adj_cap;
    int *old_pi, *old_pj, old_cap;
    double *old_hist[JAM_NLIST_HISTORY_MAX];
    unsigned char *old_touch;
} jam_neighbor_list;

/* A list for n grains carrying nhist history doubles per pair (at most
 * JAM_NLIST_HISTORY_MAX), with torque slots when torques is set. */
jam_status jam_neighbor_init(jam_neighbor_list *nl, int n, int nhist, int torques);
void jam_neighbor_free(jam_neighbor_list *nl);

/* Rebuild: every pair with |l| < rs (R0i + R0j) + skin_abs, minimum image
 * in the box L.  The history (flag and doubles) of pairs present before is
 * carried over; new pairs start at zero. */
jam_status jam_neighbor_build(jam_neighbor_list *nl, const double *x, const double *y,
                           const double *r0, double rs, double r0max,
                           double L, double skin_abs);
/* True if some pair not in the list could now be in contact. */
int jam_neighbor_stale(const jam_neighbor_list *nl, const double *x, const double *y,
                    double rs, double r0max, double L);

#endif
