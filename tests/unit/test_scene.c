/* test_scene.c — the parameter table: defaults (the spec's recommended
 * values where docs/MODEL.md fixes them), parsing of scene files (comments,
 * lists, enums, exact 64-bit seeds), errors that name file:line and the key,
 * an empty or comments-only file refused naming it, a key given twice
 * refused naming both lines,
 * range and cross-key checks, override lines that apply to their point
 * only, the per-packing seed (distinct per realization, mu and p; a function
 * of the values, not of list order or spelling), the physics stamp, and the
 * provenance written into packings. */
#include "sim_fixtures.h"

static char path[400];

static void scene_file(const char *name, const char *text)
{
    snprintf(path, sizeof path, "%s/%s", fx_dir, name);
    fx_write_text(path, text);
}

static char *stamp_of(const jam_scene *s)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    jam_scene_write_physics(f, s);
    fclose(f);
    return buf;
}

static void test_defaults(void **state)
{
    (void)state;
    jam_scene s;
    jam_scene_defaults(&s);
    /* fixed by the paper or chosen in docs/MODEL.md (each key's section) */
    assert_int_equal(s.n, 1000);
    assert_int_equal(s.poly_shape, JAM_POLY_FLAT);
    assert_true(s.poly_width == 0.2);           /* diameters in [0.8, 1.2] */
    assert_int_equal(s.mass_model, JAM_MASS_SPHERE);
    assert_int_equal(s.normal_law, JAM_LAW_HERTZ);
    assert_true(s.k_n == 1.0 && s.kt_ratio == 1.0);   /* k_t = k_n at nu = 0 */
    assert_true(s.omega0 == 0.06);
    assert_true(s.phi_init == 0.3);
    assert_true(s.tol_pressure == 1e-4 && s.tol_force == 1e-5 && s.tol_ke == 1e-10);
    assert_true(s.tol_rs == 1e-9);
    assert_int_equal(s.hold_steps, 10000);
    assert_true(s.damp_contact == 0.0 && s.damp_initial > 0 && s.damp_final > 0);
    assert_int_equal(s.seed, 20070101UL);
    /* grid and point empty */
    assert_int_equal(s.n_mu, 0);
    assert_int_equal(s.n_p, 0);
    assert_true(s.mu == 0.0 && s.p_target == 0.0);
    assert_string_equal(s.name, "unnamed");
    assert_ok(jam_scene_validate(&s));
    /* a scene of one key that repeats a default gives exactly the defaults
     * (and its name) */
    scene_file("one.scene", "# nothing else\n\n   \nn = 1000\n");
    jam_scene e;
    assert_ok(jam_scene_load(path, &e, NULL, NULL));
    assert_string_equal(e.name, "one");
    snprintf(e.name, sizeof e.name, "unnamed");
    char *a = stamp_of(&s), *b = stamp_of(&e);
    assert_string_equal(a, b);
    free(a);
    free(b);
    assert_int_equal(memcmp(&s, &e, offsetof(jam_scene, name)), 0);
}

/* An empty file, or one of comments and blank lines only, is refused naming
 * the file: it would run every default (N = 1000) without a word. */
static void test_empty_refused(void **state)
{
    (void)state;
    const char *texts[] = {"", "# nothing\n\n   \n", "\t# only comments\n# n = 64\n"};
    for (size_t k = 0; k < sizeof texts / sizeof *texts; k++) {
        scene_file("empty.scene", texts[k]);
        jam_scene e;
        jam_clear_error();
        assert_int_equal(jam_scene_load(path, &e, NULL, NULL), JAM_ERR_INPUT);
        char want[500];
        snprintf(want, sizeof want,
                 "%s: no 'key = value' line (the file is empty or only comments)", path);
        assert_non_null(strstr(jam_last_error(), want));
    }
    /* override lines alone are a scene (of defaults, varied per point) */
    scene_file("over.scene", "override 0.1 1e-3 n = 64\n");
    jam_scene e;
    assert_ok(jam_scene_load(path, &e, "0.1", "1e-3"));
    assert_int_equal(e.n, 64);
}

