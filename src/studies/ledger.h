/* ledger.h — the results ledger of a scene (docs/FORMATS.md section
 * 10): one small, exact record per finished packing, kept in the
 * repository (results/<scene>/ledger/), so that the work of a sitting
 * outlasts it.
 *
 * A record holds what the aggregation reads from the packing's statistics
 * file (contact_stats.h): the scalars of its table row, the diagnostics and
 * the analysis parameters, each under its name; the mobilisations as counts
 * on the C(m) grid of jam_aggregate (default bins); the Fig. 2a scatter
 * samples only where a figure uses the point (rounded to the 10 digits
 * scatter.tsv prints, compressed); and the packing's content checksum
 * (the sha256 of jam_packing_content's text), the point's stamp, the code
 * version, steps and CPU seconds.  A record restores a statistics file in
 * the summary form of contact_stats.h and its one-row table, which the
 * aggregation reads as it reads jam_extract's: the tables and figures are
 * the same bytes either way.
 *
 * One block file per realization (rNN.tsv: the packings of realization NN
 * of every point), one row per record, the columns named in its header (a
 * statistics column added to contact_stats.h needs no change here).  Every
 * row ends with a checksum of its text.  A malformed row, a path twice, a
 * row whose checksum disagrees or whose realization is not the block's is
 * an error naming the file, line and packing, never skipped.
 *
 * The head file LEDGER names the scene and the code that may append: pairs
 * of a code version and a simulator stamp, the first one admitted by the
 * first records, each later one by a check of re-simulated packings
 * (pipeline/ledger_check.sh). */
#ifndef JAM_LEDGER_H
#define JAM_LEDGER_H

#include <stddef.h>

#include "contact_stats.h"
#include "status.h"

#define JAM_LEDGER_FORMAT "jam-ledger 1"

typedef struct {
    char path[256];        /* the packing, relative to the scene's folder:
                              points/mu_<mu>/p_<p>/rNN.h5                 */
    char content[65];      /* sha256 (hex) of jam_packing_content's text  */
    char stamp[65];        /* the point's stamp (hex digest, as given)    */
    char code[64];         /* code version that simulated and analysed it */
    long steps;
    double cpu_s;          /* the simulator's CPU seconds (nan: unknown)  */
    jam_contact_stats st;  /* the summary form of contact_stats.h         */
    int line;              /* in its block file (0: not read from one)    */
} jam_ledger_record;

typedef struct {
    jam_ledger_record *rec;
    int n, cap;
} jam_ledger_block;

/* Read block file PATH; a missing file is an empty block when
 * MISSING_OK.  Errors (JAM_ERR_INPUT, _IO, _NOMEM) name PATH, the line and
 * the record. */
jam_status jam_ledger_block_read(const char *path, int missing_ok, jam_ledger_block *b);
/* Write B to PATH atomically (PATH.tmp.<pid>, fsync, rename). */
jam_status jam_ledger_block_write(const char *path, const jam_ledger_block *b);
void jam_ledger_block_free(jam_ledger_block *b);
/* The record of packing PATH, or NULL. */
const jam_ledger_record *jam_ledger_block_find(const jam_ledger_block *b, const char *path);
/* Append a copy of R (B takes over its arrays; R is left empty). */
jam_status jam_ledger_block_add(jam_ledger_block *b, jam_ledger_record *r);

/* The realization of packing path PATH ("points/mu_X/p_Y/rNN.h5"), or -1
 * if PATH has not that form. */
long jam_ledger_path_realization(const char *path);

/* A record from the statistics ST of a packing (jam_contact_stats_read of
 * a file jam_extract wrote, or of a restored one): counts on the default
 * grid, the scatter samples if KEEP_SCATTER.  The other fields are the
 * caller's.  JAM_ERR_NOMEM, JAM_ERR_INPUT (no samples to keep). */
jam_status jam_ledger_record_from_stats(const jam_contact_stats *st, int keep_scatter,
                                        jam_ledger_record *r);
void jam_ledger_record_free(jam_ledger_record *r);

/* Whether A and B hold the same result (content, stamp, steps, every
 * statistic, the counts, the samples; not code version or CPU): 1, else 0
 * with the first difference in WHY. */
int jam_ledger_record_same(const jam_ledger_record *a, const jam_ledger_record *b,
                           char *why, size_t size);

/* Restore the packing's statistics from R: the one-row table TSV (first)
 * and the statistics file H5, both atomically; on failure neither is left.
 * INPUT is the packing's path as jam_extract was given it (next to the
 * statistics: the files name it from their folder, as jam_extract's do). */
jam_status jam_ledger_record_restore(const jam_ledger_record *r, const char *h5,
                                     const char *tsv, const char *input);

/* The head file DIR/LEDGER. */
typedef struct {
    char scene[128];
    int n;
    struct { char code[64], simulator[65]; } admitted[64];
} jam_ledger_head;
/* A missing head is JAM_ERR_IO when !MISSING_OK, else an empty head. */
jam_status jam_ledger_head_read(const char *dir, int missing_ok, jam_ledger_head *h);
/* 1 if the pair (CODE, SIMULATOR) may append. */
int jam_ledger_head_admits(const jam_ledger_head *h, const char *code, const char *simulator);
/* Add the pair with the reason WHY and rewrite DIR/LEDGER atomically
 * (creating DIR and the head for SCENE when there is none). */
jam_status jam_ledger_head_admit(const char *dir, const char *scene, const char *code,
                                 const char *simulator, const char *why);

#endif
