/* jam_simulate — make one packing of a scene at one (mu, p, realization),
 * or evaluate / advance a configuration made elsewhere.
 *
 * Exit codes: 0 converged (or a --from run that finished its steps or its
 * evaluation), 2 usage, 3 bad input,
 * 4 I/O error, 5 numerical failure, 6 not converged (file written and
 * flagged), 7 interrupted (checkpoint written), 8 out of memory. */
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "event_log.h"
#include "scene.h"
#include "sim_run.h"

static void usage(FILE *f)
{
    fprintf(f,
"usage: jam_simulate --scene FILE --mu MU --p P --realization R -o OUT.h5\n"
"                    [--checkpoint CK.h5] [--event-log LOG] [--quiet]\n"
"                    [--cone-trace TRACE.tsv [--cone-every K]]\n"
"       jam_simulate --scene FILE --from CONF [--vel VEL] (--evaluate | --steps K)\n"
"                    [--mu MU] -o OUT.h5\n"
"       jam_simulate --help-scene\n"
"Makes one packing by radius inflation under the pressure controller and\n"
"writes it as HDF5 (docs/FORMATS.md).  --from reads a text configuration\n"
"('x y radius' lines, '# ... L = <box>') or a packing .h5, then evaluates its\n"
"contact forces (--evaluate; tangential forces start at zero) or runs K steps\n"
"with the scene's damping and no controller.\n"
"Numbers are checked as the scene table checks them (jam_scene help):\n"
"--mu >= 0, --p in [1e-12, 1], --realization an integer in [0, 9999],\n"
"--steps an integer >= 1; a bad one is bad input (exit 3).\n"
"--cone-trace: every K steps (a divisor of 1000, default 100) a line of the\n"
"contacts on the Coulomb cone (m >= 1 - 1e-6) and near it (m >= 0.99), the\n"
"stage and the hold, into TRACE.tsv (written whole at the end; a diagnostic:\n"
"the packing does not depend on it).\n"
"Exit: 0 ok, 2 usage, 3 bad input, 4 I/O, 5 numerical, 6 not converged\n"
"(file written, flagged), 7 interrupted (checkpoint written), 8 no memory.\n");
}

typedef struct {
    const char *scene, *mu, *p, *realization_text, *steps_text;
    const char *cone_trace, *cone_every_text;
    jam_sim_run_opts run;
} options;

/* Every number on the command line, checked as the scene table checks it
 * (mu >= 0, p in the range of p_list, a realization a non-negative integer,
 * steps an integer in the range of max_steps): a bad one is bad input
 * (exit 3) naming the option.  Sets the parsed mu, p, realization and steps. */
static jam_status check_numbers(options *o, double *mu, double *p)
{
    double v;
    jam_status st = JAM_OK;
    *mu = 0;
    *p = 0;
    if (o->mu && (st = jam_scene_parse_arg("--mu", "mu", o->mu, mu)))
        return st;
    if (o->p && (st = jam_scene_parse_arg("--p", "p", o->p, p)))
        return st;
    if (o->realization_text) {
        if ((st = jam_scene_parse_arg("--realization", "realization", o->realization_text, &v)))
            return st;
        o->run.realization = (int)v;
    }
    if (o->steps_text) {
        if ((st = jam_scene_parse_arg("--steps", "max_steps", o->steps_text, &v)))
            return st;
        o->run.steps = (long)v;
    }
    return st;
}

static int fail(jam_status st, const options *o)
{
    fprintf(stderr, "jam_simulate: error: %s\n", jam_last_error());
    jam_event ev;
    jam_event_begin(&ev, "failure");
    jam_event_str(&ev, "tool", "jam_simulate");
    jam_event_str(&ev, "target", o->run.out ? o->run.out : "");
    jam_event_str(&ev, "status", jam_status_name(st));
    jam_event_str(&ev, "message", jam_last_error());
    jam_event_num(&ev, "wall_s", jam_wall_seconds() - o->run.wall0);
    jam_event_num(&ev, "cpu_s", jam_cpu_seconds() - o->run.cpu0);
    jam_event_append(&ev, o->run.event_log);
    return jam_exit_code(st);
}

static volatile sig_atomic_t stop_requested;
static void on_signal(int sig) { stop_requested = sig; }

/* The command line into o: -1 to go on, else the exit code (help: 0,
 * usage: 2). */
