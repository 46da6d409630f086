/* status.h — error values shared by the whole library.
 *
 * Library code never exits and never prints to stdout: it returns a
 * jam_status and leaves a human-readable message (with file and line) in a
 * thread-local buffer that the tool's main() prints.  Tools map the status to
 * their documented exit code with jam_exit_code(). */
#ifndef JAM_STATUS_H
#define JAM_STATUS_H

typedef enum {
    JAM_OK = 0,
    JAM_ERR_USAGE,          /* bad command line                      exit 2 */
    JAM_ERR_INPUT,          /* bad scene / bad value / bad file      exit 3 */
    JAM_ERR_IO,             /* cannot read or write a file           exit 4 */
    JAM_ERR_NUMERIC,        /* NaN, blow-up, degenerate fit          exit 5 */
    JAM_NOT_CONVERGED,      /* ran to its cap; result kept, flagged  exit 6 */
    JAM_INTERRUPTED,        /* SIGINT/SIGTERM; checkpoint written    exit 7 */
    JAM_ERR_NOMEM           /* allocation failed                     exit 8 */
} jam_status;

/* Record an error message (printf-style) with the caller's file and line;
 * returns the status so that `return JAM_FAIL(JAM_ERR_INPUT, "...")` works. */
jam_status jam_fail_at(const char *file, int line, jam_status st,
                       const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
#define JAM_FAIL(st, ...) jam_fail_at(__FILE__, __LINE__, (st), __VA_ARGS__)

const char *jam_last_error(void);      /* message of the last JAM_FAIL        */
void jam_clear_error(void);
const char *jam_status_name(jam_status st);
int jam_exit_code(jam_status st);      /* documented exit code, see above     */

#endif
