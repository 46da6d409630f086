/* tsv.c — reader and atomic writer for the plain tables (see tsv.h and
 * docs/FORMATS.md section 7).
 *
 * The reader is strict on purpose: a table that does not parse exactly is a
 * bad input, and the message names the file, the line and the problem, so a
 * broken upstream step is found at once instead of turning into a wrong
 * number downstream. */
#include "tsv.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "relpath.h"

/* ---------------------------------------------------------------- reader */

/* Growable array of strings; the reader's only dynamic structure besides the
 * value array. */
typedef struct {
    char **s;
    int n, cap;
} strvec;

static int strvec_push(strvec *sv, const char *text)
{
    if (sv->n == sv->cap) {
        int cap = sv->cap ? 2 * sv->cap : 8;
        char **s = realloc(sv->s, (size_t)cap * sizeof *s);
        if (!s) return -1;
        sv->s = s;
        sv->cap = cap;
    }
    char *copy = strdup(text);
    if (!copy) return -1;
    sv->s[sv->n++] = copy;
    return 0;
}

static void strvec_free(strvec *sv)
{
    for (int i = 0; i < sv->n; i++) free(sv->s[i]);
    free(sv->s);
    sv->s = NULL;
    sv->n = sv->cap = 0;
}

/* Strip the line terminator, tolerating CRLF files written on other systems. */
static void chomp(char *line, ssize_t *len)
{
    while (*len > 0 && (line[*len - 1] == '\n' || line[*len - 1] == '\r'))
        line[--(*len)] = '\0';
}

int jam_tsv_split_tabs(char *line, char **field, int max)
{
    int n = 0;
    char *p = line;
    for (;;) {
        char *tab = strchr(p, '\t');
        if (n < max) field[n] = p;
        n++;
        if (!tab) break;
        *tab = '\0';
        p = tab + 1;
    }
    return n;
}

static int count_tabs(const char *line)
{
    int n = 0;
    for (; *line; line++)
        if (*line == '\t') n++;
    return n;
}

/* Parse one field as a double.  strtod accepts "nan", "inf", "-inf",
 * "infinity" in any case, which is exactly what the writer produces; the
 * whole field must be consumed so that "1.5x" or "" is rejected. */
static int parse_number(const char *s, double *out)
{
    if (*s == '\0') return -1;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0') return -1;
    /* ERANGE on underflow still yields a usable (denormal or zero) value;
     * overflow yields +-HUGE_VAL = inf, which we also keep: the table says
     * what it says and the consumer decides whether inf is acceptable. */
    *out = v;
    return 0;
}

static jam_status out_of_memory(const char *path, long lineno)
{
    return JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory while reading line %ld", path, lineno);
}

/* The header row into NAMES, each name non-empty and unique; *FIELD gets
 * room for the fields of one row. */
static jam_status read_header(char *line, const char *path, long lineno, strvec *names,
                              char ***field)
{
    int ncols = count_tabs(line) + 1;
    *field = malloc((size_t)ncols * sizeof **field);
    if (!*field) return out_of_memory(path, lineno);
    char **fld = *field;
    jam_tsv_split_tabs(line, fld, ncols);
    for (int c = 0; c < ncols; c++) {
        if (fld[c][0] == '\0')
            return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: header column %d has an empty name",
                            path, lineno, c + 1);
        for (int k = 0; k < c; k++)
            if (strcmp(fld[k], fld[c]) == 0)
                return JAM_FAIL(JAM_ERR_INPUT,
                                "%s:%ld: duplicate column name '%s' (columns %d and %d)",
                                path, lineno, fld[c], k + 1, c + 1);
        /* A header that parses as a number means the header row is
         * missing and we are looking at data. */
        double dummy;
        if (parse_number(fld[c], &dummy) == 0)
            return JAM_FAIL(JAM_ERR_INPUT,
                            "%s:%ld: no header row (first non-comment "
                            "line starts with numbers, e.g. '%s')",
                            path, lineno, fld[c]);
        if (strvec_push(names, fld[c])) return out_of_memory(path, lineno);
    }
    return JAM_OK;
}

/* One data row of NAMES->n numbers appended to *V, which holds NROWS rows
 * in *VCAP doubles; FIELD is the header's room for the fields. */