static int parse_args(int argc, char **argv, options *o)
{
    jam_sim_run_opts *run = &o->run;
    static const struct option longopts[] = {
        {"scene", required_argument, 0, 's'}, {"mu", required_argument, 0, 'm'},
        {"p", required_argument, 0, 'p'}, {"realization", required_argument, 0, 'r'},
        {"output", required_argument, 0, 'o'}, {"checkpoint", required_argument, 0, 'c'},
        {"event-log", required_argument, 0, 'l'}, {"from", required_argument, 0, 'f'},
        {"vel", required_argument, 0, 'v'}, {"evaluate", no_argument, 0, 'e'},
        {"steps", required_argument, 0, 'k'}, {"quiet", no_argument, 0, 'q'},
        {"cone-trace", required_argument, 0, 'T'}, {"cone-every", required_argument, 0, 'E'},
        {"help", no_argument, 0, 'h'}, {"help-scene", no_argument, 0, 'H'}, {0, 0, 0, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "s:m:p:r:o:c:l:f:v:ek:qT:E:hH", longopts, NULL)) != -1) {
        switch (c) {
        case 's': o->scene = optarg; break;
        case 'm': o->mu = optarg; break;
        case 'p': o->p = optarg; break;
        case 'r': o->realization_text = optarg; break;
        case 'o': run->out = optarg; break;
        case 'c': run->checkpoint = optarg; break;
        case 'l': run->event_log = optarg; break;
        case 'f': run->from = optarg; break;
        case 'v': run->vel = optarg; break;
        case 'e': run->evaluate = 1; break;
        case 'k': o->steps_text = optarg; break;
        case 'q': run->quiet = 1; break;
        case 'T': o->cone_trace = optarg; break;
        case 'E': o->cone_every_text = optarg; break;
        case 'h': usage(stdout); return 0;
        case 'H': jam_scene_print_help(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc || !o->scene || !run->out || (!run->from && (!o->mu || !o->p)) ||
        (run->from && !run->evaluate && !o->steps_text) || (o->cone_every_text && !o->cone_trace)) {
        usage(stderr);
        return 2;
    }
    return -1;
}

/* --cone-trace: its schedule, and its file opened under a temporary name
 * (tmp) that close_cone_trace renames into place. */
static jam_status open_cone_trace(options *o, char *tmp, size_t size)
{
    jam_sim_run_opts *run = &o->run;
    run->cone_every = 100;
    if (o->cone_every_text) {
        char *end;
        long k = strtol(o->cone_every_text, &end, 10);
        if (*end || k <= 0 || 1000 % k != 0)
            return JAM_FAIL(JAM_ERR_INPUT, "--cone-every %s: not a divisor of 1000",
                            o->cone_every_text);
        run->cone_every = k;
    }
    snprintf(tmp, size, "%s.tmp.%ld", o->cone_trace, (long)getpid());
    if (!(run->cone_trace = fopen(tmp, "w")))
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot write the cone trace", o->cone_trace);
    return JAM_OK;
}

/* The trace written whole when the run went well (st), else removed. */
static jam_status close_cone_trace(const options *o, const char *tmp, jam_status st)
{
    int bad = fclose(o->run.cone_trace) != 0;
    if (!st && bad)
        st = JAM_FAIL(JAM_ERR_IO, "%s: writing the cone trace failed", o->cone_trace);
    if (!st && rename(tmp, o->cone_trace) != 0)
        st = JAM_FAIL(JAM_ERR_IO, "%s: cannot rename the cone trace into place", o->cone_trace);
    if (st)
        remove(tmp);
    return st;
}

int main(int argc, char **argv)
{
    options o = {.run = {.tool = "jam_simulate", .report = stderr, .stop = &stop_requested}};
    jam_sim_run_opts *run = &o.run;
    const int done = parse_args(argc, argv, &o);
    if (done >= 0)
        return done;
    run->wall0 = jam_wall_seconds();
    run->cpu0 = jam_cpu_seconds();
    run->report_tty = isatty(2);
    double mu, p;
    jam_status st = check_numbers(&o, &mu, &p);
    if (st)
        return fail(st, &o);
    jam_scene sc;
    /* A --from run has no target pressure unless given one: its scene is
     * loaded without a point (no override lines apply) and p stays 0. */
    int point = o.mu && o.p;
    st = jam_scene_load(o.scene, &sc, point ? o.mu : NULL, point ? o.p : NULL);
    if (st)
        return fail(st, &o);
    sc.mu = mu;
    sc.p_target = p;

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    char trace_tmp[4096] = "";
    if (o.cone_trace && (st = open_cone_trace(&o, trace_tmp, sizeof trace_tmp)))
        return fail(st, &o);
    jam_status outcome;
    st = jam_sim_run(run, &sc, &outcome);
    if (run->cone_trace)
        st = close_cone_trace(&o, trace_tmp, st);
    return st ? fail(st, &o) : jam_exit_code(outcome);
}
