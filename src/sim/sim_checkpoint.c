/* sim_checkpoint.c — the full simulator state in one HDF5 file, so that a
 * resumed run is bit-identical to an uninterrupted one.  Saved: positions,
 * velocities, spins, the forces of the last evaluation (the next half-kick
 * needs them), rs and its rate, step, time, damping stage, stopping-rule
 * window, and the contact history of every touching pair: its flag and as
 * many doubles as the contact pieces declare (attribute `history`; dataset
 * touch_history, one row per touching pair, one column per double, in the
 * order of the pieces' slots). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "h5util.h"
#include "sim_checkpoint.h"

#define CKPT_FORMAT "jam-checkpoint"
#define CKPT_VERSION 6   /* 2: a_prev stored with F_t; 3: the controller's p slope; 4: p_hold;
                            5: every dataset with a Fletcher32 checksum;
                            6: the pieces' history, touch_history (was touch_ft) */

#define TRY(expr) do { if ((st = (expr)) != JAM_OK) goto done; } while (0)

static const char *VEC_NAMES[] = {"x", "y", "vx", "vy", "w", "fx", "fy", "tq", "r0"};

static double **vec_ptrs(jam_sim *s, double **v)
{
    double *p[] = {s->x, s->y, s->vx, s->vy, s->w, s->fx, s->fy, s->tq, s->r0};
    memcpy(v, p, sizeof p);
    return v;
}

typedef struct {
    const jam_sim *s;
    const char *stamp;
} ckpt_ctx;

static jam_status checkpoint_body(hid_t f, const void *ctx)
{
    const jam_sim *s = ((const ckpt_ctx *)ctx)->s;
    const char *stamp = ((const ckpt_ctx *)ctx)->stamp;
    const jam_neighbor_list *nl = &s->nl;
    const int nh = nl->nhist;
    jam_status st = JAM_OK;
    int nt = 0;
    for (int p = 0; p < nl->npairs; p++)
        nt += nl->touch[p];
    int *pairs = malloc(2 * (size_t)(nt + 1) * sizeof *pairs);
    double *hist = malloc(((size_t)nt * nh + 1) * sizeof *hist);
    double *v[9];
    vec_ptrs((jam_sim *)s, v);
    if (!pairs || !hist) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "checkpoint buffers");
        goto done;
    }
    for (int p = 0, c = 0; p < nl->npairs; p++)
        if (nl->touch[p]) {
            pairs[2 * c] = nl->pi[p];
            pairs[2 * c + 1] = nl->pj[p];
            for (int k = 0; k < nh; k++)
                hist[(size_t)c * nh + k] = nl->hist[k][p];
            c++;
        }
    TRY(jam_h5_write_format(f, CKPT_FORMAT, CKPT_VERSION));
    TRY(jam_h5_attr_str(f, "stamp", stamp));
    TRY(jam_h5_attr_int(f, "n", s->n));
    TRY(jam_h5_attr_int(f, "step", s->step));
    TRY(jam_h5_attr_int(f, "stage", s->stage));
    TRY(jam_h5_attr_int(f, "hold", s->hold));
    TRY(jam_h5_attr_int(f, "p_hold", s->p_hold));
    TRY(jam_h5_attr_int(f, "changes", s->changes));
    TRY(jam_h5_attr_int(f, "controller", s->controller));
    TRY(jam_h5_attr_int(f, "history", nh));
    double sc[] = {s->L, s->rs, s->rs_dot, s->dt, s->time, s->p_hat, s->kmax, s->p_slope};
    TRY(jam_h5_write_dbl(f, "scalars", sc, 8, 1));
    for (int k = 0; k < 9; k++)
        TRY(jam_h5_write_dbl(f, VEC_NAMES[k], v[k], s->n, 1));
    TRY(jam_h5_write_int(f, "touch_pairs", pairs, nt, 2));
    if (nh > 0)   /* a frictionless model keeps none */
        TRY(jam_h5_write_dbl(f, "touch_history", hist, nt, nh));
done:
    free(pairs);
    free(hist);
    return st;
}

jam_status jam_sim_checkpoint_write(const jam_sim *s, const char *path, const char *stamp)
{
    ckpt_ctx c = {s, stamp};
    return jam_h5_write_atomic(path, "checkpoint", checkpoint_body, &c);
}

/* The integer attributes of the run's progress, checked against s. */
typedef struct {
    long n, step, stage, hold, p_hold, changes, controller, history;
} ckpt_counts;

