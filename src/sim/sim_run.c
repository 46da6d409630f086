/* sim_run.c — one run of the simulator, start to written packing (sim_run.h). */
#include "sim_run.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config_text.h"
#include "environment.h"
#include "event_log.h"
#include "packing.h"
#include "relpath.h"
#include "sim.h"
#include "sim_checkpoint.h"
#include "version.h"

#define STEPS_PER_CHUNK 1000   /* steps between looks at the clock, the signal and the schedule */

typedef struct {
    const jam_sim_run_opts *o;
    const jam_scene *sc;
    jam_sim sim;
    char *stamp;                 /* the physics of the packing (checkpoints)  */
    unsigned long seed;
    long start_step;             /* the step the run started (or resumed) at  */
    double last_report;          /* wall clock of the last progress line      */
} run_state;

/* The fields that name the packing, first in every start and finish event. */
static void begin_point_event(jam_event *ev, const char *what, const run_state *r)
{
    jam_event_begin(ev, what);
    jam_event_str(ev, "tool", r->o->tool);
    jam_event_str(ev, "target", r->o->out);
    jam_event_str(ev, "scene", r->sc->name);
    jam_event_num(ev, "mu", r->sc->mu);
    jam_event_num(ev, "p", r->sc->p_target);
    jam_event_int(ev, "realization", r->o->realization);
}

static void progress(run_state *r, int force)
{
    const jam_sim *s = &r->sim;
    const int tty = r->o->report_tty && !r->o->quiet;
    double now = jam_wall_seconds();
    if (!force && now - r->last_report < (tty ? 0.5 : 60.0))
        return;
    r->last_report = now;
    fprintf(r->o->report, "%sstep %9ld  t %9.1f  p/p_t %-10.4g z_all %5.3f  KE/N %-9.3g |F|/F %-9.3g stage %d hold %ld%s",
            tty ? "\r" : "", s->step, s->time,
            s->controller ? s->p_hat / s->sc.p_target : s->p_hat,
            s->n ? 2.0 * s->ncontacts / s->n : 0.0, s->last_ke, s->last_fres,
            s->stage, s->hold, tty ? "   " : "\n");
}

/* The stamp identifies the physics of this packing; a checkpoint made with
 * anything else is refused. */
static jam_status make_stamp(run_state *r)
{
    size_t len = 0;
    FILE *f = open_memstream(&r->stamp, &len);
    if (!f)
        return JAM_FAIL(JAM_ERR_NOMEM, "checkpoint stamp");
    jam_scene_write_physics(f, r->sc);
    fprintf(f, "realization = %d\n", r->o->realization);
    return fclose(f) == 0 ? JAM_OK : JAM_FAIL(JAM_ERR_NOMEM, "checkpoint stamp");
}

/* A fresh start: the configuration given, or the random dilute state. */
static jam_status start(run_state *r)
{
    const char *from = r->o->from;
    if (!from)
        return jam_sim_init_random(&r->sim, r->sc, r->seed);
    jam_packing in;
    size_t len = strlen(from);
    jam_status st = len > 3 && strcmp(from + len - 3, ".h5") == 0
                        ? jam_packing_read(from, &in)
                        : jam_config_text_read(from, r->o->vel, &in);
    if (st)
        return st;
    /* as the text reader requires: a packing file may hold no grains, which
     * the simulator cannot take (it reads the first grain's mass) */
    if (in.n < 2)
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: %d grains (at least 2 needed)", from, in.n);
    else
        st = jam_sim_init_from(&r->sim, r->sc, &in);
    jam_packing_free(&in);
    return st;
}

/* The checkpoint, when there is one.  One made with other physics or broken
 * is ignored (said) and a random start made afresh; a --from run cannot
 * start afresh and fails with the checkpoint's message. */
