/* quantities.h — the one table of per-packing quantities (quantities.c),
 * in the manner of the scene's key table (src/model/scene.c): each row is
 * one quantity of a packing with its column name, unit and meaning, and the
 * tables it goes into, with its place there:
 *
 *   stats     the per-packing row of jam_extract (--tsv and /scalars/NAME,
 *             docs/FORMATS.md §2), hence realizations.tsv (§4): every row
 *             that is measured (not a distance), in table order;
 *   point     POINT.tsv / points.tsv (§3, §4): X X_se X_lo X_hi, at .point;
 *   zero      zero.tsv (§5): the p -> 0 fit X(p) = X0 + amp p^beta with the
 *             Hertz exponent .beta_hertz (linear springs: 1/2), at .zero;
 *   protocol  the protocol study's tables (src/studies/protocol_table.h):
 *             mean, s.e., difference from the reference, at .protocol, and
 *             the trend per decade (protocol_trend.h) where .trend.
 *
 * A distance to the marginal line (.of set) is measured by no column: it is
 * z - 3 - (.of) of each packing.  An .optional quantity (the counting rules
 * of n_m) may be missing from a table made before it, and may be NaN in a
 * converged realization; the others are required, and finite there.
 *
 * A new quantity is one row of the table: its column, its aggregation, its
 * extrapolation and its protocol columns follow (tests/unit/
 * test_quantity_added.c builds the library's table with one row more and finds
 * it in every table).  Where the table is laid out at compile time
 * (JAM_CS_NCOLS and the like), the count there is the shipped table's, and
 * test_quantities checks that it is. */
#ifndef JAM_QUANTITIES_H
#define JAM_QUANTITIES_H

#include <stddef.h>

/* How the value is held in jam_contact_stats (contact_stats.h). */
typedef enum {
    JAM_Q_REAL,      /* double                                             */
    JAM_Q_COUNT,     /* int, a count: a stored value must be a whole count */
    JAM_Q_INDEX,     /* long (the realization index; -1 if unknown)        */
    JAM_Q_FLAG,      /* int, 0 or 1 (stored: nonzero reads as 1)           */
    JAM_Q_DISTANCE   /* no field: z - 3 - .of, per packing                 */
} jam_quantity_kind;

typedef struct {
    const char *name;   /* column of the stats/realization tables, /scalars/NAME;
                           the quantity X of zero.tsv                          */
    const char *doc;    /* "unit, meaning" of the stats column                 */
    jam_quantity_kind kind;
    size_t at;          /* offsetof(jam_contact_stats, ...) of the value       */
    const char *of;     /* a distance: the n_m it is measured from             */
    int optional;       /* may be absent from an older table, or NaN           */
    /* points.tsv: position (1, 2, ...; 0: not aggregated) and meaning         */
    int point;
    const char *point_doc;
    /* zero.tsv: position (0: not extrapolated), Hertz exponent, meaning       */
    int zero;
    double beta_hertz;
    const char *zero_doc;
    /* protocol tables: position (0: not there), name there (NULL: .name),
     * "unit, meaning" there, and 1 where protocol_trend fits it              */
    int protocol;
    const char *protocol_name;
    const char *protocol_doc;
    int trend;
} jam_quantity;

/* The room for a table's quantities (a test table has one more row). */
#define JAM_QUANTITY_MAX 48

/* The tables the quantities go into (jam_quantities). */
typedef enum { JAM_QT_STATS, JAM_QT_POINT, JAM_QT_ZERO, JAM_QT_PROTOCOL, JAM_QT_TREND } jam_quantity_table;

/* The quantities of table T, in its column order, into Q (room for
 * JAM_QUANTITY_MAX); returns how many. */
int jam_quantities(jam_quantity_table t, const jam_quantity **q);

/* The row named NAME (NULL: none). */
const jam_quantity *jam_quantity_find(const char *name);

/* Its name in the protocol tables (.protocol_name, else .name). */
const char *jam_quantity_protocol_name(const jam_quantity *q);

/* Every row, in table order, and how many. */
const jam_quantity *jam_quantity_rows(int *n);

#endif
