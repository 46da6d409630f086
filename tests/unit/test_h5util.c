/* test_h5util.c — the HDF5 patterns of src/base/h5util.h: a file written
 * atomically through a body (temporary, close, rename; no temporary left)
 * reads back attribute by attribute and dataset by dataset, empty datasets
 * included; the same content gives the same bytes (no times recorded); a
 * body that fails or a file that cannot be created leaves no temporary and
 * PATH as it was, naming the file; the checked readers refuse a missing
 * object, a wrong shape, a rank above 2, a string too long for the buffer,
 * an array read as a scalar, naming the object; the format check names
 * the file and what it found, and says an older version is to be made
 * again; every dataset is chunked with a Fletcher32 checksum: one changed
 * payload byte is a read error naming the dataset, and a dataset without
 * the checksum is refused. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#define TEST_TMPDIR_NAME "test_h5util"
#define TEST_TMPDIR_OWN_SETUP
#include "test_tmpdir.h"

#include "h5util.h"
#include "version.h"

static const double D[3][2] = {{0.1, -2.5}, {1e-300, 3.0}, {-0.0, 1.0 / 3.0}};
static const int I[4] = {7, -1, 2147483647, 0};
static const int A[3] = {1, 2, 3};

static jam_status body_full(hid_t file, const void *ctx)
{
    (void)ctx;
    jam_status st = jam_h5_write_format(file, "jam-test", 3);
    hid_t g = jam_h5_group(file, "parameters");
    if (g < 0)
        return JAM_FAIL(JAM_ERR_IO, "group");
    if (!st) st = jam_h5_attr_str(g, "scene", "protocol N=500");
    if (!st) st = jam_h5_attr_int(g, "seed", -123456789012L);
    if (!st) st = jam_h5_attr_dbl(g, "mu", 0.1);
    if (!st) st = jam_h5_attr_int_array(g, "sizes", A, 3);
    H5Gclose(g);
    if (!st) st = jam_h5_write_dbl(file, "d", &D[0][0], 3, 2);
    if (!st) st = jam_h5_write_int(file, "i", I, 4, 1);
    if (!st) st = jam_h5_write_dbl(file, "empty", NULL, 0, 1);
    return st;
}

static jam_status body_fails(hid_t file, const void *ctx)
{
    (void)ctx;
    jam_h5_write_dbl(file, "d", &D[0][0], 3, 2);   /* something half-written */
    return JAM_FAIL(JAM_ERR_INPUT, "the body refuses");
}

static char path[512];

static int own_setup(void **state)
{
    (void)state;
    if (tmpdir_make())
        return -1;
    snprintf(path, sizeof path, "%s/out.h5", dir);
    return 0;
}

static int own_teardown(void **state)
{
    (void)state;
    tmpdir_remove();
    return 0;
}

static void test_write_read_back(void **state)
{
    (void)state;
    assert_int_equal(jam_h5_write_atomic(path, "test file", body_full, NULL), JAM_OK);
    assert_int_equal(count_entries(), 1);   /* no temporary left */
    hid_t f = jam_h5_open_read(path);
    assert_true(f >= 0);
    assert_int_equal(jam_h5_check_format(f, path, "jam-test", 3), JAM_OK);
    char s[64];
    assert_int_equal(jam_h5_get_attr_str(f, "code_version", s, sizeof s), JAM_OK);
    assert_string_equal(s, jam_code_version());
    hid_t g = H5Gopen2(f, "parameters", H5P_DEFAULT);
    assert_true(g >= 0);
    assert_int_equal(jam_h5_get_attr_str(g, "scene", s, sizeof s), JAM_OK);
    assert_string_equal(s, "protocol N=500");
    long l;
    assert_int_equal(jam_h5_get_attr_int(g, "seed", &l), JAM_OK);
    assert_true(l == -123456789012L);
    double v;
    assert_int_equal(jam_h5_get_attr_dbl(g, "mu", &v), JAM_OK);
    assert_true(v == 0.1);
    /* an array is not a scalar; a string too long for the buffer is refused */
    assert_int_equal(jam_h5_get_attr_int(g, "sizes", &l), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "attribute sizes is not a readable scalar"));
    assert_int_equal(jam_h5_get_attr_str(g, "scene", s, strlen("protocol N=500")), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "attribute scene"));
    assert_int_equal(jam_h5_get_attr_dbl(g, "nope", &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "attribute nope missing"));
    H5Gclose(g);

    int rows, cols;
    assert_int_equal(jam_h5_read_dims(f, "d", &rows, &cols), JAM_OK);
    assert_true(rows == 3 && cols == 2);
    double d[3][2];
    assert_int_equal(jam_h5_read_dbl(f, "d", &d[0][0], 3, 2), JAM_OK);
    assert_memory_equal(d, D, sizeof d);   /* the same bits, -0.0 included */
    assert_int_equal(jam_h5_read_dims(f, "i", &rows, &cols), JAM_OK);
    assert_true(rows == 4 && cols == 1);
    int i[4];
    assert_int_equal(jam_h5_read_int(f, "i", i, 4, 1), JAM_OK);
    assert_memory_equal(i, I, sizeof i);
    assert_int_equal(jam_h5_read_dims(f, "empty", &rows, &cols), JAM_OK);
    assert_true(rows == 0 && cols == 1);
    assert_int_equal(jam_h5_read_dbl(f, "empty", NULL, 0, 1), JAM_OK);
    /* wrong shape, missing */
    assert_int_equal(jam_h5_read_dbl(f, "d", &d[0][0], 2, 2), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "dataset d is 3x2, expected 2x2"));
    assert_int_equal(jam_h5_read_int(f, "i", i, 4, 2), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "dataset i is 4x1, expected 4x2"));
    assert_int_equal(jam_h5_read_dbl(f, "x", &d[0][0], 3, 2), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "dataset x missing"));
    H5Fclose(f);
}

