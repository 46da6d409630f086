/* ledger.c — the results ledger: block files, records, the head file
 * (ledger.h; docs/FORMATS.md section 10). */
#include "ledger.h"

#include <errno.h>
#include <limits.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <zlib.h>

#include "atomic_file.h"
#include "point_stats.h"
#include "relpath.h"
#include "strhash.h"
#include "tsv.h"

/* ---- columns ------------------------------------------------------------ */

/* The fixed columns, then a:<analysis parameter>, s:<statistics column>,
 * d:<diagnostic>, then the jump's NaN reason (the one string diagnostic),
 * the counts, the samples and the row's checksum. */
enum { C_PATH, C_CONTENT, C_STAMP, C_CODE, C_STEPS, C_CPU, N_FIXED };
static const char *const fixed_name[N_FIXED] = {"path", "content_sha256", "stamp",
                                                "code_version", "steps", "cpu_s"};
#define N_PAR 5
static const char *const par_name[N_PAR] = {"weak_cut", "z_min", "nm_eps", "iso_tol",
                                            "mobilisation_defined"};
/* All numbers of a record in column order (a:, s:, d:). */
enum { N_NUM = N_PAR + JAM_CS_NCOLS + JAM_CS_NDIAG };
enum { C_REASON = N_FIXED + N_NUM, C_COUNTS, C_SCATTER, C_CHECK, N_COLS };

/* Column k of this code's rows, as the header names it. */
static void col_name(int k, char *buf, size_t size)
{
    if (k < N_FIXED)
        snprintf(buf, size, "%s", fixed_name[k]);
    else if ((k -= N_FIXED) < N_PAR)
        snprintf(buf, size, "a:%s", par_name[k]);
    else if ((k -= N_PAR) < JAM_CS_NCOLS)
        snprintf(buf, size, "s:%s", jam_contact_stats_col_name(k));
    else if ((k -= JAM_CS_NCOLS) < JAM_CS_NDIAG)
        snprintf(buf, size, "d:%s", jam_contact_stats_diag_name[k]);
    else
        snprintf(buf, size, "%s", (const char *const[]){"d:" JAM_CS_DIAG_JUMP_REASON, "m_count",
                                                        "scatter", "check"}[k - JAM_CS_NDIAG]);
}

static void par_values(const jam_contact_stats *st, double v[N_PAR])
{
    double p[N_PAR] = {st->par.weak_cut, st->par.z_min, st->par.nm_eps, st->par.iso_tol,
                       st->mobilisation_defined};
    memcpy(v, p, sizeof p);
}

static void set_par(jam_contact_stats *st, const double v[N_PAR])
{
    st->par.weak_cut = v[0];
    st->par.z_min = (int)v[1];
    st->par.nm_eps = v[2];
    st->par.iso_tol = v[3];
    st->mobilisation_defined = (int)v[4];
}

static void numbers(const jam_contact_stats *st, double v[N_NUM])
{
    par_values(st, v);
    jam_contact_stats_row(st, v + N_PAR);
    jam_contact_stats_diag(st, v + N_PAR + JAM_CS_NCOLS);
}

/* ---- small codecs ------------------------------------------------------- */

/* The shortest %.Ng that reads back as the same double. */
static void fmt_exact(char *buf, size_t size, double x)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, x);
        if (isnan(x) || strtod(buf, NULL) == x)
            return;
    }
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return *s && !*end && errno != ERANGE;
}

static const char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static char *base64_encode(const unsigned char *in, size_t n)
{
    char *out = malloc(4 * ((n + 2) / 3) + 1), *o = out;
    if (!out)
        return NULL;
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)in[i] << 16 | (i + 1 < n ? (unsigned)in[i + 1] << 8 : 0) |
                     (i + 2 < n ? in[i + 2] : 0);
        *o++ = b64[v >> 18 & 63];
        *o++ = b64[v >> 12 & 63];
        *o++ = i + 1 < n ? b64[v >> 6 & 63] : '=';
        *o++ = i + 2 < n ? b64[v & 63] : '=';
    }
    *o = '\0';
    return out;
}

/* Decoded length in *n; NULL on a character outside the alphabet or a bad
 * length (or out of memory: *n = 0 then). */
