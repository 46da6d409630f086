/* relpath.c — input paths relative to an output's folder. */
#include "relpath.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The resolved folder of PATH (its part before the last '/', "." if none)
 * into DIR (PATH_MAX bytes); the file name after it in *NAME.  0 if the
 * folder cannot be resolved. */
static int resolve_folder(const char *path, char *dir, const char **name)
{
    const char *slash = strrchr(path, '/');
    char folder[PATH_MAX];
    if (!slash)
        snprintf(folder, sizeof folder, ".");
    else if (slash == path)
        snprintf(folder, sizeof folder, "/");
    else if ((size_t)(slash - path) < sizeof folder)
        snprintf(folder, sizeof folder, "%.*s", (int)(slash - path), path);
    else
        return 0;
    *name = slash ? slash + 1 : path;
    return realpath(folder, dir) != NULL;
}

/* Append TEXT to BUF (LEN bytes used of SIZE); 0 if it does not fit. */
static int append(char *buf, size_t size, size_t *len, const char *text)
{
    size_t n = strlen(text);
    if (*len + n >= size)
        return 0;
    memcpy(buf + *len, text, n + 1);
    *len += n;
    return 1;
}

char *jam_relpath(const char *input, const char *output, char *buf, size_t size)
{
    char in_dir[PATH_MAX], out_dir[PATH_MAX];
    const char *in_name, *out_name;
    if (!resolve_folder(input, in_dir, &in_name) || !resolve_folder(output, out_dir, &out_name) ||
        !*in_name) {
        snprintf(buf, size, "%s", input);
        return buf;
    }
    /* the longest common leading run of whole components ("/" is shared) */
    buf[0] = '\0';
    size_t common = 0;
    for (size_t k = 0;; k++) {
        int in_end = in_dir[k] == '\0' || in_dir[k] == '/';
        int out_end = out_dir[k] == '\0' || out_dir[k] == '/';
        if (in_end && out_end)
            common = k;
        if (in_dir[k] != out_dir[k] || in_dir[k] == '\0')
            break;
    }
    /* up from the output's folder to the common one, then down to the input */
    const char *down = in_dir + common;
    while (*down == '/')
        down++;
    size_t len = 0;
    int fits = 1;
    for (const char *p = out_dir + common; *p && fits; p++)
        if (*p == '/' && p[1] != '\0')   /* one component of out_dir below common */
            fits = append(buf, size, &len, "../");
    if (fits && *down)
        fits = append(buf, size, &len, down) && append(buf, size, &len, "/");
    if (fits)
        fits = append(buf, size, &len, in_name);
    if (!fits)
        snprintf(buf, size, "%s", input);
    return buf;
}
