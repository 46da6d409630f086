/* test_status.c — the error values of src/base/status.h: every status maps
 * to the exit code its comment documents and has its own name; JAM_FAIL
 * returns the status it was given and leaves the message with the caller's
 * file (base name) and line; jam_clear_error empties it; an over-long message
 * is cut, not overrun; the message buffer is per thread. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "status.h"

/* The table of status.h's comments, written out independently. */
static const struct {
    jam_status st;
    int exit_code;
} DOCUMENTED[] = {
    {JAM_OK, 0},          {JAM_ERR_USAGE, 2},     {JAM_ERR_INPUT, 3},    {JAM_ERR_IO, 4},
    {JAM_ERR_NUMERIC, 5}, {JAM_NOT_CONVERGED, 6}, {JAM_INTERRUPTED, 7}, {JAM_ERR_NOMEM, 8},
};
enum { NSTATUS = sizeof DOCUMENTED / sizeof DOCUMENTED[0] };

static void test_exit_codes(void **state)
{
    (void)state;
    for (int k = 0; k < NSTATUS; k++)
        assert_int_equal(jam_exit_code(DOCUMENTED[k].st), DOCUMENTED[k].exit_code);
}

static void test_names_distinct(void **state)
{
    (void)state;
    assert_string_equal(jam_status_name(JAM_OK), "ok");
    for (int a = 0; a < NSTATUS; a++) {
        const char *na = jam_status_name(DOCUMENTED[a].st);
        assert_non_null(na);
        assert_true(strlen(na) > 0);
        assert_string_not_equal(na, "unknown");
        for (int b = a + 1; b < NSTATUS; b++)
            assert_string_not_equal(na, jam_status_name(DOCUMENTED[b].st));
    }
}

static void test_fail_message(void **state)
{
    (void)state;
    int line = __LINE__ + 1;
    jam_status st = JAM_FAIL(JAM_ERR_INPUT, "%s: value %d too large", "scene.txt", 42);
    assert_int_equal(st, JAM_ERR_INPUT);
    char want[128];
    snprintf(want, sizeof want, "scene.txt: value 42 too large [test_status.c:%d]", line);
    assert_string_equal(jam_last_error(), want);
    /* the next failure replaces the message */
    assert_int_equal(JAM_FAIL(JAM_ERR_IO, "second"), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), "second ["));
    assert_null(strstr(jam_last_error(), "scene.txt"));
    jam_clear_error();
    assert_string_equal(jam_last_error(), "");
}

static void test_long_message_cut(void **state)
{
    (void)state;
    char big[3000];
    memset(big, 'x', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    assert_int_equal(JAM_FAIL(JAM_ERR_NUMERIC, "%s", big), JAM_ERR_NUMERIC);
    size_t len = strlen(jam_last_error());
    assert_true(len > 800);     /* most of it kept */
    assert_true(len < 1024);    /* but within the buffer */
    assert_int_equal(jam_last_error()[0], 'x');
}

static void *fail_in_thread(void *arg)
{
    (void)arg;
    static char seen[64];
    snprintf(seen, sizeof seen, "%s", jam_last_error());   /* before: empty */
    JAM_FAIL(JAM_ERR_IO, "in the thread");
    return seen;
}

static void test_thread_local(void **state)
{
    (void)state;
    JAM_FAIL(JAM_ERR_INPUT, "in main");
    pthread_t t;
    assert_int_equal(pthread_create(&t, NULL, fail_in_thread, NULL), 0);
    void *seen;
    assert_int_equal(pthread_join(t, &seen), 0);
    assert_string_equal((const char *)seen, "");
    assert_non_null(strstr(jam_last_error(), "in main ["));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exit_codes),
        cmocka_unit_test(test_names_distinct),
        cmocka_unit_test(test_fail_message),
        cmocka_unit_test(test_long_message_cut),
        cmocka_unit_test(test_thread_local),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
