/* verify.h — a target of the paper (targets.h) evaluated on a scene table
 * and judged by the verdict rule (verdict.h); the verdict table of
 * jam_verify, printed and as TSV.
 *
 * Evaluation: the compared quantity is the target's column, or A - B; its
 * error the quadrature sum of its terms, each the larger of one or two
 * columns (COL|COL2), times the Student-t factor of a count column when
 * written COL*t:NCOL; the fit's outcome column (status) decides before the
 * numbers (verdict.h).  The rows: select (targets.h).  A target whose table
 * lacks a column it names, a select 'row' on a table of several rows, an
 * extreme that matches several rows, or an outcome column holding no
 * outcome code is JAM_ERR_INPUT naming target, table and column; a table
 * that was not given or holds no row in range is NOT CHECKED, with the
 * reason.  A value missing where the fit had data is UNRESOLVED with the
 * reason its column records ("<col> mu=<mu>: ..."), else its fit's; 'all'
 * and 'wmean' judge every kept row and count those without a value
 * (paper_targets/README.md). */
#ifndef JAM_VERIFY_H
#define JAM_VERIFY_H

#include <stdio.h>

#include "status.h"
#include "targets.h"
#include "tsv.h"
#include "verdict.h"

typedef struct {
    jam_judgement j;
    char rows[200];       /* which rows it used                           */
    int shown_only;       /* the target's shown_only (targets.h)          */
} jam_verify_result;

/* One target on its table TB, read from TPATH (named in messages); TB NULL:
 * the table was not given (NOT CHECKED). */
jam_status jam_verify_evaluate(const jam_target *t, const jam_tsv_table *tb, const char *tpath,
                               jam_verify_result *res);

/* The three tables of one evaluation: the main set (paths borrowed from the
 * command line) or an --alt set (zero and muscale on another p range,
 * label and paths owned). */
#define JAM_VERIFY_MAXALT 4
typedef struct {
    const char *label, *path[JAM_NTABLES];
    int owned;             /* label and paths allocated (--alt), freed with it */
    jam_tsv_table tab[JAM_NTABLES];
    int loaded[JAM_NTABLES];
} jam_verify_tables;

/* "LABEL=ZERO.tsv,MUSCALE.tsv" into an owned set; JAM_ERR_USAGE if it is
 * not of that form. */
jam_status jam_verify_tables_parse_alt(const char *arg, jam_verify_tables *s);
/* Read every table the set names (those not named stay unloaded). */
jam_status jam_verify_tables_load(jam_verify_tables *s);
void jam_verify_tables_free(jam_verify_tables *s);

/* Every target of TL on the set: res[i] for target i. */
jam_status jam_verify_evaluate_all(const jam_target_list *tl, const jam_verify_tables *s,
                                   jam_verify_result *res);

/* The verdict table: the header line, then per target its line and, for
 * the zero and muscale targets, the values of the NALT other ranges
 * (ares[a][i]: target i on set alt[a]) as a second line, shown, not
 * counted.  A target that is not counted ends its line with "(shown, not
 * counted)" and prints no hint. */
void jam_verify_print(FILE *out, const jam_target_list *tl, const jam_verify_result *res,
                      int nalt, const jam_verify_tables *alt,
                      const jam_verify_result *const *ares);
/* The same as TSV at PATH (atomic): text columns, tab-free reasons, and
 * `counted` (yes/no) after `rows`. */
jam_status jam_verify_write_tsv(const char *path, const jam_target_list *tl,
                                const jam_verify_result *res, int nalt,
                                const jam_verify_tables *alt,
                                const jam_verify_result *const *ares);
/* The summary line "verify: N passed, M failed, K unresolved, J not
 * checked" of res[0..n-1]; count[v] the counted targets of verdict v (a
 * target shown, not counted, is in no count). */
void jam_verify_count(int n, const jam_verify_result *res, int count[4]);

#endif