static unsigned char *base64_decode(const char *in, size_t *n)
{
    size_t len = strlen(in);
    *n = 1;
    if (len % 4)
        return NULL;
    unsigned char *out = malloc(len / 4 * 3 + 1);
    if (!out) {
        *n = 0;
        return NULL;
    }
    size_t o = 0;
    for (size_t i = 0; i < len; i += 4) {
        unsigned v = 0;
        int pad = 0;
        for (int k = 0; k < 4; k++) {
            const char *p = in[i + k] ? strchr(b64, in[i + k]) : NULL;
            if (in[i + k] == '=' && i + 4 == len && k >= 2) {
                pad++;
                v <<= 6;
                continue;
            }
            if (!p || pad) {
                free(out);
                return NULL;
            }
            v = v << 6 | (unsigned)(p - b64);
        }
        out[o++] = (unsigned char)(v >> 16);
        if (pad < 2)
            out[o++] = (unsigned char)(v >> 8);
        if (pad < 1)
            out[o++] = (unsigned char)v;
    }
    *n = o;
    return out;
}

/* ---- records ------------------------------------------------------------ */

void jam_ledger_record_free(jam_ledger_record *r)
{
    jam_contact_stats_free(&r->st);
    memset(r, 0, sizeof *r);
}

long jam_ledger_path_realization(const char *path)
{
    const char *r = strrchr(path, '/');
    char tail[8];
    int len;
    long v;
    if (strncmp(path, "points/mu_", 10) || !r || !strstr(path, "/p_") ||
        sscanf(r, "/r%ld%7s%n", &v, tail, &len) != 2 || strcmp(tail, ".h5") ||
        (size_t)len != strlen(r) || v < 0 || strlen(r) < 6)
        return -1;
    return v;
}

jam_status jam_ledger_record_from_stats(const jam_contact_stats *st, int keep_scatter,
                                        jam_ledger_record *r)
{
    jam_contact_stats *o = &r->st;
    memset(o, 0, sizeof *o);
    /* the scalars, diagnostics and parameters, through their named rows */
    double v[N_NUM];
    numbers(st, v);
    set_par(o, v);
    jam_status s = jam_contact_stats_set_row(o, v + N_PAR);
    if (s)
        return s;
    jam_contact_stats_set_diag(o, v + N_PAR + JAM_CS_NCOLS);
    memcpy(o->jump_why, st->jump_why, sizeof o->jump_why);
    o->m_count_bins = JAM_PS_DEFAULT_BINS;
    o->m_count = calloc(JAM_PS_DEFAULT_BINS + 1, sizeof *o->m_count);
    if (!o->m_count)
        return JAM_FAIL(JAM_ERR_NOMEM, "mobilisation counts");
    if (st->m_count) {
        if (st->m_count_bins != JAM_PS_DEFAULT_BINS)
            return JAM_FAIL(JAM_ERR_INPUT, "statistics hold counts in %d bins, the ledger "
                            "keeps %d", st->m_count_bins, JAM_PS_DEFAULT_BINS);
        memcpy(o->m_count, st->m_count, (JAM_PS_DEFAULT_BINS + 1) * sizeof *o->m_count);
    } else if (st->mobilisation_defined) {
        /* the aggregation's own grid and binning (point_stats.c) */
        gsl_histogram *h;
        if ((s = jam_contact_stats_mhist_alloc(JAM_PS_DEFAULT_BINS, st->par.nm_eps, &h)))
            return s;
        jam_contact_stats_mhist_add(h, st->m, st->n_c);
        for (int k = 0; k <= JAM_PS_DEFAULT_BINS; k++)
            o->m_count[k] = gsl_histogram_get(h, (size_t)k);
        gsl_histogram_free(h);
    }
    if (!keep_scatter)
        return JAM_OK;
    if (!st->fn_norm)
        return JAM_FAIL(JAM_ERR_INPUT, "no scatter samples to keep (statistics restored "
                        "from a record without them)");
    size_t m1 = (size_t)(st->n_c > 0 ? st->n_c : 1);
    o->fn_norm = malloc(m1 * sizeof *o->fn_norm);
    o->ft_mu_norm = malloc(m1 * sizeof *o->ft_mu_norm);
    if (!o->fn_norm || !o->ft_mu_norm)
        return JAM_FAIL(JAM_ERR_NOMEM, "scatter samples");
    /* rounded to the digits scatter.tsv prints: the table is the same */
    for (int c = 0; c < st->n_c; c++) {
        char buf[40];
        snprintf(buf, sizeof buf, "%.10g", st->fn_norm[c]);
        o->fn_norm[c] = strtod(buf, NULL);
        snprintf(buf, sizeof buf, "%.10g", st->ft_mu_norm[c]);
        o->ft_mu_norm[c] = strtod(buf, NULL);
    }
    return JAM_OK;
}

