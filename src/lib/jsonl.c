/* jsonl.c — flat JSON event lines (see jsonl.h). */
#include "jsonl.h"

#include <stdio.h>
#include <string.h>

#include "parse_num.h"

int jam_jsonl_field(const char *line, const char *key, char *out, size_t size)
{
    char pat[80];
    if (size == 0 || snprintf(pat, sizeof pat, "\"%s\":", key) >= (int)sizeof pat)
        return 0;
    const char *p = strstr(line, pat);
    if (!p)
        return 0;
    p += strlen(pat);
    size_t k = 0;
    if (*p == '"') {
        for (p++; *p && *p != '"' && k + 1 < size; p++) {
            if (*p == '\\' && p[1])
                p++;
            out[k++] = *p;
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
    char buf[64];
    return jam_jsonl_field(line, key, buf, sizeof buf) && jam_parse_double(buf, v);
}
