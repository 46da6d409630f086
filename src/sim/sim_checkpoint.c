/* sim_checkpoint.c — the full simulator state in one HDF5 file, so that a
 * resumed run is bit-identical to an uninterrupted one.  Saved: positions,
 * velocities, spins, the forces of the last evaluation (the next half-kick
 * needs them), rs and its rate, step, time, damping stage, stopping-rule
 * window, and the contact history of every touching pair. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "h5util.h"
#include "sim_checkpoint.h"

#define CKPT_FORMAT "jam-checkpoint"
#define CKPT_VERSION 5   /* 2: a_prev stored with F_t; 3: the controller's p slope; 4: p_hold;
                            5: every dataset with a Fletcher32 checksum */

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
    jam_status st = JAM_OK;
    int nt = 0;
    for (int p = 0; p < s->nl.npairs; p++)
        nt += s->nl.touch[p];
    int *pairs = malloc(2 * (size_t)(nt + 1) * sizeof *pairs);
    double *ft = calloc(2 * (size_t)(nt + 1), sizeof *ft);   /* F_t, a_prev */
    double *v[9];
    vec_ptrs((jam_sim *)s, v);
    if (!pairs || !ft) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "checkpoint buffers");
        goto done;
    }
    for (int p = 0, c = 0; p < s->nl.npairs; p++)
        if (s->nl.touch[p]) {
            pairs[2 * c] = s->nl.pi[p];
            pairs[2 * c + 1] = s->nl.pj[p];
            ft[2 * c] = s->nl.ft ? s->nl.ft[p] : 0.0;
            ft[2 * c + 1] = s->nl.ft ? s->nl.ap[p] : 0.0;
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
    double sc[] = {s->L, s->rs, s->rs_dot, s->dt, s->time, s->p_hat, s->kmax, s->p_slope};
    TRY(jam_h5_write_dbl(f, "scalars", sc, 8, 1));
    for (int k = 0; k < 9; k++)
        TRY(jam_h5_write_dbl(f, VEC_NAMES[k], v[k], s->n, 1));
    TRY(jam_h5_write_int(f, "touch_pairs", pairs, nt, 2));
    TRY(jam_h5_write_dbl(f, "touch_ft", ft, nt, 2));
done:
    free(pairs);
    free(ft);
    return st;
}

jam_status jam_sim_checkpoint_write(const jam_sim *s, const char *path, const char *stamp)
{
    ckpt_ctx c = {s, stamp};
    return jam_h5_write_atomic(path, "checkpoint", checkpoint_body, &c);
}

jam_status jam_sim_checkpoint_read(jam_sim *s, const jam_scene *sc, const char *path,
                                   const char *stamp)
{
    hid_t f = jam_h5_open_read(path);
    if (f < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint unreadable (truncated?)", path);
    jam_status st = JAM_OK;
    char got[16384];
    long n, step, stage, hold, p_hold, changes, controller;
    int nt = 0, cols;
    int *pairs = NULL;
    double *ft = NULL;
    TRY(jam_h5_check_format(f, path, CKPT_FORMAT, CKPT_VERSION));
    TRY(jam_h5_get_attr_str(f, "stamp", got, sizeof got));
    if (strcmp(got, stamp) != 0) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint was made with other parameters", path);
        goto done;
    }
    TRY(jam_h5_get_attr_int(f, "n", &n));
    TRY(jam_h5_get_attr_int(f, "step", &step));
    TRY(jam_h5_get_attr_int(f, "stage", &stage));
    TRY(jam_h5_get_attr_int(f, "hold", &hold));
    TRY(jam_h5_get_attr_int(f, "p_hold", &p_hold));
    TRY(jam_h5_get_attr_int(f, "changes", &changes));
    TRY(jam_h5_get_attr_int(f, "controller", &controller));
    if (stage < 0 || stage > 3) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint damping stage %ld not in 0..3", path, stage);
        goto done;
    }
    if (n != s->n) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: checkpoint has %ld grains, scene %d", path, n, s->n);
        goto done;
    }
    (void)sc;
    double scal[8];
    TRY(jam_h5_read_dbl(f, "scalars", scal, 8, 1));
    double *v[9];
    vec_ptrs(s, v);
    for (int k = 0; k < 9; k++)
        TRY(jam_h5_read_dbl(f, VEC_NAMES[k], v[k], s->n, 1));
    TRY(jam_h5_read_dims(f, "touch_ft", &nt, &cols));
    pairs = malloc(2 * (size_t)(nt + 1) * sizeof *pairs);
    ft = malloc(2 * (size_t)(nt + 1) * sizeof *ft);
    if (!pairs || !ft) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "checkpoint buffers");
        goto done;
    }
    if (nt > 0)
        TRY(jam_h5_read_int(f, "touch_pairs", pairs, nt, 2));
    TRY(jam_h5_read_dbl(f, "touch_ft", ft, nt, 2));
    s->L = scal[0];
    s->rs = scal[1];
    s->rs_dot = scal[2];
    s->dt = scal[3];
    s->time = scal[4];
    s->p_hat = scal[5];
    s->kmax = scal[6];
    s->p_slope = scal[7];
    s->step = step;
    s->stage = (int)stage;
    s->hold = hold;
    s->p_hold = p_hold;
    s->changes = changes;
    s->controller = (int)controller;
    s->converged = 0;
    if (s->stage == 2)
        TRY(jam_sim_enter_settle(s));
    jam_sim_update_mass_scale(s);
    TRY(jam_neighbor_build(&s->nl, s->x, s->y, s->r0, s->rs, s->r0max, s->L,
                        s->sc.skin * s->rs));
    for (int c = 0, p = 0; c < nt; c++) {
        while (p < s->nl.npairs &&
               ((long)s->nl.pi[p] * s->n + s->nl.pj[p]) < ((long)pairs[2 * c] * s->n + pairs[2 * c + 1]))
            p++;
        if (p >= s->nl.npairs || s->nl.pi[p] != pairs[2 * c] || s->nl.pj[p] != pairs[2 * c + 1]) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: contact (%d,%d) not found on resume", path,
                          pairs[2 * c], pairs[2 * c + 1]);
            goto done;
        }
        s->nl.touch[p] = 1;
        if (s->nl.ft) {
            s->nl.ft[p] = ft[2 * c];
            s->nl.ap[p] = ft[2 * c + 1];
        }
    }
done:
    free(pairs);
    free(ft);
    H5Fclose(f);
    return jam_h5_in_file(st, path);
}
