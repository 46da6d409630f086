/* quantities.c — the table of per-packing quantities (quantities.h): one
 * row per quantity, in the column order of the per-packing stats row
 * (docs/FORMATS.md §2); the other tables place a quantity by its position
 * there (.point, .zero, .protocol).  The texts are those the tables print,
 * so a change here is a change of the published tables' bytes. */
#include "quantities.h"

#include <stddef.h>
#include <string.h>

#include "contact_stats.h"

#define AT(field) offsetof(jam_contact_stats, field)
#define THIRD (1.0 / 3)

/* A counting rule of n_m (contact_stats.h): the fraction counting m >= 1 -
 * EPS, at rule index K; EXTRA ends its docs. */
#define RULE(eps, k, extra)                                                          \
    {.name = "n_m_e" eps, .doc = "1, n_m by the rule m >= 1 - " eps ": N_m_" eps " / N_i" extra, \
     .kind = JAM_Q_REAL, .at = AT(n_m_rule[k]), .optional = 1,                       \
     .point = 7 + (k), .point_doc = "1, n_m counting m >= 1 - " eps extra,            \
     .zero = 6 + (k), .beta_hertz = THIRD, .zero_doc = "n_m counting m >= 1 - " eps}
#define COUNTED " (the counted rule at the default nm_eps)"
/* The count N_m of network contacts with m >= 1 - EPS (contact_stats.h's
 * tolerance POS). */
#define COUNT(eps, pos)                                                            \
    {.name = "N_m_" eps, .kind = JAM_Q_COUNT, .at = AT(n_m_count[pos]),             \
     .doc = "1, network contacts with m >= 1 - " eps " (0 if mu = 0)"}
/* The distance to the marginal line by counting rule RULE (index POS):
 * z - 3 - n_m_RULE per packing, "d_RULE" in the protocol tables; PDOC ends
 * its doc there. */
#define DISTANCE(rule, pos, pdoc)                                                  \
    {.name = "dml_" rule, .kind = JAM_Q_DISTANCE, .of = "n_m_" rule, .optional = 1,  \
     .zero = 12 + (pos), .beta_hertz = THIRD, .zero_doc = "z - 3 - n_m_" rule ", per packing", \
     .protocol = 5 + (pos), .protocol_name = "d_" rule,                             \
     .protocol_doc = "1, z - 3 - n_m_" rule pdoc}

