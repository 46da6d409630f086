/* test_neighbor.c — the Verlet pair list (src/sim/neighbor.h): on random
 * configurations in periodic boxes 3, 2 (all pairs) and many cells wide,
 * with grains on and next to the box edges, in a sparse box, the list is
 * exactly the pairs of an O(N^2) minimum-image brute force within
 * rs (R0i + R0j) + skin, sorted by (i, j) with i < j; the padding repeats the
 * last pair; each grain's slots list its pairs in pair order; the history of
 * pairs kept over a rebuild is carried, new pairs start from zero; and
 * `stale` turns true exactly when a displacement (minimum image) reaches half
 * the skin, or the radii's growth eats the skin. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "neighbor.h"

enum { NMAX = 400 };

static uint64_t rng = 88172645463325252ULL;
static double uniform(void)   /* xorshift64, [0, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

/* The periodic image of d nearest to 0, by plain shifting. */
static double nearest_image(double d, double L)
{
    while (d > 0.5 * L) d -= L;
    while (d < -0.5 * L) d += L;
    return d;
}

typedef struct {
    int n;
    double L, rs, skin, r0max;
    double x[NMAX], y[NMAX], r0[NMAX];
} config;

static void random_config(config *c, int n, double L, double rs, double skin)
{
    c->n = n, c->L = L, c->rs = rs, c->skin = skin, c->r0max = 0;
    for (int i = 0; i < n; i++) {
        c->x[i] = L * uniform();
        c->y[i] = L * uniform();
        c->r0[i] = 0.4 + 0.2 * uniform();
        if (c->r0[i] > c->r0max) c->r0max = c->r0[i];
    }
    /* grains on the edges and a hair inside them, where the cell index and
     * the wrap are easiest to get wrong */
    const double edge[] = {0.0, 1e-12, L - 1e-12, nextafter(L, 0), 0.5 * L};
    for (int k = 0; k < 10 && k < n; k++) {
        c->x[k] = edge[k % 5];
        c->y[k] = edge[(k / 2 + 3) % 5];
    }
}

/* The list must be exactly the brute-force pairs. */
static void check_against_brute_force(const config *c, const jam_neighbor_list *nl)
{
    int p = 0;
    for (int i = 0; i < c->n; i++)
        for (int j = i + 1; j < c->n; j++) {
            double dx = nearest_image(c->x[j] - c->x[i], c->L);
            double dy = nearest_image(c->y[j] - c->y[i], c->L);
            double d = sqrt(dx * dx + dy * dy), rc = c->rs * (c->r0[i] + c->r0[j]) + c->skin;
            if (fabs(d - rc) < 1e-9)
                fail_msg("pair %d %d on the cutoff: choose another seed", i, j);
            if (d < rc) {
                if (p >= nl->npairs || nl->pi[p] != i || nl->pj[p] != j)
                    fail_msg("pair %d (%d, %d) at distance %g < %g: list has (%d, %d)", p, i, j,
                             d, rc, p < nl->npairs ? nl->pi[p] : -1,
                             p < nl->npairs ? nl->pj[p] : -1);
                p++;
            } else if (p < nl->npairs && nl->pi[p] == i && nl->pj[p] == j) {
                fail_msg("pair (%d, %d) at distance %g >= %g listed", i, j, d, rc);
            }
        }
    assert_int_equal(nl->npairs, p);
    assert_true(nl->cap >= nl->npairs + JAM_NLIST_PAD);
    for (int q = nl->npairs; q < nl->npairs + JAM_NLIST_PAD && nl->npairs > 0; q++) {
        assert_int_equal(nl->pi[q], nl->pi[nl->npairs - 1]);
        assert_int_equal(nl->pj[q], nl->pj[nl->npairs - 1]);
    }
    /* grain m's slots: p for pairs (m, .), jslot + p for pairs (., m), in pair order */
    for (int m = 0; m < c->n; m++) {
        int k = nl->adj_start[m];
        for (int q = 0; q < nl->npairs; q++) {
            if (nl->pi[q] == m) assert_int_equal(nl->adj[k++], q);
            if (nl->pj[q] == m) assert_int_equal(nl->adj[k++], nl->jslot + q);
        }
        assert_int_equal(k, nl->adj_start[m + 1]);
    }
}

