/* status.c — the one place error messages are formatted. */
#include "status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static _Thread_local char last_error[1024];

jam_status jam_fail_at(const char *file, int line, jam_status st,
                       const char *fmt, ...)
{
    char msg[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const char *base = strrchr(file, '/');
    snprintf(last_error, sizeof last_error, "%s [%s:%d]", msg,
             base ? base + 1 : file, line);
    return st;
}

const char *jam_last_error(void) { return last_error; }
void jam_clear_error(void) { last_error[0] = '\0'; }

const char *jam_status_name(jam_status st)
{
    switch (st) {
    case JAM_OK: return "ok";
    case JAM_ERR_USAGE: return "usage";
    case JAM_ERR_INPUT: return "bad-input";
    case JAM_ERR_IO: return "io-error";
    case JAM_ERR_NUMERIC: return "numerical-failure";
    case JAM_NOT_CONVERGED: return "not-converged";
    case JAM_INTERRUPTED: return "interrupted";
    case JAM_ERR_NOMEM: return "out-of-memory";
    }
    return "unknown";
}

int jam_exit_code(jam_status st)
{
    switch (st) {
    case JAM_OK: return 0;
    case JAM_ERR_USAGE: return 2;
    case JAM_ERR_INPUT: return 3;
    case JAM_ERR_IO: return 4;
    case JAM_ERR_NUMERIC: return 5;
    case JAM_NOT_CONVERGED: return 6;
    case JAM_INTERRUPTED: return 7;
    case JAM_ERR_NOMEM: return 8;
    }
    return 1;
}
