/* jam_study_table — the tables of the protocol studies (pipeline/cost.mk):
 *   jam_study_table cost    [-b DIR] -o OUT.tsv SERIES:SCENE:REF...
 *   jam_study_table damping [-b DIR] -o OUT.tsv REF_SCENE [SCENE...]
 * Scenes are read by src/studies/study.c (realizations, last finish event per
 * packing, stamps), the tables' columns and arithmetic are
 * src/studies/study_table.c; this file is the arguments and the provenance. */
#include <getopt.h>
#include <regex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"
#include "study.h"
#include "study_table.h"
#include "tsv.h"

static const char *usage_text =
    "usage: jam_study_table cost    [-b DIR] -o OUT.tsv SERIES:SCENE:REF...\n"
    "       jam_study_table damping [-b DIR] -o OUT.tsv REF_SCENE [SCENE...]\n"
    "Reads DIR/SCENE/realizations.tsv, events.jsonl and points/*/*/stamp.txt\n"
    "of every scene named (DIR default: build).\n"
    "cost: one row per level SERIES:SCENE:REF and per (mu, p) point of SCENE;\n"
    "  d* columns are paired by realization: X(SCENE, r) - X(REF, r) over the\n"
    "  realizations converged in both (the cost scenes share seeds).\n"
    "damping: one row per scene and point; d* columns are the difference of\n"
    "  the means from REF_SCENE's at that point, s.e. in quadrature (unpaired).\n"
    "Means and s.e. over converged realizations; cost over every packing with\n"
    "a jam_simulate finish event (that time was spent).\n"
    "exit: 0 ok, 2 usage, 3 bad input (names the file and the problem),\n"
    "      4 I/O error, 8 out of memory\n";

/* ------------------------------------------------------------------ main */

static int fail(jam_status st)
{
    fprintf(stderr, "jam_study_table: error: %s\n", jam_last_error());
    return jam_exit_code(st);
}

/* The scene NAME among the nsc loaded, loaded now if new. */
static jam_status scene(const char *dir, const char *name, jam_study_scene *sc, int *nsc,
                        jam_study_scene **out)
{
    for (int i = 0; i < *nsc; i++)
        if (strcmp(sc[i].name, name) == 0) return *out = &sc[i], JAM_OK;
    jam_status st = jam_study_scene_read(dir, name, JAM_STUDY_TABLE_NCOLS, jam_study_table_cols, &sc[*nsc]);
    if (!st) *out = &sc[(*nsc)++];
    return st;
}

/* Every argument is SERIES:SCENE:REF (cost) or a scene name (damping). */
static jam_status check_args(int na, char **arg, int cost)
{
    regex_t re;
    regcomp(&re, cost ? "^[A-Za-z0-9_.-]+:[A-Za-z0-9_.-]+:[A-Za-z0-9_.-]+$" : "^[A-Za-z0-9_.-]+$",
            REG_EXTENDED | REG_NOSUB);
    jam_status st = JAM_OK;
    for (int a = 0; a < na && !st; a++)
        if (regexec(&re, arg[a], 0, NULL, 0) != 0)
            st = JAM_FAIL(JAM_ERR_INPUT, "argument '%s' is not %s", arg[a],
                          cost ? "SERIES:SCENE:REF" : "a scene name");
    regfree(&re);
    return st;
}

/* The table's '#' lines: the tool and KIND, the scenes' folder DIR, the
 * arguments, each scene's versions and the columns' doc.  LV, RF: each
 * argument's level (or scene) and reference, both among the scenes SC. */