/* A key given twice is an error naming both lines, not the last one winning;
 * an override of a key the base sets is no repetition. */
static void test_key_twice(void **state)
{
    (void)state;
    scene_file("twice.scene", "n = 64\n# more\nmu_list = 0.1\n\nn = 65\n");
    jam_scene e;
    assert_int_equal(jam_scene_load(path, &e, NULL, NULL), JAM_ERR_INPUT);
    char want[600];
    snprintf(want, sizeof want,
             "%s:5: key 'n' given twice (first on line 1); a scene gives each key once "
             "('override MU P n = ...' varies it per point)", path);
    assert_non_null(strstr(jam_last_error(), want));
    scene_file("lists.scene", "mu_list = 0.1\np_list = 1e-3\nmu_list = 1\n");
    assert_int_equal(jam_scene_load(path, &e, NULL, NULL), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), ":3: key 'mu_list' given twice (first on line 1)"));
    scene_file("over2.scene", "n = 64\noverride 0.1 1e-3 n = 65\noverride 1 1e-3 n = 66\n");
    assert_ok(jam_scene_load(path, &e, "0.1", "1e-3"));
    assert_int_equal(e.n, 65);
    assert_ok(jam_scene_load(path, &e, NULL, NULL));
    assert_int_equal(e.n, 64);
}

static void test_parse_values(void **state)
{
    (void)state;
    scene_file("vals.scene",
               "# a comment line\n"
               "n = 77   # trailing comment\n"
               "\tpoly_shape=gaussian\n"
               "poly_width = 0.2385\n"
               "mass_model = disk\n"
               "normal_law = linear\n"
               "k_n = 3.5e2\n"
               "mu_list = 0.001, 0.1 1e3\n"
               "p_list = 5e-6 2e-5\n"
               "seed = 9007199254740993\n"
               "hold_steps = 1234\n"
               "realizations = 30\n");
    jam_scene s;
    assert_ok(jam_scene_load(path, &s, NULL, NULL));
    assert_string_equal(s.name, "vals");
    assert_int_equal(s.n, 77);
    assert_int_equal(s.poly_shape, JAM_POLY_GAUSSIAN);
    assert_true(s.poly_width == 0.2385);
    assert_int_equal(s.mass_model, JAM_MASS_DISK);
    assert_int_equal(s.normal_law, JAM_LAW_LINEAR);
    assert_true(s.k_n == 350.0);
    assert_int_equal(s.n_mu, 3);
    assert_true(s.mu_list[0] == 0.001 && s.mu_list[1] == 0.1 && s.mu_list[2] == 1e3);
    assert_string_equal(s.mu_text[2], "1e3");
    assert_int_equal(s.n_p, 2);
    assert_true(s.p_list[0] == 5e-6 && s.p_list[1] == 2e-5);
    assert_true(s.seed == 9007199254740993UL);   /* 2^53 + 1: not via a double */
    assert_int_equal(s.hold_steps, 1234);
    assert_int_equal(s.realizations, 30);
    /* keys not named keep their defaults */
    assert_true(s.omega0 == 0.06);
    /* and the point given to load becomes (mu, p_target) */
    assert_ok(jam_scene_load(path, &s, "0.1", "2e-5"));
    assert_true(s.mu == 0.1 && s.p_target == 2e-5);
}

