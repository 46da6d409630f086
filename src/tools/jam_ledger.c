/* jam_ledger — a scene's results ledger (src/studies/ledger.h; docs/FORMATS.md
 * section 10): append a finished packing's record, restore its statistics
 * from the record, list, sample and check the records, admit new code. */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "jsonl.h"
#include "ledger.h"
#include "packing.h"
#include "parse_num.h"
#include "status.h"
#include "tsv.h"
#include "version.h"

static const char *usage_text =
    "usage: jam_ledger append DIR --scene NAME --simulator HASH --path REL --stats S.h5\n"
    "                  --tsv S.tsv --packing P.h5 --content SHA --stamp HASH\n"
    "                  [--events LOG] [--scatter]\n"
    "       jam_ledger check  DIR (the options of append): the record against the packing\n"
    "       jam_ledger restore DIR --path REL --stamp HASH -o S.h5 --tsv S.tsv\n"
    "       jam_ledger list   DIR --scene NAME\n"
    "       jam_ledger sample DIR --count K --seed S\n"
    "       jam_ledger sums   DIR | events DIR\n"
    "       jam_ledger admit  DIR --scene NAME --simulator HASH --why TEXT\n"
    "The results ledger DIR (results/<scene>/ledger): its head DIR/LEDGER and one\n"
    "block DIR/rNN.tsv per realization, one record per finished packing\n"
    "(docs/FORMATS.md 10).  REL: the packing relative to the scene's folder,\n"
    "points/mu_<mu>/p_<p>/rNN.h5; SHA: the sha256 of its jam_packing_content text;\n"
    "the stamp: the sha256 of its point's stamp.txt; HASH: the simulator stamp.\n"
    "  append   add the packing's record (its statistics S.h5, S.tsv of jam_extract,\n"
    "           steps from P.h5, CPU seconds from the simulator's finish event in\n"
    "           LOG; --scatter keeps the Fig. 2a samples); a record already there\n"
    "           must be the same.  Only code the head admits may add a record\n"
    "           (the first records admit theirs).\n"
    "  check    whether the ledger's record is what the packing gives.\n"
    "  restore  write the statistics S.h5, S.tsv from the record (atomically).\n"
    "  list     check every block, print the recorded packings, one per line.\n"
    "  sample   print K records chosen at random (gsl mt19937, seed S) and the\n"
    "           costliest one (most CPU seconds), sorted.\n"
    "  admit    let this code (with simulator HASH) append, for reason TEXT.\n"
    "  sums     the records as rows of packings.sha256 (content sha256, '-' for\n"
    "           the file's, which the ledger does not keep, code version, path).\n"
    "  events   the records as the simulator's finish events (steps, CPU seconds),\n"
    "           for jam_plan --actual.\n"
    "exit: 0 ok, 1 refused (code the head does not admit) or a record differs,\n"
    "      2 usage, 3 bad input (a malformed, duplicated or checksum-disagreeing\n"
    "      record, named; no record; a stale stamp), 4 I/O error, 8 out of memory.\n"
    "Every file is written atomically; on an error nothing is left half-written.\n";

typedef struct {
    const char *dir, *scene, *simulator, *path, *stats, *tsv, *packing, *content, *stamp,
        *events, *out, *why;
    int scatter;
    long count, seed;
} opts_t;

static int fail(jam_status s)
{
    fprintf(stderr, "jam_ledger: error (%s): %s\n", jam_status_name(s), jam_last_error());
    return jam_exit_code(s);
}

static int usage(const char *why)
{
    fprintf(stderr, "jam_ledger: error: %s\n%s", why, usage_text);
    return jam_exit_code(JAM_ERR_USAGE);
}

static void block_path(const char *dir, const char *rel, char *buf, size_t size)
{
    snprintf(buf, size, "%s/r%02ld.tsv", dir, jam_ledger_path_realization(rel));
}

/* The simulator's CPU seconds of packing REL: its last finish event in LOG
 * whose target ends in REL (NaN when the log has none). */