static long file_bytes(const char *p, unsigned char *buf, long size)
{
    FILE *f = fopen(p, "rb");
    assert_non_null(f);
    long n = (long)fread(buf, 1, (size_t)size, f);
    fclose(f);
    return n;
}

static void test_same_bytes(void **state)
{
    (void)state;
    char other[600];
    snprintf(other, sizeof other, "%s/again.h5", dir);
    assert_int_equal(jam_h5_write_atomic(path, "test file", body_full, NULL), JAM_OK);
    sleep(1);   /* a second later: a recorded time would differ */
    assert_int_equal(jam_h5_write_atomic(other, "test file", body_full, NULL), JAM_OK);
    static unsigned char a[1 << 16], b[1 << 16];
    long na = file_bytes(path, a, sizeof a), nb = file_bytes(other, b, sizeof b);
    assert_true(na > 0 && na < (long)sizeof a);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, (size_t)na);
}

static void test_failures_leave_nothing(void **state)
{
    (void)state;
    FILE *f = fopen(path, "w");
    fputs("old content\n", f);
    fclose(f);
    assert_int_equal(jam_h5_write_atomic(path, "test file", body_fails, NULL), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "the body refuses"));
    assert_int_equal(count_entries(), 1);
    unsigned char buf[64];
    assert_int_equal(file_bytes(path, buf, sizeof buf), 12);
    assert_memory_equal(buf, "old content\n", 12);

    char missing[600];
    snprintf(missing, sizeof missing, "%s/no/such/out.h5", dir);
    assert_int_equal(jam_h5_write_atomic(missing, "packing file", body_full, NULL), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), missing));
    assert_non_null(strstr(jam_last_error(), "cannot create packing file"));
    assert_int_equal(count_entries(), 1);

    /* not an HDF5 file: refused quietly */
    assert_true(jam_h5_open_read(path) < 0);
}

