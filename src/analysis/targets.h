/* targets.h — the paper's numbers as jam_verify reads them
 * (paper_targets/targets.tsv; layout in paper_targets/README.md).
 *
 * One row per target: its name, the paper's value and tolerance, whose
 * tolerance it is (tol_by), the scene table it is read from, the column (or
 * A-B), the error terms, the outcome column of the fit, the rows it uses
 * (select) and a hint shown when it fails.  jam_targets_read parses and
 * checks every field, so that evaluation (verify.h) meets only targets that
 * make sense; a bad file is JAM_ERR_INPUT naming file, line and field. */
#ifndef JAM_TARGETS_H
#define JAM_TARGETS_H

#include "status.h"

/* The scene tables a target can be read from. */
enum { JAM_TABLE_POINTS, JAM_TABLE_ZERO, JAM_TABLE_MUSCALE, JAM_NTABLES };
/* "points", "zero", "muscale" and the options that give them to jam_verify. */
extern const char *const jam_targets_table_name[JAM_NTABLES];
extern const char *const jam_targets_table_option[JAM_NTABLES];

/* The text columns of targets.tsv, in the order of this enum. */
enum { JAM_TF_NAME, JAM_TF_VALUE, JAM_TF_TOL, JAM_TF_TOL_BY, JAM_TF_TABLE, JAM_TF_COLUMN,
       JAM_TF_ERROR, JAM_TF_STATUS, JAM_TF_SELECT, JAM_TF_WHERE, JAM_TF_HINT, JAM_TF_N };

/* select: "row" (a one-row table), "all[,mu>X...]" (every kept row must
 * agree), "wmean[,mu<=X...]" (weighted mean of the kept rows), or a list of
 * min_mu<=X, max_mu>=X, min_p<=Y, max_p>=Y (the row of the extreme mu, then
 * of the extreme p among those). */
typedef enum {
    JAM_SELECT_ROW, JAM_SELECT_ALL, JAM_SELECT_WMEAN, JAM_SELECT_EXTREME
} jam_target_select;
enum { JAM_MU_GT, JAM_MU_GE, JAM_MU_LT, JAM_MU_LE };
#define JAM_TARGET_MAXCOND 4

typedef struct {
    char *f[JAM_TF_N];     /* the fields as written                     */
    long line;             /* line number in the targets file           */
    /* the optional column `counted`: yes (0 here, also when the file has
     * no such column) or no (1: the verdict is shown, not counted, e.g.
     * marginal_line under a counting rule other than the counted one); a
     * target built in code (zeroed) is counted */
    int shown_only;
    double value, tol;
    int table;             /* JAM_TABLE_*                               */
    jam_target_select sel;
    /* JAM_SELECT_EXTREME: mu_dir = -1 smallest mu (must be <= mu_lim), +1
     * largest (must be >= mu_lim), 0 no mu choice; p_dir, p_lim likewise. */
    int mu_dir, p_dir;
    double mu_lim, p_lim;
    /* JAM_SELECT_ALL, JAM_SELECT_WMEAN: only rows whose mu meets every
     * condition (JAM_MU_* against cond_v) */
    int ncond, cond_op[JAM_TARGET_MAXCOND];
    double cond_v[JAM_TARGET_MAXCOND];
} jam_target;

typedef struct {
    jam_target *t;
    int n;
} jam_target_list;

/* Read and check the targets file; on error nothing is left allocated.
 * JAM_ERR_IO: cannot open or read; JAM_ERR_INPUT: no header row, a missing
 * header column, a row with another number of fields, an empty name, a
 * value or tol that is no number (tol must be > 0), tol_by not paper/ours,
 * an unknown table, a bad select, an empty column/error/status field, a
 * `counted` that is neither yes nor no, no targets; JAM_ERR_NOMEM. */
jam_status jam_targets_read(const char *path, jam_target_list *tl);
void jam_targets_free(jam_target_list *tl);

/* The select field into t->sel and its limits or conditions; 0 on a bad
 * token (unknown word, no number, a second mu or p choice, more than
 * JAM_TARGET_MAXCOND conditions, nothing after the comma of an extreme). */
int jam_targets_parse_select(const char *s, jam_target *t);

/* 1 if mu meets every condition of t (always for no conditions). */
int jam_targets_row_kept(const jam_target *t, double mu);

#endif
