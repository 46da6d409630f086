/* strhash.h — the string hash of the open-addressing tables keyed by a
 * packing's target path (event_summary.c, progress.c): 64-bit FNV-1a. */
#ifndef JAM_STRHASH_H
#define JAM_STRHASH_H

#include <stdint.h>

static inline uint64_t jam_strhash(const char *s)
{
    uint64_t h = 1469598103934665603ull;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

#endif
