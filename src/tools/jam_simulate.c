/* jam_simulate — make one packing of a scene at one (mu, p, realization),
 * or evaluate / advance a configuration made elsewhere.
 *
 * Exit codes: 0 converged (or a --from run that finished its steps or its
 * evaluation), 2 usage, 3 bad input,
 * 4 I/O error, 5 numerical failure, 6 not converged (file written and
 * flagged), 7 interrupted (checkpoint written), 8 out of memory. */
#include <getopt.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config_text.h"
#include "event_log.h"
#include "packing.h"
#include "relpath.h"
#include "scene.h"
#include "sim.h"
#include "version.h"

static volatile sig_atomic_t stop_requested;
static void on_signal(int sig) { stop_requested = sig; }

static void usage(FILE *f)
{
    fprintf(f,
"usage: jam_simulate --scene FILE --mu MU --p P --realization R -o OUT.h5\n"
"                    [--checkpoint CK.h5] [--event-log LOG] [--quiet]\n"
"       jam_simulate --scene FILE --from CONF [--vel VEL] (--evaluate | --steps K)\n"
"                    [--mu MU] -o OUT.h5\n"
"       jam_simulate --help-scene\n"
"Makes one packing by radius inflation under the pressure controller and\n"
"writes it as HDF5 (pipeline/FORMATS.md).  --from reads a text configuration\n"
"('x y radius' lines, '# ... L = <box>') or a packing .h5, then evaluates its\n"
"contact forces (--evaluate; tangential forces start at zero) or runs K steps\n"
"with the scene's damping and no controller.\n"
"Numbers are checked as the scene table checks them (jam_scene help):\n"
"--mu >= 0, --p in [1e-12, 1], --realization an integer in [0, 9999],\n"
"--steps an integer >= 1; a bad one is bad input (exit 3).\n"
"Exit: 0 ok, 2 usage, 3 bad input, 4 I/O, 5 numerical, 6 not converged\n"
"(file written, flagged), 7 interrupted (checkpoint written), 8 no memory.\n");
}

typedef struct {
    const char *scene, *mu, *p, *out, *ckpt, *log, *from, *vel, *realization_text, *steps_text;
    int realization, evaluate, quiet;
    long steps;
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
        o->realization = (int)v;
    }
    if (o->steps_text) {
        if ((st = jam_scene_parse_arg("--steps", "max_steps", o->steps_text, &v)))
            return st;
        o->steps = (long)v;
    }
    return st;
}

/* The fields that name the packing, first in every start and finish event. */
static void begin_point_event(jam_event *ev, const char *what, const options *o,
                              const jam_scene *sc)
{
    jam_event_begin(ev, what);
    jam_event_str(ev, "tool", "jam_simulate");
    jam_event_str(ev, "target", o->out);
    jam_event_str(ev, "scene", sc->name);
    jam_event_num(ev, "mu", sc->mu);
    jam_event_num(ev, "p", sc->p_target);
    jam_event_int(ev, "realization", o->realization);
}

static int fail(jam_status st, const char *log, const options *o, double t0, double c0)
{
    fprintf(stderr, "jam_simulate: error: %s\n", jam_last_error());
    jam_event ev;
    jam_event_begin(&ev, "failure");
    jam_event_str(&ev, "tool", "jam_simulate");
    jam_event_str(&ev, "target", o->out ? o->out : "");
    jam_event_str(&ev, "status", jam_status_name(st));
    jam_event_str(&ev, "message", jam_last_error());
    jam_event_num(&ev, "wall_s", jam_wall_seconds() - t0);
    jam_event_num(&ev, "cpu_s", jam_cpu_seconds() - c0);
    jam_event_append(&ev, log);
    return jam_exit_code(st);
}

static void progress(const jam_sim *s, int tty, int force)
{
    static double last;
    double now = jam_wall_seconds();
    if (!force && now - last < (tty ? 0.5 : 60.0))
        return;
    last = now;
    fprintf(stderr, "%sstep %9ld  t %9.1f  p/p_t %-10.4g z_all %5.3f  KE/N %-9.3g |F|/F %-9.3g stage %d hold %ld%s",
            tty ? "\r" : "", s->step, s->time,
            s->controller ? s->p_hat / s->sc.p_target : s->p_hat,
            s->n ? 2.0 * s->ncontacts / s->n : 0.0, s->last_ke, s->last_fres,
            s->stage, s->hold, tty ? "   " : "\n");
}

