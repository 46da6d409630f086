/* fits.c — weighted least-squares fits of power laws (see fits.h). */
#include "fits.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

/* ------------------------------------------------------------- helpers */

static void fit_clear(jam_fit *fit, int npar)
{
    memset(fit, 0, sizeof *fit);
    fit->npar = npar;
    for (int i = 0; i < JAM_FIT_MAXPAR; i++) {
        fit->par[i] = fit->se[i] = NAN;
        for (int j = 0; j < JAM_FIT_MAXPAR; j++) fit->cov[i][j] = NAN;
    }
    fit->chi2 = fit->chi2dof = NAN;
}

static void fit_finish(jam_fit *fit, int n, double chi2)
{
    fit->n = n;
    fit->chi2 = chi2;
    fit->dof = n - fit->npar;
    fit->chi2dof = fit->dof > 0 ? chi2 / fit->dof : NAN;
    for (int i = 0; i < fit->npar; i++) fit->se[i] = sqrt(fit->cov[i][i]);
}

/* A parameter whose variance is zero, negative or not finite is not
 * determined by the data; reporting it would be a wrong number. */
static jam_status check_cov(const jam_fit *fit)
{
    for (int i = 0; i < fit->npar; i++) {
        if (!isfinite(fit->par[i]))
            return JAM_FAIL(JAM_ERR_NUMERIC, "parameter %d is not finite", i);
        double v = fit->cov[i][i];
        if (!isfinite(v) || !(v > 0))
            return JAM_FAIL(JAM_ERR_NUMERIC,
                            "parameter %d is not determined by the data "
                            "(variance %g)", i, v);
    }
    return JAM_OK;
}

/* Shared input checks: point count, finiteness, positive errors. */
static jam_status check_points(int n, int npar, const double *x, int x_nonneg,
                               const double *y, const double *se)
{
    if (n < npar)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "%d points, fewer than the %d parameters", n, npar);
    for (int i = 0; i < n; i++) {
        if (x && (!isfinite(x[i]) || (x_nonneg && x[i] < 0)))
            return JAM_FAIL(JAM_ERR_INPUT, "point %d: bad abscissa %g%s", i,
                            x[i], x_nonneg ? " (must be finite and >= 0)" : "");
        if (!isfinite(y[i]))
            return JAM_FAIL(JAM_ERR_INPUT, "point %d: value is %g", i, y[i]);
        if (!isfinite(se[i]) || !(se[i] > 0))
            return JAM_FAIL(JAM_ERR_INPUT,
                            "point %d: standard error %g (must be finite and > 0)",
                            i, se[i]);
    }
    return JAM_OK;
}

/* x^beta with the x = 0 limit for beta > 0, and the matching derivative
 * d/dbeta x^beta = x^beta ln x -> 0 at x = 0. */
static double powx(double x, double beta) { return x > 0 ? pow(x, beta) : 0.0; }
static double powx_dbeta(double x, double beta)
{
    return x > 0 ? pow(x, beta) * log(x) : 0.0;
}

/* ------------------------------------------------- fixed-exponent fit */

/* The weighted straight line y = a + b t; returns chi2 via *chi2.
 * Fails if t does not vary (the slope would be undetermined). */
static jam_status wline(int n, const double *t, const double *y,
                        const double *w, double *a, double *b,
                        double cov[2][2], double *chi2)
{
    int varies = 0;
    for (int i = 1; i < n; i++)
        if (t[i] != t[0]) varies = 1;
    if (!varies)
        return JAM_FAIL(JAM_ERR_NUMERIC,
                        "all %d points have the same abscissa: slope undetermined", n);
    double c00, c01, c11;
    int rc = gsl_fit_wlinear(t, 1, w, 1, y, 1, (size_t)n, a, b, &c00, &c01,
                             &c11, chi2);
    if (rc != GSL_SUCCESS || !isfinite(*a) || !isfinite(*b) || !isfinite(c00) ||
        !isfinite(c11))
        return JAM_FAIL(JAM_ERR_NUMERIC, "weighted linear fit failed (%s)",
                        gsl_strerror(rc));
    cov[0][0] = c00;
    cov[0][1] = cov[1][0] = c01;
    cov[1][1] = c11;
    return JAM_OK;
}

