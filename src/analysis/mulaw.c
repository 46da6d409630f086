/* mulaw.c — friction scaling laws with outcomes (see mulaw.h). */
#include "mulaw.h"

#include "error_text.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *jam_mulaw_status_name(jam_mulaw_status s)
{
    switch (s) {
    case JAM_LAW_OK: return "OK";
    case JAM_LAW_NO_DATA: return "no data";
    case JAM_LAW_REFUSED: return "refused";
    default: return "undetermined";
    }
}

static void outcome(jam_mulaw *out, jam_mulaw_status s, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void outcome(jam_mulaw *out, jam_mulaw_status s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    out->status = s;
    vsnprintf(out->why, sizeof out->why, fmt, ap);
    va_end(ap);
}

static void law_clear(jam_mulaw *out)
{
    memset(out, 0, sizeof *out);
    out->birge = 1;
    for (int i = 0; i < JAM_FIT_MAXPAR; i++) out->fit.par[i] = out->fit.se[i] = NAN;
}

/* sqrt(chi2/dof) when above 1: the scatter is larger than the errors say. */
static void birge_scale(jam_mulaw *out)
{
    jam_fit *f = &out->fit;
    out->birge = (f->dof > 0 && f->chi2dof > 1) ? sqrt(f->chi2dof) : 1;
    for (int i = 0; i < f->npar; i++) {
        f->se[i] *= out->birge;
        for (int j = 0; j < f->npar; j++) f->cov[i][j] *= out->birge * out->birge;
    }
}

/* A library failure becomes an outcome; only running out of memory stays
 * an error of the caller. */
static jam_status classify(jam_status st, jam_mulaw *out, jam_mulaw_status as,
                           const char *what)
{
    if (st == JAM_ERR_NOMEM) return st;
    outcome(out, as, "%s: %s", what, jam_last_error_text());
    return JAM_OK;
}

jam_status jam_mulaw_small_mu(int m, const double *mu, const double *y,
                            const double *sy, const char *what, jam_mulaw *out)
{
    law_clear(out);
    if (m < 3) {
        outcome(out, JAM_LAW_NO_DATA, "%s vs mu: %d point%s in the range, the law "
                "has 3 parameters", what, m, m == 1 ? "" : "s");
        return JAM_OK;
    }
    char ctx[96];
    snprintf(ctx, sizeof ctx, "%s vs mu", what);
    jam_status st = jam_fit_check_monotonic(m, mu, y, sy, -1, JAM_LAW_MONO_NSIGMA);
    if (st) return classify(st, out, JAM_LAW_REFUSED, ctx);
    st = jam_fit_power_free(m, mu, y, sy, JAM_LAW_EXP_LO, JAM_LAW_EXP_HI, &out->fit);
    if (st) return classify(st, out, JAM_LAW_UNDETERMINED, ctx);
    if (!(out->fit.par[JAM_POW_AMP] < 0)) {
        outcome(out, JAM_LAW_REFUSED, "%s: fitted amplitude %g: %s does not decrease "
                "with mu", ctx, -out->fit.par[JAM_POW_AMP], what);
        return JAM_OK;
    }
    birge_scale(out);
    outcome(out, JAM_LAW_OK, "%s: %d points, chi2/dof %.3g%s", ctx, m,
            out->fit.chi2dof, out->birge > 1 ? " (errors scaled by its root)" : "");
    return JAM_OK;
}

jam_status jam_mulaw_offset(int m, const double *t, const double *x, const double *sx,
                          const double *y, const double *sy, double x0, double sx0,
                          double y0, double sy0, int sign, int mono_sign,
                          const char *what, int *used, jam_mulaw *out)
{
    law_clear(out);
    if (m < 2) {
        outcome(out, JAM_LAW_NO_DATA, "%s: %d point%s in the range, the relation has "
                "2 parameters", what, m, m == 1 ? "" : "s");
        return JAM_OK;
    }
    if (!isfinite(x0) || !isfinite(y0) || !isfinite(sx0) || !isfinite(sy0)) {
        outcome(out, JAM_LAW_NO_DATA, "%s: its limits are not determined", what);
        return JAM_OK;
    }
    jam_status st;
    if (mono_sign &&
        ((st = jam_fit_check_monotonic(m, t, x, sx, mono_sign, JAM_LAW_MONO_NSIGMA)) ||
         (st = jam_fit_check_monotonic(m, t, y, sy, mono_sign, JAM_LAW_MONO_NSIGMA))))
        return classify(st, out, JAM_LAW_REFUSED, what);
    int on_side = 0;
    for (int i = 0; i < m; i++)
        on_side += sign * (x0 - x[i]) > 0 && sign * (y0 - y[i]) > 0;
    if (on_side < 2) {
        if (used)
            for (int i = 0; i < m; i++) used[i] = 0;
        outcome(out, JAM_LAW_REFUSED, "%s: only %d of %d points lie %s both limits",
                what, on_side, m, sign > 0 ? "below" : "above");
        return JAM_OK;
    }
    st = jam_fit_offset_power(m, x, sx, y, sy, x0, sx0, y0, sy0, sign, used, &out->fit);
    if (st) return classify(st, out, JAM_LAW_UNDETERMINED, what);
    birge_scale(out);
    outcome(out, JAM_LAW_OK, "%s: %d of %d points, chi2/dof %.3g%s", what,
            out->fit.n, m, out->fit.chi2dof,
            out->birge > 1 ? " (errors scaled by its root)" : "");
    return JAM_OK;
}

jam_status jam_mulaw_plateau(int m, const double *y, const double *sy,
                           const char *what, jam_mulaw *out)
{
    law_clear(out);
    if (m < 1) {
        outcome(out, JAM_LAW_NO_DATA, "%s: no point in the plateau range", what);
        return JAM_OK;
    }
    jam_status st = jam_fit_wmean(m, y, sy, &out->fit);
    if (st) return classify(st, out, JAM_LAW_UNDETERMINED, what);
    birge_scale(out);
    outcome(out, JAM_LAW_OK, "%s: %d points, chi2/dof %.3g%s", what, m,
            out->fit.chi2dof, out->birge > 1 ? " (error scaled by its root)" : "");
    return JAM_OK;
}
