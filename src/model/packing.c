/* packing.c — memory management and the HDF5 file of one packing. */
#include "packing.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "h5util.h"
#include "version.h"

jam_status jam_packing_alloc_contacts(jam_packing *pk, int nc)
{
    free(pk->ci); free(pk->cj); free(pk->fn); free(pk->ft); free(pk->overlap);
    size_t m = nc > 0 ? (size_t)nc : 1;
    pk->nc = nc;
    pk->ci = calloc(m, sizeof *pk->ci);
    pk->cj = calloc(m, sizeof *pk->cj);
    pk->fn = calloc(m, sizeof *pk->fn);
    pk->ft = calloc(m, sizeof *pk->ft);
    pk->overlap = calloc(m, sizeof *pk->overlap);
    if (!pk->ci || !pk->cj || !pk->fn || !pk->ft || !pk->overlap)
        return JAM_FAIL(JAM_ERR_NOMEM, "cannot allocate %d contacts", nc);
    return JAM_OK;
}

jam_status jam_packing_alloc(jam_packing *pk, int n, int nc)
{
    memset(pk, 0, sizeof *pk);
    if (n < 0 || nc < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "negative size (n=%d, nc=%d)", n, nc);
    size_t m = n > 0 ? (size_t)n : 1;
    pk->n = n;
    double **arr[] = {&pk->x, &pk->y, &pk->r, &pk->vx, &pk->vy, &pk->omega};
    for (size_t k = 0; k < sizeof arr / sizeof *arr; k++) {
        *arr[k] = calloc(m, sizeof(double));
        if (!*arr[k]) {
            jam_packing_free(pk);
            return JAM_FAIL(JAM_ERR_NOMEM, "cannot allocate %d particles", n);
        }
    }
    return jam_packing_alloc_contacts(pk, nc);
}

void jam_packing_free(jam_packing *pk)
{
    free(pk->x); free(pk->y); free(pk->r);
    free(pk->vx); free(pk->vy); free(pk->omega);
    free(pk->ci); free(pk->cj); free(pk->fn); free(pk->ft); free(pk->overlap);
    jam_packing_meta_free(&pk->meta);
    memset(pk, 0, sizeof *pk);
}

jam_status jam_packing_meta_set(jam_packing_meta *m, const char *key, const char *value)
{
    for (int k = 0; k < m->n; k++)
        if (strcmp(m->key[k], key) == 0) {
            char *v = strdup(value);
            if (!v)
                return JAM_FAIL(JAM_ERR_NOMEM, "meta %s", key);
            free(m->value[k]);
            m->value[k] = v;
            return JAM_OK;
        }
    char **nk = realloc(m->key, (size_t)(m->n + 1) * sizeof *nk);
    if (!nk)
        return JAM_FAIL(JAM_ERR_NOMEM, "meta %s", key);
    m->key = nk;
    char **nv = realloc(m->value, (size_t)(m->n + 1) * sizeof *nv);
    if (!nv)
        return JAM_FAIL(JAM_ERR_NOMEM, "meta %s", key);
    m->value = nv;
    m->key[m->n] = strdup(key);
    m->value[m->n] = strdup(value);
    if (!m->key[m->n] || !m->value[m->n])
        return JAM_FAIL(JAM_ERR_NOMEM, "meta %s", key);
    m->n++;
    return JAM_OK;
}

jam_status jam_packing_meta_setf(jam_packing_meta *m, const char *key, const char *fmt, ...)
{
    char buf[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    return jam_packing_meta_set(m, key, buf);
}

const char *jam_packing_meta_get(const jam_packing_meta *m, const char *key)
{
    for (int k = 0; k < m->n; k++)
        if (strcmp(m->key[k], key) == 0)
            return m->value[k];
    return NULL;
}

void jam_packing_meta_free(jam_packing_meta *m)
{
    for (int k = 0; k < m->n; k++) {
        free(m->key[k]);
        free(m->value[k]);
    }
    free(m->key);
    free(m->value);
    memset(m, 0, sizeof *m);
}

/* ---- writing ---------------------------------------------------------- */

#define TRY(expr) do { if ((st = (expr)) != JAM_OK) goto done; } while (0)
#define GROUP(var, loc, name) do { if ((var = jam_h5_group(loc, name)) < 0) { \
        st = JAM_FAIL(JAM_ERR_IO, "cannot create group %s", name); goto done; } } while (0)