jam_status jam_fit_power_fixed(int n, const double *x, const double *y,
                               const double *se, double beta, jam_fit *fit)
{
    fit_clear(fit, 2);
    jam_status st = check_points(n, 2, x, 1, y, se);
    if (st) return st;
    if (!isfinite(beta) || !(beta > 0))
        return JAM_FAIL(JAM_ERR_INPUT, "exponent %g (must be > 0)", beta);

    gsl_error_handler_t *old = gsl_set_error_handler_off();
    double *t = malloc(2 * (size_t)n * sizeof *t);
    if (!t) {
        gsl_set_error_handler(old);
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    }
    double *w = t + n;
    for (int i = 0; i < n; i++) {
        t[i] = powx(x[i], beta);
        w[i] = 1.0 / (se[i] * se[i]);
    }
    double cov[2][2], chi2;
    st = wline(n, t, y, w, &fit->par[0], &fit->par[1], cov, &chi2);
    free(t);
    gsl_set_error_handler(old);
    if (st) return st;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) fit->cov[i][j] = cov[i][j];
    fit_finish(fit, n, chi2);
    return check_cov(fit);
}

/* ------------------------------------------- nonlinear solver (GSL) */

/* Model callback: value at abscissa x for parameters p, and df/dp. */
typedef double (*model_fn)(const double *p, double x, double *dfdp);

typedef struct {
    int n, npar;
    const double *x, *y;
    model_fn model;
} nl_data;

static int nl_f(const gsl_vector *p, void *vd, gsl_vector *f)
{
    const nl_data *d = vd;
    double dfdp[JAM_FIT_MAXPAR];
    for (int i = 0; i < d->n; i++)
        gsl_vector_set(f, i, d->model(p->data, d->x[i], dfdp) - d->y[i]);
    return GSL_SUCCESS;
}

static int nl_df(const gsl_vector *p, void *vd, gsl_matrix *J)
{
    const nl_data *d = vd;
    double dfdp[JAM_FIT_MAXPAR];
    for (int i = 0; i < d->n; i++) {
        d->model(p->data, d->x[i], dfdp);
        for (int k = 0; k < d->npar; k++) gsl_matrix_set(J, i, k, dfdp[k]);
    }
    return GSL_SUCCESS;
}

/* Minimise sum w_i (model(x_i) - y_i)^2 from the start in par (overwritten
 * with the solution); cov = (J^T W J)^{-1} at the solution.  Trust-region
 * Levenberg-Marquardt with More scaling (GSL's default), which copes with
 * parameters of very different magnitudes (amplitudes vs exponents). */
static jam_status nl_solve(int n, int npar, const double *x, const double *y,
                           const double *w, model_fn model, double *par,
                           double cov[JAM_FIT_MAXPAR][JAM_FIT_MAXPAR],
                           int *iter)
{
    jam_status st = JAM_OK;
    nl_data d = {n, npar, x, y, model};
    gsl_multifit_nlinear_fdf fdf = {0};
    fdf.f = nl_f;
    fdf.df = nl_df;
    fdf.n = (size_t)n;
    fdf.p = (size_t)npar;
    fdf.params = &d;
    gsl_multifit_nlinear_parameters prm = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace *ws =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &prm, (size_t)n,
                                   (size_t)npar);
    gsl_matrix *C = gsl_matrix_alloc((size_t)npar, (size_t)npar);
    if (!ws || !C) {
        st = JAM_FAIL(JAM_ERR_NOMEM, "out of memory (nonlinear fit)");
        goto done;
    }
    gsl_vector_const_view p0 = gsl_vector_const_view_array(par, (size_t)npar);
    gsl_vector_const_view wv = gsl_vector_const_view_array(w, (size_t)n);
    int rc = gsl_multifit_nlinear_winit(&p0.vector, &wv.vector, &fdf, ws);
    if (rc != GSL_SUCCESS) {
        st = JAM_FAIL(JAM_ERR_NUMERIC, "nonlinear fit: cannot start (%s)",
                      gsl_strerror(rc));
        goto done;
    }
    int info = 0;
    rc = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 0.0, NULL, NULL, &info, ws);
    *iter = (int)gsl_multifit_nlinear_niter(ws);
    /* GSL reports "no progress on the first step" as GSL_EMAXITER.  That is
     * what happens when the start is already the minimum (a refit from a
     * converged solution, noise-free data), so accept it if the gradient
     * test says this is a stationary point. */
    if (rc == GSL_EMAXITER && *iter <= 1 &&
        gsl_multifit_nlinear_test(1e-12, 1e-8, 0.0, &info, ws) == GSL_SUCCESS)
        rc = GSL_SUCCESS;
    if (rc != GSL_SUCCESS) {
        st = JAM_FAIL(JAM_ERR_NUMERIC,
                      "nonlinear fit did not converge after %d iterations (%s)",
                      *iter, gsl_strerror(rc));
        goto done;
    }
    const gsl_vector *sol = gsl_multifit_nlinear_position(ws);
    for (int k = 0; k < npar; k++) par[k] = gsl_vector_get(sol, k);
    /* J from the workspace is already scaled by sqrt(w), so this is
     * (J^T W J)^{-1}.  epsrel = 0: GSL would otherwise zero the rows of
     * nearly dependent parameters, i.e. report them with error 0. */
    rc = gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(ws), 0.0, C);
    if (rc != GSL_SUCCESS) {
        st = JAM_FAIL(JAM_ERR_NUMERIC, "nonlinear fit: covariance failed (%s)",
                      gsl_strerror(rc));
        goto done;
    }
    for (int i = 0; i < npar; i++)
        for (int j = 0; j < npar; j++) cov[i][j] = gsl_matrix_get(C, i, j);