static int same_num(double a, double b) { return a == b || (isnan(a) && isnan(b)); }

int jam_ledger_record_same(const jam_ledger_record *a, const jam_ledger_record *b,
                           char *why, size_t size)
{
    double va[N_NUM], vb[N_NUM];
    char name[80];
    if (strcmp(a->content, b->content)) {
        snprintf(why, size, "packing content %.16s... differs from %.16s...", a->content,
                 b->content);
        return 0;
    }
    if (strcmp(a->stamp, b->stamp)) {
        snprintf(why, size, "point stamp %s differs from %s", a->stamp, b->stamp);
        return 0;
    }
    if (a->steps != b->steps) {
        snprintf(why, size, "steps %ld differ from %ld", a->steps, b->steps);
        return 0;
    }
    numbers(&a->st, va);
    numbers(&b->st, vb);
    for (int k = 0; k < N_NUM; k++)
        if (!same_num(va[k], vb[k])) {
            col_name(N_FIXED + k, name, sizeof name);
            snprintf(why, size, "%s = %.17g differs from %.17g", name, va[k], vb[k]);
            return 0;
        }
    if (strcmp(a->st.jump_why, b->st.jump_why)) {
        snprintf(why, size, "jump reason '%s' differs from '%s'", a->st.jump_why,
                 b->st.jump_why);
        return 0;
    }
    for (int k = 0; k <= a->st.m_count_bins; k++)
        if (a->st.m_count[k] != b->st.m_count[k]) {
            snprintf(why, size, "m_count bin %d: %.0f differs from %.0f", k,
                     a->st.m_count[k], b->st.m_count[k]);
            return 0;
        }
    if (!a->st.fn_norm != !b->st.fn_norm) {
        snprintf(why, size, "scatter samples kept in one record only");
        return 0;
    }
    for (int c = 0; a->st.fn_norm && c < a->st.n_c; c++)
        if (!same_num(a->st.fn_norm[c], b->st.fn_norm[c]) ||
            !same_num(a->st.ft_mu_norm[c], b->st.ft_mu_norm[c])) {
            snprintf(why, size, "scatter sample %d differs", c);
            return 0;
        }
    return 1;
}

jam_status jam_ledger_record_restore(const jam_ledger_record *r, const char *h5,
                                     const char *tsv, const char *input)
{
    /* the table first, the statistics file (the Make target) last, as
     * jam_extract does: a failure never leaves the target without it */
    jam_status s = jam_contact_stats_write_tsv(tsv, input, r->code, &r->st);
    if (s)
        return s;
    char rel[PATH_MAX];
    if ((s = jam_contact_stats_write(h5, &r->st, jam_relpath(input, h5, rel, sizeof rel))) != JAM_OK)
        unlink(tsv);
    return s;
}

/* ---- the samples' field --------------------------------------------------- */

/* "-" or "z<length>:<base64 of the zlib-compressed text>", the text one
 * "fn<TAB>ft_mu" line per contact at %.10g. */
static char *scatter_encode(const jam_contact_stats *st)
{
    if (!st->fn_norm)
        return strdup("-");
    size_t cap = (size_t)st->n_c * 64 + 1, len = 0;
    char *text = malloc(cap);
    if (!text)
        return NULL;
    for (int c = 0; c < st->n_c; c++)
        len += (size_t)snprintf(text + len, cap - len, "%.10g\t%.10g\n", st->fn_norm[c],
                                st->ft_mu_norm[c]);
    uLongf zlen = compressBound(len);
    unsigned char *z = malloc(zlen);
    char *b = NULL, *out = NULL;
    if (z && compress2(z, &zlen, (const Bytef *)text, len, 9) == Z_OK &&
        (b = base64_encode(z, zlen)) != NULL &&
        (out = malloc(strlen(b) + 32)) != NULL)
        sprintf(out, "z%zu:%s", len, b);
    free(text);
    free(z);
    free(b);
    return out;
}