static void write_provenance(jam_tsv_writer *w, const char *kind, const char *dir, int na,
                             char **arg, int cost, jam_study_scene *const *lv,
                             jam_study_scene *const *rf, const jam_study_scene *sc)
{
    jam_tsv_comment(w, "tool: jam_study_table %s", kind);
    /* the scenes' folder relative to the table ("DIR/.": relpath.h keeps the
     * last name as given, so the folder itself must be the parent), not the
     * machine's path */
    char build_dir[4096];
    snprintf(build_dir, sizeof build_dir, "%s/.", dir);
    jam_tsv_input(w, "build", build_dir, "");
    char joined[8192] = "";
    for (int a = 0; a < na; a++)
        snprintf(joined + strlen(joined), sizeof joined - strlen(joined), "%s%s", a ? " " : "", arg[a]);
    jam_tsv_comment(w, "%s: %s", cost ? "levels" : "scenes", joined);
    if (!cost) jam_tsv_comment(w, "reference: %s", arg[0]);
    /* provenance: cost names each scene once (level, then reference, in
     * order), damping each argument */
    char named[2 * na];
    memset(named, 0, sizeof named);
    for (int a = 0; a < na; a++)
        for (int j = 0; j < (cost ? 2 : 1); j++) {
            const jam_study_scene *s = j ? rf[a] : lv[a];
            if (cost && named[s - sc]++) continue;
            jam_tsv_comment(w, "scene %s:%s", s->name, s->versions ? s->versions : "");
        }
    jam_tsv_comment(w, "%s", cost ? jam_study_table_cost_doc : jam_study_table_damping_doc);
}

int main(int argc, char **argv)
{
    const char *dir = "build", *out = NULL;
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0))
        return fputs(usage_text, stdout), 0;
    int cost = argc > 1 && strcmp(argv[1], "cost") == 0;
    if (argc < 2 || (!cost && strcmp(argv[1], "damping") != 0)) {
        fputs(usage_text, stderr);
        return 2;
    }
    int c;
    optind = 2;
    while ((c = getopt(argc, argv, "b:o:h")) != -1) {
        if (c == 'b') dir = optarg;
        else if (c == 'o') out = optarg;
        else return fputs(usage_text, c == 'h' ? stdout : stderr), c == 'h' ? 0 : 2;
    }
    int na = argc - optind;
    char **arg = argv + optind;
    if (!out || na < 1) return fputs(usage_text, stderr), 2;
    jam_status st = check_args(na, arg, cost);
    if (st) return fail(st);

    /* every scene is read, and every level checked, before a byte is written */
    jam_study_scene *sc = calloc((size_t)(2 * na), sizeof *sc), *lv[na], *rf[na];
    char ser[na][256];
    const char *series[na];
    int nsc = 0;
    st = sc ? JAM_OK : JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int a = 0; !st && a < na; a++) {
        char lname[256] = "", rname[256] = "";
        if (cost) sscanf(arg[a], "%255[^:]:%255[^:]:%255s", ser[a], lname, rname);
        series[a] = ser[a];
        st = scene(dir, cost ? lname : arg[a], sc, &nsc, &lv[a]);
        if (!st) st = scene(dir, cost ? rname : arg[0], sc, &nsc, &rf[a]);
        for (int i = 0; !st && cost && i < lv[a]->npoints; i++)
            if (!jam_study_point_find(rf[a], lv[a]->point[i].key))
                st = JAM_FAIL(JAM_ERR_INPUT, "reference %s has no point mu|p = %s of %s",
                              rname, lv[a]->point[i].key, lname);
    }
    jam_tsv_writer w;
    if (!st) st = jam_tsv_open(&w, out);
    if (st) {
        for (int i = 0; i < nsc; i++) jam_study_scene_free(&sc[i]);
        free(sc);
        return fail(st);
    }
    write_provenance(&w, argv[1], dir, na, arg, cost, lv, rf, sc);
    fprintf(w.f, "%s\n", cost ? jam_study_table_cost_header : jam_study_table_damping_header);
    if (cost)
        jam_study_table_cost_rows(w.f, na, series, lv, rf);
    else
        jam_study_table_damping_rows(w.f, na, lv, rf);
    st = jam_tsv_commit(&w);
    for (int i = 0; i < nsc; i++) jam_study_scene_free(&sc[i]);
    free(sc);
    return st ? fail(st) : 0;
}