done:
    if (C) gsl_matrix_free(C);
    if (ws) gsl_multifit_nlinear_free(ws);
    return st;
}

/* -------------------------------------------- free-exponent power law */

static double model_power(const double *p, double x, double *dfdp)
{
    double t = powx(x, p[2]);
    dfdp[0] = 1.0;
    dfdp[1] = t;
    dfdp[2] = p[1] * powx_dbeta(x, p[2]);
    return p[0] + p[1] * t;
}

static double chi2_of(int n, const double *x, const double *y, const double *w,
                      model_fn model, const double *par)
{
    double dfdp[JAM_FIT_MAXPAR], s = 0;
    for (int i = 0; i < n; i++) {
        double r = model(par, x[i], dfdp) - y[i];
        s += w[i] * r * r;
    }
    return s;
}

jam_status jam_fit_power_free(int n, const double *x, const double *y,
                              const double *se, double beta_lo,
                              double beta_hi, jam_fit *fit)
{
    fit_clear(fit, 3);
    jam_status st = check_points(n, 3, x, 1, y, se);
    if (st) return st;
    if (!(beta_lo > 0) || !(beta_hi > beta_lo) || !isfinite(beta_hi))
        return JAM_FAIL(JAM_ERR_INPUT, "bad exponent range [%g, %g]", beta_lo,
                        beta_hi);
    /* An exponent needs at least two distinct positive abscissae (x = 0
     * only fixes the offset). */
    int ndist = 0;
    for (int i = 0; i < n; i++) {
        if (!(x[i] > 0)) continue;
        int seen = 0;
        for (int j = 0; j < i; j++)
            if (x[j] == x[i]) seen = 1;
        ndist += !seen;
    }
    if (ndist < 2)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "%d distinct abscissae > 0: the exponent is undetermined",
                        ndist);

    gsl_error_handler_t *old = gsl_set_error_handler_off();
    double *t = malloc(2 * (size_t)n * sizeof *t);
    if (!t) {
        gsl_set_error_handler(old);
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    }
    double *w = t + n;
    for (int i = 0; i < n; i++) w[i] = 1.0 / (se[i] * se[i]);

    /* Profile chi2(beta) on a log grid: the global start that a local
     * solver needs, and a test that the exponent is determined at all. */
    enum { NGRID = 241 };
    double best = INFINITY, par[JAM_FIT_MAXPAR] = {0};
    int gbest = -1;
    for (int g = 0; g < NGRID; g++) {
        double beta = beta_lo * pow(beta_hi / beta_lo, (double)g / (NGRID - 1));
        for (int i = 0; i < n; i++) t[i] = powx(x[i], beta);
        double a, b, c2, cv[2][2];
        if (wline(n, t, y, w, &a, &b, cv, &c2) != JAM_OK) continue;
        if (c2 < best) {
            best = c2;
            gbest = g;
            par[0] = a;
            par[1] = b;
            par[2] = beta;
        }
    }
    if (gbest < 0) {
        st = JAM_FAIL(JAM_ERR_NUMERIC, "free-exponent fit: no grid point fits");
        goto out;
    }
    if (gbest == 0 || gbest == NGRID - 1) {
        st = JAM_FAIL(JAM_ERR_NUMERIC,
                      "free-exponent fit: chi2 keeps falling towards the edge "
                      "beta = %g of [%g, %g]: the data do not select an exponent",
                      par[2], beta_lo, beta_hi);
        goto out;
    }
    st = nl_solve(n, 3, x, y, w, model_power, par, fit->cov, &fit->iter);
    if (st) goto out;
    for (int k = 0; k < 3; k++) fit->par[k] = par[k];
    if (!(par[2] >= beta_lo && par[2] <= beta_hi)) {
        st = JAM_FAIL(JAM_ERR_NUMERIC,
                      "free-exponent fit ran to beta = %g outside [%g, %g]",
                      par[2], beta_lo, beta_hi);
        goto out;
    }
    fit_finish(fit, n, chi2_of(n, x, y, w, model_power, par));
    st = check_cov(fit);
