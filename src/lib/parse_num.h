/* parse_num.h — strict number parsing for command lines and scene files:
 * the whole string (trailing blanks allowed) must be the number, no
 * overflow, and a double must be finite.  Returns 1 on success. */
#ifndef JAM_PARSE_NUM_H
#define JAM_PARSE_NUM_H

int jam_parse_double(const char *s, double *v);
int jam_parse_long(const char *s, long *v);

#endif
