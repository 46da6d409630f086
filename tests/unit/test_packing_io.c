/* test_packing_io.c — the packing file (format jam-packing, version 2):
 * write/read equality of every field and of the metadata (in order), the
 * same bytes for the same packing, no temp files left, an empty contact
 * list, and refusal — with a message naming the file and what was found —
 * of other formats, other versions, truncated, non-HDF5, missing and
 * inconsistent files (leaving the packing empty). */
#include "sim_fixtures.h"

#include <sys/stat.h>

#include <hdf5.h>

#include "h5util.h"

static char path[400];

static void set_path(const char *name) { snprintf(path, sizeof path, "%s/%s", fx_dir, name); }

/* A packing with high-entropy contents (negative tangential forces, values
 * with every mantissa bit used). */
static jam_packing sample(int n, int nc)
{
    jam_packing pk;
    assert_ok(jam_packing_alloc(&pk, n, nc));
    pk.box = 15.477428371430177;
    for (int i = 0; i < n; i++) {
        pk.x[i] = fmod(2.385 * i + M_PI, pk.box);
        pk.y[i] = fmod(1.0 / (i + 1.7) + 0.1 * i * M_E, pk.box);
        pk.r[i] = 0.4 + 0.2 * fmod(i * 0.6180339887498949, 1.0);
        pk.vx[i] = -1e-4 * sin(i + 0.3);
        pk.vy[i] = 3e-5 * cos(7.1 * i);
        pk.omega[i] = i % 3 ? 2.5e-6 * (i - 3.3) : -0.0;
    }
    for (int c = 0; c < nc; c++) {
        pk.ci[c] = c / 2;
        pk.cj[c] = c / 2 + 1 + c % 2;
        pk.fn[c] = 1e-3 * (1.0 + sqrt(c + 0.5));
        pk.ft[c] = (c % 2 ? -1 : 1) * 0.37 * pk.fn[c] / (c + 1.0);
        pk.overlap[c] = 1e-3 * log(c + 2.385);
    }
    pk.mu = 0.2385;
    pk.p_target = 2e-5;
    pk.pressure = 2.0000137e-5;
    pk.converged = 1;
    pk.steps = 123456789012L;
    assert_ok(jam_packing_meta_set(&pk.meta, "scene", "tiny"));
    assert_ok(jam_packing_meta_set(&pk.meta, "omega0", "0.059999999999999998"));
    assert_ok(jam_packing_meta_set(&pk.meta, "a_key", "with spaces, = signs and \"quotes\""));
    assert_ok(jam_packing_meta_set(&pk.meta, "empty", ""));
    assert_ok(jam_packing_meta_setf(&pk.meta, "rng_seed", "%lu", 4294967295UL));
    return pk;
}

static void assert_same_doubles(const double *a, const double *b, int n)
{
    if (n > 0)
        assert_memory_equal(a, b, sizeof(double) * (size_t)n);
}

static void assert_same_packing(const jam_packing *a, const jam_packing *b)
{
    assert_int_equal(a->n, b->n);
    assert_int_equal(a->nc, b->nc);
    assert_memory_equal(&a->box, &b->box, sizeof a->box);
    assert_same_doubles(a->x, b->x, a->n);
    assert_same_doubles(a->y, b->y, a->n);
    assert_same_doubles(a->r, b->r, a->n);
    assert_same_doubles(a->vx, b->vx, a->n);
    assert_same_doubles(a->vy, b->vy, a->n);
    assert_same_doubles(a->omega, b->omega, a->n);
    if (a->nc > 0) {
        assert_memory_equal(a->ci, b->ci, sizeof(int) * (size_t)a->nc);
        assert_memory_equal(a->cj, b->cj, sizeof(int) * (size_t)a->nc);
    }
    assert_same_doubles(a->fn, b->fn, a->nc);
    assert_same_doubles(a->ft, b->ft, a->nc);
    assert_same_doubles(a->overlap, b->overlap, a->nc);
    assert_memory_equal(&a->mu, &b->mu, sizeof a->mu);
    assert_memory_equal(&a->p_target, &b->p_target, sizeof a->p_target);
    assert_memory_equal(&a->pressure, &b->pressure, sizeof a->pressure);
    assert_int_equal(a->converged, b->converged);
    assert_int_equal(a->steps, b->steps);
    assert_int_equal(a->meta.n, b->meta.n);
    for (int k = 0; k < a->meta.n; k++) {
        assert_string_equal(a->meta.key[k], b->meta.key[k]);
        assert_string_equal(a->meta.value[k], b->meta.value[k]);
    }
}

static long file_size(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 ? (long)st.st_size : -1;
}

static int same_bytes(const char *p, const char *q)
{
    FILE *a = fopen(p, "rb"), *b = fopen(q, "rb");
    int same = a && b;
    while (same) {
        int ca = fgetc(a), cb = fgetc(b);
        same = ca == cb;
        if (ca == EOF)
            break;
    }
    if (a) fclose(a);
    if (b) fclose(b);
    return same;
}

