/* fuzz_scene.c — libFuzzer harness for the scene parser: the input bytes are
 * a scene file, loaded as a whole scene and as one (mu, p) point with its
 * overrides; a scene that loads is then formatted (stamp, metadata), which
 * walks every row of the parameter table.  Any crash, sanitizer report or
 * leak is a bug; errors are fine.  Build and run: make fuzz (hardening.mk). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "packing.h"
#include "scene.h"

static char path[256];

static void remove_input(void) { unlink(path); }

static void write_input(const uint8_t *data, size_t size)
{
    if (!path[0]) {
        const char *dir = getenv("TMPDIR");
        snprintf(path, sizeof path, "%s/fuzz_scene.%ld.scene", dir && *dir ? dir : "/tmp",
                 (long)getpid());
        atexit(remove_input);
    }
    FILE *f = fopen(path, "wb");
    if (!f)
        abort();
    if (size && fwrite(data, 1, size, f) != size)
        abort();
    if (fclose(f))
        abort();
}

/* One parameter into packing metadata, as sim_run.c puts them. */
static jam_status put_meta(void *meta, const char *key, const char *value)
{
    return jam_packing_meta_set(meta, key, value);
}

static void exercise(const jam_scene *s)
{
    FILE *null = fopen("/dev/null", "w");
    if (null) {
        jam_scene_write_physics(null, s);
        fclose(null);
    }
    jam_packing_meta m = {0};
    jam_scene_each_value(s, put_meta, &m);
    jam_packing_meta_free(&m);
    (void)jam_scene_point_seed(s, s->mu, s->p_target, 3);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    write_input(data, size);
    jam_scene s;
    if (jam_scene_load(path, &s, NULL, NULL) == JAM_OK)
        exercise(&s);
    /* a point: the first grid values if any, else a fixed one */
    char mu[32] = "0.1", p[32] = "1e-3";
    if (jam_scene_load(path, &s, NULL, NULL) == JAM_OK && s.n_mu > 0 && s.n_p > 0) {
        snprintf(mu, sizeof mu, "%s", s.mu_text[0]);
        snprintf(p, sizeof p, "%s", s.p_text[0]);
    }
    if (jam_scene_load(path, &s, mu, p) == JAM_OK)
        exercise(&s);
    return 0;
}