/* Every error names the file and line, and what is wrong. */
static void test_errors(void **state)
{
    (void)state;
    struct { const char *text; const char *line; const char *needle; } bad[] = {
        {"n = 64\nhold_stepz = 10\n", ":2:", "unknown key 'hold_stepz'"},
        {"n = 64\n\n# c\nn 64\n", ":4:", "expected 'key = value'"},
        {"n = 1\n", ":1:", "out of range"},
        {"dt_fraction = 0.5\n", ":1:", "out of range"},
        {"n = 64.5\n", ":1:", "not an integer"},
        {"n = sixty\n", ":1:", "not a number"},
        {"n = 64 65\n", ":1:", "not a number"},
        {"poly_shape = cubic\n", ":1:", "not one of"},
        {"normal_law = Hertz\n", ":1:", "not one of"},
        {"mu_list = 0.1 0.2 0.1\n", ":1:", "repeated"},
        {"mu_list = 0.1 -1\n", ":1:", "'-1'"},
        {"p_list = 0\n", ":1:", "'0'"},
        {"n = \n", ":1:", "empty key or value"},
        {"= 3\n", ":1:", "empty key or value"},
        {"skin = nan\n", ":1:", "skin"},
        {"n = 64\noverride 0.1 nope hold_steps = 5\n", ":2:", "override MU P"},
        {"override 0.1 1e-3 hold_stepz = 5\n", ":1:", "unknown key 'hold_stepz'"},
        {"override 0.1 1e-3 n = 0\n", ":1:", "out of range"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        scene_file("bad.scene", bad[k].text);
        jam_scene s;
        jam_status st = jam_scene_load(path, &s, NULL, NULL);
        const char *msg = jam_last_error();
        if (st != JAM_ERR_INPUT || !strstr(msg, path) || !strstr(msg, bad[k].line) ||
            !strstr(msg, bad[k].needle)) {
            print_error("case %zu (%s): status %s, message '%s'\n", k, bad[k].text,
                        jam_status_name(st), msg);
            fail();
        }
    }
    /* a missing file is an I/O error naming it */
    snprintf(path, sizeof path, "%s/none.scene", fx_dir);
    jam_scene s;
    assert_int_equal(jam_scene_load(path, &s, NULL, NULL), JAM_ERR_IO);
    assert_non_null(strstr(jam_last_error(), path));
    /* a line longer than the buffer */
    char *longl = malloc(20000);
    memset(longl, ' ', 19990);
    memcpy(longl, "n = 64", 6);
    strcpy(longl + 19990, "\n");
    scene_file("long.scene", longl);
    free(longl);
    assert_int_equal(jam_scene_load(path, &s, NULL, NULL), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "too long"));
    /* a non-numeric point */
    scene_file("ok.scene", "n = 64\n");
    assert_int_equal(jam_scene_load(path, &s, "abc", "1e-3"), JAM_ERR_INPUT);
    /* jam_scene_set alone */
    jam_scene_defaults(&s);
    assert_int_equal(jam_scene_set(&s, "no_such_key", "1"), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "no_such_key"));
    assert_ok(jam_scene_set(&s, "omega0", "0.0617"));
    assert_true(s.omega0 == 0.0617);
}

static void test_validate(void **state)
{
    (void)state;
    jam_scene s;
    jam_scene_defaults(&s);
    s.damp_initial = s.damp_final = s.damp_contact = 0.0;
    assert_int_equal(jam_scene_validate(&s), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "damping"));
    s.damp_contact = 0.2385;   /* dashpots alone are allowed */
    assert_ok(jam_scene_validate(&s));
    jam_scene_defaults(&s);
    s.phi_init = 0.81;
    assert_int_equal(jam_scene_validate(&s), JAM_ERR_INPUT);
    jam_scene_defaults(&s);
    s.poly_width = 0.3;   /* legal in the table ... */
    assert_ok(jam_scene_validate(&s));
    /* ... and the file goes through the same checks */
    scene_file("damp.scene", "damp_initial = 0\ndamp_final = 0\n");
    assert_int_equal(jam_scene_load(path, &s, NULL, NULL), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "damping"));
}