static void build_and_check(int n, double L, double rs, double skin, int trials)
{
    static config c;
    for (int t = 0; t < trials; t++) {
        random_config(&c, n, L, rs, skin);
        jam_neighbor_list nl;
        assert_int_equal(jam_neighbor_init(&nl, n, 2 * (t % 2), t % 2), JAM_OK);
        assert_int_equal(jam_neighbor_build(&nl, c.x, c.y, c.r0, rs, c.r0max, L, skin), JAM_OK);
        check_against_brute_force(&c, &nl);
        assert_int_equal(nl.rebuilt, 1);
        assert_int_equal(nl.builds, 1);
        /* a rebuild after moving everything is again exact */
        for (int i = 0; i < n; i++) {
            c.x[i] = fmod(c.x[i] + 0.37 * L + 0.1 * uniform(), L);
            c.y[i] = fmod(c.y[i] + L - 0.1 * uniform(), L);
        }
        assert_int_equal(jam_neighbor_build(&nl, c.x, c.y, c.r0, rs, c.r0max, L, skin), JAM_OK);
        check_against_brute_force(&c, &nl);
        assert_int_equal(nl.builds, 2);
        jam_neighbor_free(&nl);
    }
}

/* cut = 2 rs r0max + skin <= 1.5: L = 4.6 gives 3 cells a side. */
static void test_three_cells(void **state)
{
    (void)state;
    build_and_check(30, 4.6, 1.0, 0.3, 20);
}

/* L = 4: floor(L / cut) = 2, too few to be distinct; every pair tested. */
static void test_two_cells(void **state)
{
    (void)state;
    build_and_check(20, 4.0, 1.0, 0.3, 20);
}

/* Dense, many cells (N = 400 at phi ~ 0.8), and inflated radii. */
static void test_many_cells(void **state)
{
    (void)state;
    build_and_check(400, 20.0, 1.0, 0.1, 4);
    build_and_check(400, 20.0, 1.3, 0.25, 4);
}

/* Two grains in a huge box, near each other across the edge. */
static void test_sparse_box(void **state)
{
    (void)state;
    const double L = 1e6, x[] = {0.1, L - 0.2}, y[] = {5.0, 5.5}, r0[] = {0.5, 0.5};
    jam_neighbor_list nl;
    assert_int_equal(jam_neighbor_init(&nl, 2, 0, 0), JAM_OK);
    assert_int_equal(jam_neighbor_build(&nl, x, y, r0, 1.0, 0.5, L, 0.1), JAM_OK);
    assert_int_equal(nl.npairs, 1);   /* |l| = sqrt(0.09 + 0.25) < 1.1 */
    assert_int_equal(nl.pi[0], 0);
    assert_int_equal(nl.pj[0], 1);
    jam_neighbor_free(&nl);
}

/* History double k of pair (i, j), as the test writes it. */
static double hist_value(int i, int j, int k)
{
    return 1000.0 * i + j + 0.125 * (k + 1);
}

/* Every history double a list carries (as many as the pieces declare: here
 * 1, 2 and the most there may be) survives a rebuild with its pair; new
 * pairs start at zero. */
