/* config_text.c — reader for "x y radius" text configurations. */
#include "config_text.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The 'x y radius' lines of f, as triples in *out (n of them), and the box
 * from a '# ... L = <box>' line (NAN without one). */
static jam_status read_grains(FILE *f, const char *path, double **out, int *n_out, double *L)
{
    int cap = 1024, n = 0, lineno = 0;
    double *buf = malloc(3 * (size_t)cap * sizeof *buf);
    char line[1024];
    jam_status st = JAM_OK;
    *L = NAN;
    while (buf && fgets(line, sizeof line, f)) {
        lineno++;
        if (line[0] == '#') {
            char *p = strstr(line, "L = ");
            if (p)
                *L = strtod(p + 4, NULL);
            continue;
        }
        double a, b, c;
        char extra;
        int k = sscanf(line, "%lf %lf %lf %c", &a, &b, &c, &extra);
        if (k < 0)      /* a blank line; one that does not start with a number is refused */
            continue;
        if (k != 3 || !isfinite(a) || !isfinite(b) || !(c > 0) || !isfinite(c)) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%d: expected 'x y radius' with radius > 0",
                          path, lineno);
            break;
        }
        if (n == cap) {
            cap *= 2;
            double *nb = realloc(buf, 3 * (size_t)cap * sizeof *buf);
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
        }
        buf[3 * n] = a;
        buf[3 * n + 1] = b;
        buf[3 * n + 2] = c;
        n++;
    }
    if (!buf)
        return JAM_FAIL(JAM_ERR_NOMEM, "%s: too many grains", path);
    *out = buf;
    *n_out = n;
    return st;
}

/* The 'vx vy' lines of vel_path, one per grain of pk. */
static jam_status read_velocities(const char *vel_path, jam_packing *pk)
{
    FILE *v = fopen(vel_path, "r");
    if (!v)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot open: %s", vel_path, strerror(errno));
    const int n = pk->n;
    int i = 0, lineno = 0;
    char line[1024];
    jam_status st = JAM_OK;
    while (fgets(line, sizeof line, v)) {
        lineno++;
        if (line[0] == '#')
            continue;
        double a, b;
        int k = sscanf(line, "%lf %lf", &a, &b);
        if (k < 0)  /* a blank line */
            continue;
        if (k != 2 || i >= n || !isfinite(a) || !isfinite(b)) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%d: expected 'vx vy' (one line per grain, %d grains)",
                          vel_path, lineno, n);
            break;
        }
        pk->vx[i] = a;
        pk->vy[i] = b;
        i++;
    }
    fclose(v);
    if (!st && i != n)
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: %d velocities for %d grains", vel_path, i, n);
    return st;
}

jam_status jam_config_text_read(const char *path, const char *vel_path, jam_packing *pk)
{
    memset(pk, 0, sizeof *pk);
    FILE *f = fopen(path, "r");
    if (!f)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    double L, *buf = NULL;
    int n = 0;
    jam_status st = read_grains(f, path, &buf, &n, &L);
    fclose(f);
    if (!st && !(L > 0 && isfinite(L)))
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: no '# ... L = <box>' header line with a finite box > 0", path);
    if (!st && n < 2)
        st = JAM_FAIL(JAM_ERR_INPUT, "%s: fewer than 2 grains", path);
    if (!st)
        st = jam_packing_alloc(pk, n, 0);
    if (st) {
        free(buf);
        return st;
    }
    pk->box = L;
    for (int i = 0; i < n; i++) {
        pk->x[i] = buf[3 * i];
        pk->y[i] = buf[3 * i + 1];
        pk->r[i] = buf[3 * i + 2];
    }
    free(buf);
    if (vel_path && (st = read_velocities(vel_path, pk)))
        jam_packing_free(pk);
    return st;
}