static jam_status read_row(char *line, char **field, const strvec *names, int nrows,
                           double **v, size_t *vcap, const char *path, long lineno)
{
    int ncols = names->n;
    int nf = count_tabs(line) + 1;
    if (nf != ncols)
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: ragged row: %d fields, header has %d columns",
                        path, lineno, nf, ncols);
    jam_tsv_split_tabs(line, field, ncols);
    size_t need = (size_t)(nrows + 1) * (size_t)ncols;
    if (need > *vcap) {
        size_t cap = *vcap ? 2 * *vcap : (size_t)ncols * 16;
        while (cap < need) cap *= 2;
        double *nv = realloc(*v, cap * sizeof *nv);
        if (!nv) return out_of_memory(path, lineno);
        *v = nv;
        *vcap = cap;
    }
    for (int c = 0; c < ncols; c++)
        if (parse_number(field[c], &(*v)[(size_t)nrows * ncols + c]))
            return JAM_FAIL(JAM_ERR_INPUT, "%s:%ld: column '%s': not a number: '%s'", path,
                            lineno, names->s[c], field[c]);
    return JAM_OK;
}

jam_status jam_tsv_table_read(const char *path, jam_tsv_table *t)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot open for reading: %s", path,
                        strerror(errno));

    jam_status st = JAM_OK;
    strvec comments = {0}, names = {0};
    double *v = NULL;
    size_t vcap = 0;
    int nrows = 0;
    char *line = NULL;
    size_t linecap = 0;
    char **field = NULL;
    long lineno = 0;
    int have_header = 0;
    ssize_t len;

    while (!st && (len = getline(&line, &linecap, f)) >= 0) {
        lineno++;
        chomp(line, &len);
        if (line[0] == '#') {
            /* Store the text after "# " (or after "#" if no space follows). */
            const char *text = line + 1;
            if (*text == ' ') text++;
            if (strvec_push(&comments, text)) st = out_of_memory(path, lineno);
        } else if (len == 0) {
            continue;               /* blank lines carry nothing (gnuplot blocks) */
        } else if (!have_header) {
            st = read_header(line, path, lineno, &names, &field);
            have_header = 1;
        } else if (!(st = read_row(line, field, &names, nrows, &v, &vcap, path, lineno))) {
            nrows++;
        }
    }
    if (!st && ferror(f))
        st = JAM_FAIL(JAM_ERR_IO, "%s: read error: %s", path, strerror(errno));
    if (!st && !have_header)
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no header row (file has %ld lines, "
                      "all comments or blank)", path, lineno);
    free(line);
    free(field);
    fclose(f);
    if (st) {
        strvec_free(&comments);
        strvec_free(&names);
        free(v);
        return st;
    }
    t->ncols = names.n;
    t->nrows = nrows;
    t->name = names.s;
    t->v = v;
    t->ncomments = comments.n;
    t->comment = comments.s;
    return JAM_OK;
}

void jam_tsv_table_free(jam_tsv_table *t)
{
    if (!t) return;
    for (int i = 0; i < t->ncols; i++) free(t->name ? t->name[i] : NULL);
    free(t->name);
    for (int i = 0; i < t->ncomments; i++) free(t->comment ? t->comment[i] : NULL);
    free(t->comment);
    free(t->v);
    memset(t, 0, sizeof *t);
}

int jam_tsv_table_col(const jam_tsv_table *t, const char *name)
{
    for (int c = 0; c < t->ncols; c++)
        if (strcmp(t->name[c], name) == 0) return c;
    return -1;
}

jam_status jam_tsv_table_require_col(const jam_tsv_table *t, const char *path,
                                 const char *name, int *col)
{
    *col = jam_tsv_table_col(t, name);
    if (*col < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: required column '%s' is missing",
                        path ? path : "(table)", name);
    return JAM_OK;
}

/* ---------------------------------------------------------------- writer */

jam_status jam_tsv_open(jam_tsv_writer *w, const char *path)
{
    memset(w, 0, sizeof *w);
    w->path = strdup(path);
    size_t n = strlen(path) + 32;
    w->tmp = malloc(n);
    if (!w->path || !w->tmp) {
        free(w->path);
        free(w->tmp);
        memset(w, 0, sizeof *w);
        return JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", path);
    }
    /* The pid makes concurrent writers of the same target (make -j races,
     * reruns) use distinct temporaries; the rename decides who wins. */
    snprintf(w->tmp, n, "%s.tmp.%ld", path, (long)getpid());
    w->f = fopen(w->tmp, "w");
    if (!w->f) {
        jam_status st = JAM_FAIL(JAM_ERR_IO, "%s: cannot create: %s", w->tmp,
                                 strerror(errno));
        free(w->path);
        free(w->tmp);
        memset(w, 0, sizeof *w);
        return st;
    }
    return JAM_OK;
}