static jam_status resume(run_state *r, int *resumed)
{
    *resumed = 0;
    const char *ck = r->o->checkpoint;
    if (!ck || access(ck, F_OK) != 0)
        return JAM_OK;
    jam_status st = jam_sim_checkpoint_read(&r->sim, r->sc, ck, r->stamp);
    if (!st) {
        *resumed = 1;
        return JAM_OK;
    }
    fprintf(r->o->report, "%s: warning: ignoring checkpoint: %s\n", r->o->tool, jam_last_error());
    jam_sim_free(&r->sim);
    return r->o->from ? JAM_ERR_INPUT : jam_sim_init_random(&r->sim, r->sc, r->seed);
}

static jam_status checkpoint(run_state *r)
{
    const jam_sim_run_opts *o = r->o;
    jam_status st = jam_sim_checkpoint_write(&r->sim, o->checkpoint, r->stamp);
    if (st)
        return st;
    jam_event ev;
    jam_event_begin(&ev, "checkpoint");
    jam_event_str(&ev, "tool", o->tool);
    jam_event_str(&ev, "target", o->out);
    jam_event_int(&ev, "step", r->sim.step);
    jam_event_num(&ev, "wall_s", jam_wall_seconds() - o->wall0);
    /* The state the stopping rule last saw, so that a log traces how a run
     * approaches the rule (which criterion holds it up; docs/PERFORMANCE.md). */
    const jam_sim *s = &r->sim;
    jam_event_num(&ev, "time", s->time);
    jam_event_num(&ev, "p_dev", s->p_hat / r->sc->p_target - 1.0);
    jam_event_num(&ev, "z_all", s->n > 0 ? 2.0 * s->ncontacts / s->n : 0);
    jam_event_num(&ev, "fres", s->last_fres);
    jam_event_num(&ev, "tres", s->last_tres);
    jam_event_num(&ev, "ke_n", s->last_ke);
    jam_event_num(&ev, "fmean", s->last_fmean);
    jam_event_num(&ev, "rs_rate", s->rs > 0 ? s->rs_dot / s->rs : 0);
    jam_event_int(&ev, "stage", s->stage);
    jam_event_int(&ev, "hold", s->hold);
    jam_event_append(&ev, o->event_log);
    return JAM_OK;
}

/* The trace's columns (jam_sim_run_opts.cone_trace): at this step, the
 * contacts of the packing as it would be written now, those on the cone
 * (m >= 1 - 1e-6, the n_m tolerance of the analysis) and within 1% of it
 * (m >= 0.99), m = |F_t| / (mu F_n) over every contact with F_n > 0 (before
 * any rattler or weak-force cut: the simulator's view, not the analysis'). */
static const char CONE_TRACE_HEADER[] =
    "# jam_simulate --cone-trace: contacts on the Coulomb cone during the run\n"
    "# col step: 1, time step\n# col time: t0, simulated time\n"
    "# col stage: 1, damping stage (0 forming, 1 quench, 2 settle, 3 no drag)\n"
    "# col hold: steps, steps the stopping rule has held\n"
    "# col contacts: 1, contacts with F_n > 0\n"
    "# col on_cone: 1, contacts with m >= 1 - 1e-6\n# col near_cone: 1, contacts with m >= 0.99\n"
    "# col ke_per: E<d>^3, kinetic energy per grain\n# col p_ratio: 1, p / p_target\n"
    "step\ttime\tstage\thold\tcontacts\ton_cone\tnear_cone\tke_per\tp_ratio\n";

static jam_status cone_trace_line(run_state *r)
{
    const jam_sim *s = &r->sim;
    jam_packing pk;
    jam_status st = jam_sim_packing(s, &pk);
    if (st)
        return st;
    int nc = 0, on = 0, near = 0;
    for (int c = 0; c < pk.nc; c++) {
        if (!(pk.fn[c] > 0))
            continue;
        nc++;
        double m = s->sc.mu > 0 ? fabs(pk.ft[c]) / (s->sc.mu * pk.fn[c]) : 0.0;
        on += m >= 1.0 - 1e-6;
        near += m >= 0.99;
    }
    jam_packing_free(&pk);
    fprintf(r->o->cone_trace, "%ld\t%.6g\t%d\t%ld\t%d\t%d\t%d\t%.6g\t%.10g\n", s->step, s->time,
            s->stage, s->hold, nc, on, near, jam_sim_kinetic(s) / s->n,
            s->sc.p_target > 0 ? s->p_hat / s->sc.p_target : NAN);
    return ferror(r->o->cone_trace) ? JAM_FAIL(JAM_ERR_IO, "writing the cone trace failed") : JAM_OK;
}

