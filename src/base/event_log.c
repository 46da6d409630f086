/* event_log.c — JSON Lines writer (the only place dates are made). */
#include "event_log.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static void put(jam_event *ev, const char *fmt, ...)
{
    if (ev->overflow)
        return;
    va_list ap;
    va_start(ap, fmt);
    int room = (int)sizeof ev->buf - ev->len;
    int n = vsnprintf(ev->buf + ev->len, (size_t)room, fmt, ap);
    va_end(ap);
    if (n < 0 || n >= room - 2)
        ev->overflow = 1;
    else
        ev->len += n;
}

static void put_escaped(jam_event *ev, const char *s)
{
    put(ev, "\"");
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            put(ev, "\\%c", c);
        else if (c < 0x20)
            put(ev, "\\u%04x", c);
        else
            put(ev, "%c", c);
    }
    put(ev, "\"");
}

void jam_event_begin(jam_event *ev, const char *event)
{
    ev->len = 0;
    ev->overflow = 0;
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    struct tm tm;
    gmtime_r(&ts.tv_sec, &tm);
    char t[64];
    strftime(t, sizeof t, "%Y-%m-%dT%H:%M:%S", &tm);
    put(ev, "{\"time\":\"%s.%03ldZ\",\"event\":", t, ts.tv_nsec / 1000000);
    put_escaped(ev, event);
}

void jam_event_str(jam_event *ev, const char *key, const char *value)
{
    put(ev, ",");
    put_escaped(ev, key);
    put(ev, ":");
    put_escaped(ev, value ? value : "");
}

void jam_event_num(jam_event *ev, const char *key, double value)
{
    put(ev, ",");
    put_escaped(ev, key);
    if (isfinite(value))
        put(ev, ":%.9g", value);
    else
        put(ev, ":null");
}

void jam_event_int(jam_event *ev, const char *key, long value)
{
    put(ev, ",");
    put_escaped(ev, key);
    put(ev, ":%ld", value);
}

jam_status jam_event_append(jam_event *ev, const char *path)
{
    if (!path || !*path)
        return JAM_OK;
    if (ev->overflow)
        return JAM_FAIL(JAM_ERR_INPUT, "event line longer than %zu bytes", sizeof ev->buf);
    ev->buf[ev->len++] = '}';
    ev->buf[ev->len++] = '\n';
    int fd = open(path, O_WRONLY | O_APPEND | O_CREAT, 0644);
    if (fd < 0)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot open event log: %s", path, strerror(errno));
    ssize_t w = write(fd, ev->buf, (size_t)ev->len);
    int e = errno;
    close(fd);
    ev->len -= 2;
    if (w != ev->len + 2)
        return JAM_FAIL(JAM_ERR_IO, "%s: event log write failed: %s", path, strerror(e));
    return JAM_OK;
}

double jam_wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double jam_cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
