/* jsonl.h — reading the flat JSON objects of the event log (one per line,
 * written by event_log.c and pipeline/run_step.sh: string and number
 * values, no nesting). */
#ifndef JAM_JSONL_H
#define JAM_JSONL_H

#include <stddef.h>

/* The value of "key": in LINE, copied into out (strings without their
 * quotes, backslash escapes undone); 0 if the key is absent. */
int jam_jsonl_field(const char *line, const char *key, char *out, size_t size);

/* The value of "key" as a number; 0 if absent, not a number, or quoted
 * (a JSON string, "1.5", is not a number). */
int jam_jsonl_number(const char *line, const char *key, double *v);

#endif