static jam_status body_rank3(hid_t file, const void *ctx)
{
    (void)ctx;
    hsize_t d[3] = {2, 2, 2};
    hid_t s = H5Screate_simple(3, d, NULL);
    hid_t ds = H5Dcreate2(file, "cube", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(s);
    return jam_h5_write_format(file, "other-format", 2);
}

static void test_format_check(void **state)
{
    (void)state;
    assert_int_equal(jam_h5_write_atomic(path, "test file", body_rank3, NULL), JAM_OK);
    hid_t f = jam_h5_open_read(path);
    assert_true(f >= 0);
    int rows, cols;
    assert_int_equal(jam_h5_read_dims(f, "cube", &rows, &cols), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "dataset cube has rank 3"));
    char want[700];
    assert_int_equal(jam_h5_check_format(f, path, "jam-packing", 2), JAM_ERR_INPUT);
    snprintf(want, sizeof want, "%s: format is 'other-format', expected 'jam-packing'", path);
    assert_non_null(strstr(jam_last_error(), want));
    assert_int_equal(jam_h5_check_format(f, path, "other-format", 1), JAM_ERR_INPUT);
    snprintf(want, sizeof want, "%s: other-format format version 2 is not supported (this code "
                                "reads 1)", path);
    assert_non_null(strstr(jam_last_error(), want));
    assert_int_equal(jam_h5_check_format(f, path, "other-format", 3), JAM_ERR_INPUT);
    snprintf(want, sizeof want, "%s: other-format format version 2 is older than this code "
                                "reads (3): make the file again with this code", path);
    assert_non_null(strstr(jam_last_error(), want));
    assert_int_equal(jam_h5_check_format(f, path, "other-format", 2), JAM_OK);
    hid_t g = jam_h5_group(f, "g");   /* read-only: cannot create */
    assert_true(g < 0);
    H5Fclose(f);

    /* a file with no format attribute */
    hid_t c = jam_h5_create(path);
    assert_true(c >= 0);
    H5Fclose(c);
    f = jam_h5_open_read(path);
    assert_int_equal(jam_h5_check_format(f, path, "jam-packing", 1), JAM_ERR_INPUT);
    snprintf(want, sizeof want, "%s: not a jam-packing file (no format attribute)", path);
    assert_non_null(strstr(jam_last_error(), want));
    H5Fclose(f);
}

/* A dataset written the old way: contiguous, no checksum. */
static jam_status body_unchecked(hid_t file, const void *ctx)
{
    (void)ctx;
    hsize_t d = 3;
    hid_t sp = H5Screate_simple(1, &d, NULL);
    hid_t ds = H5Dcreate2(file, "plain", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT);
    herr_t e = H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &D[0][0]);
    H5Dclose(ds);
    H5Sclose(sp);
    return e < 0 ? JAM_FAIL(JAM_ERR_IO, "plain") : jam_h5_write_dbl(file, "d", &D[0][0], 3, 2);
}

static void test_checksums(void **state)
{
    (void)state;
    assert_int_equal(jam_h5_write_atomic(path, "test file", body_unchecked, NULL), JAM_OK);
    hid_t f = jam_h5_open_read(path);
    assert_true(f >= 0);
    double d[3][2];
    assert_int_equal(jam_h5_read_dbl(f, "plain", &d[0][0], 3, 1), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "dataset plain has no checksum (Fletcher32)"));
    /* the written one: chunked, filtered; where its one chunk lies */
    hid_t ds = H5Dopen2(f, "d", H5P_DEFAULT);
    hid_t dcpl = H5Dget_create_plist(ds);
    assert_int_equal(H5Pget_layout(dcpl), H5D_CHUNKED);
    unsigned flags, conf;
    size_t nelem = 0;
    assert_true(H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &nelem, NULL, 0,
                                     NULL, &conf) >= 0);
    H5Pclose(dcpl);
    hsize_t off[2] = {0, 0};
    unsigned mask;
    haddr_t addr;
    hsize_t size;
    assert_true(H5Dget_chunk_info_by_coord(ds, off, &mask, &addr, &size) >= 0);
    assert_true(size == sizeof D + 4);   /* the payload and its 4-byte checksum */
    H5Dclose(ds);
    H5Fclose(f);
    /* flip one bit of the payload's fifth byte: a read error, not a value */
    FILE *fp = fopen(path, "r+b");
    assert_non_null(fp);
    assert_int_equal(fseek(fp, (long)addr + 4, SEEK_SET), 0);
    int c = fgetc(fp);
    assert_int_equal(fseek(fp, (long)addr + 4, SEEK_SET), 0);
    fputc(c ^ 0x10, fp);
    fclose(fp);
    f = jam_h5_open_read(path);
    assert_true(f >= 0);
    assert_int_equal(jam_h5_read_dbl(f, "d", &d[0][0], 3, 2), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "dataset d is corrupt"));
    H5Fclose(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_write_read_back, own_setup, own_teardown),
        cmocka_unit_test_setup_teardown(test_same_bytes, own_setup, own_teardown),
        cmocka_unit_test_setup_teardown(test_failures_leave_nothing, own_setup, own_teardown),
        cmocka_unit_test_setup_teardown(test_format_check, own_setup, own_teardown),
        cmocka_unit_test_setup_teardown(test_checksums, own_setup, own_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
