/* fuzz_packing.c — libFuzzer harness for the packing reader: the input bytes
 * are an HDF5 file given to jam_packing_read().  A packing that reads must be
 * self-consistent (the invariants the reader promises: contacts ci < cj < n,
 * a positive finite box, finite values); a refusal must leave *pk empty.
 * HDF5 itself is not instrumented, so coverage guidance comes from our code
 * only; crashes inside libhdf5 on crafted files are still caught. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "packing.h"

static char path[256];

static void remove_input(void) { unlink(path); }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!path[0]) {
        const char *dir = getenv("TMPDIR");
        snprintf(path, sizeof path, "%s/fuzz_packing.%ld.h5", dir && *dir ? dir : "/tmp",
                 (long)getpid());
        atexit(remove_input);
    }
    FILE *f = fopen(path, "wb");
    if (!f || (size && fwrite(data, 1, size, f) != size) || fclose(f))
        abort();
    jam_packing pk;
    jam_status st = jam_packing_read(path, &pk);
    if (st != JAM_OK) {
        if (pk.x || pk.ci || pk.meta.n || pk.n)
            abort();   /* a refusal leaves the packing empty */
        return 0;
    }
    if (!(pk.box > 0) || !isfinite(pk.box) || pk.n < 0 || pk.nc < 0)
        abort();
    for (int i = 0; i < pk.n; i++)
        if (!isfinite(pk.x[i] + pk.y[i] + pk.r[i] + pk.vx[i] + pk.vy[i] + pk.omega[i]))
            abort();
    for (int c = 0; c < pk.nc; c++)
        if (pk.ci[c] < 0 || pk.ci[c] >= pk.cj[c] || pk.cj[c] >= pk.n ||
            !isfinite(pk.fn[c] + pk.ft[c] + pk.overlap[c]))
            abort();
    for (int k = 0; k < pk.meta.n; k++)
        if (!pk.meta.key[k] || !pk.meta.value[k] || strlen(pk.meta.key[k]) == 0)
            abort();
    jam_packing_free(&pk);
    return 0;
}
