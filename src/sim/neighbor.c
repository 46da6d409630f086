/* neighbor.c — cell grid -> sorted Verlet pair list with history transfer. */
#include "neighbor.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

jam_status jam_neighbor_init(jam_neighbor_list *nl, int n, int nhist, int torques)
{
    memset(nl, 0, sizeof *nl);
    if (nhist < 0 || nhist > JAM_NLIST_HISTORY_MAX)
        return JAM_FAIL(JAM_ERR_INPUT, "neighbor list: %d history doubles per pair (at most %d)",
                        nhist, JAM_NLIST_HISTORY_MAX);
    nl->n = n;
    nl->nhist = nhist;
    nl->torques = torques;
    nl->x0 = calloc((size_t)n, sizeof *nl->x0);
    nl->y0 = calloc((size_t)n, sizeof *nl->y0);
    nl->next = calloc((size_t)n, sizeof *nl->next);
    if (!nl->x0 || !nl->y0 || !nl->next)
        return JAM_FAIL(JAM_ERR_NOMEM, "neighbor list for %d grains", n);
    return JAM_OK;
}

void jam_neighbor_free(jam_neighbor_list *nl)
{
    free(nl->pi); free(nl->pj); free(nl->touch);
    free(nl->x0); free(nl->y0); free(nl->head); free(nl->next); free(nl->cand);
    free(nl->old_pi); free(nl->old_pj); free(nl->old_touch);
    for (int k = 0; k < nl->nhist; k++) {
        free(nl->hist[k]);
        free(nl->old_hist[k]);
    }
    free(nl->slot_fx); free(nl->slot_fy); free(nl->slot_tq); free(nl->adj_start); free(nl->adj);
    memset(nl, 0, sizeof *nl);
}

