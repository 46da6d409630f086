/* parse_num.c — strtod/strtol with the checks every caller needs. */
#include "parse_num.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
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

jam_status jam_parse_option_double(const char *option, const char *text, double lo, double hi,
                             double *v)
{
    if (jam_parse_double(text, v) && *v >= lo && *v <= hi)
        return JAM_OK;
    if (isinf(hi))
        return JAM_FAIL(JAM_ERR_INPUT, "%s '%s': not a number >= %g", option, text, lo);
    return JAM_FAIL(JAM_ERR_INPUT, "%s '%s': not a number in [%g, %g]", option, text, lo, hi);
}

jam_status jam_parse_option_long(const char *option, const char *text, long lo, long hi, long *v)
{
    if (jam_parse_long(text, v) && *v >= lo && *v <= hi)
        return JAM_OK;
    if (hi == LONG_MAX)
        return JAM_FAIL(JAM_ERR_INPUT, "%s '%s': not an integer >= %ld", option, text, lo);
    return JAM_FAIL(JAM_ERR_INPUT, "%s '%s': not an integer in [%ld, %ld]", option, text, lo, hi);
}