void jam_tsv_warn(jam_tsv_writer *w, const char *tool, const char *fmt, ...)
{
    char buf[1200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    fprintf(stderr, "%s: warning: %s\n", tool, buf);
    jam_tsv_comment(w, "warning: %s", buf);
}

void jam_tsv_input(jam_tsv_writer *w, const char *key, const char *input, const char *suffix)
{
    char rel[PATH_MAX];
    jam_tsv_comment(w, "%s: %s%s", key, jam_relpath(input, w->path, rel, sizeof rel),
                    suffix);
}

void jam_tsv_comment(jam_tsv_writer *w, const char *fmt, ...)
{
    if (!w->f) return;
    /* Heap-formatted so that a long provenance line (many inputs) is never
     * silently truncated. */
    char *buf = NULL;
    va_list ap;
    va_start(ap, fmt);
    int n = vasprintf(&buf, fmt, ap);
    va_end(ap);
    if (n < 0) {
        /* Out of memory: poison the stream so that commit fails instead of
         * writing a table with a missing provenance line. */
        fclose(w->f);
        w->f = NULL;
        return;
    }
    /* A newline inside a comment would start a non-comment line and corrupt
     * the table, so every physical line gets its own "# ". */
    fputs("# ", w->f);
    for (const char *p = buf; *p; p++) {
        fputc(*p, w->f);
        if (*p == '\n' && p[1] != '\0') fputs("# ", w->f);
    }
    if (n == 0 || buf[n - 1] != '\n') fputc('\n', w->f);
    free(buf);
}

void jam_tsv_columns(jam_tsv_writer *w, int ncols, const char *const *names,
                     const char *const *docs)
{
    if (!w->f) return;
    if (docs)
        for (int c = 0; c < ncols; c++)
            if (docs[c]) fprintf(w->f, "# col %s: %s\n", names[c], docs[c]);
    for (int c = 0; c < ncols; c++)
        fprintf(w->f, "%s%s", c ? "\t" : "", names[c]);
    fputc('\n', w->f);
    w->ncols = ncols;
}

/* One value in the table's number syntax.  glibc prints a NaN with the sign
 * bit set as "-nan"; the format says "nan", and the sign of a NaN means
 * nothing, so normalise it (same inputs => same bytes). */
static void put_value(FILE *f, double x)
{
    if (isnan(x))
        fputs("nan", f);
    else if (isinf(x))
        fputs(x > 0 ? "inf" : "-inf", f);
    else
        fprintf(f, "%.10g", x);
}

void jam_tsv_row(jam_tsv_writer *w, const double *values)
{
    if (!w->f) return;
    if (w->ncols <= 0) {
        /* A row before the header is a caller bug; poison the writer so that
         * commit fails instead of writing a table without its data. */
        fclose(w->f);
        w->f = NULL;
        return;
    }
    for (int c = 0; c < w->ncols; c++) {
        if (c) fputc('\t', w->f);
        put_value(w->f, values[c]);
    }
    fputc('\n', w->f);
}

static void writer_release(jam_tsv_writer *w)
{
    free(w->path);
    free(w->tmp);
    memset(w, 0, sizeof *w);
}

jam_status jam_tsv_commit(jam_tsv_writer *w)
{
    if (!w->f) {
        /* Never opened, or poisoned by an allocation failure mid-write. */
        jam_status st = JAM_FAIL(JAM_ERR_IO, "%s: writer is not open (failed "
                                 "open or out of memory while writing)",
                                 w->path ? w->path : "(tsv)");
        if (w->tmp) unlink(w->tmp);
        writer_release(w);
        return st;
    }
    jam_status st = JAM_OK;
    /* A write error anywhere earlier is sticky in the stream, so checking
     * here catches a full disk during any row. */
    int bad = (fflush(w->f) != 0) || ferror(w->f);
    int err = errno;
    if (!bad && fsync(fileno(w->f)) != 0) { bad = 1; err = errno; }
    if (fclose(w->f) != 0 && !bad) { bad = 1; err = errno; }
    w->f = NULL;
    if (bad) {
        st = JAM_FAIL(JAM_ERR_IO, "%s: write failed: %s", w->tmp, strerror(err));
        unlink(w->tmp);
        writer_release(w);
        return st;
    }
    if (rename(w->tmp, w->path) != 0) {
        st = JAM_FAIL(JAM_ERR_IO, "%s: cannot rename to %s: %s", w->tmp,
                      w->path, strerror(errno));
        unlink(w->tmp);
        writer_release(w);
        return st;
    }
    /* fsync the directory so the rename itself survives a crash; failure
     * here is not worth failing the tool over (some filesystems refuse). */
    char *dcopy = strdup(w->path);
    if (dcopy) {
        int dfd = open(dirname(dcopy), O_RDONLY | O_DIRECTORY);
        if (dfd >= 0) {
            (void)fsync(dfd);
            close(dfd);
        }
        free(dcopy);
    }
    writer_release(w);
    return JAM_OK;
}

void jam_tsv_abort(jam_tsv_writer *w)
{
    if (!w) return;
    if (w->f) {
        fclose(w->f);
        w->f = NULL;
    }
    if (w->tmp) unlink(w->tmp);
    writer_release(w);
}