static void test_override(void **state)
{
    (void)state;
    scene_file("ov.scene",
               "mu_list = 0.1 1\n"
               "p_list = 1e-4 1e-3\n"
               "hold_steps = 500\n"
               "override 0.1 1e-4 hold_steps = 777\n"
               "override 1 1e-3 damp_final = 0.2385\n"
               "override 1 1e-3 n = 321\n"
               "tol_force = 3e-5\n");
    jam_scene s, d;
    jam_scene_defaults(&d);
    assert_true(d.damp_final != 0.2385);
    /* no point: the base values */
    assert_ok(jam_scene_load(path, &s, NULL, NULL));
    assert_int_equal(s.hold_steps, 500);
    assert_true(s.damp_final == d.damp_final);
    assert_int_equal(s.n, 1000);
    /* (0.1, 1e-4): only its own override; later base lines still apply */
    assert_ok(jam_scene_load(path, &s, "0.1", "1e-4"));
    assert_int_equal(s.hold_steps, 777);
    assert_true(s.damp_final == d.damp_final);
    assert_int_equal(s.n, 1000);
    assert_true(s.tol_force == 3e-5);
    /* the point is matched by value, not by spelling */
    assert_ok(jam_scene_load(path, &s, "1e-1", "0.0001"));
    assert_int_equal(s.hold_steps, 777);
    /* (1, 1e-3): both of its overrides, not the other */
    assert_ok(jam_scene_load(path, &s, "1", "1e-3"));
    assert_int_equal(s.hold_steps, 500);
    assert_true(s.damp_final == 0.2385);
    assert_int_equal(s.n, 321);
    /* (0.1, 1e-3) and (1, 1e-4): none */
    assert_ok(jam_scene_load(path, &s, "0.1", "1e-3"));
    assert_int_equal(s.hold_steps, 500);
    assert_int_equal(s.n, 1000);
    assert_ok(jam_scene_load(path, &s, "1", "1e-4"));
    assert_true(s.damp_final == d.damp_final);
    /* the stamp of a point changes with its override only */
    jam_scene a, b, c;
    assert_ok(jam_scene_load(path, &a, "0.1", "1e-3"));
    assert_ok(jam_scene_load(path, &b, "0.1", "1e-4"));
    scene_file("ov2.scene",
               "mu_list = 0.1 1\np_list = 1e-4 1e-3\nhold_steps = 500\ntol_force = 3e-5\n");
    assert_ok(jam_scene_load(path, &c, "0.1", "1e-3"));
    char *sa = stamp_of(&a), *sc = stamp_of(&c), *sb = stamp_of(&b);
    assert_string_equal(sa, sc);
    assert_true(strstr(sb, "hold_steps = 777\n") != NULL);
    free(sa);
    free(sb);
    free(sc);
}

static void test_point_seed(void **state)
{
    (void)state;
    jam_scene s;
    jam_scene_defaults(&s);
    const double mus[] = {0, 1e-3, 0.01, 0.1, 1, 10, 1e3};
    const double ps[] = {4e-3, 5e-4, 2e-4, 5e-5, 2e-5, 5e-6};
    enum { NM = 7, NP = 6, NR = 30 };
    static unsigned long seen[NM * NP * NR];
    int k = 0;
    for (int m = 0; m < NM; m++)
        for (int p = 0; p < NP; p++)
            for (int r = 0; r < NR; r++) {
                unsigned long v = jam_scene_point_seed(&s, mus[m], ps[p], r);
                assert_true(v <= 0xffffffffUL);   /* mt19937 takes 32 bits */
                for (int q = 0; q < k; q++)
                    if (seen[q] == v) {
                        print_error("seed collision: mu %g p %g r %d\n", mus[m], ps[p], r);
                        fail();
                    }
                seen[k++] = v;
            }
    /* a function of the values: same (mu, p, r) => same seed, whatever the
     * list order or the spelling in the file */
    scene_file("s1.scene", "mu_list = 0.01 1 1000\np_list = 2e-5 5e-4\n");
    jam_scene a, b;
    assert_ok(jam_scene_load(path, &a, NULL, NULL));
    scene_file("s2.scene", "mu_list = 1e3 1.0 0.010\np_list = 5e-4 0.00002\n");
    assert_ok(jam_scene_load(path, &b, NULL, NULL));
    for (int m = 0; m < 3; m++)
        for (int p = 0; p < 2; p++)
            for (int r = 0; r < 4; r++)
                assert_int_equal(jam_scene_point_seed(&a, a.mu_list[m], a.p_list[p], r),
                                 jam_scene_point_seed(&b, b.mu_list[2 - m], b.p_list[1 - p], r));
    /* and of the scene seed */
    jam_scene c = a;
    c.seed = a.seed + 1;
    assert_int_not_equal(jam_scene_point_seed(&a, 0.01, 2e-5, 0),
                         jam_scene_point_seed(&c, 0.01, 2e-5, 0));
    /* the same point through jam_scene_load gives the same seed */
    assert_ok(jam_scene_load(path, &b, "1.0", "2e-5"));
    assert_int_equal(jam_scene_point_seed(&b, b.mu, b.p_target, 3),
                     jam_scene_point_seed(&a, 1, 2e-5, 3));
}