static jam_status scatter_decode(const char *field, jam_contact_stats *st)
{
    if (!strcmp(field, "-"))
        return JAM_OK;
    unsigned long len;
    int off = 0;
    if (sscanf(field, "z%lu:%n", &len, &off) != 1 || off == 0 || len > (1ul << 30))
        return JAM_FAIL(JAM_ERR_INPUT, "scatter field is neither '-' nor z<length>:<base64>");
    size_t zn;
    unsigned char *z = base64_decode(field + off, &zn);
    if (!z)
        return zn ? JAM_FAIL(JAM_ERR_INPUT, "scatter field: bad base64")
                  : JAM_FAIL(JAM_ERR_NOMEM, "scatter field");
    char *text = malloc(len + 1);
    uLongf got = len;
    int zs = text ? uncompress((Bytef *)text, &got, z, zn) : Z_MEM_ERROR;
    free(z);
    if (zs != Z_OK || got != len) {
        free(text);
        return zs == Z_MEM_ERROR ? JAM_FAIL(JAM_ERR_NOMEM, "scatter field")
                                 : JAM_FAIL(JAM_ERR_INPUT, "scatter field: not the zlib "
                                            "stream of %lu bytes it announces", len);
    }
    text[len] = '\0';
    size_t m1 = (size_t)(st->n_c > 0 ? st->n_c : 1);
    st->fn_norm = malloc(m1 * sizeof *st->fn_norm);
    st->ft_mu_norm = malloc(m1 * sizeof *st->ft_mu_norm);
    if (!st->fn_norm || !st->ft_mu_norm) {
        free(text);
        return JAM_FAIL(JAM_ERR_NOMEM, "scatter samples");
    }
    char *p = text;
    int c = 0;
    for (; c < st->n_c && *p; c++) {
        char *e1, *e2;
        st->fn_norm[c] = strtod(p, &e1);
        st->ft_mu_norm[c] = strtod(e1, &e2);
        if (e1 == p || *e1 != '\t' || e2 == e1 + 1 || *e2 != '\n')
            break;
        p = e2 + 1;
    }
    int ok = c == st->n_c && !*p;
    free(text);
    return ok ? JAM_OK : JAM_FAIL(JAM_ERR_INPUT, "scatter field: not %d lines 'fn<TAB>ft_mu' "
                                  "(N_c)", st->n_c);
}

/* ---- block files ---------------------------------------------------------- */

void jam_ledger_block_free(jam_ledger_block *b)
{
    for (int i = 0; i < b->n; i++)
        jam_ledger_record_free(&b->rec[i]);
    free(b->rec);
    memset(b, 0, sizeof *b);
}

const jam_ledger_record *jam_ledger_block_find(const jam_ledger_block *b, const char *path)
{
    for (int i = 0; i < b->n; i++)
        if (!strcmp(b->rec[i].path, path))
            return &b->rec[i];
    return NULL;
}

jam_status jam_ledger_block_add(jam_ledger_block *b, jam_ledger_record *r)
{
    if (b->n == b->cap) {
        int cap = b->cap ? 2 * b->cap : 16;
        jam_ledger_record *n = realloc(b->rec, (size_t)cap * sizeof *n);
        if (!n)
            return JAM_FAIL(JAM_ERR_NOMEM, "ledger block of %d records", cap);
        b->rec = n;
        b->cap = cap;
    }
    b->rec[b->n++] = *r;
    memset(r, 0, sizeof *r);
    return JAM_OK;
}

static int is_hex(const char *s, size_t n)
{
    size_t k = 0;
    for (; s[k]; k++)
        if (!strchr("0123456789abcdef", s[k]))
            return 0;
    return k == n;
}

static int parse_counts(const char *field, jam_contact_stats *st)
{
    int n = 1;
    for (const char *p = field; *p; p++)
        n += *p == ',';
    if (n < 3 || !(st->m_count = calloc((size_t)n, sizeof *st->m_count)))
        return 0;
    st->m_count_bins = n - 1;
    const char *p = field;
    for (int k = 0; k < n; k++) {
        char *end;
        if (*p != ',' && *p) {
            long v = strtol(p, &end, 10);
            if (v < 0 || end == p || (*end && *end != ','))
                return 0;
            st->m_count[k] = (double)v;
            p = end;
        }
        if (*p == ',')
            p++;
    }
    return 1;
}