static jam_status write_body(hid_t f, const jam_packing *pk)
{
    jam_status st = JAM_OK;
    hid_t h5md = -1, cr = -1, mods = -1, gran = -1, parts = -1, grains = -1,
          box = -1, conn = -1, con = -1, obs = -1, par = -1;
    double *xy = NULL, *v = NULL;
    int *pairs = NULL;
    size_t n = (size_t)(pk->n > 0 ? pk->n : 1), nc = (size_t)(pk->nc > 0 ? pk->nc : 1);

    TRY(jam_h5_write_format(f, JAM_PACKING_FORMAT, JAM_PACKING_VERSION));
    GROUP(h5md, f, "h5md");
    int ver[2] = {1, 1};
    TRY(jam_h5_attr_int_array(h5md, "version", ver, 2));
    GROUP(cr, h5md, "creator");
    TRY(jam_h5_attr_str(cr, "name", "jam_simulate"));
    TRY(jam_h5_attr_str(cr, "version", jam_code_version()));
    GROUP(mods, h5md, "modules");
    GROUP(gran, mods, "granular");
    int gver[2] = {0, 1};
    TRY(jam_h5_attr_int_array(gran, "version", gver, 2));

    GROUP(parts, f, "particles");
    GROUP(grains, parts, "grains");
    GROUP(box, grains, "box");
    TRY(jam_h5_attr_int(box, "dimension", 2));
    TRY(jam_h5_attr_str(box, "boundary", "periodic,periodic"));
    double edges[2] = {pk->box, pk->box};
    TRY(jam_h5_write_dbl(box, "edges", edges, 2, 1));

    xy = malloc(2 * n * sizeof *xy);
    v = malloc(2 * n * sizeof *v);
    pairs = malloc(2 * nc * sizeof *pairs);
    if (!xy || !v || !pairs) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "packing write buffers");
        goto done;
    }
    for (int i = 0; i < pk->n; i++) {
        xy[2 * i] = pk->x[i];
        xy[2 * i + 1] = pk->y[i];
        v[2 * i] = pk->vx[i];
        v[2 * i + 1] = pk->vy[i];
    }
    TRY(jam_h5_write_dbl(grains, "position", xy, pk->n, 2));
    TRY(jam_h5_write_dbl(grains, "radius", pk->r, pk->n, 1));
    TRY(jam_h5_write_dbl(grains, "velocity", v, pk->n, 2));
    TRY(jam_h5_write_dbl(grains, "omega", pk->omega, pk->n, 1));

    for (int c = 0; c < pk->nc; c++) {
        pairs[2 * c] = pk->ci[c];
        pairs[2 * c + 1] = pk->cj[c];
    }
    GROUP(conn, f, "connectivity");
    TRY(jam_h5_write_int(conn, "contacts", pairs, pk->nc, 2));
    GROUP(con, f, "contacts");
    TRY(jam_h5_write_dbl(con, "normal_force", pk->fn, pk->nc, 1));
    TRY(jam_h5_write_dbl(con, "tangential_force", pk->ft, pk->nc, 1));
    TRY(jam_h5_write_dbl(con, "overlap", pk->overlap, pk->nc, 1));

    GROUP(obs, f, "observables");
    TRY(jam_h5_attr_dbl(obs, "pressure", pk->pressure));
    TRY(jam_h5_attr_dbl(obs, "mu", pk->mu));
    TRY(jam_h5_attr_dbl(obs, "p_target", pk->p_target));
    TRY(jam_h5_attr_int(obs, "converged", pk->converged));
    TRY(jam_h5_attr_int(obs, "steps", pk->steps));
    TRY(jam_h5_attr_int(obs, "n_particles", pk->n));
    TRY(jam_h5_attr_int(obs, "n_contacts", pk->nc));

    GROUP(par, f, "parameters");
    for (int k = 0; k < pk->meta.n; k++)
        TRY(jam_h5_attr_str(par, pk->meta.key[k], pk->meta.value[k]));
