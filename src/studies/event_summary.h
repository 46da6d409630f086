/* event_summary.h — what a scene's event log says (JSON Lines written by
 * jam_simulate, pipeline/run_step.sh and the SLURM launcher
 * pipeline/slurm-submit.sh): per tool its runs, failures, wall and CPU
 * seconds; the SLURM jobs' queue wait and run time; and per packing its
 * state, for `make log` and `make status` (jam_log).
 *
 * A packing's state is that of its last event (run_step.sh's, the
 * simulator's own, or a SLURM job's: submit -> queued, job_start or the
 * simulator's start -> running, finish -> done, failure -> failed; exit 6,
 * not converged, is done: kept and flagged).  A packing counts as done only
 * if its file exists: it is looked up under the log's folder (the target's
 * path from its points/ folder on, so a moved data folder still counts),
 * else as the target names it.  A finished packing whose file is gone is
 * "missing" (make remakes it).
 *
 * The scheduler's answer (a jobs file, one "JOBID STATE" per line: sacct's
 * lines, then squeue's, which win; pipeline/slurm-status.sh writes it)
 * overrides the log for a packing the log has queued or running:
 * PENDING... queued, RUNNING... running, COMPLETED done, FAILED,
 * CANCELLED, TIMEOUT... failed, and a job the scheduler does not know any
 * more failed ("gone from the queue without an end record"). */
#ifndef JAM_EVENT_SUMMARY_H
#define JAM_EVENT_SUMMARY_H

#include <stddef.h>
#include <stdio.h>

#include "status.h"

typedef enum {
    JAM_PACKING_NONE, JAM_PACKING_SUBMITTING, JAM_PACKING_QUEUED, JAM_PACKING_RUNNING,
    JAM_PACKING_DONE, JAM_PACKING_FAILED
} jam_packing_state;

typedef struct {
    char target[512];
    jam_packing_state state;
    int unconverged;
    char job[32];         /* the SLURM job of the latest submission */
    char job_log[512];
    char why[256];        /* the failure: the simulator's message, the exit, the job's state */
    double wall;          /* the simulator's wall seconds when it finished */
} jam_event_summary_packing;

typedef struct { char tool[64]; long runs, fails; double wall, cpu; } jam_event_summary_tool;

#define JAM_EVENT_SUMMARY_MAX_TOOLS 64
typedef struct {
    jam_event_summary_tool tools[JAM_EVENT_SUMMARY_MAX_TOOLS];
    int ntools;
    jam_event_summary_packing *pk;   /* in the order of their first event */
    size_t npk, cap;
    size_t *slot;         /* open addressing on the target: index + 1, 0 empty */
    size_t nslot;
    long job_runs;        /* SLURM jobs' steps, their queue wait and run time */
    double queue_sum, queue_max, run_sum;
    long lines;           /* lines read */
} jam_event_summary;

/* Read the log from F into S (zeroed first); JAM_ERR_NOMEM (S freed). */
jam_status jam_event_summary_read(FILE *f, jam_event_summary *s);
void jam_event_summary_free(jam_event_summary *s);

/* The record of TARGET, created if new; NULL when out of memory. */
jam_event_summary_packing *jam_event_summary_packing_of(jam_event_summary *s,
                                                        const char *target);
/* One event LINE (event EV of tool TOOL) applied to the packing's state. */
void jam_event_summary_apply(jam_event_summary_packing *r, const char *line, const char *ev,
                             const char *tool);

/* `make log`: the tool table, the SLURM line, the failed packings, the
 * count of lines read from EVENTS. */
void jam_event_summary_print(FILE *out, const jam_event_summary *s, const char *events);

/* The scheduler's answer. */
typedef struct { char id[32]; char state[32]; } jam_job_state;
/* Read a jobs file ('#' lines and lines without two words skipped); NULL
 * when it cannot be read (or out of memory). */
jam_job_state *jam_event_summary_read_jobs(const char *path, size_t *n);
/* The state of JOB (later lines win): JAM_PACKING_QUEUED, _RUNNING, _DONE
 * (COMPLETED), _FAILED with "job ID STATE" in why, or _NONE if not listed. */
jam_packing_state jam_event_summary_job_state(const jam_job_state *js, size_t n,
                                              const char *job, char *why, size_t size);

/* Whether the packing TARGET's file is there: under LOGDIR from the
 * target's last points/ folder on, else the target itself. */
int jam_event_summary_packing_exists(const char *target, const char *logdir);

typedef struct {
    int done, queued, running, failed, missing, unconverged, gone;
    int from_ledger;      /* of the done ones: records of the results ledger,
                             not simulated here (jam_log status --ledger) */
    double wall_done;     /* wall seconds of the done packings */
} jam_event_summary_counts;

/* Each packing's final state: a submission not yet started is queued under
 * SLURM, else running; the scheduler's answer (JOBS, may be NULL) where
 * there is one; done but its file gone under LOGDIR is missing. */
void jam_event_summary_settle(jam_event_summary *s, int slurm, const jam_job_state *jobs,
                              size_t njobs, const char *logdir, jam_event_summary_counts *c);

/* `make status`: the counts of packings (of EXPECT, < 0: not said), the
 * failed ones (10 at most), the ETA. */
void jam_event_summary_print_status(FILE *out, const jam_event_summary *s,
                                    const jam_event_summary_counts *c, long expect, int slurm,
                                    const char *queue_source, int have_jobs);

#endif