static jam_status cpu_of(const char *log, const char *rel, double *cpu)
{
    *cpu = NAN;
    if (!log)
        return JAM_OK;
    FILE *f = fopen(log, "r");
    if (!f)
        return errno == ENOENT ? JAM_OK
                               : JAM_FAIL(JAM_ERR_IO, "%s: cannot read: %s", log, strerror(errno));
    char *line = NULL, target[1024], ev[32], tool[64];
    size_t cap = 0, nrel = strlen(rel);
    while (getline(&line, &cap, f) >= 0) {
        double v;
        if (!jam_jsonl_field(line, "event", ev, sizeof ev) || strcmp(ev, "finish") ||
            !jam_jsonl_field(line, "tool", tool, sizeof tool) || strcmp(tool, "jam_simulate") ||
            !jam_jsonl_field(line, "target", target, sizeof target) ||
            jam_jsonl_field(line, "exit", ev, sizeof ev) || !jam_jsonl_number(line, "cpu_s", &v))
            continue;
        size_t n = strlen(target);
        if (n >= nrel && !strcmp(target + n - nrel, rel) && (n == nrel || target[n - nrel - 1] == '/'))
            *cpu = v;
    }
    free(line);
    fclose(f);
    return JAM_OK;
}

/* The code version the statistics table names (what jam_extract was). */
static jam_status tsv_code(const char *tsv, char *code, size_t size)
{
    jam_tsv_table t;
    jam_status s = jam_tsv_table_read(tsv, &t);
    if (s)
        return s;
    s = JAM_FAIL(JAM_ERR_INPUT, "%s: no '# code_version:' line", tsv);
    for (int i = 0; i < t.ncomments; i++)
        if (!strncmp(t.comment[i], "code_version: ", 14)) {
            snprintf(code, size, "%s", t.comment[i] + 14);
            s = JAM_OK;
        }
    jam_tsv_table_free(&t);
    return s;
}

/* The record the packing gives (append, check). */
static jam_status fresh_record(const opts_t *o, int keep_scatter, jam_ledger_record *r)
{
    memset(r, 0, sizeof *r);
    jam_contact_stats st;
    jam_packing pk;
    jam_status s = jam_contact_stats_read(o->stats, &st);
    if (s)
        return s;
    s = jam_ledger_record_from_stats(&st, keep_scatter, r);
    jam_contact_stats_free(&st);
    if (s)
        return JAM_FAIL(s, "%s: %s", o->stats, jam_last_error());
    if (snprintf(r->path, sizeof r->path, "%s", o->path) >= (int)sizeof r->path ||
        snprintf(r->content, sizeof r->content, "%s", o->content) != 64 ||
        snprintf(r->stamp, sizeof r->stamp, "%s", o->stamp) >= (int)sizeof r->stamp)
        return JAM_FAIL(JAM_ERR_USAGE, "--path too long, --content not 64 hex digits, or "
                        "--stamp too long");
    if ((s = tsv_code(o->tsv, r->code, sizeof r->code)) != JAM_OK)
        return s;
    if ((s = jam_packing_read(o->packing, &pk)) != JAM_OK)
        return s;
    r->steps = pk.steps;
    jam_packing_free(&pk);
    return cpu_of(o->events, o->path, &r->cpu_s);
}

static int need(const opts_t *o, const char *which)
{
    const char *v[] = {o->scene, o->simulator, o->path, o->stats, o->tsv, o->packing,
                       o->content, o->stamp, o->out, o->why};
    const char *n[] = {"--scene", "--simulator", "--path", "--stats", "--tsv", "--packing",
                       "--content", "--stamp", "-o", "--why"};
    for (int k = 0; which[k]; k++) {
        int i = which[k] - 'a';
        if (!v[i]) {
            char msg[64];
            snprintf(msg, sizeof msg, "missing %s", n[i]);
            return usage(msg);
        }
    }
    if (o->path && jam_ledger_path_realization(o->path) < 0)
        return usage("--path must be points/mu_<mu>/p_<p>/rNN.h5");
    return 0;
}

/* The head must exist and name the scene. */
static jam_status head_of(const opts_t *o, int missing_ok, jam_ledger_head *h)
{
    jam_status s = jam_ledger_head_read(o->dir, missing_ok, h);
    if (!s && h->scene[0] && o->scene && strcmp(h->scene, o->scene))
        s = JAM_FAIL(JAM_ERR_INPUT, "%s/LEDGER: the ledger of scene %s, not %s", o->dir,
                     h->scene, o->scene);
    return s;
}