static int grow(void **p, size_t elem, int cap)
{
    void *q = realloc(*p, elem * (size_t)(cap > 0 ? cap : 1));
    if (!q)
        return 0;
    *p = q;
    return 1;
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

static inline double wrap_d(double d, double L, double invL)
{
    return d - L * nearbyint(d * invL);
}

/* Room for `need` pairs plus the padding in every per-pair array. */
static int reserve(jam_neighbor_list *nl, int need)
{
    if (need + JAM_NLIST_PAD <= nl->cap)
        return 1;
    int nc = nl->cap ? 2 * nl->cap : 1024;
    if (nc < need + JAM_NLIST_PAD)
        nc = need + JAM_NLIST_PAD;
    if (!grow((void **)&nl->pi, sizeof(int), nc) ||
        !grow((void **)&nl->pj, sizeof(int), nc) ||
        !grow((void **)&nl->touch, 1, nc))
        return 0;
    for (int k = 0; k < nl->nhist; k++)
        if (!grow((void **)&nl->hist[k], sizeof(double), nc))
            return 0;
    nl->cap = nc;
    return 1;
}

/* Append pair (i, j) to the new list, growing it as needed. */
static int push_pair(jam_neighbor_list *nl, int i, int j)
{
    if (!reserve(nl, nl->npairs + 1))
        return 0;
    nl->pi[nl->npairs] = i;
    nl->pj[nl->npairs] = j;
    nl->touch[nl->npairs] = 0;
    for (int k = 0; k < nl->nhist; k++)
        nl->hist[k][nl->npairs] = 0.0;
    nl->npairs++;
    return 1;
}

/* After the pairs are in: pad them to whole vectors, size the force slots
 * and index each grain's slots in pair order. */
static int finish_list(jam_neighbor_list *nl)
{
    const int n = nl->n, np = nl->npairs;
    if (!reserve(nl, np))
        return 0;
    for (int p = np; p < np + JAM_NLIST_PAD; p++) {
        nl->pi[p] = np ? nl->pi[np - 1] : 0;
        nl->pj[p] = np ? nl->pj[np - 1] : (n > 1);
        nl->touch[p] = 0;
        for (int k = 0; k < nl->nhist; k++)
            nl->hist[k][p] = 0.0;
    }
    if (nl->slot_cap < nl->cap) {
        size_t ns = 2 * (size_t)nl->cap;
        if (!grow((void **)&nl->slot_fx, sizeof(double), (int)ns) ||
            !grow((void **)&nl->slot_fy, sizeof(double), (int)ns) ||
            (nl->torques && !grow((void **)&nl->slot_tq, sizeof(double), (int)ns)))
            return 0;
        nl->slot_cap = nl->cap;
    }
    nl->jslot = nl->cap;
    if (nl->adj_cap < 2 * np + 1) {
        if (!grow((void **)&nl->adj, sizeof(int), 2 * np + 1))
            return 0;
        nl->adj_cap = 2 * np + 1;
    }
    if (!nl->adj_start && !grow((void **)&nl->adj_start, sizeof(int), n + 1))
        return 0;
    /* counting sort by grain; scanning pairs in order keeps pair order */
    int *start = nl->adj_start;
    memset(start, 0, (size_t)(n + 1) * sizeof *start);
    for (int p = 0; p < np; p++) {
        start[nl->pi[p] + 1]++;
        start[nl->pj[p] + 1]++;
    }
    for (int m = 0; m < n; m++)
        start[m + 1] += start[m];
    int *fill = nl->next;   /* free until the next build */
    memcpy(fill, start, (size_t)n * sizeof *fill);
    for (int p = 0; p < np; p++) {
        nl->adj[fill[nl->pi[p]]++] = p;
        nl->adj[fill[nl->pj[p]]++] = nl->jslot + p;
    }
    return 1;
}

/* Keep the list as it is in old_*, for the history transfer. */
static int keep_old_list(jam_neighbor_list *nl)
{
    const int old_n = nl->npairs;
    if (old_n > nl->old_cap) {
        if (!grow((void **)&nl->old_pi, sizeof(int), old_n) ||
            !grow((void **)&nl->old_pj, sizeof(int), old_n) ||
            !grow((void **)&nl->old_touch, 1, old_n))
            return 0;
        for (int k = 0; k < nl->nhist; k++)
            if (!grow((void **)&nl->old_hist[k], sizeof(double), old_n))
                return 0;
        nl->old_cap = old_n;
    }
    if (old_n > 0) {
        memcpy(nl->old_pi, nl->pi, (size_t)old_n * sizeof(int));
        memcpy(nl->old_pj, nl->pj, (size_t)old_n * sizeof(int));
        memcpy(nl->old_touch, nl->touch, (size_t)old_n);
        for (int k = 0; k < nl->nhist; k++)
            memcpy(nl->old_hist[k], nl->hist[k], (size_t)old_n * sizeof(double));
    }
    return 1;
}

/* The side of the cell grid: cells at least cut wide, but no more than a
 * few per grain: a sparse box (2 grains, L = 1e6) would otherwise ask for
 * ~1e12 cells, and nc * nc overflows int.  Wider cells find the same pairs,
 * only testing more candidates; counted in long long and double so nothing
 * wraps.  Too few cells to be distinct (or L / cut not a number): 1, i.e.
 * test all pairs. */
static int grid_side(int n, double L, double cut)
{
    long long max_cells = 4LL * n;
    if (max_cells > INT_MAX)
        max_cells = INT_MAX;
    double ncd = floor(L / cut), nc_max = floor(sqrt((double)max_cells));
    while (nc_max * nc_max > (double)max_cells)   /* sqrt may round up */
        nc_max -= 1.0;
    if (ncd > nc_max)
        ncd = nc_max;
    return ncd >= 3.0 ? (int)ncd : 1;
}

static inline int cell_of(double v, double cell, int nc)
{
    int c = (int)(v / cell);
    return c < 0 ? 0 : (c >= nc ? nc - 1 : c);
}

/* The new list: for each i in order, its partners j > i within range, sorted. */
static jam_status find_pairs(jam_neighbor_list *nl, const double *x, const double *y,
                             const double *r0, double rs, double L, double skin_abs, int nc)
{
    const int n = nl->n;
    const double invL = 1.0 / L, cell = L / nc;
    if (!grow((void **)&nl->head, sizeof(int), nc * nc))
        return JAM_FAIL(JAM_ERR_NOMEM, "cell grid %dx%d", nc, nc);
    for (int c = 0; c < nc * nc; c++)
        nl->head[c] = -1;
    /* Insert in reverse so each cell lists its grains in increasing order. */
    for (int i = n - 1; i >= 0; i--) {
        int c = cell_of(y[i], cell, nc) * nc + cell_of(x[i], cell, nc);
        nl->next[i] = nl->head[c];
        nl->head[c] = i;
    }
    if (nl->ncand_cap < n) {
        if (!grow((void **)&nl->cand, sizeof(int), n))
            return JAM_FAIL(JAM_ERR_NOMEM, "candidate buffer");
        nl->ncand_cap = n;
    }
    nl->npairs = 0;
    const int span = nc == 1 ? 0 : 1;
    for (int i = 0; i < n; i++) {
        const int cx = cell_of(x[i], cell, nc), cy = cell_of(y[i], cell, nc);
        int ncand = 0;
        for (int oy = -span; oy <= span; oy++)
            for (int ox = -span; ox <= span; ox++) {
                int c = ((cy + oy + nc) % nc) * nc + (cx + ox + nc) % nc;
                for (int j = nl->head[c]; j >= 0; j = nl->next[j]) {
                    if (j <= i)
                        continue;
                    double dx = wrap_d(x[j] - x[i], L, invL);
                    double dy = wrap_d(y[j] - y[i], L, invL);
                    double rc = rs * (r0[i] + r0[j]) + skin_abs;
                    if (dx * dx + dy * dy < rc * rc)
                        nl->cand[ncand++] = j;
                }
            }
        qsort(nl->cand, (size_t)ncand, sizeof(int), cmp_int);
        for (int k = 0; k < ncand; k++)
            if (!push_pair(nl, i, nl->cand[k]))
                return JAM_FAIL(JAM_ERR_NOMEM, "pair list");
    }
    return JAM_OK;
}

/* Carry the history over from the old_n pairs kept: both lists are sorted
 * by (i, j). */
static void carry_history(jam_neighbor_list *nl, int old_n)
{
    const long n = nl->n;
    for (int a = 0, b = 0; a < old_n && b < nl->npairs;) {
        long ka = (long)nl->old_pi[a] * n + nl->old_pj[a];
        long kb = (long)nl->pi[b] * n + nl->pj[b];
        if (ka < kb)
            a++;
        else if (kb < ka)
            b++;
        else {
            nl->touch[b] = nl->old_touch[a];
            for (int k = 0; k < nl->nhist; k++)
                nl->hist[k][b] = nl->old_hist[k][a];
            a++;
            b++;
        }
    }
}

jam_status jam_neighbor_build(jam_neighbor_list *nl, const double *x, const double *y,
                           const double *r0, double rs, double r0max,
                           double L, double skin_abs)
{
    const int n = nl->n, old_n = nl->npairs;
    if (!keep_old_list(nl))
        return JAM_FAIL(JAM_ERR_NOMEM, "neighbor list copy");
    const int nc = grid_side(n, L, 2.0 * rs * r0max + skin_abs);
    jam_status st = find_pairs(nl, x, y, r0, rs, L, skin_abs, nc);
    if (st)
        return st;
    carry_history(nl, old_n);
    if (!finish_list(nl))
        return JAM_FAIL(JAM_ERR_NOMEM, "force slots for %d pairs", nl->npairs);
    memcpy(nl->x0, x, (size_t)n * sizeof *x);
    memcpy(nl->y0, y, (size_t)n * sizeof *y);
    nl->rs0 = rs;
    nl->skin_abs = skin_abs;
    nl->builds++;
    nl->rebuilt = 1;
    return JAM_OK;
}

int jam_neighbor_stale(const jam_neighbor_list *nl, const double *x, const double *y,
                    double rs, double r0max, double L)
{
    if (nl->builds == 0)
        return 1;
    double invL = 1.0 / L, dmax2 = 0.0;
    for (int i = 0; i < nl->n; i++) {
        double dx = wrap_d(x[i] - nl->x0[i], L, invL);
        double dy = wrap_d(y[i] - nl->y0[i], L, invL);
        double d2 = dx * dx + dy * dy;
        if (d2 > dmax2)
            dmax2 = d2;
    }
    /* Two grains each moved at most dmax, and each radius grew at most
     * (rs - rs0) r0max. */
    double growth = 2.0 * fabs(rs - nl->rs0) * r0max;
    return 2.0 * sqrt(dmax2) + growth >= nl->skin_abs;
}