static void test_history_carried(void **state)
{
    (void)state;
    const int counts[] = {1, 2, JAM_NLIST_HISTORY_MAX};
    for (int t = 0; t < 3; t++) {
        const int nh = counts[t];
        static config c;
        random_config(&c, 60, 8.0, 1.0, 0.3);
        jam_neighbor_list nl;
        assert_int_equal(jam_neighbor_init(&nl, c.n, nh, 1), JAM_OK);
        assert_int_equal(nl.nhist, nh);
        assert_int_equal(jam_neighbor_build(&nl, c.x, c.y, c.r0, 1.0, c.r0max, c.L, 0.3), JAM_OK);
        for (int p = 0; p < nl.npairs; p++) {
            assert_true(nl.touch[p] == 0);
            for (int k = 0; k < nh; k++) {
                assert_true(nl.hist[k][p] == 0);
                nl.hist[k][p] = hist_value(nl.pi[p], nl.pj[p], k);
            }
            nl.touch[p] = 1;
        }
        static int before[NMAX][NMAX];
        memset(before, 0, sizeof before);
        for (int p = 0; p < nl.npairs; p++) before[nl.pi[p]][nl.pj[p]] = 1;
        for (int i = 0; i < c.n; i++) c.x[i] = fmod(c.x[i] + 0.2 * uniform(), c.L);
        assert_int_equal(jam_neighbor_build(&nl, c.x, c.y, c.r0, 1.0, c.r0max, c.L, 0.3), JAM_OK);
        check_against_brute_force(&c, &nl);
        int kept = 0, fresh = 0;
        for (int p = 0; p < nl.npairs; p++) {
            int i = nl.pi[p], j = nl.pj[p];
            if (before[i][j]) {
                kept++;
                assert_true(nl.touch[p] == 1);
                for (int k = 0; k < nh; k++)
                    assert_true(nl.hist[k][p] == hist_value(i, j, k));
            } else {
                fresh++;
                assert_true(nl.touch[p] == 0);
                for (int k = 0; k < nh; k++)
                    assert_true(nl.hist[k][p] == 0);
            }
        }
        assert_true(kept > 0 && fresh > 0);   /* the move made both kinds */
        jam_neighbor_free(&nl);
    }
}

/* More history than a list holds is refused, not overrun. */
static void test_history_bound(void **state)
{
    (void)state;
    jam_neighbor_list nl;
    assert_int_equal(jam_neighbor_init(&nl, 4, JAM_NLIST_HISTORY_MAX + 1, 1), JAM_ERR_INPUT);
    jam_neighbor_free(&nl);
}

static void test_stale(void **state)
{
    (void)state;
    const double L = 10, skin = 0.3, r0max = 0.5, rs = 1.0;
    double x[] = {1, 5, 9.99}, y[] = {1, 5, 5}, r0[] = {0.5, 0.5, 0.5};
    jam_neighbor_list nl;
    assert_int_equal(jam_neighbor_init(&nl, 3, 0, 0), JAM_OK);
    assert_int_equal(jam_neighbor_stale(&nl, x, y, rs, r0max, L), 1);   /* never built */
    assert_int_equal(jam_neighbor_build(&nl, x, y, r0, rs, r0max, L, skin), JAM_OK);
    assert_int_equal(jam_neighbor_stale(&nl, x, y, rs, r0max, L), 0);
    double mx[3], my[3];
    const double frac[] = {0.499, 0.501};
    for (int k = 0; k < 2; k++) {
        memcpy(mx, x, sizeof x);
        memcpy(my, y, sizeof y);
        /* grain 1 moves frac * skin along a diagonal */
        mx[1] += frac[k] * skin / sqrt(2.0);
        my[1] -= frac[k] * skin / sqrt(2.0);
        assert_int_equal(jam_neighbor_stale(&nl, mx, my, rs, r0max, L), k);
        /* grain 2 across the edge: 9.99 -> 9.99 + d - L, by minimum image */
        memcpy(mx, x, sizeof x);
        mx[2] = x[2] + frac[k] * skin - L;
        assert_int_equal(jam_neighbor_stale(&nl, mx, y, rs, r0max, L), k);
    }
    /* growth of the radii: 2 (rs - rs0) r0max against the skin */
    assert_int_equal(jam_neighbor_stale(&nl, x, y, rs + 0.999 * skin / (2 * r0max), r0max, L), 0);
    assert_int_equal(jam_neighbor_stale(&nl, x, y, rs + 1.001 * skin / (2 * r0max), r0max, L), 1);
    assert_int_equal(jam_neighbor_stale(&nl, x, y, rs - 1.001 * skin / (2 * r0max), r0max, L), 1);
    /* growth and displacement add: each half of the skin's worth is enough together */
    memcpy(mx, x, sizeof x);
    mx[0] += 0.26 * skin;
    assert_int_equal(jam_neighbor_stale(&nl, mx, y, rs + 0.5 * skin / (2 * r0max), r0max, L), 1);
    jam_neighbor_free(&nl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_three_cells),
        cmocka_unit_test(test_two_cells),
        cmocka_unit_test(test_many_cells),
        cmocka_unit_test(test_sparse_box),
        cmocka_unit_test(test_history_carried),
        cmocka_unit_test(test_history_bound),
        cmocka_unit_test(test_stale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