/* Steps in chunks up to the limit (a --from run counts from where it
 * started, a packing from step 0), checkpointing on the scene's schedule and
 * when asked to stop. */
static jam_status advance(run_state *r)
{
    const jam_sim_run_opts *o = r->o;
    jam_sim *s = &r->sim;
    const long limit = o->from ? (o->evaluate ? 0 : o->steps) : r->sc->max_steps;
    const long base = o->from ? r->start_step : 0;
    const long chunk = o->cone_trace ? o->cone_every : STEPS_PER_CHUNK;
    if (o->cone_trace)
        fputs(CONE_TRACE_HEADER, o->cone_trace);
    while (!s->converged && s->step - base < limit) {
        long todo = chunk - s->step % chunk;
        if (s->step - base + todo > limit)
            todo = limit - (s->step - base);
        jam_status st = jam_sim_advance(s, todo);
        if (st)
            return st;
        if (o->cone_trace && (st = cone_trace_line(r)))
            return st;
        if (!o->quiet)
            progress(r, 0);
        const int stop = o->stop && *o->stop;
        const int due = o->checkpoint && r->sc->checkpoint_every > 0 &&
                        s->step % r->sc->checkpoint_every == 0;
        if ((stop || due) && o->checkpoint && (st = checkpoint(r)))
            return st;
        if (stop)
            return JAM_FAIL(JAM_INTERRUPTED, "interrupted by signal %d at step %ld%s",
                            (int)*o->stop, s->step, o->checkpoint ? " (checkpoint written)" : "");
    }
    return JAM_OK;
}

/* One scene parameter into the packing's metadata (jam_scene_each_value). */
static jam_status put_meta(void *meta, const char *key, const char *value)
{
    return jam_packing_meta_set(meta, key, value);
}

static jam_status write_packing(const run_state *r)
{
    const jam_sim *s = &r->sim;
    const jam_sim_run_opts *o = r->o;
    jam_packing pk;
    jam_status st = jam_sim_packing(s, &pk);
    if (st)
        return st;
    jam_packing_meta *m = &pk.meta;
    const char *tangential =
        jam_sim_contact_piece_name(JAM_SLOT_TANGENTIAL, s->contact.piece[JAM_SLOT_TANGENTIAL]);
    st = jam_scene_each_value(r->sc, put_meta, m);
    if (!st) st = jam_packing_meta_setf(m, "realization", "%d", o->realization);
    if (!st) st = jam_packing_meta_setf(m, "rng_seed", "%lu", r->seed);
    if (!st) st = jam_packing_meta_set(m, "rng_type", "gsl_rng_mt19937");
    if (!st) st = jam_packing_meta_set(m, "code_version", jam_code_version());
    if (!st) st = jam_packing_meta_set(m, "force_kernel", s->force_kernel);
    if (!st) st = jam_packing_meta_set(m, "tangential_law", tangential);
    if (!st) st = jam_packing_meta_setf(m, "rs_final", "%.17g", s->rs);
    if (!st) st = jam_packing_meta_setf(m, "t_c", "%.17g", s->t_c);
    if (!st) st = jam_packing_meta_setf(m, "dt_final", "%.17g", s->dt);
    if (!st) st = jam_packing_meta_setf(m, "time_final", "%.17g", s->time);
    if (!st) st = jam_packing_meta_setf(m, "ke_per_grain", "%.6g", s->last_ke);
    if (!st) st = jam_packing_meta_setf(m, "force_residual", "%.6g", s->last_fres);
    if (!st) st = jam_packing_meta_setf(m, "torque_residual", "%.6g", s->last_tres);
    /* a --from input as seen from the output's folder, not where it lies */
    char from_rel[PATH_MAX];
    const char *source = o->from ? jam_relpath(o->from, o->out, from_rel, sizeof from_rel)
                                 : "random-dilute-start";
    if (!st) st = jam_packing_meta_set(m, "source", source);
    if (!st)
        st = jam_packing_write(o->out, &pk);
    jam_packing_free(&pk);
    return st;
}

