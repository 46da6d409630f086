/* environment.c — the compiler, library versions and CPU of this process. */
#include "environment.h"

#include <gnu/libc-version.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_version.h>
#include <hdf5.h>

const char *jam_env_compiler(void)
{
#if defined(__clang__)
    return "clang " __clang_version__;
#elif defined(__GNUC__)
    return "gcc " __VERSION__;
#else
    return "unknown";
#endif
}

/* The headers' version, which is the running library's: HDF5 refuses to
 * run with another (H5check_version at its start).  Not H5get_libversion:
 * that would start the library here, before h5util.c turns its exit
 * handler off (the handler crashes after a failed close on a full disk). */
void jam_env_hdf5(char *buf, size_t size)
{
    snprintf(buf, size, "%d.%d.%d", H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE);
}

const char *jam_env_gsl(void) { return gsl_version; }

const char *jam_env_glibc(void) { return gnu_get_libc_version(); }

void jam_env_cpu(char *buf, size_t size)
{
    snprintf(buf, size, "unknown");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f)
        return;
    char line[512];
    while (fgets(line, sizeof line, f)) {
        const char *colon = strchr(line, ':');
        if (strncmp(line, "model name", 10) != 0 || !colon)
            continue;
        colon += 1 + (colon[1] == ' ');
        snprintf(buf, size, "%.*s", (int)strcspn(colon, "\n"), colon);
        break;
    }
    fclose(f);
}
