/* progress.h — the progress line of one finished pipeline step.
 *
 * pipeline/run_step.sh calls jam_progress right after appending the finish
 * (or failure) event of TARGET to the scene's event log LOG; it prints
 *
 *   [37/228] simulate mu=0.01 p=2e-5 r01       16.6 s   ETA 9 min
 *
 * The count and the ETA belong to the make invocation RUN: before it starts,
 * pipeline/plan_run.sh writes one "planned" event per step that invocation
 * will run, so k of its N planned steps have finished.  The ETA is the CPU
 * time the unfinished planned steps are expected to take, divided by the
 * rate at which this run has been using CPU (finished steps plus the
 * elapsed time of the running ones, over the time since its first step
 * started).  A step's expected CPU is the last CPU time the same target took
 * in the log (an earlier run), else the mean of the same tool's steps; a
 * tool never seen counts as free (borrowing the simulator's cost for the
 * analysis steps, the only ones that can be unseen while packings run,
 * overstated the ETA of a first run several times).  "Now" is the time of
 * the latest event in the log, so the line depends on the log alone.
 * Without --run, or for a run that planned nothing (a make invocation
 * outside a scene's graph), the line has neither count nor ETA.
 *
 * Only the events of run_step.sh are read (they carry "exit" when they end);
 * the tools' own events in the same log are ignored. */
#ifndef JAM_PROGRESS_H
#define JAM_PROGRESS_H

#include <stddef.h>
#include <stdio.h>

#include "status.h"

#define JAM_PROGRESS_MAX_TOOLS 64

/* "2026-12-15T18:32:09.551Z" as seconds since the epoch; NAN if malformed. */
double jam_progress_parse_time(const char *s);

/* What the log says about each target. */
typedef struct {
    char *target;
    int tool;                 /* index into tools[]                           */
    int has_history;          /* a finished step of this target in the log    */
    double last_cpu;          /* ... and the CPU seconds of the latest one    */
    int planned;              /* this run planned it                          */
    double started;           /* this run started it at (NAN: not started)    */
    int ended;                /* this run finished it (or it failed)          */
    double cpu;               /* ... taking these CPU seconds                 */
} jam_progress_step;

typedef struct { char name[64]; double cpu_sum; long finished; } jam_progress_tool;

typedef struct {
    jam_progress_step *slots; /* open addressing on the target name           */
    size_t cap, used;
    jam_progress_tool tools[JAM_PROGRESS_MAX_TOOLS];
    int ntools;
} jam_progress_ledger;

/* What the log says about this run and about the step just ended. */
typedef struct {
    double now;               /* time of the latest event                     */
    double began;             /* first start of this run                      */
    long planned, ended;      /* this run's planned and ended steps           */
    int found;                /* the step's end event was seen, and its ...   */
    int exit_code;            /* ... exit status, ...                         */
    double cpu;               /* ... CPU seconds                              */
    char tool[64];            /* ... and tool                                 */
} jam_progress_view;

/* Read the log F for run RUN (NULL: none) and the step TARGET just ended
 * into LG and RV (both initialised here); JAM_ERR_NOMEM (LG freed). */
jam_status jam_progress_read(FILE *f, const char *run, const char *target,
                             jam_progress_ledger *lg, jam_progress_view *rv);
void jam_progress_ledger_free(jam_progress_ledger *lg);

/* "simulate mu=0.01 p=2e-5 r01" from jam_simulate and
 * .../points/mu_0.01/p_2e-5/r01.h5; "table points.tsv" from jam_tsvcat. */
void jam_progress_describe(const char *tool, const char *target, char *out, size_t size);
/* "42 s", "3 min", "1.5 h" (rounded up below 90 min). */
void jam_progress_format_eta(double seconds, char *out, size_t size);
/* Seconds until this run's planned steps are done (see above); NAN when
 * the log cannot tell (nothing left, or no CPU used yet). */
double jam_progress_eta(const jam_progress_ledger *lg, const jam_progress_view *rv);

/* The line of TARGET (RV.found must be set), with count and ETA when RUN
 * planned its steps. */
void jam_progress_print(FILE *out, const char *run, const char *target,
                        const jam_progress_ledger *lg, const jam_progress_view *rv);

#endif