/* One row's fields F (NF of them) through the header's map COL (which
 * column of this code each header column is) into R. */
static jam_status parse_row(char **f, const int *col, jam_ledger_record *r)
{
    double v[N_NUM];
    for (int i = 0; i < N_COLS; i++) {
        const char *x = f[i];
        int k = col[i];
        if (k == C_PATH) {
            if (snprintf(r->path, sizeof r->path, "%s", x) >= (int)sizeof r->path ||
                jam_ledger_path_realization(x) < 0)
                return JAM_FAIL(JAM_ERR_INPUT, "path '%s' is not points/mu_<mu>/p_<p>/rNN.h5", x);
        } else if (k == C_CONTENT || k == C_STAMP || k == C_CODE) {
            char *dst = k == C_CONTENT ? r->content : k == C_STAMP ? r->stamp : r->code;
            size_t cap = k == C_CONTENT ? sizeof r->content : k == C_STAMP ? sizeof r->stamp
                                                                           : sizeof r->code;
            if ((k == C_CONTENT && !is_hex(x, 64)) || (k == C_STAMP && !is_hex(x, strlen(x))) ||
                !*x || strlen(x) >= cap)
                return JAM_FAIL(JAM_ERR_INPUT, "%s '%.70s' is malformed", fixed_name[k], x);
            strcpy(dst, x);
        } else if (k == C_STEPS) {
            double d;
            if (!parse_double(x, &d) || d < 0 || d != floor(d))
                return JAM_FAIL(JAM_ERR_INPUT, "steps '%s' is not a count", x);
            r->steps = (long)d;
        } else if (k == C_CPU) {
            if (!parse_double(x, &r->cpu_s))
                return JAM_FAIL(JAM_ERR_INPUT, "cpu_s '%s' is not a number", x);
        } else if (k == C_REASON) {
            /* printable text only: the field is one of a tab-separated row */
            for (const char *c = x; *c; c++)
                if ((unsigned char)*c < 0x20)
                    return JAM_FAIL(JAM_ERR_INPUT, "d:%s has a control character",
                                    JAM_CS_DIAG_JUMP_REASON);
            if (snprintf(r->st.jump_why, sizeof r->st.jump_why, "%s", x) >=
                (int)sizeof r->st.jump_why)
                return JAM_FAIL(JAM_ERR_INPUT, "d:%s '%.40s...' is longer than %zu characters",
                                JAM_CS_DIAG_JUMP_REASON, x, sizeof r->st.jump_why - 1);
        } else if (k < N_FIXED + N_NUM) {
            if (!parse_double(x, &v[k - N_FIXED])) {
                char name[80];
                col_name(k, name, sizeof name);
                return JAM_FAIL(JAM_ERR_INPUT, "%s '%s' is not a number", name, x);
            }
        }
    }
    set_par(&r->st, v);
    jam_status s = jam_contact_stats_set_row(&r->st, v + N_PAR);
    if (s)
        return s;
    jam_contact_stats_set_diag(&r->st, v + N_PAR + JAM_CS_NCOLS);
    for (int i = 0; i < N_COLS; i++) {
        if (col[i] == C_COUNTS && !parse_counts(f[i], &r->st))
            return r->st.m_count ? JAM_FAIL(JAM_ERR_INPUT, "m_count is not comma-separated counts")
                                 : JAM_FAIL(JAM_ERR_INPUT, "m_count: too few bins, or no memory");
        if (col[i] == C_SCATTER && (s = scatter_decode(f[i], &r->st)) != JAM_OK)
            return s;
    }
    if (r->st.m_count_bins != JAM_PS_DEFAULT_BINS)
        return JAM_FAIL(JAM_ERR_INPUT, "m_count has %d bins, the aggregation's grid %d",
                        r->st.m_count_bins, JAM_PS_DEFAULT_BINS);
    return JAM_OK;
}

static uint64_t row_check(const char *text, size_t len)
{
    return jam_strhash_bytes(JAM_STRHASH_SEED, text, len);
}

