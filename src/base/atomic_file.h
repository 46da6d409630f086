/* atomic_file.h — outputs appear complete or not at all.
 * Write to jam_atomic_tmp_name(path) ("PATH.tmp.<pid>"), then jam_atomic_commit()
 * fsyncs it and renames it over PATH; on failure unlink the temporary. */
#ifndef JAM_ATOMIC_FILE_H
#define JAM_ATOMIC_FILE_H

#include <stddef.h>

#include "status.h"

/* Fills buf with "PATH.tmp.<pid>"; JAM_ERR_INPUT if it does not fit. */
jam_status jam_atomic_tmp_name(const char *path, char *buf, size_t size);
/* fsync(tmp), rename(tmp, path), fsync the directory. */
jam_status jam_atomic_commit(const char *tmp, const char *path);

#endif
