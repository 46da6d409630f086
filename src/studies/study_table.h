/* study_table.h — the two tables of the protocol studies (make cost, make
 * damping; pipeline/cost.mk; the tool is jam_study_table): their column
 * docs, headers and rows, over scenes read by src/studies/study.h with the
 * realizations.tsv columns jam_study_table_cols.
 *
 * cost: one row per level (SERIES, SCENE, REF) and (mu, p) point of SCENE;
 *   means and s.e. of z, n_m, phi_pR over the converged realizations, cost
 *   (cpu_s, wall_s, steps) over every packing with a finish event (that time
 *   was spent), and d* columns paired by realization: X(SCENE, r) - X(REF, r)
 *   over the realizations converged in both (the cost scenes share seeds).
 * damping: one row per scene and point; means and s.e. of z, n_m, f_m,
 *   phi_pR, iso, rattler_fraction, and d* columns the difference of the means
 *   from the reference's at that point, s.e. in quadrature (unpaired).
 * Numbers are written "%.10g", NaN as "nan", each after a tab. */
#ifndef JAM_STUDY_TABLE_H
#define JAM_STUDY_TABLE_H

#include <stdio.h>

#include "study.h"

/* The realizations.tsv columns the rows read, in the order of a
 * realization's v[]: jam_study_table_cols[JAM_STUDY_TABLE_Z] = "z", ... */
enum {
    JAM_STUDY_TABLE_Z,          /* z                */
    JAM_STUDY_TABLE_N_M,        /* n_m              */
    JAM_STUDY_TABLE_PHI_PR,     /* phi_pR           */
    JAM_STUDY_TABLE_RATTLERS,   /* rattler_fraction */
    JAM_STUDY_TABLE_N_C,        /* N_c              */
    JAM_STUDY_TABLE_N_M6,       /* N_m_1e-6         */
    JAM_STUDY_TABLE_NCOLS
};
extern const char *const jam_study_table_cols[JAM_STUDY_TABLE_NCOLS];

/* The quantities a damping row summarises per point, in its column order:
 * z, n_m, f_m = N_m_1e-6 / N_c (NaN where N_c = 0), phi_pR,
 * iso = z - 3 - n_m, rattler_fraction. */
enum {
    JAM_STUDY_TABLE_Q_Z,
    JAM_STUDY_TABLE_Q_N_M,
    JAM_STUDY_TABLE_Q_F_M,
    JAM_STUDY_TABLE_Q_PHI_PR,
    JAM_STUDY_TABLE_Q_ISO,
    JAM_STUDY_TABLE_Q_RATTLERS,
    JAM_STUDY_TABLE_NQ
};

/* The "col" comment lines (without '#') and the header line (without '\n'). */
extern const char *const jam_study_table_cost_doc;
extern const char *const jam_study_table_cost_header;
extern const char *const jam_study_table_damping_doc;
extern const char *const jam_study_table_damping_header;

/* One cost row: point PT of level scene S in series SER, against the
 * reference scene REF's point RP of the same key (NULL: none, n_paired 0
 * and the d* columns NaN). */
void jam_study_table_cost_row(FILE *f, const char *ser, const jam_study_scene *s,
                              const jam_study_scene *ref, const jam_study_point *pt,
                              const jam_study_point *rp);
/* All cost rows of NA levels (series SER[a], level LV[a], reference RF[a]):
 * by series (in order of first mention), then point (ascending mu, then p,
 * over the union of the series' levels), then level in the order given, so
 * that one (series, point) curve is a run of consecutive rows.  A level's
 * point missing from its reference gives a row without pairs (the tool
 * refuses such levels before writing). */
void jam_study_table_cost_rows(FILE *f, int na, const char *const *ser, jam_study_scene *const *lv,
                               jam_study_scene *const *rf);

/* Means and s.e. (jam_study_mean_se) of the JAM_STUDY_TABLE_NQ quantities
 * over a point's converged realizations; COUNTS (may be NULL) gets
 * [n_collapsed (f_m < 0.02), n_real, n_m_min, n_m_max] (min, max NaN if
 * none converged). */
void jam_study_table_damping_summary(const jam_study_point *pt, double mean[JAM_STUDY_TABLE_NQ],
                                     double se[JAM_STUDY_TABLE_NQ], double counts[4]);
/* One damping row: point PT of scene S against the reference scene REF's
 * point RP of the same key (NULL: differences NaN; S == REF: 0). */
void jam_study_table_damping_row(FILE *f, const jam_study_scene *s, const jam_study_point *pt,
                                 const jam_study_scene *ref, const jam_study_point *rp);
/* All damping rows: every point of each LV[a], in order, against RF[a]. */
void jam_study_table_damping_rows(FILE *f, int na, jam_study_scene *const *lv,
                                  jam_study_scene *const *rf);

#endif
