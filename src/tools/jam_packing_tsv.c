/* jam_packing_tsv — one packing as two plain tables for figures/packing.gp:
 * the disks (with the rattlers of docs/MODEL.md, 'Definitions', marked) and
 * the contacts as segments (with F_n, the mobilisation and whether the
 * contact is fully mobilised).  The rattler and network rule is the one of
 * jam_extract (src/analysis/contact_stats.c), so the picture shows exactly the
 * network that the statistics count. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "parse_num.h"
#include "contact_stats.h"
#include "packing.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

static const char *usage_text =
    "usage: jam_packing_tsv PACKING.h5 --disks D.tsv --contacts C.tsv [options]\n"
    "Write one packing as two tables (input of figures/packing.gp).\n"
    "  -d, --disks D.tsv       one row per particle: x y r rattler box\n"
    "                          (rattler = 1 if removed by the iterative rule)\n"
    "  -c, --contacts C.tsv    one row per contact of the packing file:\n"
    "                          x1 y1 x2 y2 fn fn_norm m mobilised network\n"
    "                          (x2,y2 = the minimum image of j seen from i,\n"
    "                          so a segment may leave the box [0,L)^2)\n"
    "  -e, --eps EPS           fully mobilised: m >= 1 - EPS (default 1e-6)\n"
    "  -w, --weak-cut X        weak contacts: F_n < X <F_n>_all are broken\n"
    "                          (default 1e-3, as jam_extract)\n"
    "  -z, --zmin K            rattler rule: fewer than K contacts (default 2)\n"
    "  -h, --help              this text\n"
    "fn_norm = F_n / <F_n> over network contacts; m = |F_t| / (mu F_n) (nan at\n"
    "mu = 0); mobilised = 1 for network contacts with m >= 1 - EPS; network = 1\n"
    "for contacts that are neither weak nor touch a rattler.\n"
    "exit: 0 ok, 2 usage, 3 bad input (a bad option value, not a jam-packing\n"
    "      file, bad values),\n"
    "      4 I/O error, 8 out of memory.  On error no output file is left.\n";

static void provenance(jam_tsv_writer *w, const char *in, const jam_packing *pk,
                       const jam_contact_stats_params *par)
{
    jam_tsv_comment(w, "tool: jam_packing_tsv");
    jam_tsv_comment(w, "code_version: %s", jam_code_version());
    jam_tsv_input(w, "inputs", in, "");
    jam_tsv_comment(w, "mu: %.10g", pk->mu);
    jam_tsv_comment(w, "p_target: %.10g", pk->p_target);
    jam_tsv_comment(w, "box: %.10g", pk->box);
    jam_tsv_comment(w, "weak_cut: %.10g, z_min: %d, eps: %.10g", par->weak_cut,
                    par->z_min, par->nm_eps);
}

static jam_status write_disks(jam_tsv_writer *w, const char *path, const char *in,
                              const jam_packing *pk, const jam_contact_stats_params *par,
                              const jam_contact_stats *st)
{
    static const char *const names[] = {"x", "y", "r", "rattler", "box"};
    static const char *const docs[] = {
        "<d>, centre x in [0, box)", "<d>, centre y in [0, box)", "<d>, radius",
        "-, 1 if a rattler (iterative removal of < z_min contacts), else 0",
        "<d>, periodic box edge L (the same on every row)"};
    jam_status s = jam_tsv_open(w, path);
    if (s)
        return s;
    provenance(w, in, pk, par);
    jam_tsv_columns(w, 5, names, docs);
    for (int i = 0; i < pk->n; i++) {
        double row[5] = {pk->x[i], pk->y[i], pk->r[i], st->rattler[i] ? 1.0 : 0.0,
                         pk->box};
        jam_tsv_row(w, row);
    }
    return JAM_OK;
}

static jam_status write_contacts(jam_tsv_writer *w, const char *path,
                                 const char *in, const jam_packing *pk,
                                 const jam_contact_stats_params *par,
                                 const jam_contact_stats *st)
{
    static const char *const names[] = {"x1", "y1", "x2", "y2", "fn", "fn_norm",
                                        "m", "mobilised", "network"};
    static const char *const docs[] = {
        "<d>, centre of particle i", "<d>, centre of particle i",
        "<d>, minimum image of the centre of j seen from i",
        "<d>, minimum image of the centre of j seen from i",
        "E<d>^2, elastic normal force",
        "-, F_n / <F_n> over the network contacts (nan if there are none)",
        "-, mobilisation |F_t| / (mu F_n) (nan at mu = 0)",
        "-, 1 if a network contact with m >= 1 - eps, else 0",
        "-, 1 if neither weak nor touching a rattler, else 0"};
    int *pos = malloc((size_t)(pk->nc > 0 ? pk->nc : 1) * sizeof *pos);
    if (!pos)
        return JAM_FAIL(JAM_ERR_NOMEM, "%s: out of memory", in);
    for (int c = 0; c < pk->nc; c++)
        pos[c] = -1;
    for (int k = 0; k < st->n_c; k++)
        pos[st->net_index[k]] = k;

    jam_status s = jam_tsv_open(w, path);
    if (s) {
        free(pos);
        return s;
    }
    provenance(w, in, pk, par);
    jam_tsv_columns(w, 9, names, docs);
    const double L = pk->box;
    for (int c = 0; c < pk->nc; c++) {
        int i = pk->ci[c], j = pk->cj[c];
        double dx = pk->x[j] - pk->x[i], dy = pk->y[j] - pk->y[i];
        dx -= L * nearbyint(dx / L);
        dy -= L * nearbyint(dy / L);
        double m = (pk->mu > 0 && pk->fn[c] > 0) ? fabs(pk->ft[c]) / (pk->mu * pk->fn[c])
                                                 : NAN;
        int net = pos[c] >= 0;
        if (net && st->mobilisation_defined)
            m = st->m[pos[c]];
        int mob = net && st->mobilisation_defined && m >= 1.0 - par->nm_eps;
        double fnn = (st->n_c > 0 && st->mean_fn > 0) ? pk->fn[c] / st->mean_fn : NAN;
        double row[9] = {pk->x[i], pk->y[i], pk->x[i] + dx, pk->y[i] + dy, pk->fn[c],
                         fnn, m, mob ? 1.0 : 0.0, net ? 1.0 : 0.0};
        jam_tsv_row(w, row);
    }
    free(pos);
    return JAM_OK;
}

static jam_status run(const char *in, const char *disks, const char *contacts,
                      const jam_contact_stats_params *par)
{
    jam_packing pk;
    jam_contact_stats st;
    jam_tsv_writer wd = {0}, wc = {0};
    memset(&st, 0, sizeof st);

    jam_status s = jam_packing_read(in, &pk);
    if (s)
        return s;
    s = jam_contact_stats_analyse(&pk, par, -1, in, &st);
    if (s)
        goto done;
    /* Both tables are staged before either is renamed into place. */
    s = write_disks(&wd, disks, in, &pk, par, &st);
    if (s)
        goto done;
    s = write_contacts(&wc, contacts, in, &pk, par, &st);
    if (s)
        goto done;
    s = jam_tsv_commit(&wd);
    if (s)
        goto done;
    s = jam_tsv_commit(&wc);
    if (s) {
        remove(disks);
        goto done;
    }
    if (!st.mobilisation_defined)
        fprintf(stderr, "jam_packing_tsv: note: %s: mu = 0, no contact is marked "
                "mobilised\n", in);
