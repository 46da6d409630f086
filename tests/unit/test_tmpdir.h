/* test_tmpdir.h — the scratch folder of a cmocka test program: setup()
 * makes $TMPDIR/<TEST_TMPDIR_NAME>.XXXXXX (TMPDIR unset: /tmp), teardown()
 * empties and removes it, count_entries() says how many files are in it (to
 * prove nothing was left behind); and assert_close(), a double comparison
 * with a tolerance.
 * Define TEST_TMPDIR_NAME before including; include after cmocka.h.  A
 * program that needs only assert_close() may leave the folder helpers unused. */
#ifndef TEST_TMPDIR_H
#define TEST_TMPDIR_H

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#define assert_close(a, b, tol) assert_close_at((a), (b), (tol), #a, __FILE__, __LINE__)
static __attribute__((unused)) void assert_close_at(double a, double b, double tol, const char *what,
                            const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s = %.17g, expected %.17g (tolerance %g)\n", what, a, b, tol);
        _fail(file, line);
    }
}

static char dir[256];

static __attribute__((unused)) int tmpdir_make(void)
{
    const char *tmp = getenv("TMPDIR");
    int len = snprintf(dir, sizeof dir, "%s/" TEST_TMPDIR_NAME ".XXXXXX", tmp && *tmp ? tmp : "/tmp");
    return len < (int)sizeof dir && mkdtemp(dir) ? 0 : -1;
}

static __attribute__((unused)) void tmpdir_remove(void)
{
    DIR *d = opendir(dir);
    if (d) {
        struct dirent *e;
        char p[512];
        while ((e = readdir(d)))
            if (e->d_name[0] != '.') {
                snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
                unlink(p);
            }
        closedir(d);
    }
    rmdir(dir);
}

/* Define TEST_TMPDIR_OWN_SETUP to write setup/teardown around the two above. */
#ifndef TEST_TMPDIR_OWN_SETUP
static __attribute__((unused)) int setup(void **state)
{
    (void)state;
    return tmpdir_make();
}

static __attribute__((unused)) int teardown(void **state)
{
    (void)state;
    tmpdir_remove();
    return 0;
}
#endif

static __attribute__((unused)) int count_entries(void)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (e->d_name[0] != '.') n++;
    closedir(d);
    return n;
}

#endif
