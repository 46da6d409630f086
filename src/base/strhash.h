/* strhash.h — the string hash of the open-addressing tables keyed by a
 * packing's target path (event_summary.c, progress.c) and of the ledger's
 * row checksums (ledger.c): 64-bit FNV-1a. */
#ifndef JAM_STRHASH_H
#define JAM_STRHASH_H

#include <stddef.h>
#include <stdint.h>

#define JAM_STRHASH_SEED 1469598103934665603ull

/* Continue hash H over the N bytes at S. */
static inline uint64_t jam_strhash_bytes(uint64_t h, const char *s, size_t n)
{
    for (size_t k = 0; k < n; k++)
        h = (h ^ (unsigned char)s[k]) * 1099511628211ull;
    return h;
}

static inline uint64_t jam_strhash(const char *s)
{
    uint64_t h = JAM_STRHASH_SEED;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

#endif
