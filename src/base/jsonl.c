/* jsonl.c — flat JSON event lines (see jsonl.h). */
#include "jsonl.h"

#include <stdio.h>
#include <string.h>

#include "parse_num.h"

/* The escape after a backslash at *p (p past the backslash): its UTF-8
 * bytes into c, their count returned, *p moved past the escape.  \uXXXX
 * is one code point of the Basic Multilingual Plane (event_log.c writes
 * control characters so); an escape JSON does not know stands for its
 * character. */
static int unescape(const char **p, char c[3])
{
    const char *s = *p;
    *p = s + 1;
    switch (*s) {
    case 'b': c[0] = '\b'; return 1;
    case 'f': c[0] = '\f'; return 1;
    case 'n': c[0] = '\n'; return 1;
    case 'r': c[0] = '\r'; return 1;
    case 't': c[0] = '\t'; return 1;
    case 'u': break;
    default: c[0] = *s; return 1;   /* \" \\ \/ */
    }
    unsigned u = 0;
    for (int i = 1; i <= 4; i++) {
        int h = s[i];
        int d = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10
              : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
        if (d < 0) {   /* not four hex digits: the 'u' itself */
            c[0] = 'u';
            return 1;
        }
        u = 16 * u + (unsigned)d;
    }
    *p = s + 5;
    if (u < 0x80) {
        c[0] = (char)u;
        return 1;
    }
    if (u < 0x800) {
        c[0] = (char)(0xc0 | u >> 6);
        c[1] = (char)(0x80 | (u & 0x3f));
        return 2;
    }
    c[0] = (char)(0xe0 | u >> 12);
    c[1] = (char)(0x80 | (u >> 6 & 0x3f));
    c[2] = (char)(0x80 | (u & 0x3f));
    return 3;
}

/* Where the value of "key" begins in LINE; NULL if the key is absent. */
static const char *value_of(const char *line, const char *key)
{
    char pat[80];
    if (snprintf(pat, sizeof pat, "\"%s\":", key) >= (int)sizeof pat)
        return NULL;
    const char *p = strstr(line, pat);
    return p ? p + strlen(pat) : NULL;
}

int jam_jsonl_field(const char *line, const char *key, char *out, size_t size)
{
    const char *p = size > 0 ? value_of(line, key) : NULL;
    if (!p)
        return 0;
    size_t k = 0;
    if (*p == '"') {
        for (p++; *p && *p != '"';) {
            char c[3] = {*p};
            int len = 1;
            if (*p == '\\' && p[1]) {
                p++;
                len = unescape(&p, c);
            } else {
                p++;
            }
            if (k + (size_t)len >= size)
                break;   /* cut whole characters only */
            memcpy(out + k, c, (size_t)len);
            k += (size_t)len;
        }
    } else {
        while (*p && *p != ',' && *p != '}' && *p != '\n' && k + 1 < size)
            out[k++] = *p++;
    }
    out[k] = '\0';
    return 1;
}

int jam_jsonl_number(const char *line, const char *key, double *v)
{
    /* A quoted value is a string, even one that reads as a number: a
     * number written as "1.5" is another writer's mistake, not data. */
    const char *p = value_of(line, key);
    char buf[64];
    return p && *p != '"' && jam_jsonl_field(line, key, buf, sizeof buf) &&
           jam_parse_double(buf, v);
}
