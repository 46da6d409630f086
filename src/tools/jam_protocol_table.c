/* jam_protocol_table — the tables of the protocol study (`make protocol`,
 * pipeline/protocol.mk, docs/STUDIES.md "Protocol study"): d = z - 3 - n_m,
 * z, n_m and phi_+R of each study scene at each of its (mu, p) points, and
 * their differences from a reference scene (the default protocol) at the
 * same point, paired by realization or (--unpaired) differences of means;
 * --zero OUT also the p -> 0 values of each scene's zero.tsv.  What the
 * tables hold and how they are made: src/studies/protocol_table.h. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

#include "parse_num.h"
#include "protocol_table.h"
#include "status.h"

static const char *usage_text =
    "usage: jam_protocol_table -o OUT.tsv [--unpaired] [--zero ZERO_OUT.tsv]\n"
    "                          [--d-se-target E] REF_DIR [DIR...]\n"
    "One row per scene (data folder DATA/<scene>, REF_DIR first) and (mu, p):\n"
    "means and standard errors over converged realizations of d = z - 3 - n_m,\n"
    "z, n_m, phi_pR, and their differences from REF_DIR at the same point:\n"
    "paired by realization index (scenes with the same seeds), or with\n"
    "--unpaired as differences of means, errors in quadrature.\n"
    "  -o, --output OUT      the table (written atomically)\n"
    "      --unpaired        differences of means (scenes of different N)\n"
    "      --zero OUT        also the p -> 0 values of each DIR/zero.tsv per mu\n"
    "      --d-se-target E   n_real_needed: realizations for s.e.(d) <= E\n"
    "                        (default 0.03)\n"
    "Reads DIR/realizations.tsv, DIR/points/*/*/stamp.txt, DIR/events.jsonl\n"
    "(CPU; through src/studies/study.h), DIR/zero.tsv (with --zero).\n"
    "exit: 0 ok, 2 usage, 3 bad input (names the file and the problem),\n"
    "      4 I/O error, 8 out of memory; nothing is written on error\n";

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"output", required_argument, NULL, 'o'}, {"unpaired", no_argument, NULL, 'u'},
        {"zero", required_argument, NULL, 'z'},   {"d-se-target", required_argument, NULL, 't'},
        {"help", no_argument, NULL, 'h'},         {NULL, 0, NULL, 0},
    };
    const char *out = NULL, *zero = NULL;
    int unpaired = 0, c;
    double target = 0.03;
    jam_status st = JAM_OK;
    while (!st && (c = getopt_long(argc, argv, "o:h", opts, NULL)) != -1) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'u': unpaired = 1; break;
        case 'z': zero = optarg; break;
        case 't': st = jam_parse_option_double("--d-se-target", optarg, 1e-9, 1e9, &target); break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
    }
    if (!st && (!out || optind >= argc)) {
        fprintf(stderr, "jam_protocol_table: error: %s\n", !out ? "missing -o OUT" : "no scene folders");
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    int ns = argc - optind;
    jam_protocol_table_scene *sc = st ? NULL : calloc((size_t)ns, sizeof *sc);
    if (!st && !sc) st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    int nread = 0;
    for (int i = 0; i < ns && !st; i++)
        if (!(st = jam_protocol_table_scene_read(argv[optind + i], &sc[i]))) nread = i + 1;
    /* both tables or neither: the zero table (more inputs) first */
    if (!st && zero) st = jam_protocol_table_write_zero(zero, sc, ns);
    if (!st) {
        st = jam_protocol_table_write(out, sc, ns, unpaired, target);
        if (st && zero) remove(zero);
    }
    for (int i = 0; sc && i < nread; i++) jam_protocol_table_scene_free(&sc[i]);
    free(sc);
    if (st) {
        fprintf(stderr, "jam_protocol_table: error (%s): %s\n", jam_status_name(st), jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