out:
    free(t);   /* also frees w */
    gsl_set_error_handler(old);
    return st;
}

/* ------------------------------------- power law between deviations */

static double model_dev(const double *p, double dx, double *dfdp)
{
    /* p = {k, lnC}: C > 0 by construction, since both deviations are > 0 */
    double f = exp(p[1]) * pow(dx, p[0]);
    dfdp[0] = f * log(dx);
    dfdp[1] = f;
    return f;
}

/* One effective-variance fit of dy = C dx^k on points that all have
 * dx > 0, dy > 0.  par = {k, lnC} in and out (in: start, or NAN for a
 * log-log start); cov of (k, lnC). */
static jam_status dev_fit(int n, const double *dx, const double *sdx,
                          const double *dy, const double *sdy, double par[2],
                          double cov[JAM_FIT_MAXPAR][JAM_FIT_MAXPAR],
                          double *chi2, int *iter)
{
    jam_status st = JAM_OK;
    double *buf = malloc(3 * (size_t)n * sizeof *buf);
    if (!buf) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    double *lx = buf, *ly = buf + n, *w = buf + 2 * n;
    for (int i = 0; i < n; i++) {
        lx[i] = log(dx[i]);
        ly[i] = log(dy[i]);
    }
    if (!isfinite(par[0])) {
        /* Start: weighted line in logs, errors of the logs sigma/d. */
        double k = 1.0, lc = 0.0, cv[2][2], c2;
        for (int it = 0; it < 20; it++) {
            for (int i = 0; i < n; i++) {
                double ex = sdx[i] / dx[i], ey = sdy[i] / dy[i];
                w[i] = 1.0 / (ey * ey + k * k * ex * ex);
            }
            st = wline(n, lx, ly, w, &lc, &k, cv, &c2);
            if (st) goto done;
        }
        par[0] = k;
        par[1] = lc;
    }
    /* Effective variance: the weights depend on the slope of the model, so
     * alternate solve / reweight until the parameters stop moving. */
    int converged = 0, total = 0;
    for (int outer = 0; outer < 100 && !converged; outer++) {
        double C = exp(par[1]);
        for (int i = 0; i < n; i++) {
            double slope = C * par[0] * pow(dx[i], par[0] - 1.0);
            w[i] = 1.0 / (sdy[i] * sdy[i] + slope * slope * sdx[i] * sdx[i]);
        }
        double prev[2] = {par[0], par[1]};
        int it = 0;
        st = nl_solve(n, 2, dx, dy, w, model_dev, par, cov, &it);
        total += it;
        if (st) goto done;
        converged = fabs(par[0] - prev[0]) < 1e-10 * (1 + fabs(par[0])) &&
                    fabs(par[1] - prev[1]) < 1e-10 * (1 + fabs(par[1]));
    }
    *iter = total;
    if (!converged) {
        st = JAM_FAIL(JAM_ERR_NUMERIC,
                      "effective-variance reweighting did not settle in 100 rounds");
        goto done;
    }
    *chi2 = chi2_of(n, dx, dy, w, model_dev, par);
done:
    free(buf);
    return st;
}

/* Deviations of the selected points from limits (x0, y0). */
static int deviations(int n, const double *x, const double *y, double x0,
                      double y0, int sign, const int *sel, double *dx,
                      double *dy, const double *sx, const double *sy,
                      double *sdx, double *sdy)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (!sel[i]) continue;
        double a = sign * (x0 - x[i]), b = sign * (y0 - y[i]);
        if (!(a > 0 && b > 0)) continue;
        dx[m] = a;
        dy[m] = b;
        sdx[m] = sx[i];
        sdy[m] = sy[i];
        m++;
    }
    return m;
}