/* The stamp holds physics keys only: non-physics keys leave it alone. */
static void test_stamp(void **state)
{
    (void)state;
    jam_scene a;
    jam_scene_defaults(&a);
    a.mu = 0.1;
    a.p_target = 2e-5;
    char *s0 = stamp_of(&a);
    const char *nonphys[][2] = {{"skin", "0.3"}, {"checkpoint_every", "77"},
                                {"realizations", "30"}, {"mu_list", "0.1 1"},
                                {"p_list", "2e-5"}, {"extrapolate_p_max", "5e-4"}};
    for (size_t k = 0; k < sizeof nonphys / sizeof *nonphys; k++) {
        jam_scene b = a;
        assert_ok(jam_scene_set(&b, nonphys[k][0], nonphys[k][1]));
        char *s1 = stamp_of(&b);
        assert_string_equal(s0, s1);
        free(s1);
    }
    const char *phys[][2] = {{"n", "999"}, {"omega0", "0.0600001"}, {"damp_final", "0.051"},
                             {"seed", "20070102"}, {"normal_law", "linear"},
                             {"hold_steps", "10001"}, {"poly_shape", "gaussian"}};
    for (size_t k = 0; k < sizeof phys / sizeof *phys; k++) {
        jam_scene b = a;
        assert_ok(jam_scene_set(&b, phys[k][0], phys[k][1]));
        char *s1 = stamp_of(&b);
        if (strcmp(s0, s1) == 0) {
            print_error("changing %s leaves the stamp unchanged\n", phys[k][0]);
            fail();
        }
        free(s1);
    }
    jam_scene b = a;
    b.mu = 0.1000000000000001;
    char *s2 = stamp_of(&b);
    assert_string_not_equal(s0, s2);   /* %.17g: every bit of mu counts */
    free(s2);
    free(s0);
}

/* One parameter into packing metadata, as sim_run.c puts them. */
static jam_status put_meta(void *meta, const char *key, const char *value)
{
    return jam_packing_meta_set(meta, key, value);
}

/* Provenance: every key in the metadata, numbers exact. */
static void test_meta_and_help(void **state)
{
    (void)state;
    scene_file("meta.scene", "n = 64\nomega0 = 0.0617\nmu_list = 0.01 1\n");
    jam_scene s;
    assert_ok(jam_scene_load(path, &s, "0.01", "2.385e-4"));
    jam_packing_meta m = {0};
    assert_ok(jam_scene_each_value(&s, put_meta, &m));
    assert_string_equal(jam_packing_meta_get(&m, "scene"), "meta");
    assert_string_equal(jam_packing_meta_get(&m, "n"), "64");
    assert_true(strtod(jam_packing_meta_get(&m, "omega0"), NULL) == 0.0617);
    assert_true(strtod(jam_packing_meta_get(&m, "p_target"), NULL) == 2.385e-4);
    assert_string_equal(jam_packing_meta_get(&m, "normal_law"), "hertz");
    assert_string_equal(jam_packing_meta_get(&m, "mu_list"), "0.01 1");
    char *help = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&help, &len);
    jam_scene_print_help(f);
    fclose(f);
    /* --help lists every key written to the metadata */
    for (int k = 0; k < m.n; k++) {
        if (!strcmp(m.key[k], "scene") || !strcmp(m.key[k], "mu") || !strcmp(m.key[k], "p_target"))
            continue;
        char key[80];
        snprintf(key, sizeof key, "  %s ", m.key[k]);
        if (!strstr(help, key)) {
            print_error("--help-scene does not list '%s'\n", m.key[k]);
            fail();
        }
    }
    assert_true(m.n > 25);
    free(help);
    jam_packing_meta_free(&m);
}

