/* test_scene_extra.c — two scene-file readings that once went wrong: a seed
 * written in exponent notation, and a per-point override followed by a
 * base line of the same key (src/model/scene.c). */
#include "sim_fixtures.h"

static char path[400];
static void scene_file(const char *text)
{
    snprintf(path, sizeof path, "%s/x.scene", fx_dir);
    fx_write_text(path, text);
}

/* seed = 2.385e6 passes the numeric and integer checks (2385000) but is then
 * re-parsed with strtoul, which stops at the '.', giving seed = 2. */
static void test_seed_exponent_notation(void **state)
{
    (void)state;
    jam_scene s;
    scene_file("seed = 2.385e6\n");
    jam_status st = jam_scene_load(path, &s, NULL, NULL);
    /* either refused or read as 2385000 — never silently 2 */
    if (st == JAM_OK)
        assert_int_equal(s.seed, 2385000UL);
    scene_file("seed = 1e3\n");
    st = jam_scene_load(path, &s, NULL, NULL);
    if (st == JAM_OK)
        assert_int_equal(s.seed, 1000UL);
}

/* An override applies to its point whatever its place in the file: a base
 * line further down must not silently undo it. */
static void test_override_wins_over_later_base_line(void **state)
{
    (void)state;
    scene_file("mu_list = 0.1\np_list = 1e-4\n"
               "override 0.1 1e-4 hold_steps = 777\n"
               "hold_steps = 500\n");
    jam_scene s;
    assert_int_equal(jam_scene_load(path, &s, "0.1", "1e-4"), JAM_OK);
    assert_int_equal(s.hold_steps, 777);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_seed_exponent_notation, fx_setup_dir, fx_teardown_dir),
        cmocka_unit_test_setup_teardown(test_override_wins_over_later_base_line, fx_setup_dir, fx_teardown_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
