/* atomic_file.c — temp-name, fsync and rename. */
#include "atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

jam_status jam_atomic_tmp_name(const char *path, char *buf, size_t size)
{
    int n = snprintf(buf, size, "%s.tmp.%ld", path, (long)getpid());
    if (n < 0 || (size_t)n >= size)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: path too long", path);
    return JAM_OK;
}

static void fsync_path(const char *p, int flags)
{
    int fd = open(p, flags);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
}

jam_status jam_atomic_commit(const char *tmp, const char *path)
{
    int fd = open(tmp, O_RDONLY);
    if (fd < 0) {
        int e = errno;
        unlink(tmp);   /* whatever is there is not a committed file */
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot reopen temporary: %s", tmp, strerror(e));
    }
    if (fsync(fd) != 0) {
        int e = errno;
        close(fd);
        unlink(tmp);
        return JAM_FAIL(JAM_ERR_IO, "%s: fsync failed: %s", path, strerror(e));
    }
    close(fd);
    if (rename(tmp, path) != 0) {
        int e = errno;
        unlink(tmp);
        return JAM_FAIL(JAM_ERR_IO, "%s: rename failed: %s", path, strerror(e));
    }
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", path);
    fsync_path(dirname(dir), O_RDONLY | O_DIRECTORY);
    return JAM_OK;
}
