/* error_text.h — a library error message as text for a table.
 *
 * jam_last_error() carries " [file.c:line]" (its own, and those of the
 * messages it quotes).  Text that lands in a table (a fit refused, in
 * muscale.tsv and verify.tsv) leaves them out: a table's bytes must not move
 * when only the code's line numbers do.  stderr and the event log keep them.
 * (Here, not in base/status: base is part of the simulator's identity.) */
#ifndef JAM_ERROR_TEXT_H
#define JAM_ERROR_TEXT_H

#include <stddef.h>

/* msg without its locations, into out (n bytes, cut if longer); out. */
char *jam_error_text(const char *msg, char *out, size_t n);

/* jam_last_error() so, in a per-thread buffer. */
const char *jam_last_error_text(void);

#endif