static const jam_quantity TABLE[] = {
    {.name = "mu", .doc = "1, Coulomb friction coefficient", .kind = JAM_Q_REAL, .at = AT(mu)},
    {.name = "p_target", .doc = "E<d>, target pressure p/(E<d>) of the packing",
     .kind = JAM_Q_REAL, .at = AT(p_target)},
    {.name = "realization", .doc = "1, realization index (-1 if unknown)",
     .kind = JAM_Q_INDEX, .at = AT(realization)},
    {.name = "converged", .doc = "1, 1 if the packing met its stopping rule, 0 if it ran to its cap",
     .kind = JAM_Q_FLAG, .at = AT(converged)},
    {.name = "N", .doc = "1, particles", .kind = JAM_Q_COUNT, .at = AT(n)},
    {.name = "N_i", .doc = "1, interacting particles N_i (N minus rattlers)",
     .kind = JAM_Q_COUNT, .at = AT(n_i)},
    {.name = "N_c", .doc = "1, network contacts N_c: unbroken contacts between non-rattlers",
     .kind = JAM_Q_COUNT, .at = AT(n_c)},
    {.name = "N_rattlers",
     .doc = "1, rattlers N - N_i (iterative removal, fewer than z_min contacts)",
     .kind = JAM_Q_COUNT, .at = AT(n_rattlers)},
    {.name = "z", .doc = "1, contact number z = 2 N_c / N_i", .kind = JAM_Q_REAL, .at = AT(z),
     .point = 1, .point_doc = "1, contact number 2 N_c / N_i",
     .zero = 1, .beta_hertz = THIRD, .zero_doc = "contact number of the rattler-free network",
     .protocol = 2, .protocol_doc = "1, contact number of the rattler-free network", .trend = 1},
    {.name = "n_m",
     .doc = "1, fully mobilised contacts per interacting particle N_m/N_i "
            "(m >= 1 - nm_eps, nm_eps = 1e-6 unless the stats file says otherwise)",
     .kind = JAM_Q_REAL, .at = AT(n_m),
     .point = 2, .point_doc = "1, fully mobilised contacts per interacting particle N_m/N_i",
     .zero = 2, .beta_hertz = THIRD, .zero_doc = "fully mobilised contacts per non-rattler",
     .protocol = 3, .protocol_doc = "1, fully mobilised contacts per non-rattler (N_m/N_i)",
     .trend = 1},
    {.name = "rattler_fraction", .doc = "1, rattler fraction 1 - N_i/N", .kind = JAM_Q_REAL,
     .at = AT(rattler_fraction), .point = 5, .point_doc = "1, rattler fraction 1 - N_i/N"},
    {.name = "phi_pR", .doc = "1, packing fraction with rattlers sum_all pi R^2 / L^2",
     .kind = JAM_Q_REAL, .at = AT(phi_pR),
     .point = 3, .point_doc = "1, packing fraction with rattlers",
     .zero = 3, .beta_hertz = 2 * THIRD, .zero_doc = "packing fraction, rattlers included",
     .protocol = 4, .protocol_doc = "1, packing fraction, rattlers included", .trend = 1},
    {.name = "phi_mR",
     .doc = "1, packing fraction without rattlers sum_non-rattlers pi R^2 / L^2",
     .kind = JAM_Q_REAL, .at = AT(phi_mR),
     .point = 4, .point_doc = "1, packing fraction without rattlers",
     .zero = 4, .beta_hertz = THIRD, .zero_doc = "packing fraction, rattlers excluded"},
    {.name = "pressure", .doc = "E<d>, measured pressure sum |l| F_n / (2 L^2)",
     .kind = JAM_Q_REAL, .at = AT(pressure), .point = 6, .point_doc = "E<d>, measured pressure"},
    {.name = "mean_fn", .doc = "E<d>^2, mean normal force <F_n> over the N_c network contacts",
     .kind = JAM_Q_REAL, .at = AT(mean_fn)},
    {.name = "N_m_1e-8", .kind = JAM_Q_COUNT, .at = AT(n_m_count[0]),
     .doc = "1, network contacts with m = |F_t|/(mu F_n) >= 1 - 1e-8 (0 if mu = 0)"},
    COUNT("1e-6", 1),
    COUNT("1e-4", 2),
    COUNT("1e-2", 3),
    COUNT("3e-2", 4),
    RULE("1e-8", 0, ""),
    RULE("1e-6", 1, COUNTED),
    RULE("1e-4", 2, ""),
    RULE("1e-2", 3, ""),
    RULE("3e-2", 4, ""),
    {.name = "n_m_jump", .doc = "1, n_m by the extrapolated jump: (z/2) jump (nan where jump is)",
     .kind = JAM_Q_REAL, .at = AT(n_m_rule[JAM_CS_RULE_JUMP]), .optional = 1,
     .point = 12, .point_doc = "1, n_m by the extrapolated jump of C(m) at m = 1, (z/2) jump "
                               "(nan if any realization's jump is)",
     .zero = 11, .beta_hertz = THIRD, .zero_doc = "n_m by the extrapolated jump of C(m) at m = 1"},
    {.name = "jump",
     .doc = "1, jump of C(m) at m = 1: 1 - C_fit(1-), C_fit the least-squares line through C on "
            "the grid m = 0.2, 0.205, ..., 0.9 (nan at mu = 0 or with < 10 contacts there)",
     .kind = JAM_Q_REAL, .at = AT(jump)},
    /* the distances to the marginal line z = 3 + n_m (docs/MODEL.md): every
     * one goes to 0 as z does */
    {.name = "dml", .kind = JAM_Q_DISTANCE, .of = "n_m",
     .zero = 5, .beta_hertz = THIRD, .zero_doc = "distance to the marginal line z - 3 - n_m, per packing",
     .protocol = 1, .protocol_name = "d",
     .protocol_doc = "1, distance to the marginal line z - 3 - n_m (per packing)", .trend = 1},
    DISTANCE("e1e-8", 0, " (per packing; nan for tables made before the counting rules)"),
    DISTANCE("e1e-6", 1, " (per packing; d at the default nm_eps)"),
    DISTANCE("e1e-4", 2, " (per packing)"),
    DISTANCE("e1e-2", 3, " (per packing)"),
    DISTANCE("e3e-2", 4, " (per packing)"),
    {.name = "dml_jump", .kind = JAM_Q_DISTANCE, .of = "n_m_jump", .optional = 1,
     .zero = 17, .beta_hertz = THIRD, .zero_doc = "z - 3 - n_m_jump, per packing",
     .protocol = 10, .protocol_name = "d_jump",
     .protocol_doc = "1, z - 3 - n_m_jump, n_m by the extrapolated jump of C(m) (per packing)"},
#ifdef JAM_QUANTITIES_TEST_ROWS
    /* a test build's extra rows (tests/unit/test_quantity_added.c) */
#include JAM_QUANTITIES_TEST_ROWS
#endif
};
#define NROWS ((int)(sizeof TABLE / sizeof *TABLE))
_Static_assert(NROWS <= JAM_QUANTITY_MAX, "room for every quantity");

const jam_quantity *jam_quantity_rows(int *n)
{
    *n = NROWS;
    return TABLE;
}

const jam_quantity *jam_quantity_find(const char *name)
{
    for (int k = 0; k < NROWS; k++)
        if (strcmp(TABLE[k].name, name) == 0)
            return &TABLE[k];
    return NULL;
}

const char *jam_quantity_protocol_name(const jam_quantity *q)
{
    return q->protocol_name ? q->protocol_name : q->name;
}

/* A row's position in table T (0: not in it). */
static int position(const jam_quantity *q, jam_quantity_table t, int stats_rank)
{
    switch (t) {
    case JAM_QT_STATS: return q->kind == JAM_Q_DISTANCE ? 0 : stats_rank;
    case JAM_QT_POINT: return q->point;
    case JAM_QT_ZERO: return q->zero;
    case JAM_QT_PROTOCOL: return q->protocol;
    case JAM_QT_TREND: return q->trend ? q->protocol : 0;
    }
    return 0;
}

int jam_quantities(jam_quantity_table t, const jam_quantity **q)
{
    /* positions may leave gaps (the trend takes some protocol columns):
     * the order is by position, ties by table order */
    int n = 0, rank = 0;
    int pos[JAM_QUANTITY_MAX];
    for (int k = 0; k < NROWS; k++) {
        rank += TABLE[k].kind != JAM_Q_DISTANCE;
        int p = position(&TABLE[k], t, rank);
        if (p <= 0)
            continue;
        int i = n++;
        while (i > 0 && pos[i - 1] > p) {
            pos[i] = pos[i - 1];
            q[i] = q[i - 1];
            i--;
        }
        pos[i] = p;
        q[i] = &TABLE[k];
    }
    return n;
}
