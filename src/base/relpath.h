/* relpath.h — how an output names its inputs: as paths relative to the
 * folder the output is written to, so that the same run under another data
 * folder (make DATA=...) writes the same bytes. */
#ifndef JAM_RELPATH_H
#define JAM_RELPATH_H

#include <stddef.h>

/* INPUT as seen from the folder that holds (or will hold) OUTPUT: both
 * folders are resolved (realpath: symlinks, "..", the working directory),
 * the file name of INPUT is kept as given, e.g. "r00.h5" next to the
 * output, "points/mu_0.1/p_1e-3/point.tsv" below it, "../x/r00.h5" beside
 * it.  If a folder cannot be resolved (it does not exist: reading or writing
 * then fails anyway) or the result does not fit, INPUT is copied as given.
 * Returns BUF. */
char *jam_relpath(const char *input, const char *output, char *buf, size_t size);

#endif