static int cmd_append(const opts_t *o, int check_only)
{
    int rc = need(o, "abcdefgh");
    if (rc)
        return rc;
    jam_ledger_head h;
    jam_status s = head_of(o, !check_only, &h);
    if (s)
        return fail(s);
    int admitted = h.n == 0 || jam_ledger_head_admits(&h, jam_code_version(), o->simulator);
    if (!check_only && h.n == 0 &&
        (s = jam_ledger_head_admit(o->dir, o->scene, jam_code_version(), o->simulator,
                                   "the first records")))
        return fail(s);
    /* one appender at a time (make -j): the folder is the lock */
    int dfd = open(o->dir, O_RDONLY | O_DIRECTORY);
    if (dfd < 0 || flock(dfd, LOCK_EX) != 0) {
        if (dfd >= 0)
            close(dfd);
        return fail(JAM_FAIL(JAM_ERR_IO, "%s: cannot lock: %s", o->dir, strerror(errno)));
    }
    char bpath[4096], why[256];
    block_path(o->dir, o->path, bpath, sizeof bpath);
    jam_ledger_block b;
    jam_ledger_record r;
    memset(&r, 0, sizeof r);
    rc = -1;
    if ((s = jam_ledger_block_read(bpath, !check_only, &b)) == JAM_OK) {
        const jam_ledger_record *old = jam_ledger_block_find(&b, o->path);
        if (check_only && !old)
            s = JAM_FAIL(JAM_ERR_INPUT, "%s: no record of %s", bpath, o->path);
        else if ((s = fresh_record(o, old ? old->st.fn_norm != NULL : o->scatter, &r)) != JAM_OK)
            ;
        else if (old && !jam_ledger_record_same(old, &r, why, sizeof why)) {
            fprintf(stderr, "jam_ledger: %s:%d: record %s differs from what the packing gives "
                    "now: %s\n", bpath, old->line, o->path, why);
            rc = 1;
        } else if (old)
            rc = 0;   /* the same: nothing to add */
        else if (!admitted) {
            /* a new record only from code the head admits */
            fprintf(stderr, "jam_ledger: refused: %s/LEDGER does not admit code %s with "
                    "simulator %s (its records are of other code): run `make check-results "
                    "SCENE=%s`, which re-simulates a sample of them and admits this code if "
                    "they come out the same\n", o->dir, jam_code_version(), o->simulator,
                    o->scene);
            rc = 1;
        } else if (!(s = jam_ledger_block_add(&b, &r)))
            s = jam_ledger_block_write(bpath, &b);
        jam_ledger_block_free(&b);
    }
    jam_ledger_record_free(&r);
    close(dfd);   /* drops the lock */
    if (s)
        return fail(s);
    return rc < 0 ? 0 : rc;
}

static int cmd_restore(const opts_t *o)
{
    int rc = need(o, "chei");
    if (rc)
        return rc;
    char bpath[4096];
    block_path(o->dir, o->path, bpath, sizeof bpath);
    jam_ledger_block b;
    jam_status s = jam_ledger_block_read(bpath, 1, &b);
    if (s)
        return fail(s);
    const jam_ledger_record *r = jam_ledger_block_find(&b, o->path);
    /* the packing as jam_extract would have been given it: beside S.h5 */
    char input[4096];
    const char *slash = strrchr(o->out, '/');
    snprintf(input, sizeof input, "%.*s%s", slash ? (int)(slash - o->out + 1) : 0, o->out,
             strrchr(o->path, '/') + 1);
    if (!r)
        s = JAM_FAIL(JAM_ERR_INPUT, "%s: no record of %s", bpath, o->path);
    else if (strcmp(r->stamp, o->stamp))
        s = JAM_FAIL(JAM_ERR_INPUT, "%s:%d: record %s: made at point stamp %s, the point's "
                     "stamp is now %s (the scene changed there: its records no longer "
                     "stand; move them out of the ledger to re-simulate)", bpath, r->line,
                     o->path, r->stamp, o->stamp);
    else
        s = jam_ledger_record_restore(r, o->out, o->tsv, input);
    jam_ledger_block_free(&b);
    return s ? fail(s) : 0;
}

