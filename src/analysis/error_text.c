/* error_text.c — error messages without their source locations (error_text.h). */
#include "error_text.h"

#include "status.h"

/* Is s at " [name.c:123]" (or .h), one of jam_fail_at's locations?  Its
 * length, or 0. */
static size_t location_at(const char *s)
{
    if (s[0] != ' ' || s[1] != '[') return 0;
    size_t i = 2;
    while (s[i] && s[i] != ']' && s[i] != ':' && s[i] != ' ') i++;
    if (s[i] != ':' || i < 5 || s[i - 2] != '.' || (s[i - 1] != 'c' && s[i - 1] != 'h')) return 0;
    size_t digits = ++i;
    while (s[i] >= '0' && s[i] <= '9') i++;
    return (i > digits && s[i] == ']') ? i + 1 : 0;
}

char *jam_error_text(const char *msg, char *out, size_t n)
{
    if (n == 0) return out;
    size_t k = 0;
    while (*msg && k + 1 < n) {
        size_t skip = location_at(msg);
        if (skip) msg += skip;
        else out[k++] = *msg++;
    }
    out[k] = '\0';
    return out;
}

const char *jam_last_error_text(void)
{
    static _Thread_local char text[1024];
    return jam_error_text(jam_last_error(), text, sizeof text);
}