static void test_round_trip(void **state)
{
    (void)state;
    jam_packing pk = sample(23, 31), got;
    set_path("rt.h5");
    assert_ok(jam_packing_write(path, &pk));
    assert_int_equal(fx_count_entries(), 1);   /* the temp file was renamed */
    assert_ok(jam_packing_read(path, &got));
    assert_same_packing(&pk, &got);
    /* format attributes as documented */
    hid_t f = jam_h5_open_read(path);
    assert_true(f >= 0);
    char fmt[64];
    long ver;
    assert_ok(jam_h5_get_attr_str(f, "format", fmt, sizeof fmt));
    assert_string_equal(fmt, JAM_PACKING_FORMAT);
    assert_ok(jam_h5_get_attr_int(f, "format_version", &ver));
    assert_int_equal(ver, JAM_PACKING_VERSION);
    H5Fclose(f);
    /* written again, and from the read copy: the same bytes */
    char p2[400], p3[400];
    snprintf(p2, sizeof p2, "%s/rt2.h5", fx_dir);
    snprintf(p3, sizeof p3, "%s/rt3.h5", fx_dir);
    assert_ok(jam_packing_write(p2, &pk));
    assert_ok(jam_packing_write(p3, &got));
    assert_true(same_bytes(path, p2));
    assert_true(same_bytes(path, p3));
    /* overwriting an existing file works (rename over it) */
    pk.pressure = 3.3e-5;
    assert_ok(jam_packing_write(p2, &pk));
    jam_packing again;
    assert_ok(jam_packing_read(p2, &again));
    assert_true(again.pressure == 3.3e-5);
    assert_false(same_bytes(path, p2));
    assert_int_equal(fx_count_entries(), 3);
    jam_packing_free(&again);
    jam_packing_free(&got);
    jam_packing_free(&pk);
}

static void test_no_contacts(void **state)
{
    (void)state;
    jam_packing pk = sample(5, 0), got;
    jam_packing_meta_free(&pk.meta);
    pk.converged = 0;
    set_path("empty.h5");
    assert_ok(jam_packing_write(path, &pk));
    assert_ok(jam_packing_read(path, &got));
    assert_same_packing(&pk, &got);
    assert_int_equal(got.nc, 0);
    assert_int_equal(got.meta.n, 0);
    jam_packing_free(&got);
    jam_packing_free(&pk);
}

/* Rewrite the root attributes of a valid file. */
static void set_root_attrs(const char *p, const char *format, long version, int drop_format)
{
    hid_t f = H5Fopen(p, H5F_ACC_RDWR, H5P_DEFAULT);
    assert_true(f >= 0);
    assert_true(H5Adelete(f, "format") >= 0);
    assert_true(H5Adelete(f, "format_version") >= 0);
    if (!drop_format) {
        assert_ok(jam_h5_attr_str(f, "format", format));
        assert_ok(jam_h5_attr_int(f, "format_version", version));
    }
    assert_true(H5Fclose(f) >= 0);
}

static void expect_refused(const char *p, jam_status want, const char *needle)
{
    jam_packing got;
    jam_clear_error();
    jam_status st = jam_packing_read(p, &got);
    const char *msg = jam_last_error();
    if (st != want || !strstr(msg, p) || (needle && !strstr(msg, needle))) {
        print_error("%s: status %s (want %s), message '%s' (want '%s')\n", p, jam_status_name(st),
                    jam_status_name(want), msg, needle ? needle : "");
        fail();
    }
    /* left empty */
    assert_int_equal(got.n, 0);
    assert_int_equal(got.nc, 0);
    assert_null(got.x);
    assert_null(got.ci);
    assert_int_equal(got.meta.n, 0);
}

