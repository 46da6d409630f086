/* jam_tsvcat — concatenate tables with identical columns into one scene
 * table (points.tsv, realizations.tsv; docs/FORMATS.md section 4).
 *
 * Rows are sorted by the first two columns (numeric, stable), so the output
 * does not depend on the order in which Make lists the inputs' directories
 * beyond ties, and ties keep the command-line order.  --inputs LIST takes
 * the input paths from a file (white-space separated), after those of the
 * command line: a scene's realizations.tsv has one input per packing (2340 for the
 * paper grid), more than one command line holds (Make writes the list with
 * $(file ...)). */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"
#include "tsv.h"
#include "version.h"

static const char *usage_text =
    "usage: jam_tsvcat -o OUT [--inputs LIST] [IN.tsv...]\n"
    "Concatenate TSV tables that have identical columns (same names, same\n"
    "order). Rows are sorted by the first two columns, numerically and\n"
    "stably (ties keep input order; NaN sorts last). Comment lines common to\n"
    "all inputs are kept (tool: / code_version: renamed input_tool: /\n"
    "input_code_version:); one '# inputs: PATH' line per input, PATH relative\n"
    "to OUT's folder.\n"
    "  -o, --output OUT   output table (written atomically)\n"
    "  -i, --inputs LIST  more input tables: their paths in the file LIST,\n"
    "                     separated by white space, after those of the\n"
    "                     command line\n"
    "  -h, --help         this text\n"
    "exit: 0 ok, 2 usage (no input at all), 3 bad input (mismatched columns,\n"
    "      bad table, a path in LIST too long), 4 I/O error (an input or LIST\n"
    "      unreadable), 8 out of memory\n";

typedef struct {
    const double *v;
    int ncols;
} sort_ctx;

static sort_ctx g_sort;   /* qsort has no context argument in C11 */

/* NaN-last numeric order; equal keys fall back to the original index, which
 * makes qsort stable. */
static int cmp_key(double a, double b)
{
    int na = isnan(a), nb = isnan(b);
    if (na || nb) return na - nb;
    return (a > b) - (a < b);
}

static int cmp_rows(const void *pa, const void *pb)
{
    size_t ia = *(const size_t *)pa, ib = *(const size_t *)pb;
    const double *ra = g_sort.v + ia * g_sort.ncols;
    const double *rb = g_sort.v + ib * g_sort.ncols;
    int nk = g_sort.ncols < 2 ? g_sort.ncols : 2;
    for (int k = 0; k < nk; k++) {
        int c = cmp_key(ra[k], rb[k]);
        if (c) return c;
    }
    return (ia > ib) - (ia < ib);
}

static int starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

static int has_comment(const jam_tsv_table *t, const char *text)
{
    for (int i = 0; i < t->ncomments; i++)
        if (strcmp(t->comment[i], text) == 0) return 1;
    return 0;
}

/* Read the NIN inputs into T (*NREAD of them read, to be freed), each with
 * the first one's columns; *NROWS: their rows in all. */
static jam_status read_inputs(int nin, char **in, jam_tsv_table *t, int *nread, size_t *nrows)
{
    *nrows = 0;
    for (int i = 0; i < nin; i++) {
        jam_status st = jam_tsv_table_read(in[i], &t[i]);
        if (st) return st;
        (*nread)++;
        if (t[i].ncols != t[0].ncols)
            return JAM_FAIL(JAM_ERR_INPUT,
                            "%s: %d columns, but %s has %d (inputs must have "
                            "identical columns)",
                            in[i], t[i].ncols, in[0], t[0].ncols);
        for (int c = 0; c < t[0].ncols; c++)
            if (strcmp(t[i].name[c], t[0].name[c]) != 0)
                return JAM_FAIL(JAM_ERR_INPUT,
                                "%s: column %d is '%s', but in %s it is '%s' "
                                "(inputs must have identical columns)",
                                in[i], c + 1, t[i].name[c], in[0], t[0].name[c]);
        *nrows += (size_t)t[i].nrows;
    }
    return JAM_OK;
}

/* Provenance shared by every input (scene, analysis parameters, column
 * docs) is still true of the concatenation, so keep it; per-input lines
 * (their own inputs, and the ones they dropped: named relative to each
 * input's folder, so the same text in every input can still mean other
 * files) are not, so drop them. */
static void write_common_comments(jam_tsv_writer *w, const jam_tsv_table *t, int nin)
{
    for (int k = 0; k < t[0].ncomments; k++) {
        const char *c = t[0].comment[k];
        if (starts_with(c, "inputs:") || starts_with(c, "dropped:") || starts_with(c, "col "))
            continue;
        int common = 1;
        for (int i = 1; i < nin && common; i++) common = has_comment(&t[i], c);
        if (!common) continue;
        if (starts_with(c, "tool:") || starts_with(c, "code_version:"))
            jam_tsv_comment(w, "input_%s", c);
        else
            jam_tsv_comment(w, "%s", c);
    }
}

/* Column docs from the first input T (written by jam_tsv_columns so they
 * sit right above the header, as every table in the pipeline has them). */
