/* tsv.h — the plain tables that tools exchange and gnuplot reads.
 *
 * Layout (see docs/FORMATS.md):
 *   # key: value            provenance lines (tool, code version, scene, inputs)
 *   # col NAME: unit, meaning   one per column
 *   NAME1<TAB>NAME2...      exactly one header row with the column names
 *   v11<TAB>v12...          numeric rows, "%.10g" (NaN written as "nan")
 * No dates, so the same inputs give the same bytes. */
#ifndef JAM_TSV_H
#define JAM_TSV_H

#include <stdio.h>

#include "status.h"

typedef struct {
    int ncols, nrows;
    char **name;           /* ncols column names                        */
    double *v;             /* nrows * ncols values, row-major           */
    int ncomments;
    char **comment;        /* '#' lines without the leading "# "        */
} jam_tsv_table;

jam_status jam_tsv_table_read(const char *path, jam_tsv_table *t);
/* Split `line` in place at tabs into at most `max` fields; returns the number
 * of fields found (may exceed max, in which case only max are stored). */
int jam_tsv_split_tabs(char *line, char **field, int max);
void jam_tsv_table_free(jam_tsv_table *t);
int jam_tsv_table_col(const jam_tsv_table *t, const char *name);   /* -1 if absent */
/* Like jam_tsv_table_col, but a missing column is JAM_ERR_INPUT naming `path`
 * (may be NULL) and the column. */
jam_status jam_tsv_table_require_col(const jam_tsv_table *t, const char *path,
                                 const char *name, int *col);
static inline double jam_tsv_table_get(const jam_tsv_table *t, int row, int col)
{
    return t->v[(size_t)row * t->ncols + col];
}

/* Writer: open PATH.tmp.<pid>; jam_tsv_commit fsyncs and renames into place,
 * jam_tsv_abort unlinks the temporary. */
typedef struct {
    FILE *f;
    char *path, *tmp;
    int ncols;
} jam_tsv_writer;

jam_status jam_tsv_open(jam_tsv_writer *w, const char *path);
void jam_tsv_comment(jam_tsv_writer *w, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* "# KEY: PATH" naming an input (KEY "inputs", "dropped", ...) relative to
 * the table's own folder (relpath.h), so that where the data folder lies
 * does not change the bytes; SUFFIX (may be "") follows the path. */
void jam_tsv_input(jam_tsv_writer *w, const char *key, const char *input, const char *suffix);
/* A warning that travels with the data: "TOOL: warning: ..." on stderr and
 * "# warning: ..." among the table's comments. */
void jam_tsv_warn(jam_tsv_writer *w, const char *tool, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Column doc lines then the header row; names and docs are parallel arrays. */
void jam_tsv_columns(jam_tsv_writer *w, int ncols, const char *const *names,
                     const char *const *docs);
void jam_tsv_row(jam_tsv_writer *w, const double *values);
jam_status jam_tsv_commit(jam_tsv_writer *w);
void jam_tsv_abort(jam_tsv_writer *w);

#endif
