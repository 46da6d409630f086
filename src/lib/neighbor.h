/* neighbor.h — Verlet pair list built from a cell grid, carrying the
 * per-pair contact history (tangential force, in-contact flag).
 *
 * Pairs are kept sorted by (i, j), i < j.  Forces are summed in that order,
 * and pairs beyond contact contribute nothing, so results do not depend on
 * when the list is rebuilt — which is what makes resumed runs bit-identical. */
#ifndef JAM_NEIGHBOR_H
#define JAM_NEIGHBOR_H

#include "status.h"

typedef struct {
    int npairs, cap;
    int *pi, *pj;
    double *ft;             /* tangential force history (NULL: frictionless) */
    double *ap;             /* contact radius at the last evaluation (with ft) */
    unsigned char *touch;   /* 1 if the pair overlapped at the last evaluation */
    /* state at the last build, for the rebuild test */
    double *x0, *y0;
    double rs0, skin_abs;
    long builds;
    /* scratch */
    int n, *head, *next, *cand, ncand_cap;
    int *old_pi, *old_pj, old_cap;
    double *old_ft, *old_ap;
    unsigned char *old_touch;
} jam_nlist;

jam_status jam_nlist_init(jam_nlist *nl, int n, int with_history);
void jam_nlist_free(jam_nlist *nl);

/* Rebuild: every pair with |l| < rs (R0i + R0j) + skin_abs, minimum image
 * in the box L.  History of pairs present before is carried over. */
jam_status jam_nlist_build(jam_nlist *nl, const double *x, const double *y,
                           const double *r0, double rs, double r0max,
                           double L, double skin_abs);
/* True if some pair not in the list could now be in contact. */
int jam_nlist_stale(const jam_nlist *nl, const double *x, const double *y,
                    double rs, double r0max, double L);

#endif
