/* event_log.h — one JSON object per line, appended with a single write()
 * on an O_APPEND descriptor, so concurrent tools (make -j) never interleave.
 *
 *   jam_event ev; jam_event_begin(&ev, "finish");
 *   jam_event_str(&ev, "tool", "jam_simulate"); jam_event_num(&ev, "wall_s", 1.5);
 *   jam_event_append(&ev, "build/default/events.jsonl");
 * Every line carries "time" (UTC, ISO 8601) and "event". */
#ifndef JAM_EVENT_LOG_H
#define JAM_EVENT_LOG_H

#include "status.h"

typedef struct {
    char buf[8192];
    int len, overflow;
} jam_event;

void jam_event_begin(jam_event *ev, const char *event);
void jam_event_str(jam_event *ev, const char *key, const char *value);
void jam_event_num(jam_event *ev, const char *key, double value);
void jam_event_int(jam_event *ev, const char *key, long value);
/* Close the object and append it; path NULL or "" does nothing. */
jam_status jam_event_append(jam_event *ev, const char *path);

/* Wall-clock and process CPU seconds, for the durations logged. */
double jam_wall_seconds(void);
double jam_cpu_seconds(void);

#endif
