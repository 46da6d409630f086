/* jump_fit.c — the extrapolated jump of C(m) at m = 1 (jump_fit.h). */
#include "jump_fit.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>

#define NGRID (JAM_JUMP_FIT_K_HI - JAM_JUMP_FIT_K_LO + 1)

jam_status jam_jump_fit_run(const double *m, int n, jam_jump_fit *out)
{
    *out = (jam_jump_fit){NAN, NAN, NAN, 0, 0, NULL};
    const double lo = (double)JAM_JUMP_FIT_K_LO / JAM_JUMP_FIT_GRID;
    const double hi = (double)JAM_JUMP_FIT_K_HI / JAM_JUMP_FIT_GRID;
    for (int i = 0; i < n; i++)
        if (isfinite(m[i])) {
            out->n_finite++;
            if (m[i] >= lo && m[i] <= hi)
                out->n_window++;
        }
    if (out->n_finite == 0) {
        out->why = "no finite mobilisation (mu = 0 or no network contact)";
        return JAM_OK;
    }
    if (out->n_window < JAM_JUMP_FIT_MIN) {
        out->why = "fewer than 10 network contacts with 0.2 <= m <= 0.9";
        return JAM_OK;
    }
    double *x = malloc(2 * NGRID * sizeof *x), *c = x ? x + NGRID : NULL;
    if (!x)
        return JAM_FAIL(JAM_ERR_NOMEM, "jump of C(m): %d grid points", NGRID);
    for (int k = 0; k < NGRID; k++) {
        x[k] = (double)(JAM_JUMP_FIT_K_LO + k) / JAM_JUMP_FIT_GRID;
        c[k] = 0;
    }
    /* a contact below x_k counts at that grid point and every later one */
    for (int i = 0; i < n; i++) {
        if (!isfinite(m[i]))
            continue;
        for (int k = NGRID - 1; k >= 0 && m[i] < x[k]; k--)
            c[k] += 1;
    }
    for (int k = 0; k < NGRID; k++)
        c[k] /= out->n_finite;
    double cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x, 1, c, 1, NGRID, &out->c0, &out->c1, &cov00, &cov01, &cov11, &sumsq);
    free(x);
    out->jump = 1.0 - (out->c0 + out->c1);
    return JAM_OK;
}