done:
    free(xy); free(v); free(pairs);
    hid_t gs[] = {par, obs, con, conn, box, grains, parts, gran, mods, cr, h5md};
    for (size_t k = 0; k < sizeof gs / sizeof *gs; k++)
        if (gs[k] >= 0)
            H5Gclose(gs[k]);
    return st;
}

static jam_status packing_body(hid_t f, const void *pk)
{
    return write_body(f, pk);
}

jam_status jam_packing_write(const char *path, const jam_packing *pk)
{
    return jam_h5_write_atomic(path, "file", packing_body, pk);
}

/* ---- reading ---------------------------------------------------------- */

static herr_t collect_attr(hid_t loc, const char *name, const H5A_info_t *info,
                           void *data)
{
    (void)info;
    jam_packing_meta *m = data;
    char buf[8192];
    if (jam_h5_get_attr_str(loc, name, buf, sizeof buf) != JAM_OK)
        return -1;
    return jam_packing_meta_set(m, name, buf) == JAM_OK ? 0 : -1;
}

/* Every number a packing holds is finite: NaN or Inf read from a file would
 * pass unseen into a simulation or the statistics. */
static jam_status check_finite(const char *path, const char *name, const double *v,
                               int rows, int cols)
{
    for (size_t k = 0; k < (size_t)rows * (size_t)cols; k++)
        if (!isfinite(v[k]))
            return JAM_FAIL(JAM_ERR_INPUT, "%s: %s has a non-finite value (%g in row %zu)",
                            path, name, v[k], k / (size_t)cols);
    return JAM_OK;
}

/* The N grains' state into PK, every value finite. */
static jam_status read_grains(hid_t f, const char *path, int n, jam_packing *pk)
{
    jam_status st = JAM_OK;
    double *xy = malloc(2 * (size_t)(n + 1) * sizeof *xy);
    double *v = malloc(2 * (size_t)(n + 1) * sizeof *v);
    if (!xy || !v) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "%s: read buffers", path);
        goto done;
    }
    TRY(jam_h5_read_dbl(f, "/particles/grains/position", xy, n, 2));
    TRY(jam_h5_read_dbl(f, "/particles/grains/radius", pk->r, n, 1));
    TRY(jam_h5_read_dbl(f, "/particles/grains/velocity", v, n, 2));
    TRY(jam_h5_read_dbl(f, "/particles/grains/omega", pk->omega, n, 1));
    TRY(check_finite(path, "/particles/grains/position", xy, n, 2));
    TRY(check_finite(path, "/particles/grains/radius", pk->r, n, 1));
    TRY(check_finite(path, "/particles/grains/velocity", v, n, 2));
    TRY(check_finite(path, "/particles/grains/omega", pk->omega, n, 1));
    for (int i = 0; i < n; i++) {
        pk->x[i] = xy[2 * i];
        pk->y[i] = xy[2 * i + 1];
        pk->vx[i] = v[2 * i];
        pk->vy[i] = v[2 * i + 1];
    }
done:
    free(xy);
    free(v);
    return st;
}

/* The NC contacts between the N grains into PK: finite forces and
 * overlaps, each pair i < j of existing grains. */
