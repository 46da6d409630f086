/* parse_num.c — strtod/strtol with the checks every caller needs. */
#include "parse_num.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>

static int only_blanks(const char *end)
{
    while (*end && isspace((unsigned char)*end))
        end++;
    return *end == '\0';
}

int jam_parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && only_blanks(end) && errno == 0 && isfinite(*v);
}

int jam_parse_long(const char *s, long *v)
{
    char *end;
    errno = 0;
    *v = strtol(s, &end, 10);
    return end != s && only_blanks(end) && errno == 0;
}