/* The header row: which of this code's columns each one is. */
static jam_status parse_header(char *line, int *col)
{
    char *f[N_COLS + 1];
    int nf = jam_tsv_split_tabs(line, f, N_COLS + 1);
    int seen[N_COLS] = {0};
    char name[80];
    for (int i = 0; i < nf && i < N_COLS + 1; i++) {
        int k = 0;
        for (; k < N_COLS; k++) {
            col_name(k, name, sizeof name);
            if (!strcmp(name, f[i]))
                break;
        }
        if (k == N_COLS)
            return JAM_FAIL(JAM_ERR_INPUT, "header: column '%s' is not one this code writes "
                            "(records of other analysis code: docs/FORMATS.md 10)", f[i]);
        if (seen[k]++)
            return JAM_FAIL(JAM_ERR_INPUT, "header: column '%s' twice", f[i]);
        col[i] = k;
    }
    for (int k = 0; k < N_COLS; k++)
        if (!seen[k]) {
            col_name(k, name, sizeof name);
            return JAM_FAIL(JAM_ERR_INPUT, "header: no column '%s' (records of other analysis "
                            "code: docs/FORMATS.md 10)", name);
        }
    if (col[N_COLS - 1] != N_COLS - 1)
        return JAM_FAIL(JAM_ERR_INPUT, "header: 'check' must be the last column");
    return JAM_OK;
}

jam_status jam_ledger_block_read(const char *path, int missing_ok, jam_ledger_block *b)
{
    memset(b, 0, sizeof *b);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        if (errno == ENOENT && missing_ok)
            return JAM_OK;
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot read: %s", path, strerror(errno));
    }
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    long block_r = -1;
    char tail[8];
    if (sscanf(base, "r%ld%7s", &block_r, tail) != 2 || strcmp(tail, ".tsv"))
        block_r = -1;
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    int lineno = 0, have_header = 0, col[N_COLS];
    char **f = malloc((N_COLS + 1) * sizeof *f);
    jam_status s = f ? JAM_OK : JAM_FAIL(JAM_ERR_NOMEM, "%s", path);
    while (!s && (len = getline(&line, &cap, fp)) >= 0) {
        lineno++;
        if (len > 0 && line[len - 1] == '\n')
            line[--len] = '\0';
        if (line[0] == '#' || (!have_header && !line[0]))
            continue;
        if (!have_header) {
            have_header = 1;
            if ((s = parse_header(line, col)) != JAM_OK)
                s = JAM_FAIL(s, "%s:%d: %s", path, lineno, jam_last_error());
            continue;
        }
        char *last = strrchr(line, '\t');
        char key[300];
        snprintf(key, sizeof key, "%.*s", (int)strcspn(line, "\t"), line);
        jam_ledger_record r;
        memset(&r, 0, sizeof r);
        r.line = lineno;
        char want[17];
        snprintf(want, sizeof want, "%016" PRIx64, last ? row_check(line, (size_t)(last - line)) : 0);
        if (!last || strcmp(last + 1, want)) {
            s = JAM_FAIL(JAM_ERR_INPUT, "%s:%d: record %s: its checksum %s disagrees with "
                         "its text (%s): edited or damaged", path, lineno, key,
                         last ? last + 1 : "(none)", want);
            break;
        }
        int nf = jam_tsv_split_tabs(line, f, N_COLS + 1);
        if (nf != N_COLS)
            s = JAM_FAIL(JAM_ERR_INPUT, "%d fields, the header has %d", nf, N_COLS);
        else
            s = parse_row(f, col, &r);
        if (!s && block_r >= 0 && jam_ledger_path_realization(r.path) != block_r)
            s = JAM_FAIL(JAM_ERR_INPUT, "not of realization %ld, the block's", block_r);
        const jam_ledger_record *dup = s ? NULL : jam_ledger_block_find(b, r.path);
        if (dup)
            s = JAM_FAIL(JAM_ERR_INPUT, "also on line %d (duplicated)", dup->line);
        if (!s)
            s = jam_ledger_block_add(b, &r);
        if (s) {
            s = JAM_FAIL(s, "%s:%d: record %s: %s", path, lineno, key, jam_last_error());
            jam_ledger_record_free(&r);
        }
    }
    if (!s && ferror(fp))
        s = JAM_FAIL(JAM_ERR_IO, "%s: read error", path);
    if (!s && !have_header)
        s = JAM_FAIL(JAM_ERR_INPUT, "%s: no header row (not a ledger block)", path);
    free(f);
    free(line);
    fclose(fp);
    if (s)
        jam_ledger_block_free(b);
    return s;
}

