/* h5util.c — reproducible HDF5 writing and checked reading. */
#include "h5util.h"

#include <unistd.h>

#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "version.h"

static hid_t no_times_gcpl(void)
{
    hid_t p = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_obj_track_times(p, 0);
    return p;
}

/* Before the library initialises: no exit handler.  After a failed
 * H5Fclose (a full disk) HDF5 1.10's handler closes the half-closed file
 * again and crashes (SIGSEGV), hiding the tool's exit code; every file here
 * is closed explicitly, so the handler has nothing to do. */
static void h5_init(void)
{
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

hid_t jam_h5_create(const char *path)
{
    h5_init();
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    H5Pset_obj_track_times(fcpl, 0);
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    /* Pinned bounds: the file layout does not drift with library defaults.
     * The 1.10 format keeps a single-chunk dataset's chunk address, size and
     * filter mask in its checksummed object header (1.8's chunk B-tree has
     * no checksum), so with Fletcher32 on the data no byte goes unchecked. */
    H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fcpl);
    H5Pclose(fapl);
    return f;
}

hid_t jam_h5_open_read(const char *path)
{
    h5_init();
    return H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
}

hid_t jam_h5_group(hid_t loc, const char *name)
{
    hid_t gcpl = no_times_gcpl();
    hid_t g = H5Gcreate2(loc, name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5Pclose(gcpl);
    return g;
}

static jam_status write_attr(hid_t loc, const char *name, hid_t type,
                             hid_t space, const void *buf)
{
    hid_t a = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = a < 0 ? -1 : H5Awrite(a, type, buf);
    if (a >= 0)
        H5Aclose(a);
    H5Sclose(space);
    if (e < 0)
        return JAM_FAIL(JAM_ERR_IO, "cannot write attribute %s", name);
    return JAM_OK;
}

jam_status jam_h5_attr_str(hid_t loc, const char *name, const char *value)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, strlen(value) + 1);
    H5Tset_strpad(t, H5T_STR_NULLTERM);
    jam_status st = write_attr(loc, name, t, H5Screate(H5S_SCALAR), value);
    H5Tclose(t);
    return st;
}

jam_status jam_h5_attr_int(hid_t loc, const char *name, long value)
{
    return write_attr(loc, name, H5T_NATIVE_LONG, H5Screate(H5S_SCALAR), &value);
}

jam_status jam_h5_attr_dbl(hid_t loc, const char *name, double value)
{
    return write_attr(loc, name, H5T_NATIVE_DOUBLE, H5Screate(H5S_SCALAR), &value);
}

jam_status jam_h5_attr_int_array(hid_t loc, const char *name, const int *v, int n)
{
    hsize_t d = (hsize_t)n;
    return write_attr(loc, name, H5T_NATIVE_INT, H5Screate_simple(1, &d, NULL), v);
}

/* Rows per chunk: one chunk holds a whole dataset of up to 65536 rows (a
 * packing of that many grains), so a bigger one is not one huge buffer. */
#define CHUNK_ROWS 65536

/* Every dataset is chunked and carries HDF5's Fletcher32 checksum, so a
 * changed payload byte is a read error; the object headers (attributes,
 * layout) have their own checksums in this format.  An empty dataset has no
 * chunk to check: its first dimension is extendible so it can be chunked
 * (filtered) like the others. */
static jam_status write_data(hid_t loc, const char *name, hid_t ftype,
                             hid_t mtype, const void *v, int rows, int cols)
{
    const int rank = cols > 1 ? 2 : 1;
    hsize_t d[2] = {(hsize_t)rows, (hsize_t)cols};
    hsize_t maxd[2] = {rows > 0 ? (hsize_t)rows : H5S_UNLIMITED, (hsize_t)cols};
    hsize_t chunk[2] = {rows > CHUNK_ROWS ? CHUNK_ROWS : (rows > 0 ? (hsize_t)rows : 1),
                        (hsize_t)cols};
    hid_t s = H5Screate_simple(rank, d, maxd);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(dcpl, 0);
    herr_t e = H5Pset_chunk(dcpl, rank, chunk) < 0 || H5Pset_fletcher32(dcpl) < 0 ? -1 : 0;
    hid_t ds = e < 0 ? -1 : H5Dcreate2(loc, name, ftype, s, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    e = ds < 0 ? -1 : (rows > 0 ? H5Dwrite(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) : 0);
    if (ds >= 0)
        H5Dclose(ds);
    H5Pclose(dcpl);
    H5Sclose(s);
    if (e < 0)
        return JAM_FAIL(JAM_ERR_IO, "cannot write dataset %s", name);
    return JAM_OK;
}

jam_status jam_h5_write_dbl(hid_t loc, const char *name, const double *v,
                            int rows, int cols)
{
    return write_data(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, rows, cols);
}

jam_status jam_h5_write_int(hid_t loc, const char *name, const int *v,
                            int rows, int cols)
{
    return write_data(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT, v, rows, cols);
}

jam_status jam_h5_read_dims(hid_t loc, const char *name, int *rows, int *cols)
{
    hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
    if (ds < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "dataset %s missing", name);
    hid_t s = H5Dget_space(ds);
    int nd = H5Sget_simple_extent_ndims(s);
    hsize_t d[2] = {0, 1};
    if (nd >= 1 && nd <= 2)
        H5Sget_simple_extent_dims(s, d, NULL);
    H5Sclose(s);
    H5Dclose(ds);
    if (nd < 1 || nd > 2)
        return JAM_FAIL(JAM_ERR_INPUT, "dataset %s has rank %d", name, nd);
    if (d[0] > 100000000u || d[1] > 16)
        return JAM_FAIL(JAM_ERR_INPUT, "dataset %s has implausible size", name);
    *rows = (int)d[0];
    *cols = nd == 2 ? (int)d[1] : 1;
    return JAM_OK;
}

/* A value is trusted only when HDF5 checked it: the dataset must carry the
 * Fletcher32 filter that write_data gives every dataset. */
static int has_checksum(hid_t ds)
{
    hid_t dcpl = H5Dget_create_plist(ds);
    if (dcpl < 0)
        return 0;
    unsigned flags = 0, conf = 0;
    size_t nelem = 0;
    int ok = H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &nelem, NULL, 0,
                                  NULL, &conf) >= 0;
    H5Pclose(dcpl);
    return ok;
}