static void test_refusals(void **state)
{
    (void)state;
    jam_packing pk = sample(11, 9);
    char p[400];
    /* another format */
    snprintf(p, sizeof p, "%s/other.h5", fx_dir);
    assert_ok(jam_packing_write(p, &pk));
    set_root_attrs(p, "jam-stats", 1, 0);
    expect_refused(p, JAM_ERR_INPUT, "'jam-stats'");
    /* an unknown version: the message names the one found and the one known */
    snprintf(p, sizeof p, "%s/v7.h5", fx_dir);
    assert_ok(jam_packing_write(p, &pk));
    set_root_attrs(p, JAM_PACKING_FORMAT, 7, 0);
    expect_refused(p, JAM_ERR_INPUT, "version 7");
    assert_non_null(strstr(jam_last_error(), "reads 2"));
    /* a file of version 1 (before the checksums): refused, naming the file,
     * its version and the remedy, not read without its checksums */
    snprintf(p, sizeof p, "%s/v1.h5", fx_dir);
    assert_ok(jam_packing_write(p, &pk));
    set_root_attrs(p, JAM_PACKING_FORMAT, 1, 0);
    expect_refused(p, JAM_ERR_INPUT, "version 1 is older");
    assert_non_null(strstr(jam_last_error(), p));
    assert_non_null(strstr(jam_last_error(), "make the file again"));
    /* no format attribute at all */
    snprintf(p, sizeof p, "%s/nofmt.h5", fx_dir);
    assert_ok(jam_packing_write(p, &pk));
    set_root_attrs(p, NULL, 0, 1);
    expect_refused(p, JAM_ERR_INPUT, "format");
    /* truncated: every cut of the file is refused, not half read */
    snprintf(p, sizeof p, "%s/full.h5", fx_dir);
    assert_ok(jam_packing_write(p, &pk));
    long size = file_size(p);
    assert_true(size > 2000);
    FILE *in = fopen(p, "rb");
    char *bytes = malloc((size_t)size);
    assert_int_equal(fread(bytes, 1, (size_t)size, in), (size_t)size);
    fclose(in);
    const double cuts[] = {0.0, 0.01, 0.3, 0.5, 0.77, 0.95};
    for (size_t k = 0; k < sizeof cuts / sizeof *cuts; k++) {
        char t[400];
        snprintf(t, sizeof t, "%s/cut%zu.h5", fx_dir, k);
        FILE *out = fopen(t, "wb");
        fwrite(bytes, 1, (size_t)(cuts[k] * size), out);
        fclose(out);
        jam_packing got;
        jam_status st = jam_packing_read(t, &got);
        if (st == JAM_OK) {
            print_error("a file cut at %.0f%% was read\n", 100 * cuts[k]);
            fail();
        }
        assert_non_null(strstr(jam_last_error(), t));
        assert_int_equal(got.n, 0);
        assert_null(got.x);
    }
    free(bytes);
    /* not HDF5 */
    snprintf(p, sizeof p, "%s/text.h5", fx_dir);
    fx_write_text(p, "# L = 10\n1 2 0.5\n");
    expect_refused(p, JAM_ERR_INPUT, "not an HDF5 file");
    /* missing */
    snprintf(p, sizeof p, "%s/none.h5", fx_dir);
    expect_refused(p, JAM_ERR_IO, NULL);
    /* contacts that name no particle, or i >= j */
    snprintf(p, sizeof p, "%s/badidx.h5", fx_dir);
    pk.cj[4] = pk.n;
    assert_ok(jam_packing_write(p, &pk));
    expect_refused(p, JAM_ERR_INPUT, "bad indices");
    pk.cj[4] = pk.ci[4];
    assert_ok(jam_packing_write(p, &pk));
    expect_refused(p, JAM_ERR_INPUT, "bad indices");
    pk.cj[4] = pk.ci[4] + 1;
    /* a non-positive box */
    snprintf(p, sizeof p, "%s/box.h5", fx_dir);
    pk.box = -2.385;
    assert_ok(jam_packing_write(p, &pk));
    expect_refused(p, JAM_ERR_INPUT, "box");
    pk.box = 10.0;
    /* a dataset with the wrong length */
    snprintf(p, sizeof p, "%s/len.h5", fx_dir);
    assert_ok(jam_packing_write(p, &pk));
    hid_t f = H5Fopen(p, H5F_ACC_RDWR, H5P_DEFAULT);
    assert_true(f >= 0);
    assert_true(H5Ldelete(f, "/contacts/overlap", H5P_DEFAULT) >= 0);
    hid_t g = H5Gopen2(f, "/contacts", H5P_DEFAULT);
    assert_ok(jam_h5_write_dbl(g, "overlap", pk.overlap, pk.nc - 1, 1));
    H5Gclose(g);
    H5Fclose(f);
    expect_refused(p, JAM_ERR_INPUT, "overlap");
    jam_packing_free(&pk);
}

/* Alloc/free and the metadata helpers. */
static void test_alloc_and_meta(void **state)
{
    (void)state;
    jam_packing pk;
    assert_int_equal(jam_packing_alloc(&pk, -1, 0), JAM_ERR_INPUT);
    assert_ok(jam_packing_alloc(&pk, 3, 2));
    for (int i = 0; i < 3; i++)
        assert_true(pk.x[i] == 0 && pk.omega[i] == 0);
    assert_ok(jam_packing_alloc_contacts(&pk, 5));
    assert_int_equal(pk.nc, 5);
    assert_true(pk.fn[4] == 0.0);
    assert_ok(jam_packing_meta_set(&pk.meta, "k", "v1"));
    assert_ok(jam_packing_meta_setf(&pk.meta, "x", "%.17g", 0.1));
    assert_ok(jam_packing_meta_set(&pk.meta, "k", "v2"));   /* replaces, keeps its place */
    assert_int_equal(pk.meta.n, 2);
    assert_string_equal(pk.meta.key[0], "k");
    assert_string_equal(jam_packing_meta_get(&pk.meta, "k"), "v2");
    assert_string_equal(jam_packing_meta_get(&pk.meta, "x"), "0.10000000000000001");
    assert_null(jam_packing_meta_get(&pk.meta, "nope"));
    jam_packing_free(&pk);
    assert_null(pk.x);
    assert_int_equal(pk.meta.n, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_round_trip, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_no_contacts, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_refusals, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test(test_alloc_and_meta),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
