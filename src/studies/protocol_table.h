/* protocol_table.h — the tables of the protocol study (`make protocol`,
 * pipeline/protocol.mk, docs/STUDIES.md "Protocol study"; the tool is
 * jam_protocol_table): the distance to the marginal line d = z - 3 - n_m,
 * z, n_m and phi_+R of each study scene at each of its (mu, p) points, and
 * their differences from a reference scene (the default protocol) at the
 * same point.
 *
 * Each scene is its data folder DATA/<scene>: realizations.tsv
 * (docs/FORMATS.md §4) for the values, points/<pt>/stamp.txt for the
 * protocol parameters (N, omega0, drag: the same at every point of a scene),
 * events.jsonl for the CPU per packing (the last jam_simulate finish event
 * of each packing), all three through src/studies/study.h.
 *
 * Differences.  Paired (the default): the study scenes share their seeds,
 * so realization r of a variant starts from the same dilute state as
 * realization r of the reference; the difference is the mean over the
 * realizations converged in both, its error the standard error of those
 * per-realization differences.  Unpaired (scenes of different N, whose
 * packings have nothing in common): difference of the means, errors in
 * quadrature.
 *
 * The zero table: one row per scene and mu from DATA/<scene>/zero.tsv (the
 * p -> 0 extrapolation of jam_extrapolate, FORMATS.md §5), with the
 * differences from the reference (in quadrature: the fits have their own
 * errors). */
#ifndef JAM_PROTOCOL_TABLE_H
#define JAM_PROTOCOL_TABLE_H

#include "status.h"
#include "study.h"

/* the quantities of a packing: the protocol quantities of
 * src/analysis/quantities.h, in its order: d, z, n_m, phi_pR, then d by
 * every counting rule of n_m (contact_stats.h): d_e1e-8 d_e1e-6 d_e1e-4
 * d_e1e-2 d_e3e-2 d_jump = z - 3 - n_m_<rule> (NaN where the realization
 * table has no such column: made before the rules).  JAM_PROTOCOL_TABLE_NQ
 * and the column numbers below are the shipped table's (test_quantities
 * checks them); jam_protocol_table_nq() is the table's, and its name for
 * quantity q jam_protocol_table_qname(q). */
#define JAM_PROTOCOL_TABLE_NQ 10
int jam_protocol_table_nq(void);
const char *jam_protocol_table_qname(int q);
/* A main-table row: N, inv_N, omega0, damp_initial, damp_final, mu,
 * p_target, n_real, n_dropped (JAM_PROTOCOL_TABLE_NFIX columns); then per
 * quantity q its mean and standard error (NFIX + 2q, NFIX + 2q + 1);
 * n_pairs (NFIX + 2 NQ); per quantity the difference from the reference and
 * its error (NFIX + 2 NQ + 1 + 2q, ... + 1); n_real_needed; cpu_s. */
#define JAM_PROTOCOL_TABLE_NFIX 9
#define JAM_PROTOCOL_TABLE_NCOLS (JAM_PROTOCOL_TABLE_NFIX + 4 * JAM_PROTOCOL_TABLE_NQ + 3)
/* the columns of such a row by name, for the callers of
 * jam_protocol_table_point_row */
#define JAM_PROTOCOL_TABLE_COL_N_REAL 7
#define JAM_PROTOCOL_TABLE_COL_MEAN(q) (JAM_PROTOCOL_TABLE_NFIX + 2 * (q))
#define JAM_PROTOCOL_TABLE_COL_SE(q) (JAM_PROTOCOL_TABLE_NFIX + 2 * (q) + 1)
#define JAM_PROTOCOL_TABLE_COL_N_PAIRS (JAM_PROTOCOL_TABLE_NFIX + 2 * JAM_PROTOCOL_TABLE_NQ)
#define JAM_PROTOCOL_TABLE_COL_DIFF(q) (JAM_PROTOCOL_TABLE_COL_N_PAIRS + 1 + 2 * (q))
#define JAM_PROTOCOL_TABLE_COL_DIFF_SE(q) (JAM_PROTOCOL_TABLE_COL_N_PAIRS + 2 + 2 * (q))
#define JAM_PROTOCOL_TABLE_COL_NEEDED (JAM_PROTOCOL_TABLE_COL_N_PAIRS + 1 + 2 * JAM_PROTOCOL_TABLE_NQ)
#define JAM_PROTOCOL_TABLE_COL_CPU (JAM_PROTOCOL_TABLE_COL_NEEDED + 1)

typedef struct {
    const char *dir;                   /* DATA/<scene>, as given             */
    jam_study_scene st;                /* its points (src/studies/study.h)       */
    double n, omega0, damp_initial, damp_final;   /* its protocol            */
} jam_protocol_table_scene;

/* The realization columns read (x->v), those the quantities need in their
 * order (shipped table: z n_m phi_pR n_m_e1e-8 n_m_e1e-6 n_m_e1e-4 n_m_e1e-2
 * n_m_e3e-2 n_m_jump). */
#define JAM_PROTOCOL_TABLE_NV 9
/* Quantity q of a realization read by jam_protocol_table_scene_read:
 * q = 0 d = z - 3 - n_m, 1 z, 2 n_m, 3 phi_pR, 4 ... 9 d_<rule>. */
double jam_protocol_table_quantity(const jam_study_realization *x, int q);

/* DIR = DATA/NAME: the scene through study.h, its protocol from the stamps
 * (one protocol per scene: every point's stamp must agree, else
 * JAM_ERR_INPUT naming the key). */
jam_status jam_protocol_table_scene_read(const char *dir, jam_protocol_table_scene *s);
void jam_protocol_table_scene_free(jam_protocol_table_scene *s);

/* One main-table row (JAM_PROTOCOL_TABLE_NCOLS values): point PT of scene S
 * against the reference's point RP of the same key (NULL: none; the
 * differences NaN).  n_real_needed: the realizations for s.e.(d) <= TARGET
 * at the scatter measured here (at least n_real).  V, DV: scratch of at
 * least the larger realization count. */
void jam_protocol_table_point_row(const jam_protocol_table_scene *s, const jam_study_point *pt,
                                  const jam_study_point *rp, int unpaired, double target,
                                  double *v, double *dv, double *row);

/* The main table of the NS scenes SC (SC[0] the reference) into OUT,
 * atomically: one row per scene and point, ascending mu, p, N, omega0,
 * damp_final, damp_initial. */
jam_status jam_protocol_table_write(const char *out, const jam_protocol_table_scene *sc, int ns,
                                    int unpaired, double target);

/* The zero table from each SC[i].dir/zero.tsv into OUT, atomically:
 * ascending mu, then N. */
jam_status jam_protocol_table_write_zero(const char *out, const jam_protocol_table_scene *sc, int ns);

#endif