static jam_status write_result(const jam_sim *s, const jam_scene *sc, const options *o,
                               unsigned long seed)
{
    jam_packing pk;
    jam_status st = jam_sim_packing(s, &pk);
    if (st)
        return st;
    st = jam_scene_to_meta(sc, &pk.meta);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "realization", "%d", o->realization);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "rng_seed", "%lu", seed);
    if (!st) st = jam_packing_meta_set(&pk.meta, "rng_type", "gsl_rng_mt19937");
    if (!st) st = jam_packing_meta_set(&pk.meta, "code_version", jam_code_version());
    if (!st) st = jam_packing_meta_set(&pk.meta, "force_kernel", s->force_kernel);
    if (!st) st = jam_packing_meta_set(&pk.meta, "tangential_law", s->friction ? "incremental-mindlin-coulomb" : "none");
    if (!st) st = jam_packing_meta_setf(&pk.meta, "rs_final", "%.17g", s->rs);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "t_c", "%.17g", s->t_c);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "dt_final", "%.17g", s->dt);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "time_final", "%.17g", s->time);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "ke_per_grain", "%.6g", s->last_ke);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "force_residual", "%.6g", s->last_fres);
    if (!st) st = jam_packing_meta_setf(&pk.meta, "torque_residual", "%.6g", s->last_tres);
    /* a --from input as seen from the output's folder, not where it lies */
    char from_rel[PATH_MAX];
    const char *source = o->from ? jam_relpath(o->from, o->out, from_rel, sizeof from_rel)
                                 : "random-dilute-start";
    if (!st) st = jam_packing_meta_set(&pk.meta, "source", source);
    if (!st)
        st = jam_packing_write(o->out, &pk);
    jam_packing_free(&pk);
    return st;
}