static const char *block_doc =
    "# " JAM_LEDGER_FORMAT ": one finished packing per row (docs/FORMATS.md section 10)\n"
    "# path: the packing, relative to the scene's folder; content_sha256: sha256 of its\n"
    "#   jam_packing_content text; stamp: sha256 of its point's stamp.txt; code_version,\n"
    "#   steps, cpu_s (the simulator's CPU seconds); a: analysis parameters, s: the\n"
    "#   statistics row (rNN.stats.tsv), d: diagnostics, at full precision (d:jump_reason:\n"
    "#   why the jump is nan, empty where it is found); m_count: the\n"
    "#   mobilisations counted on the C(m) grid of jam_aggregate (empty = 0); scatter: '-',\n"
    "#   or z<length>:<base64 of the zlib-compressed 'fn<TAB>ft_mu' lines at %.10g> where\n"
    "#   Fig. 2a uses the point; check: FNV-1a 64 of the row's text before it.\n";

static jam_status write_row(FILE *fp, const jam_ledger_record *r)
{
    size_t cap = 16384, len = 0;
    char *text = malloc(cap), num[40];
    char *sc = scatter_encode(&r->st);
    jam_status s = JAM_OK;
    if (!text || !sc) {
        free(text);
        free(sc);
        return JAM_FAIL(JAM_ERR_NOMEM, "ledger row");
    }
#define PUT(...) do { if (len < cap) len += (size_t)snprintf(text + len, cap - len, __VA_ARGS__); } while (0)
    fmt_exact(num, sizeof num, r->cpu_s);
    PUT("%s\t%s\t%s\t%s\t%ld\t%s", r->path, r->content, r->stamp, r->code, r->steps, num);
    double v[N_NUM];
    numbers(&r->st, v);
    for (int k = 0; k < N_NUM; k++) {
        fmt_exact(num, sizeof num, v[k]);
        PUT("\t%s", num);
    }
    for (const char *c = r->st.jump_why; *c; c++)
        if ((unsigned char)*c < 0x20) {
            free(text);
            free(sc);
            return JAM_FAIL(JAM_ERR_INPUT, "%s: the jump's reason has a control character",
                            r->path);
        }
    PUT("\t%s\t", r->st.jump_why);
    for (int k = 0; k <= r->st.m_count_bins; k++) {
        if (r->st.m_count[k] != 0)
            PUT("%.0f", r->st.m_count[k]);
        if (k < r->st.m_count_bins)
            PUT(",");
    }
#undef PUT
    if (len >= cap) {
        free(text);
        free(sc);
        return JAM_FAIL(JAM_ERR_INPUT, "ledger row of %s longer than %zu bytes", r->path, cap);
    }
    uint64_t h = jam_strhash_bytes(jam_strhash_bytes(row_check(text, len), "\t", 1), sc,
                                   strlen(sc));
    if (fprintf(fp, "%s\t%s\t%016" PRIx64 "\n", text, sc, h) < 0)
        s = JAM_FAIL(JAM_ERR_IO, "ledger row of %s", r->path);
    free(text);
    free(sc);
    return s;
}

/* The end of every ledger write: close FP (its temporary TMP), then rename it
 * to PATH unless S or the close failed; on failure nothing is left. */
static jam_status close_and_commit(FILE *fp, const char *tmp, const char *path, jam_status s)
{
    if (fclose(fp) != 0 && !s)
        s = JAM_FAIL(JAM_ERR_IO, "%s: write failed: %s", tmp, strerror(errno));
    if (!s)
        s = jam_atomic_commit(tmp, path);
    if (s)
        unlink(tmp);
    return s;
}

jam_status jam_ledger_block_write(const char *path, const jam_ledger_block *b)
{
    char tmp[4096];
    jam_status s = jam_atomic_tmp_name(path, tmp, sizeof tmp);
    if (s)
        return s;
    FILE *fp = fopen(tmp, "w");
    if (!fp)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot create: %s", tmp, strerror(errno));
    char name[80];
    fputs(block_doc, fp);
    for (int k = 0; k < N_COLS; k++) {
        col_name(k, name, sizeof name);
        fprintf(fp, "%s%c", name, k + 1 < N_COLS ? '\t' : '\n');
    }
    for (int i = 0; i < b->n && !s; i++)
        s = write_row(fp, &b->rec[i]);
    return close_and_commit(fp, tmp, path, s);
}