static jam_status read_contacts(hid_t f, const char *path, int n, int nc, jam_packing *pk)
{
    jam_status st = JAM_OK;
    int *pairs = malloc(2 * (size_t)(nc + 1) * sizeof *pairs);
    if (!pairs) return JAM_FAIL(JAM_ERR_NOMEM, "%s: read buffers", path);
    if (nc > 0)
        TRY(jam_h5_read_int(f, "/connectivity/contacts", pairs, nc, 2));
    TRY(jam_h5_read_dbl(f, "/contacts/normal_force", pk->fn, nc, 1));
    TRY(jam_h5_read_dbl(f, "/contacts/tangential_force", pk->ft, nc, 1));
    TRY(jam_h5_read_dbl(f, "/contacts/overlap", pk->overlap, nc, 1));
    TRY(check_finite(path, "/contacts/normal_force", pk->fn, nc, 1));
    TRY(check_finite(path, "/contacts/tangential_force", pk->ft, nc, 1));
    TRY(check_finite(path, "/contacts/overlap", pk->overlap, nc, 1));
    for (int c = 0; c < nc; c++) {
        pk->ci[c] = pairs[2 * c];
        pk->cj[c] = pairs[2 * c + 1];
        if (pk->ci[c] < 0 || pk->cj[c] >= n || pk->ci[c] >= pk->cj[c]) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: contact %d has bad indices (%d, %d)",
                          path, c, pk->ci[c], pk->cj[c]);
            goto done;
        }
    }
done:
    free(pairs);
    return st;
}

/* /observables (required) and /parameters (optional: its attributes into
 * pk->meta, in creation order where the file tracks it). */
static jam_status read_attributes(hid_t f, const char *path, jam_packing *pk)
{
    jam_status st = JAM_OK;
    hid_t g = H5Gopen2(f, "/observables", H5P_DEFAULT);
    if (g < 0) return JAM_FAIL(JAM_ERR_INPUT, "%s: /observables missing", path);
    long conv = 0;
    TRY(jam_h5_get_attr_dbl(g, "pressure", &pk->pressure));
    TRY(jam_h5_get_attr_dbl(g, "mu", &pk->mu));
    TRY(jam_h5_get_attr_dbl(g, "p_target", &pk->p_target));
    TRY(jam_h5_get_attr_int(g, "converged", &conv));
    TRY(jam_h5_get_attr_int(g, "steps", &pk->steps));
    pk->converged = (int)conv;
    H5Gclose(g);
    g = H5Gopen2(f, "/parameters", H5P_DEFAULT);
    if (g >= 0) {
        hsize_t idx = 0;
        if (H5Aiterate2(g, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_attr,
                        &pk->meta) < 0 &&
            H5Aiterate2(g, H5_INDEX_NAME, H5_ITER_INC, &(hsize_t){0}, collect_attr,
                        &pk->meta) < 0) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s: /parameters unreadable", path);
            goto done;
        }
    }
done:
    if (g >= 0)
        H5Gclose(g);
    return st;
}

static jam_status read_body(hid_t f, const char *path, jam_packing *pk)
{
    jam_status st = JAM_OK;
    int n, cols, nc;

    TRY(jam_h5_check_format(f, path, JAM_PACKING_FORMAT, JAM_PACKING_VERSION));
    TRY(jam_h5_read_dims(f, "/particles/grains/radius", &n, &cols));
    TRY(jam_h5_read_dims(f, "/connectivity/contacts", &nc, &cols));
    if (nc > 0 && cols != 2) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: /connectivity/contacts is not Nc x 2", path);
        goto done;
    }
    TRY(jam_packing_alloc(pk, n, nc));
    double edges[2];
    TRY(jam_h5_read_dbl(f, "/particles/grains/box/edges", edges, 2, 1));
    pk->box = edges[0];
    TRY(read_grains(f, path, n, pk));
    TRY(read_contacts(f, path, n, nc, pk));
    if (!(pk->box > 0) || !isfinite(pk->box)) {
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: box edge %g is not positive", path, pk->box);
        goto done;
    }
    TRY(read_attributes(f, path, pk));
done:
    return jam_h5_in_file(st, path);
}

jam_status jam_packing_read(const char *path, jam_packing *pk)
{
    memset(pk, 0, sizeof *pk);
    if (access(path, R_OK) != 0)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot read file", path);
    hid_t f = jam_h5_open_read(path);
    if (f < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: not an HDF5 file, or truncated/corrupt", path);
    jam_status st = read_body(f, path, pk);
    H5Fclose(f);
    if (st)
        jam_packing_free(pk);
    return st;
}