int main(int argc, char **argv)
{
    options o = {0};
    o.realization = 0;
    static const struct option longopts[] = {
        {"scene", required_argument, 0, 's'}, {"mu", required_argument, 0, 'm'},
        {"p", required_argument, 0, 'p'}, {"realization", required_argument, 0, 'r'},
        {"output", required_argument, 0, 'o'}, {"checkpoint", required_argument, 0, 'c'},
        {"event-log", required_argument, 0, 'l'}, {"from", required_argument, 0, 'f'},
        {"vel", required_argument, 0, 'v'}, {"evaluate", no_argument, 0, 'e'},
        {"steps", required_argument, 0, 'k'}, {"quiet", no_argument, 0, 'q'},
        {"help", no_argument, 0, 'h'}, {"help-scene", no_argument, 0, 'H'}, {0, 0, 0, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "s:m:p:r:o:c:l:f:v:ek:qhH", longopts, NULL)) != -1) {
        switch (c) {
        case 's': o.scene = optarg; break;
        case 'm': o.mu = optarg; break;
        case 'p': o.p = optarg; break;
        case 'r': o.realization_text = optarg; break;
        case 'o': o.out = optarg; break;
        case 'c': o.ckpt = optarg; break;
        case 'l': o.log = optarg; break;
        case 'f': o.from = optarg; break;
        case 'v': o.vel = optarg; break;
        case 'e': o.evaluate = 1; break;
        case 'k': o.steps_text = optarg; break;
        case 'q': o.quiet = 1; break;
        case 'h': usage(stdout); return 0;
        case 'H': jam_scene_print_help(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc || !o.scene || !o.out || (!o.from && (!o.mu || !o.p)) ||
        (o.from && !o.evaluate && !o.steps_text)) {
        usage(stderr);
        return 2;
    }
    double t0 = jam_wall_seconds(), c0 = jam_cpu_seconds();
    double mu, p;
    jam_status st = check_numbers(&o, &mu, &p);
    if (st)
        return fail(st, o.log, &o, t0, c0);
    jam_scene sc;
    /* A --from run has no target pressure unless given one: its scene is
     * loaded without a point (no override lines apply) and p stays 0. */
    int point = o.mu && o.p;
    st = jam_scene_load(o.scene, &sc, point ? o.mu : NULL, point ? o.p : NULL);
    if (st)
        return fail(st, o.log, &o, t0, c0);
    sc.mu = mu;
    sc.p_target = p;
    /* The stamp identifies the physics of this packing; a checkpoint made
     * with anything else is refused. */
    char *stamp = NULL;
    size_t stamp_len = 0;
    FILE *sf = open_memstream(&stamp, &stamp_len);
    jam_scene_write_physics(sf, &sc);
    fprintf(sf, "realization = %d\n", o.realization);
    fclose(sf);

    unsigned long seed = jam_scene_point_seed(&sc, sc.mu, sc.p_target, o.realization);
    jam_sim sim = {0};   /* jam_sim_free() may run before any init (a --from read error) */
    if (o.from) {
        jam_packing in;
        size_t len = strlen(o.from);
        st = len > 3 && strcmp(o.from + len - 3, ".h5") == 0
                 ? jam_packing_read(o.from, &in)
                 : jam_config_text_read(o.from, o.vel, &in);
        /* as the text reader requires: a packing file may hold no grains,
         * which the simulator cannot take (it reads the first grain's mass) */
        if (!st && in.n < 2) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: %d grains (at least 2 needed)", o.from, in.n);
            jam_packing_free(&in);
        }
        if (!st) {
            st = jam_sim_init_from(&sim, &sc, &in);
            jam_packing_free(&in);
        }
    } else {
        st = jam_sim_init_random(&sim, &sc, seed);
    }
    if (st) {
        jam_sim_free(&sim);   /* safe after a failed init */
        free(stamp);
        return fail(st, o.log, &o, t0, c0);
    }
    int resumed = 0;
    if (o.ckpt && access(o.ckpt, F_OK) == 0) {
        st = jam_sim_checkpoint_read(&sim, &sc, o.ckpt, stamp);
        if (st) {
            fprintf(stderr, "jam_simulate: warning: ignoring checkpoint: %s\n", jam_last_error());
            jam_sim_free(&sim);
            st = o.from ? JAM_ERR_INPUT : jam_sim_init_random(&sim, &sc, seed);
            if (st) {
                free(stamp);
                return fail(st, o.log, &o, t0, c0);
            }
        } else {
            resumed = 1;
        }
    }

    jam_event ev;
    begin_point_event(&ev, "start", &o, &sc);
    jam_event_int(&ev, "seed", (long)seed);
    jam_event_int(&ev, "n", sim.n);
    jam_event_str(&ev, "kernel", sim.force_kernel);
    jam_event_str(&ev, "code_version", jam_code_version());
    jam_event_int(&ev, "resumed_at_step", resumed ? sim.step : -1);
    jam_event_append(&ev, o.log);

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    int tty = isatty(2) && !o.quiet;
    long limit = o.from ? (o.evaluate ? 0 : o.steps) : sc.max_steps;
    const long chunk = 1000;
    long start_step = sim.step;
    while (!st && !sim.converged && sim.step - (o.from ? start_step : 0) < limit) {
        long todo = chunk - sim.step % chunk;
        if (sim.step - (o.from ? start_step : 0) + todo > limit)
            todo = limit - (sim.step - (o.from ? start_step : 0));
        st = jam_sim_advance(&sim, todo);
        if (st)
            break;
        if (!o.quiet)
            progress(&sim, tty, 0);
        int want_ckpt = o.ckpt && sc.checkpoint_every > 0 && sim.step % sc.checkpoint_every == 0;
        if (stop_requested || want_ckpt) {
            if (o.ckpt) {
                jam_status cs = jam_sim_checkpoint_write(&sim, o.ckpt, stamp);
                if (cs) {
                    st = cs;
                    break;
                }
                jam_event_begin(&ev, "checkpoint");
                jam_event_str(&ev, "tool", "jam_simulate");
                jam_event_str(&ev, "target", o.out);
                jam_event_int(&ev, "step", sim.step);
                jam_event_num(&ev, "wall_s", jam_wall_seconds() - t0);
                jam_event_append(&ev, o.log);
            }
            if (stop_requested) {
                st = JAM_FAIL(JAM_INTERRUPTED, "interrupted by signal %d at step %ld%s",
                              (int)stop_requested, sim.step,
                              o.ckpt ? " (checkpoint written)" : "");
                break;
            }
        }
    }
    if (tty)
        progress(&sim, tty, 1), fputc('\n', stderr);
    if (st) {
        jam_sim_free(&sim);
        free(stamp);
        return fail(st, o.log, &o, t0, c0);
    }
    if (o.from && o.evaluate)
        sim.converged = 1;   /* a force evaluation has nothing to converge */
    st = write_result(&sim, &sc, &o, seed);
    if (st) {
        jam_sim_free(&sim);
        free(stamp);
        return fail(st, o.log, &o, t0, c0);
    }
    if (o.ckpt)
        unlink(o.ckpt);
    double wall = jam_wall_seconds() - t0, cpu = jam_cpu_seconds() - c0;
    /* A --from run asked for a number of steps, not for convergence: it
     * succeeded when it did them (the file still says converged or not). */
    jam_status final = sim.converged || o.from ? JAM_OK : JAM_NOT_CONVERGED;
    begin_point_event(&ev, "finish", &o, &sc);
    jam_event_int(&ev, "n", sim.n);
    jam_event_int(&ev, "steps", sim.step);
    jam_event_num(&ev, "wall_s", wall);
    jam_event_num(&ev, "cpu_s", cpu);
    jam_event_num(&ev, "ns_per_particle_step",
                  sim.step > start_step ? 1e9 * cpu / ((double)sim.n * (sim.step - start_step)) : 0);
    jam_event_str(&ev, "status", jam_status_name(final));
    jam_event_int(&ev, "converged", sim.converged);
    jam_event_num(&ev, "pressure", sim.p_hat);
    jam_event_num(&ev, "rs_final", sim.rs);
    jam_event_append(&ev, o.log);
    if (!o.quiet)
        fprintf(stderr, "jam_simulate: %s: %s after %ld steps, %.1f s CPU (%.1f ns/particle-step)\n",
                o.out, sim.converged ? "converged" : "NOT converged", sim.step, cpu,
                sim.step > start_step ? 1e9 * cpu / ((double)sim.n * (sim.step - start_step)) : 0.0);
    jam_sim_free(&sim);
    free(stamp);
    return jam_exit_code(final);
}
