/* test_packing_content.c — the canonical content text of a packing
 * (src/analysis/packing_content.h): a hand-made packing written field by field
 * in the fixed order, each double as a C99 hex float whose text reads back
 * to the same bits (0.1, 1/3, -0.0, subnormals, the largest double); an empty contact list is bare headers; the parameters and
 * provenance (meta) do not enter; a stream that fails is JAM_ERR_IO. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TEST_TMPDIR_NAME "test_packing_content"
#include "test_tmpdir.h"

#include "packing_content.h"

static char text[4096];

static const char *content(const jam_packing *pk)
{
    FILE *f = fmemopen(text, sizeof text, "w");
    assert_non_null(f);
    assert_int_equal(jam_packing_content_write(f, pk), JAM_OK);
    assert_int_equal(fclose(f), 0);
    return text;
}

/* Two grains and one contact, every number chosen with a known hex form. */
static void hand_made(jam_packing *pk, int with_contact)
{
    assert_int_equal(jam_packing_alloc(pk, 2, with_contact), JAM_OK);
    pk->box = 4.5;                     /* 0x1.2p+2 */
    pk->mu = 0.5;                      /* 0x1p-1 */
    pk->p_target = 0.25;               /* 0x1p-2 */
    pk->pressure = 3.0;                /* 0x1.8p+1 */
    pk->converged = 1;
    pk->steps = 123456789012L;
    pk->x[0] = 1.0, pk->x[1] = 2.0;    /* 0x1p+0 0x1p+1 */
    pk->y[0] = 0.75, pk->y[1] = -1.5;  /* 0x1.8p-1 -0x1.8p+0 */
    pk->r[0] = 0.5, pk->r[1] = 0.625;  /* 0x1p-1 0x1.4p-1 */
    pk->vx[0] = 0, pk->vx[1] = -0.0;   /* 0x0p+0 -0x0p+0 */
    pk->vy[0] = 8, pk->vy[1] = 0.125;  /* 0x1p+3 0x1p-3 */
    pk->omega[0] = -2, pk->omega[1] = 1024;   /* -0x1p+1 0x1p+10 */
    if (with_contact) {
        pk->ci[0] = 0, pk->cj[0] = 1;
        pk->fn[0] = 6.0;               /* 0x1.8p+2 */
        pk->ft[0] = -0.375;            /* -0x1.8p-2 */
        pk->overlap[0] = 0.0625;       /* 0x1p-4 */
    }
}

static void test_fields(void **state)
{
    (void)state;
    jam_packing pk;
    hand_made(&pk, 1);
    assert_string_equal(content(&pk), "jam-packing-content 1\n"
                                      "box 0x1.2p+2\n"
                                      "mu 0x1p-1\n"
                                      "p_target 0x1p-2\n"
                                      "pressure 0x1.8p+1\n"
                                      "converged 1\n"
                                      "steps 123456789012\n"
                                      "x 2 0x1p+0 0x1p+1\n"
                                      "y 2 0x1.8p-1 -0x1.8p+0\n"
                                      "r 2 0x1p-1 0x1.4p-1\n"
                                      "vx 2 0x0p+0 -0x0p+0\n"
                                      "vy 2 0x1p+3 0x1p-3\n"
                                      "omega 2 -0x1p+1 0x1p+10\n"
                                      "ci 1 0\n"
                                      "cj 1 1\n"
                                      "fn 1 0x1.8p+2\n"
                                      "ft 1 -0x1.8p-2\n"
                                      "overlap 1 0x1p-4\n");
    jam_packing_free(&pk);
}

static void test_no_contacts(void **state)
{
    (void)state;
    jam_packing pk;
    hand_made(&pk, 0);
    const char *t = content(&pk);
    assert_non_null(strstr(t, "omega 2 -0x1p+1 0x1p+10\nci 0\ncj 0\nfn 0\nft 0\noverlap 0\n"));
    /* and the text ends there */
    size_t len = strlen(t), tail = strlen("overlap 0\n");
    assert_string_equal(t + len - tail, "overlap 0\n");
    jam_packing_free(&pk);
}

static void test_hex_round_trip(void **state)
{
    (void)state;
    const double v[] = {0.1, 1.0 / 3.0, -0.0, 4.9406564584124654e-324, 2.2250738585072009e-308,
                        DBL_MAX, -DBL_MIN, 15.477428371430177, 1e-17};
    enum { NV = sizeof v / sizeof v[0] };
    jam_packing pk;
    assert_int_equal(jam_packing_alloc(&pk, NV, 0), JAM_OK);
    memcpy(pk.x, v, sizeof v);
    const char *t = strstr(content(&pk), "\nx ");
    assert_non_null(t);
    char *p;
    assert_int_equal(strtol(t + 3, &p, 10), NV);
    for (int i = 0; i < NV; i++) {
        double back = strtod(p, &p);
        assert_memory_equal(&back, &v[i], sizeof back);   /* the same bits */
    }
    assert_int_equal(*p, '\n');
    jam_packing_free(&pk);
}

static void test_meta_left_out(void **state)
{
    (void)state;
    jam_packing pk;
    hand_made(&pk, 1);
    char before[sizeof text];
    strcpy(before, content(&pk));
    assert_int_equal(jam_packing_meta_set(&pk.meta, "code_version", "src-000000000000"), JAM_OK);
    assert_int_equal(jam_packing_meta_set(&pk.meta, "kernel", "avx2"), JAM_OK);
    assert_string_equal(content(&pk), before);
    /* while one bit of a grain's position changes it */
    pk.x[1] = nextafter(pk.x[1], 3.0);
    assert_string_not_equal(content(&pk), before);
    jam_packing_free(&pk);
}

static void test_stream_failure(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/content.txt", dir);
    FILE *f = fopen(path, "w");
    fclose(f);
    f = fopen(path, "r");   /* a stream that cannot be written */
    jam_packing pk;
    hand_made(&pk, 1);
    assert_int_equal(jam_packing_content_write(f, &pk), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), "packing content"));
    fclose(f);
    jam_packing_free(&pk);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fields),
        cmocka_unit_test(test_no_contacts),
        cmocka_unit_test(test_hex_round_trip),
        cmocka_unit_test(test_meta_left_out),
        cmocka_unit_test_setup_teardown(test_stream_failure, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
