/* study.h — one scene of a protocol study (make cost, make damping;
 * pipeline/cost.mk) as its tables need it: for each (mu, p) point, each
 * realization's outcome, its cost and the point's physics, from the inputs
 * of the scene's folder DIR/NAME:
 *   realizations.tsv          one row per packing (FORMATS.md section 4)
 *   events.jsonl              the last jam_simulate "finish" event of each
 *                             packing: steps, cpu_s, wall_s (a rerun's event
 *                             replaces an earlier one; run_step.sh's own
 *                             finish line has no steps and is skipped)
 *   ledger_events.jsonl       (where the scene has a results ledger) the
 *                             same events of its records (jam_ledger
 *                             events), read first: a packing restored from
 *                             the ledger has its cost from there
 *   points/mu_<mu>/p_<p>/stamp.txt the point's physics, "key = value" lines
 *                             (jam_scene stamp), in sorted path order
 * They are matched on the key "%.6g|%.6g" of (mu, p), so that the
 * JSON's 0.10000000000000001 and the table's 0.1 are one point. */
#ifndef JAM_STUDY_H
#define JAM_STUDY_H

#include "status.h"

#define JAM_STUDY_KEY 64

typedef struct {
    int r;             /* realization index                                  */
    int converged;
    double *v;         /* the caller's columns (jam_study_scene_read's cols) */
    int has_cost;      /* a jam_simulate finish event was found              */
    double steps, cpu_s, wall_s;
} jam_study_realization;

typedef struct {
    char key[JAM_STUDY_KEY];
    double mu, p_target;            /* as the point's first table row has them */
    int n;
    jam_study_realization *real;    /* in table order                         */
    int npar;
    char **par_name;                /* the stamp's keys and values (NaN where */
    double *par_value;              /* the value is not a number)             */
} jam_study_point;

typedef struct {
    char *name;
    char *versions;        /* " code_version: ..." per (input_)code_version
                              comment of realizations.tsv, concatenated      */
    int ncols;
    int npoints;
    jam_study_point *point;   /* ascending mu, then p                        */
} jam_study_scene;

/* Read scene NAME under DIR.  cols: the realizations.tsv columns to keep
 * (beyond mu, p_target, realization and converged, which are always
 * required); each must exist, except one written "?NAME", which is NaN
 * where the table has no column NAME (a table older than it).  A missing or empty input, a missing column or
 * a realization listed twice at one point is JAM_ERR_INPUT naming the file. */
jam_status jam_study_scene_read(const char *dir, const char *name, int ncols,
                                const char *const *cols, jam_study_scene *s);
void jam_study_scene_free(jam_study_scene *s);

/* The point with key KEY, or NULL. */
const jam_study_point *jam_study_point_find(const jam_study_scene *s, const char *key);
/* Realization r of a point, or NULL. */
const jam_study_realization *jam_study_realization_find(const jam_study_point *pt, int r);
/* A stamp parameter, NaN if the point has no stamp or the stamp no such key. */
double jam_study_param(const jam_study_point *pt, const char *name);

/* Order of two keys as points of a table: ascending mu, then p. */
int jam_study_key_cmp(const char *a, const char *b);

/* Mean and standard error (sample sd / sqrt(n)) of v[0..n-1], summed in order: NaN mean if
 * n < 1, NaN s.e. if n < 2. */
void jam_study_mean_se(const double *v, int n, double *mean, double *se);

#endif