static jam_status read_counts(hid_t f, const char *path, const jam_sim *s, ckpt_counts *k)
{
    jam_status st = JAM_OK;
    const char *names[] = {"n", "step", "stage", "hold", "p_hold", "changes", "controller",
                           "history"};
    long *dst[] = {&k->n, &k->step, &k->stage, &k->hold, &k->p_hold, &k->changes,
                   &k->controller, &k->history};
    for (int i = 0; i < 8; i++)
        TRY(jam_h5_get_attr_int(f, names[i], dst[i]));
    if (k->stage < 0 || k->stage > 3)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint damping stage %ld not in 0..3", path,
                        k->stage);
    if (k->n != s->n)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint has %ld grains, scene %d", path, k->n,
                        s->n);
    if (k->history != s->nl.nhist)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "%s: checkpoint has %ld history doubles per contact, the contact "
                        "model %s %d",
                        path, k->history, s->force_kernel, s->nl.nhist);
done:
    return st;
}

/* The touching pairs and their history, into the list rebuilt at the
 * restored state (pairs and list both sorted by (i, j)). */
static jam_status restore_contacts(jam_sim *s, const char *path, int nt, const int *pairs,
                                   const double *hist)
{
    jam_neighbor_list *nl = &s->nl;
    const int nh = nl->nhist;
    for (int c = 0, p = 0; c < nt; c++) {
        const long want = (long)pairs[2 * c] * s->n + pairs[2 * c + 1];
        while (p < nl->npairs && ((long)nl->pi[p] * s->n + nl->pj[p]) < want)
            p++;
        if (p >= nl->npairs || nl->pi[p] != pairs[2 * c] || nl->pj[p] != pairs[2 * c + 1])
            return JAM_FAIL(JAM_ERR_INPUT, "%s: contact (%d,%d) not found on resume", path,
                            pairs[2 * c], pairs[2 * c + 1]);
        nl->touch[p] = 1;
        for (int k = 0; k < nh; k++)
            nl->hist[k][p] = hist[(size_t)c * nh + k];
    }
    return JAM_OK;
}

jam_status jam_sim_checkpoint_read(jam_sim *s, const jam_scene *sc, const char *path,
                                   const char *stamp)
{
    (void)sc;
    hid_t f = jam_h5_open_read(path);
    if (f < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint unreadable (truncated?)", path);
    jam_status st = JAM_OK;
    char got[16384];
    ckpt_counts k;
    int nt = 0, cols = 0;
    int *pairs = NULL;
    double *hist = NULL;
    const int nh = s->nl.nhist;
    TRY(jam_h5_check_format(f, path, CKPT_FORMAT, CKPT_VERSION));
    TRY(jam_h5_get_attr_str(f, "stamp", got, sizeof got));
    if (strcmp(got, stamp) != 0) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint was made with other parameters", path);
        goto done;
    }
    TRY(read_counts(f, path, s, &k));
    double scal[8];
    TRY(jam_h5_read_dbl(f, "scalars", scal, 8, 1));
    double *v[9];
    vec_ptrs(s, v);
    for (int i = 0; i < 9; i++)
        TRY(jam_h5_read_dbl(f, VEC_NAMES[i], v[i], s->n, 1));
    TRY(jam_h5_read_dims(f, "touch_pairs", &nt, &cols));
    pairs = malloc(2 * (size_t)(nt + 1) * sizeof *pairs);
    hist = malloc(((size_t)nt * nh + 1) * sizeof *hist);
    if (!pairs || !hist) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "checkpoint buffers");
        goto done;
    }
    if (nt > 0)
        TRY(jam_h5_read_int(f, "touch_pairs", pairs, nt, 2));
    if (nh > 0)
        TRY(jam_h5_read_dbl(f, "touch_history", hist, nt, nh));
    s->L = scal[0];
    s->rs = scal[1];
    s->rs_dot = scal[2];
    s->dt = scal[3];
    s->time = scal[4];
    s->p_hat = scal[5];
    s->kmax = scal[6];
    s->p_slope = scal[7];
    s->step = k.step;
    s->stage = (int)k.stage;
    s->hold = k.hold;
    s->p_hold = k.p_hold;
    s->changes = k.changes;
    s->controller = (int)k.controller;
    s->converged = 0;
    if (s->stage == 2)
        TRY(jam_sim_enter_settle(s));
    jam_sim_update_mass_scale(s);
    TRY(jam_neighbor_build(&s->nl, s->x, s->y, s->r0, s->rs, s->r0max, s->L,
                        s->sc.skin * s->rs));
    TRY(restore_contacts(s, path, nt, pairs, hist));
done:
    free(pairs);
    free(hist);
    H5Fclose(f);
    return jam_h5_in_file(st, path);
}