static jam_status read_data(hid_t loc, const char *name, hid_t mtype, void *v,
                            int rows, int cols)
{
    int r, c;
    jam_status st = jam_h5_read_dims(loc, name, &r, &c);
    if (st)
        return st;
    if (r != rows || c != cols)
        return JAM_FAIL(JAM_ERR_INPUT, "dataset %s is %dx%d, expected %dx%d",
                        name, r, c, rows, cols);
    if (rows == 0)
        return JAM_OK;
    hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
    if (!has_checksum(ds)) {
        H5Dclose(ds);
        return JAM_FAIL(JAM_ERR_INPUT, "dataset %s has no checksum (Fletcher32)", name);
    }
    herr_t e = H5Dread(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(ds);
    if (e < 0)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "dataset %s is corrupt (checksum mismatch or unreadable)", name);
    return JAM_OK;
}

jam_status jam_h5_read_dbl(hid_t loc, const char *name, double *v, int rows, int cols)
{
    return read_data(loc, name, H5T_NATIVE_DOUBLE, v, rows, cols);
}

jam_status jam_h5_read_int(hid_t loc, const char *name, int *v, int rows, int cols)
{
    return read_data(loc, name, H5T_NATIVE_INT, v, rows, cols);
}

jam_status jam_h5_get_attr_str(hid_t loc, const char *name, char *buf, size_t size)
{
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "attribute %s missing", name);
    hid_t ft = H5Aget_type(a);
    int ok = H5Tget_class(ft) == H5T_STRING && !H5Tis_variable_str(ft) &&
             H5Tget_size(ft) < size;
    herr_t e = -1;
    if (ok) {
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, H5Tget_size(ft));
        memset(buf, 0, size);
        e = H5Aread(a, mt, buf);
        H5Tclose(mt);
    }
    H5Tclose(ft);
    H5Aclose(a);
    if (e < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "attribute %s is not a readable string", name);
    return JAM_OK;
}

static jam_status get_attr(hid_t loc, const char *name, hid_t mtype, void *v)
{
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "attribute %s missing", name);
    hid_t s = H5Aget_space(a);
    hssize_t n = H5Sget_simple_extent_npoints(s);
    H5Sclose(s);
    herr_t e = n == 1 ? H5Aread(a, mtype, v) : -1;
    H5Aclose(a);
    if (e < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "attribute %s is not a readable scalar", name);
    return JAM_OK;
}

jam_status jam_h5_get_attr_int(hid_t loc, const char *name, long *v)
{
    return get_attr(loc, name, H5T_NATIVE_LONG, v);
}

jam_status jam_h5_get_attr_dbl(hid_t loc, const char *name, double *v)
{
    return get_attr(loc, name, H5T_NATIVE_DOUBLE, v);
}

jam_status jam_h5_in_file(jam_status s, const char *path)
{
    if (s && s != JAM_ERR_NOMEM && strstr(jam_last_error(), path) == NULL) {
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", jam_last_error());
        JAM_FAIL(s, "%s: %s", path, msg);
    }
    return s;
}

jam_status jam_h5_write_format(hid_t file, const char *format, long version)
{
    jam_status st = jam_h5_attr_str(file, "format", format);
    if (!st)
        st = jam_h5_attr_int(file, "format_version", version);
    if (!st)
        st = jam_h5_attr_str(file, "code_version", jam_code_version());
    return st;
}

jam_status jam_h5_check_format(hid_t file, const char *path, const char *format,
                               long version)
{
    char got[128];
    long v;
    if (jam_h5_get_attr_str(file, "format", got, sizeof got))
        return JAM_FAIL(JAM_ERR_INPUT, "%s: not a %s file (no format attribute)",
                        path, format);
    if (strcmp(got, format) != 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: format is '%s', expected '%s'", path,
                        got, format);
    if (jam_h5_get_attr_int(file, "format_version", &v))
        return JAM_FAIL(JAM_ERR_INPUT, "%s: no format_version attribute", path);
    /* An older file is refused too, not read without its guarantees (the
     * checksums came with a version): making it again is the remedy. */
    if (v < version)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "%s: %s format version %ld is older than this code reads (%ld): "
                        "make the file again with this code",
                        path, format, v, version);
    if (v != version)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "%s: %s format version %ld is not supported (this code reads %ld)",
                        path, format, v, version);
    return JAM_OK;
}

jam_status jam_h5_write_atomic(const char *path, const char *what, jam_h5_body_fn body,
                               const void *ctx)
{
    char tmp[4200];
    jam_status st = jam_atomic_tmp_name(path, tmp, sizeof tmp);
    if (st)
        return st;
    hid_t f = jam_h5_create(tmp);
    if (f < 0) {
        unlink(tmp);   /* HDF5 may have created it before failing (full disk) */
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot create %s", tmp, what);
    }
    st = body(f, ctx);
    if (H5Fclose(f) < 0 && !st)
        st = JAM_FAIL(JAM_ERR_IO, "%s: close failed (disk full?)", path);
    if (!st)
        st = jam_atomic_commit(tmp, path);
    if (st)
        unlink(tmp);   /* never renamed: what is left there is no committed file */
    return st;
}