/* Every block of DIR, in name order. */
static jam_status read_all(const char *dir, jam_ledger_block **blocks, size_t *n)
{
    char pat[4096];
    glob_t g;
    snprintf(pat, sizeof pat, "%s/r*.tsv", dir);
    *blocks = NULL;
    *n = 0;
    int e = glob(pat, 0, NULL, &g);
    if (e == GLOB_NOMATCH)
        return JAM_OK;
    if (e)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot list the blocks", dir);
    jam_status s = JAM_OK;
    *blocks = calloc(g.gl_pathc, sizeof **blocks);
    if (!*blocks)
        s = JAM_FAIL(JAM_ERR_NOMEM, "%zu blocks", g.gl_pathc);
    for (size_t i = 0; !s && i < g.gl_pathc; i++)
        if (!(s = jam_ledger_block_read(g.gl_pathv[i], 0, &(*blocks)[i])))
            *n = i + 1;
    globfree(&g);
    return s;
}

static void free_all(jam_ledger_block *blocks, size_t n)
{
    for (size_t i = 0; i < n; i++)
        jam_ledger_block_free(&blocks[i]);
    free(blocks);
}

static int cmp_rec(const void *a, const void *b)
{
    return strcmp((*(const jam_ledger_record *const *)a)->path,
                  (*(const jam_ledger_record *const *)b)->path);
}

/* MODE: 0 list, 1 sample, 2 sums, 3 events. */
/* `sample`: K = o->count distinct records of the NR (in path order) drawn
 * with the seed o->seed, the costliest among them, in path order. */
static jam_status print_sample(const opts_t *o, const jam_ledger_record *const *all, size_t nr)
{
    size_t k = (size_t)o->count < nr ? (size_t)o->count : nr, top = 0;
    size_t *idx = malloc(nr * sizeof *idx), *pick = malloc((k + 1) * sizeof *pick);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!idx || !pick || !rng) {
        free(idx); free(pick);
        if (rng) gsl_rng_free(rng);
        return JAM_FAIL(JAM_ERR_NOMEM, "sample");
    }
    gsl_rng_set(rng, (unsigned long)o->seed);
    for (size_t i = 0; i < nr; i++) {
        idx[i] = i;
        if (!(all[i]->cpu_s <= all[top]->cpu_s) && !isnan(all[i]->cpu_s))
            top = i;
    }
    if (k > 0)
        gsl_ran_choose(rng, pick, k, idx, nr, sizeof *idx);
    int have_top = 0;
    for (size_t i = 0; i < k; i++)
        have_top |= pick[i] == top;
    for (size_t i = 0; i < k; i++) {
        if (!have_top && top < pick[i]) {
            printf("%s\n", all[top]->path);
            have_top = 1;
        }
        printf("%s\n", all[pick[i]]->path);
    }
    if (!have_top)
        printf("%s\n", all[top]->path);
    gsl_rng_free(rng);
    free(idx);
    free(pick);
    return JAM_OK;
}

static int cmd_list_sample(const opts_t *o, int mode)
{
    jam_ledger_head h;
    jam_status s = head_of(o, 0, &h);
    jam_ledger_block *blocks = NULL;
    size_t nb = 0, nr = 0;
    if (!s)
        s = read_all(o->dir, &blocks, &nb);
    for (size_t i = 0; i < nb; i++)
        nr += (size_t)blocks[i].n;
    const jam_ledger_record **all = malloc((nr ? nr : 1) * sizeof *all);
    if (!s && !all)
        s = JAM_FAIL(JAM_ERR_NOMEM, "%zu records", nr);
    if (s) {
        free(all);
        free_all(blocks, nb);
        return fail(s);
    }
    nr = 0;
    for (size_t i = 0; i < nb; i++)
        for (int k = 0; k < blocks[i].n; k++)
            all[nr++] = &blocks[i].rec[k];
    qsort(all, nr, sizeof *all, cmp_rec);
    if (mode == 1 && nr > 0) {
        s = print_sample(o, all, nr);
    } else if (mode == 0) {
        for (size_t i = 0; i < nr; i++)
            printf("%s\n", all[i]->path);
    } else if (mode == 2) {
        for (size_t i = 0; i < nr; i++)
            printf("%s\t-\t%s\t%s\n", all[i]->content, all[i]->code, all[i]->path);
    } else if (mode == 3) {
        for (size_t i = 0; i < nr; i++) {
            const jam_ledger_record *r = all[i];
            /* what jam_plan reads of a finish event (src/studies/plan.h) */
            printf("{\"time\":\"ledger\",\"event\":\"finish\",\"tool\":\"jam_simulate\","
                   "\"target\":\"%s\",\"mu\":%.17g,\"p\":%.17g,\"realization\":%ld,\"n\":%d,"
                   "\"steps\":%ld,\"converged\":%d,\"code_version\":\"%s\"", r->path, r->st.mu,
                   r->st.p_target, r->st.realization, r->st.n, r->steps, r->st.converged, r->code);
            printf(isnan(r->cpu_s) ? "}\n" : ",\"cpu_s\":%.6f}\n", r->cpu_s);
        }
    }
    free(all);
    free_all(blocks, nb);
    if (s)
        return fail(s);
    if (fflush(stdout) != 0)
        return fail(JAM_FAIL(JAM_ERR_IO, "writing to stdout failed"));
    return 0;
}

