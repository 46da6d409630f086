/* h5util.h — the few HDF5 patterns every file here uses, written once:
 * reproducible creation (no object time tracking, pinned format bounds),
 * scalar/string attributes, 1-D/2-D datasets, and checked reads.
 * All functions return jam_status and report the object path on failure. */
#ifndef JAM_H5UTIL_H
#define JAM_H5UTIL_H

#include <hdf5.h>

#include "status.h"

/* Create PATH (truncating) with time tracking off; returns file id or < 0. */
hid_t jam_h5_create(const char *path);
/* Open read-only with HDF5's own error printing silenced. */
hid_t jam_h5_open_read(const char *path);
hid_t jam_h5_group(hid_t loc, const char *name);   /* create, no times */

jam_status jam_h5_attr_str(hid_t loc, const char *name, const char *value);
jam_status jam_h5_attr_int(hid_t loc, const char *name, long value);
jam_status jam_h5_attr_dbl(hid_t loc, const char *name, double value);
jam_status jam_h5_attr_int_array(hid_t loc, const char *name, const int *v, int n);

/* Datasets: rows x cols (cols = 1 for a vector). n = 0 gives an empty set. */
jam_status jam_h5_write_dbl(hid_t loc, const char *name, const double *v,
                            int rows, int cols);
jam_status jam_h5_write_int(hid_t loc, const char *name, const int *v,
                            int rows, int cols);

/* Readers.  *rows is the first dimension; cols must match the file. */
jam_status jam_h5_read_dims(hid_t loc, const char *name, int *rows, int *cols);
jam_status jam_h5_read_dbl(hid_t loc, const char *name, double *v, int rows, int cols);
jam_status jam_h5_read_int(hid_t loc, const char *name, int *v, int rows, int cols);
jam_status jam_h5_get_attr_str(hid_t loc, const char *name, char *buf, size_t size);
jam_status jam_h5_get_attr_int(hid_t loc, const char *name, long *v);
jam_status jam_h5_get_attr_dbl(hid_t loc, const char *name, double *v);

/* Write PATH atomically: body(file, ctx) fills a new file created under a
 * temporary name (jam_h5_create), which is then closed, fsynced and renamed
 * (jam_atomic_commit).  On any failure the temporary is removed and PATH is
 * left as it was; WHAT names the kind of file in the create error. */
typedef jam_status (*jam_h5_body_fn)(hid_t file, const void *ctx);
jam_status jam_h5_write_atomic(const char *path, const char *what, jam_h5_body_fn body,
                               const void *ctx);

/* Prefix the pending message of a failed read or write of PATH with PATH
 * unless it names it already (out of memory is left as it is); returns s. */
jam_status jam_h5_in_file(jam_status s, const char *path);

/* Check @format and @format_version on the root; names what it found. */
jam_status jam_h5_check_format(hid_t file, const char *path, const char *format,
                               long version);
jam_status jam_h5_write_format(hid_t file, const char *format, long version);

#endif