/* ---- the head file ---------------------------------------------------------- */

static void head_path(const char *dir, char *buf, size_t size)
{
    snprintf(buf, size, "%s/LEDGER", dir);
}

jam_status jam_ledger_head_read(const char *dir, int missing_ok, jam_ledger_head *h)
{
    char path[4096], line[1024];
    memset(h, 0, sizeof *h);
    head_path(dir, path, sizeof path);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        if (errno == ENOENT && missing_ok)
            return JAM_OK;
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot read the ledger's head: %s", path,
                        strerror(errno));
    }
    jam_status s = JAM_OK;
    for (int lineno = 1; !s && fgets(line, sizeof line, fp); lineno++) {
        line[strcspn(line, "\n")] = '\0';
        char *f[4];
        if (line[0] == '#' || !line[0])
            continue;
        int nf = jam_tsv_split_tabs(line, f, 4);
        if (nf == 2 && !strcmp(f[0], "scene") &&
            snprintf(h->scene, sizeof h->scene, "%s", f[1]) < (int)sizeof h->scene)
            continue;
        if (nf == 4 && !strcmp(f[0], "admit") && h->n < 64 &&
            strlen(f[1]) < sizeof h->admitted[0].code &&
            strlen(f[2]) < sizeof h->admitted[0].simulator) {
            strcpy(h->admitted[h->n].code, f[1]);
            strcpy(h->admitted[h->n].simulator, f[2]);
            h->n++;
            continue;
        }
        s = JAM_FAIL(JAM_ERR_INPUT, "%s:%d: neither 'scene<TAB>NAME' nor "
                     "'admit<TAB>CODE<TAB>SIMULATOR<TAB>WHY' (at most 64)", path, lineno);
    }
    fclose(fp);
    if (!s && !h->scene[0])
        s = JAM_FAIL(JAM_ERR_INPUT, "%s: no 'scene' line", path);
    return s;
}

int jam_ledger_head_admits(const jam_ledger_head *h, const char *code, const char *simulator)
{
    for (int i = 0; i < h->n; i++)
        if (!strcmp(h->admitted[i].code, code) && !strcmp(h->admitted[i].simulator, simulator))
            return 1;
    return 0;
}

jam_status jam_ledger_head_admit(const char *dir, const char *scene, const char *code,
                                 const char *simulator, const char *why)
{
    char path[4096], tmp[4096];
    jam_ledger_head h;
    jam_status s = jam_ledger_head_read(dir, 1, &h);
    if (s)
        return s;
    if (h.scene[0] && strcmp(h.scene, scene))
        return JAM_FAIL(JAM_ERR_INPUT, "%s/LEDGER: the ledger of scene %s, not %s", dir,
                        h.scene, scene);
    if (strchr(code, '\t') || strchr(simulator, '\t') || strchr(why, '\t') ||
        strchr(why, '\n') || !*code || !*simulator)
        return JAM_FAIL(JAM_ERR_USAGE, "admit: empty code or simulator, or a tab in a field");
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot create: %s", dir, strerror(errno));
    head_path(dir, path, sizeof path);
    if ((s = jam_atomic_tmp_name(path, tmp, sizeof tmp)) != JAM_OK)
        return s;
    FILE *fp = fopen(tmp, "w");
    if (!fp)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot create: %s", tmp, strerror(errno));
    /* the old lines as they were, then the new one */
    FILE *old = fopen(path, "r");
    if (old) {
        char buf[4096];
        size_t n;
        while ((n = fread(buf, 1, sizeof buf, old)) > 0)
            fwrite(buf, 1, n, fp);
        fclose(old);
    } else {
        fprintf(fp, "# " JAM_LEDGER_FORMAT ": the results ledger of a scene (docs/FORMATS.md "
                "section 10)\n# admit: code version, simulator stamp, why it may append\n"
                "scene\t%s\n", scene);
    }
    fprintf(fp, "admit\t%s\t%s\t%s\n", code, simulator, why);
    return close_and_commit(fp, tmp, path, s);
}