int main(int argc, char **argv)
{
    enum { OPT_SCENE = 1000, OPT_SIM, OPT_PATH, OPT_STATS, OPT_TSV, OPT_PACKING, OPT_CONTENT, OPT_STAMP,
           OPT_EVENTS, OPT_SCATTER, OPT_COUNT, OPT_SEED, OPT_WHY };
    static const struct option lopts[] = {
        {"scene", required_argument, NULL, OPT_SCENE}, {"simulator", required_argument, NULL, OPT_SIM},
        {"path", required_argument, NULL, OPT_PATH}, {"stats", required_argument, NULL, OPT_STATS},
        {"tsv", required_argument, NULL, OPT_TSV}, {"packing", required_argument, NULL, OPT_PACKING},
        {"content", required_argument, NULL, OPT_CONTENT}, {"stamp", required_argument, NULL, OPT_STAMP},
        {"events", required_argument, NULL, OPT_EVENTS}, {"scatter", no_argument, NULL, OPT_SCATTER},
        {"count", required_argument, NULL, OPT_COUNT}, {"seed", required_argument, NULL, OPT_SEED},
        {"why", required_argument, NULL, OPT_WHY}, {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'}, {NULL, 0, NULL, 0}};
    gsl_set_error_handler_off();
    opts_t o;
    memset(&o, 0, sizeof o);
    o.count = 10;
    o.seed = 1;
    jam_status st = JAM_OK;
    int c;
    while ((c = getopt_long(argc, argv, "o:h", lopts, NULL)) != -1) {
        switch (c) {
        case OPT_SCENE: o.scene = optarg; break;
        case OPT_SIM: o.simulator = optarg; break;
        case OPT_PATH: o.path = optarg; break;
        case OPT_STATS: o.stats = optarg; break;
        case OPT_TSV: o.tsv = optarg; break;
        case OPT_PACKING: o.packing = optarg; break;
        case OPT_CONTENT: o.content = optarg; break;
        case OPT_STAMP: o.stamp = optarg; break;
        case OPT_EVENTS: o.events = optarg; break;
        case OPT_SCATTER: o.scatter = 1; break;
        case OPT_WHY: o.why = optarg; break;
        case 'o': o.out = optarg; break;
        case OPT_COUNT: st = jam_parse_option_long("--count", optarg, 0, 1000000, &o.count); break;
        case OPT_SEED: st = jam_parse_option_long("--seed", optarg, 0, 4294967295L, &o.seed); break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs(usage_text, stderr); return jam_exit_code(JAM_ERR_USAGE);
        }
        if (st)
            return fail(st);
    }
    if (argc - optind != 2)
        return usage("expected a command and the ledger folder DIR");
    const char *cmd = argv[optind];
    o.dir = argv[optind + 1];
    if (!strcmp(cmd, "append"))
        return cmd_append(&o, 0);
    if (!strcmp(cmd, "check"))
        return cmd_append(&o, 1);
    if (!strcmp(cmd, "restore"))
        return cmd_restore(&o);
    if (!strcmp(cmd, "list"))
        return cmd_list_sample(&o, 0);
    if (!strcmp(cmd, "sample"))
        return cmd_list_sample(&o, 1);
    if (!strcmp(cmd, "sums"))
        return cmd_list_sample(&o, 2);
    if (!strcmp(cmd, "events"))
        return cmd_list_sample(&o, 3);
    if (!strcmp(cmd, "admit")) {
        int rc = need(&o, "abj");
        if (rc)
            return rc;
        st = jam_ledger_head_admit(o.dir, o.scene, jam_code_version(), o.simulator, o.why);
        return st ? fail(st) : 0;
    }
    return usage("unknown command");
}
