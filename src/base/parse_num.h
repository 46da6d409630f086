/* parse_num.h — strict number parsing for command lines and scene files:
 * the whole string (trailing blanks allowed) must be the number, no
 * overflow, and a double must be finite.  Returns 1 on success. */
#ifndef JAM_PARSE_NUM_H
#define JAM_PARSE_NUM_H

#include "status.h"

int jam_parse_double(const char *s, double *v);
int jam_parse_long(const char *s, long *v);

/* The value of a command-line option, parsed as above and checked against
 * [lo, hi] (hi = HUGE_VAL / LONG_MAX: no upper bound).  On failure:
 * JAM_ERR_INPUT (exit 3) with the message "OPTION 'TEXT': not a number in
 * [lo, hi]" (or "not an integer", ">= lo"). */
jam_status jam_parse_option_double(const char *option, const char *text, double lo, double hi,
                             double *v);
jam_status jam_parse_option_long(const char *option, const char *text, long lo, long hi, long *v);

#endif