done:
    if (s && wd.tmp)
        jam_tsv_abort(&wd);
    if (s && wc.tmp)
        jam_tsv_abort(&wc);
    jam_contact_stats_free(&st);
    jam_packing_free(&pk);
    return s;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"disks", required_argument, NULL, 'd'},
        {"contacts", required_argument, NULL, 'c'},
        {"eps", required_argument, NULL, 'e'},
        {"weak-cut", required_argument, NULL, 'w'},
        {"zmin", required_argument, NULL, 'z'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    gsl_set_error_handler_off();
    jam_contact_stats_params par = jam_contact_stats_defaults();
    const char *disks = NULL, *contacts = NULL;
    long zmin = 0;
    jam_status st = JAM_OK;
    int c;
    while ((c = getopt_long(argc, argv, "d:c:e:w:z:h", opts, NULL)) != -1) {
        switch (c) {
        case 'd': disks = optarg; break;
        case 'c': contacts = optarg; break;
        /* a bad number is bad input (exit 3), named with its option */
        case 'e':
            st = jam_parse_option_double("--eps", optarg, 0, 1, &par.nm_eps);
            if (!st && !(par.nm_eps > 0 && par.nm_eps < 1))   /* both ends open */
                st = JAM_FAIL(JAM_ERR_INPUT, "--eps '%s': not a number in (0, 1)", optarg);
            break;
        case 'w': st = jam_parse_option_double("--weak-cut", optarg, 0, HUGE_VAL, &par.weak_cut); break;
        case 'z':
            st = jam_parse_option_long("--zmin", optarg, 0, 64, &zmin);
            par.z_min = (int)zmin;
            break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
        if (st) {
            fprintf(stderr, "jam_packing_tsv: error: %s\n", jam_last_error());
            return jam_exit_code(st);
        }
    }
    const char *why = NULL;
    if (!disks || !contacts)
        why = "both --disks and --contacts are required";
    else if (optind >= argc)
        why = "no input packing";
    else if (argc - optind > 1)
        why = "exactly one input packing expected";
    else if (strcmp(disks, contacts) == 0 || strcmp(disks, argv[optind]) == 0 ||
             strcmp(contacts, argv[optind]) == 0)
        why = "input and outputs must be different files";
    if (why) {
        fprintf(stderr, "jam_packing_tsv: error: %s\n", why);
        fputs(usage_text, stderr);
        return jam_exit_code(JAM_ERR_USAGE);
    }
    st = run(argv[optind], disks, contacts, &par);
    if (st) {
        fprintf(stderr, "jam_packing_tsv: error (%s): %s\n", jam_status_name(st),
                jam_last_error());
        return jam_exit_code(st);
    }
    return 0;
}