/* Command-line values checked as the table checks them: the ends of each
 * range are in, a step beyond is out, integers where the table has them,
 * and the message names the option and the text. */
static void test_parse_arg(void **state)
{
    (void)state;
    double v;
    assert_ok(jam_scene_parse_arg("--mu", "mu", "0", &v));
    assert_true(v == 0);
    assert_ok(jam_scene_parse_arg("--mu", "mu", "1e12", &v));
    assert_int_equal(jam_scene_parse_arg("--mu", "mu", "-1e-300", &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "--mu '-1e-300'"));
    assert_ok(jam_scene_parse_arg("--p", "p", "1", &v));
    assert_ok(jam_scene_parse_arg("--p", "p", "1e-12", &v));
    assert_int_equal(jam_scene_parse_arg("--p", "p", "1.0000001", &v), JAM_ERR_INPUT);
    assert_int_equal(jam_scene_parse_arg("--p", "p", "0", &v), JAM_ERR_INPUT);
    assert_ok(jam_scene_parse_arg("-r", "realization", "07", &v));
    assert_true(v == 7);
    assert_ok(jam_scene_parse_arg("-r", "realization", "9999", &v));
    assert_int_equal(jam_scene_parse_arg("-r", "realization", "10000", &v), JAM_ERR_INPUT);
    assert_int_equal(jam_scene_parse_arg("-r", "realization", "0.5", &v), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "-r '0.5': not an integer"));
    assert_int_equal(jam_scene_parse_arg("-r", "realization", "", &v), JAM_ERR_INPUT);
    /* any numeric key: its own range and type */
    assert_ok(jam_scene_parse_arg("--steps", "max_steps", "1e3", &v));
    assert_true(v == 1000);
    assert_int_equal(jam_scene_parse_arg("--steps", "max_steps", "0", &v), JAM_ERR_INPUT);
    assert_int_equal(jam_scene_parse_arg("--dt", "dt_fraction", "0.2", &v), JAM_ERR_INPUT);
    assert_ok(jam_scene_parse_arg("--dt", "dt_fraction", "0.15", &v));
    /* not a numeric quantity: the caller's mistake */
    assert_int_equal(jam_scene_parse_arg("--law", "normal_law", "1", &v), JAM_ERR_USAGE);
    assert_int_equal(jam_scene_parse_arg("--x", "no_such_key", "1", &v), JAM_ERR_USAGE);
    /* the point of jam_scene_load is checked the same way */
    scene_file("ok.scene", "n = 64\n");
    jam_scene sc;
    assert_int_equal(jam_scene_load(path, &sc, "-0.5", "1e-3"), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "point mu '-0.5'"));
    assert_int_equal(jam_scene_load(path, &sc, "0.1", "2"), JAM_ERR_INPUT);
    assert_non_null(strstr(jam_last_error(), "point p '2'"));
    assert_ok(jam_scene_load(path, &sc, "0", "1e-3"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_defaults, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_empty_refused, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_key_twice, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_parse_values, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_errors, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_parse_arg, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_validate, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_override, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_point_seed, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test(test_stamp),
        cmocka_unit_test_setup_teardown(test_meta_and_help, fx_setup_dir, fx_teardown_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