static jam_status write_columns(jam_tsv_writer *w, const jam_tsv_table *t)
{
    const char **docs = calloc((size_t)t->ncols, sizeof *docs);
    if (!docs) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int c = 0; c < t->ncols; c++) {
        char prefix[512];
        snprintf(prefix, sizeof prefix, "col %s: ", t->name[c]);
        for (int k = 0; k < t->ncomments; k++)
            if (starts_with(t->comment[k], prefix)) {
                docs[c] = t->comment[k] + strlen(prefix);
                break;
            }
    }
    jam_tsv_columns(w, t->ncols, (const char *const *)t->name, docs);
    free(docs);
    return JAM_OK;
}

static jam_status run(const char *out, int nin, char **in)
{
    jam_status st = JAM_OK;
    jam_tsv_table *t = calloc((size_t)nin, sizeof *t);
    double *all = NULL;
    size_t *order = NULL;
    jam_tsv_writer w = {0};
    int nread = 0;
    if (!t) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");

    size_t nrows;
    if ((st = read_inputs(nin, in, t, &nread, &nrows))) goto done;

    const int ncols = t[0].ncols;
    all = malloc((nrows ? nrows : 1) * (size_t)ncols * sizeof *all);
    order = malloc((nrows ? nrows : 1) * sizeof *order);
    if (!all || !order) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory for %zu rows", nrows);
        goto done;
    }
    size_t r = 0;
    for (int i = 0; i < nin; i++) {
        memcpy(all + r * ncols, t[i].v,
               (size_t)t[i].nrows * (size_t)ncols * sizeof *all);
        r += (size_t)t[i].nrows;
    }
    for (size_t k = 0; k < nrows; k++) order[k] = k;
    g_sort.v = all;
    g_sort.ncols = ncols;
    qsort(order, nrows, sizeof *order, cmp_rows);

    st = jam_tsv_open(&w, out);
    if (st) goto done;
    jam_tsv_comment(&w, "tool: jam_tsvcat");
    jam_tsv_comment(&w, "code_version: %s", jam_code_version());
    for (int i = 0; i < nin; i++) jam_tsv_input(&w, "inputs", in[i], "");
    write_common_comments(&w, t, nin);
    if ((st = write_columns(&w, &t[0]))) goto done;
    for (size_t k = 0; k < nrows; k++) jam_tsv_row(&w, all + order[k] * ncols);
    st = jam_tsv_commit(&w);

done:
    if (st && w.tmp) jam_tsv_abort(&w);
    for (int i = 0; i < nread; i++) jam_tsv_table_free(&t[i]);
    free(t);
    free(all);
    free(order);
    return st;
}

/* The paths of the command line, then those of LIST (NULL: none), into
 * *IN (*NIN of them; the array and LIST's strings to be freed by
 * free_inputs).  LIST separates its paths by white space, as Make's
 * $(file ...) writes a list. */
static jam_status gather_inputs(int argc, char **argv, const char *list, char ***in, int *nin,
                                int *nowned)
{
    int cap = argc > 0 ? argc : 1, n = 0;
    char **v = malloc((size_t)cap * sizeof *v);
    if (!v) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int i = 0; i < argc; i++) v[n++] = argv[i];
    *in = v;
    *nin = n;
    *nowned = 0;
    if (!list) return JAM_OK;
    FILE *f = fopen(list, "r");
    if (!f) return JAM_FAIL(JAM_ERR_IO, "--inputs %s: cannot read: %s", list, strerror(errno));
    char path[4096];
    jam_status st = JAM_OK;
    while (!st && fscanf(f, "%4095s", path) == 1) {
        if (strlen(path) == sizeof path - 1) {
            st = JAM_FAIL(JAM_ERR_INPUT, "--inputs %s: a path of %zu characters or more", list,
                          sizeof path - 1);
            break;
        }
        if (n == cap) {
            cap *= 2;
            char **nv = realloc(v, (size_t)cap * sizeof *nv);
            if (!nv) { st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory"); break; }
            *in = v = nv;
        }
        if (!(v[n] = strdup(path))) { st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory"); break; }
        *nin = ++n;
        (*nowned)++;
    }
    if (!st && ferror(f)) st = JAM_FAIL(JAM_ERR_IO, "--inputs %s: read error", list);
    fclose(f);
    return st;
}

static void free_inputs(char **in, int nin, int nowned)
{
    for (int i = nin - nowned; i < nin; i++) free(in[i]);
    free(in);
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"output", required_argument, NULL, 'o'},
        {"inputs", required_argument, NULL, 'i'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *out = NULL, *list = NULL;
    int c;
    while ((c = getopt_long(argc, argv, "o:i:h", opts, NULL)) != -1) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'i': list = optarg; break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!out) {
        fprintf(stderr, "jam_tsvcat: error: missing -o OUT\n");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    char **in = NULL;
    int nin = 0, nowned = 0;
    jam_status st = gather_inputs(argc - optind, argv + optind, list, &in, &nin, &nowned);
    if (!st && nin == 0) {
        free_inputs(in, nin, nowned);
        fprintf(stderr, "jam_tsvcat: error: no input tables%s\n", list ? " (LIST is empty)" : "");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (!st) st = run(out, nin, in);
    free_inputs(in, nin, nowned);
    if (st) {
        fprintf(stderr, "jam_tsvcat: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