/* The data of an offset-power fit, as jam_fit_offset_power takes them. */
typedef struct {
    int n;
    const double *x, *sx, *y, *sy;
    double x0, sx0, y0, sy0;
    int sign;
} offset_data;

static jam_status check_offset_data(const offset_data *d)
{
    if (d->n < 2)
        return JAM_FAIL(JAM_ERR_INPUT, "%d points, fewer than the 2 parameters", d->n);
    jam_status st = check_points(d->n, 0, NULL, 0, d->y, d->sy);
    if (st) return st;
    for (int i = 0; i < d->n; i++)
        if (!isfinite(d->x[i]) || !isfinite(d->sx[i]) || d->sx[i] < 0)
            return JAM_FAIL(JAM_ERR_INPUT, "point %d: abscissa %g +- %g", i,
                            d->x[i], d->sx[i]);
    if (!isfinite(d->x0) || !isfinite(d->y0) || !isfinite(d->sx0) || !isfinite(d->sy0) ||
        d->sx0 < 0 || d->sy0 < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "bad limits x0 = %g +- %g, y0 = %g +- %g",
                        d->x0, d->sx0, d->y0, d->sy0);
    if (d->sign != 1 && d->sign != -1)
        return JAM_FAIL(JAM_ERR_INPUT, "sign must be +1 or -1, not %d", d->sign);
    return JAM_OK;
}

/* Propagate the limits' errors into COV of the fit PAR on the points SEL:
 * d(k, lnC)/d(x0), d/d(y0) by central differences of size 0.1 sigma (small
 * enough to be linear, large enough to stay clear of round-off), then add
 * J diag(s0^2) J^T.  BUF: room for 4 n doubles. */
static jam_status add_limit_errors(const offset_data *d, const int *sel, double *buf,
                                   const double par[2],
                                   double cov[JAM_FIT_MAXPAR][JAM_FIT_MAXPAR])
{
    const int n = d->n;
    double *dx = buf, *dy = buf + n, *sdx = buf + 2 * n, *sdy = buf + 3 * n;
    const double lim[2] = {d->x0, d->y0}, slim[2] = {d->sx0, d->sy0};
    for (int which = 0; which < 2; which++) {
        if (!(slim[which] > 0)) continue;
        double h = 0.1 * slim[which], g[2];
        double pp[2][2];
        for (int s = 0; s < 2; s++) {
            double l[2] = {lim[0], lim[1]};
            l[which] += s ? -h : h;
            int mm = deviations(n, d->x, d->y, l[0], l[1], d->sign, sel, dx, dy, d->sx, d->sy,
                                sdx, sdy);
            double c2, cv[JAM_FIT_MAXPAR][JAM_FIT_MAXPAR];
            int it;
            pp[s][0] = par[0];
            pp[s][1] = par[1];
            if (mm < 2)
                return JAM_FAIL(JAM_ERR_NUMERIC,
                                "shifting a limit by 0.1 sigma leaves %d points", mm);
            jam_status st = dev_fit(mm, dx, sdx, dy, sdy, pp[s], cv, &c2, &it);
            if (st) return st;
        }
        for (int k = 0; k < 2; k++) g[k] = (pp[0][k] - pp[1][k]) / (2 * h);
        for (int a = 0; a < 2; a++)
            for (int b = 0; b < 2; b++)
                cov[a][b] += g[a] * g[b] * slim[which] * slim[which];
    }
    return JAM_OK;
}