static void log_start(const run_state *r, int resumed)
{
    jam_event ev;
    begin_point_event(&ev, "start", r);
    jam_event_int(&ev, "seed", (long)r->seed);
    jam_event_int(&ev, "n", r->sim.n);
    jam_event_str(&ev, "kernel", r->sim.force_kernel);
    jam_event_str(&ev, "code_version", jam_code_version());
    jam_event_int(&ev, "resumed_at_step", resumed ? r->sim.step : -1);
    /* Same bytes need the same compiler and libraries: the run says which. */
    char hdf5[64], cpu[256];
    jam_env_hdf5(hdf5, sizeof hdf5);
    jam_env_cpu(cpu, sizeof cpu);
    jam_event_str(&ev, "compiler", jam_env_compiler());
    jam_event_str(&ev, "hdf5", hdf5);
    jam_event_str(&ev, "gsl", jam_env_gsl());
    jam_event_str(&ev, "glibc", jam_env_glibc());
    jam_event_str(&ev, "cpu", cpu);
    jam_event_append(&ev, r->o->event_log);
}

static void log_finish(const run_state *r, jam_status outcome)
{
    const jam_sim *s = &r->sim;
    const jam_sim_run_opts *o = r->o;
    const double wall = jam_wall_seconds() - o->wall0, cpu = jam_cpu_seconds() - o->cpu0;
    const long steps = s->step - r->start_step;
    const double ns = steps > 0 ? 1e9 * cpu / ((double)s->n * steps) : 0.0;
    jam_event ev;
    begin_point_event(&ev, "finish", r);
    jam_event_int(&ev, "n", s->n);
    jam_event_int(&ev, "steps", s->step);
    jam_event_num(&ev, "wall_s", wall);
    jam_event_num(&ev, "cpu_s", cpu);
    jam_event_num(&ev, "ns_per_particle_step", ns);
    jam_event_str(&ev, "status", jam_status_name(outcome));
    jam_event_int(&ev, "converged", s->converged);
    jam_event_num(&ev, "pressure", s->p_hat);
    jam_event_num(&ev, "rs_final", s->rs);
    jam_event_append(&ev, o->event_log);
    if (!o->quiet)
        fprintf(o->report, "%s: %s: %s after %ld steps, %.1f s CPU (%.1f ns/particle-step)\n",
                o->tool, o->out, s->converged ? "converged" : "NOT converged", s->step, cpu, ns);
}

jam_status jam_sim_run(const jam_sim_run_opts *o, const jam_scene *sc, jam_status *outcome)
{
    run_state r = {.o = o, .sc = sc};
    r.seed = jam_scene_point_seed(sc, sc->mu, sc->p_target, o->realization);
    int resumed = 0;
    *outcome = JAM_OK;
    jam_status st = make_stamp(&r);
    if (!st)
        st = start(&r);
    if (!st)
        st = resume(&r, &resumed);
    if (!st) {
        r.start_step = r.sim.step;
        log_start(&r, resumed);
        st = advance(&r);
        if (o->report_tty && !o->quiet)
            progress(&r, 1), fputc('\n', o->report);
    }
    if (!st) {
        if (o->from && o->evaluate)
            r.sim.converged = 1;   /* a force evaluation has nothing to converge */
        st = write_packing(&r);
    }
    if (!st) {
        if (o->checkpoint)
            unlink(o->checkpoint);
        /* A --from run asked for a number of steps, not for convergence: it
         * succeeded when it did them (the file still says converged or not). */
        *outcome = r.sim.converged || o->from ? JAM_OK : JAM_NOT_CONVERGED;
        log_finish(&r, *outcome);
    }
    jam_sim_free(&r.sim);   /* safe after a failed or no init */
    free(r.stamp);
    return st;
}
