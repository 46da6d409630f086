/* jam_packing_content — print the physical content of a packing file as
 * canonical text (src/analysis/packing_content.h): what the simulation produced,
 * without the parameters and provenance the file also carries (code version,
 * kernel name), so that a rerun by other code can be compared exactly with
 * published results (pipeline/results.mk: `make check-results`). */
#include <getopt.h>
#include <stdio.h>

#include "packing.h"
#include "packing_content.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_packing_content [--meta KEY] PACKING.h5\n"
    "Print the content of a packing (grains, contacts, forces, observables;\n"
    "not its parameters or provenance) as canonical text on stdout: one line\n"
    "per field, doubles as C99 hex floats, so equal text = equal bits.\n"
    "  -m, --meta KEY   print instead the value of parameter KEY of the file\n"
    "                   (e.g. code_version, force_kernel)\n"
    "  -h, --help       this text\n"
    "exit: 0 ok, 2 usage, 3 not a jam-packing file (or bad values, or no\n"
    "      parameter KEY),\n"
    "      4 I/O error, 8 out of memory\n";

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"meta", required_argument, 0, 'm'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    const char *meta_key = NULL;
    int c;
    while ((c = getopt_long(argc, argv, "m:h", opts, NULL)) != -1) {
        if (c == 'm') {
            meta_key = optarg;
            continue;
        }
        if (c == 'h') {
            fputs(usage_text, stdout);
            return 0;
        }
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    if (optind != argc - 1) {
        fprintf(stderr, "jam_packing_content: error: expected one packing file\n%s", usage_text);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    jam_packing pk;
    jam_status st = jam_packing_read(argv[optind], &pk);
    if (st == JAM_OK) {
        const char *value = meta_key ? jam_packing_meta_get(&pk.meta, meta_key) : NULL;
        if (meta_key && !value)
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: no parameter '%s'", argv[optind], meta_key);
        else if (meta_key)
            printf("%s\n", value);
        else
            st = jam_packing_content_write(stdout, &pk);
        if (st == JAM_OK && fflush(stdout) != 0)
            st = JAM_FAIL(JAM_ERR_IO, "%s: writing its content to stdout failed", argv[optind]);
        jam_packing_free(&pk);
    }
    if (st != JAM_OK) {
        fprintf(stderr, "jam_packing_content: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