jam_status jam_fit_offset_power(int n, const double *x, const double *sx,
                                const double *y, const double *sy, double x0,
                                double sx0, double y0, double sy0, int sign,
                                int *used, jam_fit *fit)
{
    fit_clear(fit, 2);
    const offset_data d = {n, x, sx, y, sy, x0, sx0, y0, sy0, sign};
    jam_status st = check_offset_data(&d);
    if (st) return st;

    int *sel = malloc((size_t)n * sizeof *sel);
    double *buf = malloc(4 * (size_t)n * sizeof *buf);
    if (!sel || !buf) {
        free(sel);
        free(buf);
        return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    }
    double *dx = buf, *dy = buf + n, *sdx = buf + 2 * n, *sdy = buf + 3 * n;
    gsl_error_handler_t *old = gsl_set_error_handler_off();

    int m = 0;
    for (int i = 0; i < n; i++) {
        sel[i] = sign * (x0 - x[i]) > 0 && sign * (y0 - y[i]) > 0;
        m += sel[i];
        if (used) used[i] = sel[i];
    }
    if (m < 2) {
        st = JAM_FAIL(JAM_ERR_INPUT,
                      "only %d of %d points deviate from the limits in the "
                      "direction of the power law: nothing to fit", m, n);
        goto out;
    }
    deviations(n, x, y, x0, y0, sign, sel, dx, dy, sx, sy, sdx, sdy);
    int distinct = 0;
    for (int i = 1; i < m; i++)
        if (dx[i] != dx[0]) distinct = 1;
    if (!distinct) {
        st = JAM_FAIL(JAM_ERR_NUMERIC, "all deviations dx are equal: exponent "
                      "undetermined");
        goto out;
    }
    double par[2] = {NAN, NAN}, cov[JAM_FIT_MAXPAR][JAM_FIT_MAXPAR], chi2;
    st = dev_fit(m, dx, sdx, dy, sdy, par, cov, &chi2, &fit->iter);
    if (st) goto out;
    if ((st = add_limit_errors(&d, sel, buf, par, cov))) goto out;
    /* Report C, not ln C: cov(k, C) = C cov(k, lnC), var C = C^2 var lnC. */
    double C = exp(par[1]);
    fit->par[JAM_OP_K] = par[0];
    fit->par[JAM_OP_C] = C;
    fit->cov[0][0] = cov[0][0];
    fit->cov[0][1] = fit->cov[1][0] = C * cov[0][1];
    fit->cov[1][1] = C * C * cov[1][1];
    fit_finish(fit, m, chi2);
    st = check_cov(fit);
out:
    gsl_set_error_handler(old);
    free(sel);
    free(buf);
    return st;
}

/* ------------------------------------------------------ weighted mean */

jam_status jam_fit_wmean(int n, const double *y, const double *se,
                         jam_fit *fit)
{
    fit_clear(fit, 1);
    jam_status st = check_points(n, 1, NULL, 0, y, se);
    if (st) return st;
    double sw = 0, swy = 0;
    for (int i = 0; i < n; i++) {
        double w = 1.0 / (se[i] * se[i]);
        sw += w;
        swy += w * y[i];
    }
    double mean = swy / sw, chi2 = 0;
    for (int i = 0; i < n; i++) {
        double r = (y[i] - mean) / se[i];
        chi2 += r * r;
    }
    fit->par[0] = mean;
    fit->cov[0][0] = 1.0 / sw;
    fit_finish(fit, n, chi2);
    return check_cov(fit);
}

/* ------------------------------------------------------- monotonicity */

static const double *g_sort_x;
static int cmp_by_x(const void *a, const void *b)
{
    double xa = g_sort_x[*(const int *)a], xb = g_sort_x[*(const int *)b];
    return (xa > xb) - (xa < xb);
}

jam_status jam_fit_check_monotonic(int n, const double *x, const double *y,
                               const double *se, int sign, double nsigma)
{
    if (n < 2) return JAM_OK;
    jam_status st = check_points(n, 1, x, 0, y, se);
    if (st) return st;
    int *idx = malloc((size_t)n * sizeof *idx);
    if (!idx) return JAM_FAIL(JAM_ERR_NOMEM, "out of memory");
    for (int i = 0; i < n; i++) idx[i] = i;
    g_sort_x = x;
    qsort(idx, (size_t)n, sizeof *idx, cmp_by_x);
    for (int k = 0; k + 1 < n; k++) {
        int i = idx[k], j = idx[k + 1];
        double step = sign * (y[j] - y[i]);
        double tol = nsigma * sqrt(se[i] * se[i] + se[j] * se[j]);
        if (step < -tol) {
            st = JAM_FAIL(JAM_ERR_NUMERIC,
                          "series is not monotonic: from x = %g to x = %g the "
                          "value goes from %g to %g, against the expected "
                          "direction by more than %g sigma",
                          x[i], x[j], y[i], y[j], nsigma);
            break;
        }
    }
    if (!st && !(sign * (y[idx[n - 1]] - y[idx[0]]) > 0))
        st = JAM_FAIL(JAM_ERR_NUMERIC,
                      "series is not monotonic: from x = %g to x = %g the "
                      "value goes from %g to %g, not %s",
                      x[idx[0]], x[idx[n - 1]], y[idx[0]], y[idx[n - 1]],
                      sign > 0 ? "increasing" : "decreasing");
    free(idx);
    return st;
}
