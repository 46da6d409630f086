/* aggregate.h — the tables of one (mu, p) point over its realizations
 * (docs/FORMATS.md §3), from the statistics of point_stats.h:
 * POINT.tsv (one row: mean, standard error and bootstrap 95% interval of
 * each quantity), CM.tsv (pooled C(m), P(m)) and SC.tsv (the normalised
 * force scatter).  The inputs are listed sorted in the provenance, so that,
 * like the numbers, the bytes do not depend on the command-line order. */
#ifndef JAM_AGGREGATE_H
#define JAM_AGGREGATE_H

#include "point_stats.h"
#include "status.h"
#include "tsv.h"

/* mu p_target n_real n_dropped, then X X_se X_lo X_hi per quantity (in the
 * shipped table: JAM_AGGREGATE_NPOINT columns; a point's: 4 + 4 nx). */
enum { JAM_AGGREGATE_NPOINT = 4 + 4 * JAM_PS_NX };

/* Each table on an open writer: provenance (the N inputs IN, the dropped
 * ones, the analysis parameters), columns, rows. */
void jam_aggregate_write_point(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt,
                               const jam_point_stats_params *par);
void jam_aggregate_write_cm(jam_tsv_writer *w, int n, char **in, const jam_point_stats *pt);
void jam_aggregate_write_scatter(jam_tsv_writer *w, int n, char **in,
                                 const jam_point_stats *pt);

/* Aggregate the N stats files INPUTS into PT (the caller frees it) and
 * write OUT, and CM, SC where not NULL: all are committed, or none is left
 * (an error after some commits removes them).  The errors of
 * jam_point_stats_aggregate, JAM_ERR_IO, JAM_ERR_NOMEM; PT is freed then. */
jam_status jam_aggregate_run(const char *out, const char *cm, const char *sc, int n,
                             char *const *inputs, const jam_point_stats_params *par,
                             jam_point_stats *pt);

#endif
