/* contact_stats.c — weak-force cut, iterative rattler removal, z, phi,
 * mobilisation, and the jam-stats HDF5 file (see contact_stats.h). */
#include "contact_stats.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "h5util.h"
#include "jump_fit.h"
#include "quantities.h"
#include "tsv.h"

const double jam_contact_stats_eps[JAM_CS_NEPS] = {1e-8, 1e-6, 1e-4, 1e-2, 3e-2};
const char *const jam_contact_stats_eps_name[JAM_CS_NEPS] = {"1e-8", "1e-6", "1e-4", "1e-2",
                                                             "3e-2"};
const char *const jam_contact_stats_rule_name[JAM_CS_NRULE] = {"e1e-8", "e1e-6", "e1e-4",
                                                               "e1e-2", "e3e-2", "jump"};

/* Rounding when the simulator truncates F_t to mu F_n (and the final length
 * rescale) can put m a few ulps above 1; beyond this it is a real violation
 * of the Coulomb condition and is counted as such. */
#define OVER_CONE_TOL 1e-9

jam_contact_stats_params jam_contact_stats_defaults(void)
{
    jam_contact_stats_params p = {.weak_cut = 1e-3, .z_min = 2, .nm_eps = 1e-6, .iso_tol = 0.005};
    return p;
}

void jam_contact_stats_free(jam_contact_stats *st)
{
    free(st->net_index);
    free(st->m);
    free(st->fn_norm);
    free(st->ft_mu_norm);
    free(st->rattler);
    free(st->m_count);
    memset(st, 0, sizeof *st);
}

static const char *nm(const char *name) { return name ? name : "(packing)"; }

static jam_status check_params(const jam_contact_stats_params *par, const char *name)
{
    if (!(par->weak_cut >= 0) || !isfinite(par->weak_cut))
        return JAM_FAIL(JAM_ERR_USAGE, "%s: weak cut %g must be finite and >= 0",
                        nm(name), par->weak_cut);
    if (par->z_min < 0 || par->z_min > 64)
        return JAM_FAIL(JAM_ERR_USAGE, "%s: z_min %d out of range [0, 64]",
                        nm(name), par->z_min);
    if (!(par->nm_eps > 0 && par->nm_eps < 1))
        return JAM_FAIL(JAM_ERR_USAGE, "%s: mobilisation eps %g not in (0, 1)",
                        nm(name), par->nm_eps);
    if (!(par->iso_tol >= 0) || !isfinite(par->iso_tol))
        return JAM_FAIL(JAM_ERR_USAGE, "%s: isostaticity tolerance %g must be >= 0",
                        nm(name), par->iso_tol);
    return JAM_OK;
}

static jam_status check_packing(const jam_packing *pk, const char *name)
{
    if (pk->n <= 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: packing has no particles", nm(name));
    if (pk->nc < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: negative contact count", nm(name));
    if (!(pk->box > 0) || !isfinite(pk->box))
        return JAM_FAIL(JAM_ERR_INPUT, "%s: box edge %g is not positive", nm(name), pk->box);
    if (!(pk->mu >= 0) || !isfinite(pk->mu))
        return JAM_FAIL(JAM_ERR_INPUT, "%s: friction mu = %g is not finite and >= 0",
                        nm(name), pk->mu);
    for (int i = 0; i < pk->n; i++)
        if (!(pk->r[i] >= 0) || !isfinite(pk->r[i]))
            return JAM_FAIL(JAM_ERR_INPUT, "%s: particle %d has radius %g",
                            nm(name), i, pk->r[i]);
    for (int c = 0; c < pk->nc; c++) {
        int i = pk->ci[c], j = pk->cj[c];
        if (i < 0 || j < 0 || i >= pk->n || j >= pk->n || i == j)
            return JAM_FAIL(JAM_ERR_INPUT, "%s: contact %d has bad indices (%d, %d)",
                            nm(name), c, i, j);
        if (!isfinite(pk->fn[c]) || !isfinite(pk->ft[c]))
            return JAM_FAIL(JAM_ERR_INPUT, "%s: contact %d has non-finite force "
                            "(F_n = %g, F_t = %g)", nm(name), c, pk->fn[c], pk->ft[c]);
    }
    return JAM_OK;
}

/* Iterative rattler removal on the unbroken contacts.  Each sweep removes,
 * all at once, every remaining particle with fewer than z_min contacts to
 * remaining particles.  Any order gives the same final set (the z_min-core
 * of the graph); sweeps only make rattler_rounds well defined. */
static jam_status remove_rattlers(const jam_packing *pk, const unsigned char *broken,
                                  int z_min, unsigned char *rattler, int *rounds)
{
    int n = pk->n, nc = pk->nc;
    int *deg = calloc((size_t)n, sizeof *deg);
    int *start = calloc((size_t)n + 1, sizeof *start);
    int *adj = malloc(2 * (size_t)(nc > 0 ? nc : 1) * sizeof *adj);
    int *queue = malloc((size_t)n * sizeof *queue);
    if (!deg || !start || !adj || !queue) {
        free(deg); free(start); free(adj); free(queue);
        return JAM_FAIL(JAM_ERR_NOMEM, "rattler removal for %d particles", n);
    }
    /* Compressed adjacency over unbroken contacts (neighbour indices). */
    for (int c = 0; c < nc; c++)
        if (!broken[c]) {
            deg[pk->ci[c]]++;
            deg[pk->cj[c]]++;
        }
    for (int i = 0; i < n; i++)
        start[i + 1] = start[i] + deg[i];
    int *fill = queue; /* reused as a cursor array before the queue is needed */
    for (int i = 0; i < n; i++)
        fill[i] = start[i];
    for (int c = 0; c < nc; c++)
        if (!broken[c]) {
            adj[fill[pk->ci[c]]++] = pk->cj[c];
            adj[fill[pk->cj[c]]++] = pk->ci[c];
        }

    memset(rattler, 0, (size_t)n);
    *rounds = 0;
    for (;;) {
        int nq = 0;
        for (int i = 0; i < n; i++)
            if (!rattler[i] && deg[i] < z_min)
                queue[nq++] = i;
        if (nq == 0)
            break;
        (*rounds)++;
        for (int q = 0; q < nq; q++)
            rattler[queue[q]] = 1;
        for (int q = 0; q < nq; q++)
            for (int k = start[queue[q]]; k < start[queue[q] + 1]; k++)
                if (!rattler[adj[k]])
                    deg[adj[k]]--;
    }
    free(deg); free(start); free(adj); free(queue);
    return JAM_OK;
}

/* Step 2: the reference mean is over every contact, before any removal,
 * so that the cut does not depend on which contacts it removes. */
static void cut_weak(const jam_packing *pk, double weak_cut, unsigned char *broken,
                     jam_contact_stats *st)
{
    int nc = pk->nc;
    double sum = 0;
    for (int c = 0; c < nc; c++)
        sum += pk->fn[c];
    st->mean_fn_all = nc > 0 ? sum / nc : NAN;
    double cut = nc > 0 ? weak_cut * st->mean_fn_all : 0;
    for (int c = 0; c < nc; c++)
        if (!(pk->fn[c] > 0) || pk->fn[c] < cut) {
            broken[c] = 1;
            st->n_weak++;
        }
}

/* Steps 4-5: the network of the unbroken contacts between non-rattlers, its
 * z and packing fractions, and its contacts' arrays (allocated here). */
static jam_status network(const jam_packing *pk, const unsigned char *broken,
                          jam_contact_stats *st, const char *name)
{
    int n = pk->n, nc = pk->nc;
    double area = pk->box * pk->box, phi_all = 0, phi_net = 0;
    for (int i = 0; i < n; i++) {
        double a = M_PI * pk->r[i] * pk->r[i];
        phi_all += a;
        if (!st->rattler[i]) {
            phi_net += a;
            st->n_i++;
        }
    }
    st->phi_pR = phi_all / area;
    st->phi_mR = phi_net / area;
    st->n_rattlers = n - st->n_i;
    st->rattler_fraction = 1.0 - (double)st->n_i / n;
    for (int c = 0; c < nc; c++)
        if (!broken[c] && !st->rattler[pk->ci[c]] && !st->rattler[pk->cj[c]])
            st->n_c++;
    st->z = st->n_i > 0 ? 2.0 * st->n_c / st->n_i : NAN;

    size_t m1 = (size_t)(st->n_c > 0 ? st->n_c : 1);
    st->net_index = malloc(m1 * sizeof *st->net_index);
    st->m = malloc(m1 * sizeof *st->m);
    st->fn_norm = malloc(m1 * sizeof *st->fn_norm);
    st->ft_mu_norm = malloc(m1 * sizeof *st->ft_mu_norm);
    if (!st->net_index || !st->m || !st->fn_norm || !st->ft_mu_norm)
        return JAM_FAIL(JAM_ERR_NOMEM, "%s: network arrays", nm(name));
    int k = 0;
    double sum_net = 0;
    for (int c = 0; c < nc; c++)
        if (!broken[c] && !st->rattler[pk->ci[c]] && !st->rattler[pk->cj[c]]) {
            st->net_index[k++] = c;
            sum_net += pk->fn[c];
        }
    st->mean_fn = st->n_c > 0 ? sum_net / st->n_c : NAN;
    return JAM_OK;
}

/* Step 6.  mu = 0: no tangential forces exist, so m is undefined (not 0):
 * counting such contacts as "mobilised" or "free" would both be wrong. */
static jam_status mobilisation(const jam_packing *pk, const jam_contact_stats_params *par,
                               jam_contact_stats *st)
{
    st->mobilisation_defined = pk->mu > 0;
    st->max_m = NAN;
    for (int k = 0; k < st->n_c; k++) {
        int c = st->net_index[k];
        st->fn_norm[k] = pk->fn[c] / st->mean_fn;
        if (!st->mobilisation_defined) {
            st->m[k] = NAN;
            st->ft_mu_norm[k] = NAN;
            continue;
        }
        double m = fabs(pk->ft[c]) / (pk->mu * pk->fn[c]);
        st->m[k] = m;
        st->ft_mu_norm[k] = pk->ft[c] / (pk->mu * st->mean_fn);
        if (k == 0 || m > st->max_m)
            st->max_m = m;
        for (int e = 0; e < JAM_CS_NEPS; e++)
            if (m >= 1.0 - jam_contact_stats_eps[e])
                st->n_m_count[e]++;
        if (m >= 1.0 - par->nm_eps)
            st->n_m_nm++;
        if (m > 1.0 + OVER_CONE_TOL)
            st->n_over_cone++;
    }
    st->n_m = st->n_i > 0 ? (double)st->n_m_nm / st->n_i : NAN;
    for (int e = 0; e < JAM_CS_NEPS; e++)
        st->n_m_rule[e] = st->n_i > 0 ? (double)st->n_m_count[e] / st->n_i : NAN;
    jam_jump_fit jf;
    jam_status s = jam_jump_fit_run(st->m, st->n_c, &jf);
    if (s != JAM_OK)
        return s;
    st->jump = jf.jump;
    snprintf(st->jump_why, sizeof st->jump_why, "%s", jf.why ? jf.why : "");
    /* (z/2) jump = (N_c/N_i) jump: the jump as contacts per particle */
    st->n_m_rule[JAM_CS_RULE_JUMP] = st->z / 2 * st->jump;
    return JAM_OK;
}

/* Step 7. */
static void isostaticity(double iso_tol, jam_contact_stats *st)
{
    if (st->n_i > 0) {
        double slack;
        if (st->mobilisation_defined) {
            st->iso_bound = 3.0 + st->n_m;
            slack = 2.0 / st->n_i;
        } else {
            st->iso_bound = 4.0;
            slack = 4.0 / st->n_i;
        }
        st->iso_margin = st->z - st->iso_bound;
        st->iso_ok = st->iso_margin >= -(slack + iso_tol);
    } else {
        st->iso_bound = NAN;
        st->iso_margin = NAN;
        st->iso_ok = 1;
    }
}

jam_status jam_contact_stats_analyse(const jam_packing *pk, const jam_contact_stats_params *par,
                          long realization, const char *name,
                          jam_contact_stats *st)
{
    memset(st, 0, sizeof *st);
    jam_status s = check_params(par, name);
    if (!s)
        s = check_packing(pk, name);
    if (s)
        return s;

    int n = pk->n, nc = pk->nc;
    st->par = *par;
    st->mu = pk->mu;
    st->p_target = pk->p_target;
    st->pressure = pk->pressure;
    st->converged = pk->converged;
    st->realization = realization;
    st->n = n;
    st->nc_all = nc;

    unsigned char *broken = calloc((size_t)(nc > 0 ? nc : 1), 1);
    st->rattler = calloc((size_t)n, 1);
    if (!broken || !st->rattler) {
        free(broken);
        jam_contact_stats_free(st);
        return JAM_FAIL(JAM_ERR_NOMEM, "%s: analysis buffers", nm(name));
    }
    cut_weak(pk, par->weak_cut, broken, st);
    /* Step 3. */
    s = remove_rattlers(pk, broken, par->z_min, st->rattler, &st->rattler_rounds);
    if (!s)
        s = network(pk, broken, st, name);
    free(broken);
    if (!s)
        s = mobilisation(pk, par, st);
    if (s) {
        jam_contact_stats_free(st);
        return s;
    }
    isostaticity(par->iso_tol, st);
    return JAM_OK;
}

/* ---- table row -------------------------------------------------------- */

/* The columns are the stats quantities of quantities.h, in its order. */
static int stats_quantities(const jam_quantity **q)
{
    return jam_quantities(JAM_QT_STATS, q);
}

int jam_contact_stats_ncols(void)
{
    const jam_quantity *q[JAM_QUANTITY_MAX];
    return stats_quantities(q);
}

const char *jam_contact_stats_col_name(int k)
{
    const jam_quantity *q[JAM_QUANTITY_MAX];
    return k >= 0 && k < stats_quantities(q) ? q[k]->name : NULL;
}

double jam_contact_stats_value(const jam_contact_stats *st, const jam_quantity *q)
{
    const char *at = (const char *)st + q->at;
    switch (q->kind) {
    case JAM_Q_REAL: return *(const double *)at;
    case JAM_Q_COUNT:
    case JAM_Q_FLAG: return *(const int *)at;
    case JAM_Q_INDEX: return (double)*(const long *)at;
    case JAM_Q_DISTANCE: break;
    }
    const jam_quantity *of = jam_quantity_find(q->of);
    return of ? st->z - 3 - jam_contact_stats_value(st, of) : NAN;
}

void jam_contact_stats_row(const jam_contact_stats *st, double *row)
{
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int n = stats_quantities(q);
    for (int k = 0; k < n; k++)
        row[k] = jam_contact_stats_value(st, q[k]);
}

const char *const jam_contact_stats_diag_name[JAM_CS_NDIAG] = {
    "n_contacts_input", "n_weak", "rattler_rounds", "N_m_nm_eps", "n_over_cone", "iso_ok",
    "mean_fn_all", "max_m", "iso_bound", "iso_margin"};

void jam_contact_stats_diag(const jam_contact_stats *st, double v[JAM_CS_NDIAG])
{
    double d[JAM_CS_NDIAG] = {st->nc_all, st->n_weak, st->rattler_rounds, st->n_m_nm,
                              st->n_over_cone, st->iso_ok, st->mean_fn_all, st->max_m,
                              st->iso_bound, st->iso_margin};
    memcpy(v, d, sizeof d);
}

void jam_contact_stats_set_diag(jam_contact_stats *st, const double v[JAM_CS_NDIAG])
{
    st->nc_all = (int)v[0];
    st->n_weak = (int)v[1];
    st->rattler_rounds = (int)v[2];
    st->n_m_nm = (int)v[3];
    st->n_over_cone = (int)v[4];
    st->iso_ok = (int)v[5];
    st->mean_fn_all = v[6];
    st->max_m = v[7];
    st->iso_bound = v[8];
    st->iso_margin = v[9];
}

/* ---- HDF5 file -------------------------------------------------------- */

#define TRY(expr) do { if ((s = (expr)) != JAM_OK) goto done; } while (0)
#define GROUP(var, loc, name) do { if ((var = jam_h5_group(loc, name)) < 0) { \
        s = JAM_FAIL(JAM_ERR_IO, "cannot create group %s", name); goto done; } } while (0)

/* Each /scalars value is a one-element dataset (not a scalar dataspace):
 * only a chunked dataset carries the checksum of jam_h5_write_dbl.  Named
 * from the file's root, so that a message says scalars/NAME. */
static jam_status write_scalar(hid_t file, const char *name, double v)
{
    char path[128];
    snprintf(path, sizeof path, "scalars/%s", name);
    return jam_h5_write_dbl(file, path, &v, 1, 1);
}

static jam_status read_scalar(hid_t file, const char *name, double *v)
{
    char path[128];
    snprintf(path, sizeof path, "scalars/%s", name);
    return jam_h5_read_dbl(file, path, v, 1, 1);
}

static jam_status attr_dbl_array(hid_t loc, const char *name, const double *v, int n)
{
    hsize_t d = (hsize_t)n;
    hid_t sp = H5Screate_simple(1, &d, NULL);
    hid_t a = H5Acreate2(loc, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_DOUBLE, v);
    if (a >= 0)
        H5Aclose(a);
    H5Sclose(sp);
    return e < 0 ? JAM_FAIL(JAM_ERR_IO, "cannot write attribute %s", name) : JAM_OK;
}

static jam_status write_body(hid_t f, const jam_contact_stats *st, const char *input)
{
    jam_status s = JAM_OK;
    hid_t sc = -1, net = -1, parts = -1, diag = -1;
    int *ratt = NULL;

    TRY(jam_h5_write_format(f, JAM_STATS_FORMAT, JAM_STATS_VERSION));
    TRY(jam_h5_attr_str(f, "tool", "jam_extract"));
    if (input)
        TRY(jam_h5_attr_str(f, "input", input));
    TRY(jam_h5_attr_dbl(f, "weak_cut", st->par.weak_cut));
    TRY(jam_h5_attr_str(f, "weak_cut_reference",
                        "F_n < weak_cut * mean F_n over all contacts of the packing, "
                        "taken before any removal"));
    TRY(jam_h5_attr_int(f, "z_min", st->par.z_min));
    TRY(jam_h5_attr_str(f, "rattler_rule",
                        "iterative: remove particles with fewer than z_min unbroken "
                        "contacts to non-removed particles until nothing changes"));
    TRY(attr_dbl_array(f, "mobilisation_eps", jam_contact_stats_eps, JAM_CS_NEPS));
    TRY(jam_h5_attr_dbl(f, "nm_eps", st->par.nm_eps));
    TRY(jam_h5_attr_dbl(f, "iso_tol", st->par.iso_tol));
    TRY(jam_h5_attr_int(f, "mobilisation_defined", st->mobilisation_defined));

    GROUP(sc, f, "scalars");
    double row[JAM_QUANTITY_MAX];
    jam_contact_stats_row(st, row);
    for (int k = 0; k < jam_contact_stats_ncols(); k++)
        TRY(write_scalar(f, jam_contact_stats_col_name(k), row[k]));

    GROUP(diag, f, "diagnostics");
    double dv[JAM_CS_NDIAG];
    jam_contact_stats_diag(st, dv);
    for (int k = 0; k < JAM_CS_NDIAG; k++)
        TRY(k < JAM_CS_NDIAG_INT ? jam_h5_attr_int(diag, jam_contact_stats_diag_name[k], (long)dv[k])
                                 : jam_h5_attr_dbl(diag, jam_contact_stats_diag_name[k], dv[k]));
    /* the reason the jump is NaN: the one string diagnostic ("" where the
     * jump is found) */
    TRY(jam_h5_attr_str(diag, JAM_CS_DIAG_JUMP_REASON, st->jump_why));

    GROUP(net, f, "network");
    if (st->m_count) {
        /* the summary form (contact_stats.h): counts instead of contacts */
        TRY(jam_h5_attr_int(net, "m_count_bins", st->m_count_bins));
        TRY(jam_h5_write_dbl(net, "m_count", st->m_count, st->m_count_bins + 1, 1));
    } else {
        TRY(jam_h5_write_int(net, "contact_index", st->net_index, st->n_c, 1));
        TRY(jam_h5_write_dbl(net, "m", st->m, st->n_c, 1));
    }
    if (st->fn_norm) {
        TRY(jam_h5_write_dbl(net, "fn_norm", st->fn_norm, st->n_c, 1));
        TRY(jam_h5_write_dbl(net, "ft_mu_norm", st->ft_mu_norm, st->n_c, 1));
    }
    if (!st->rattler)
        goto done;
    GROUP(parts, f, "particles");
    ratt = malloc((size_t)(st->n > 0 ? st->n : 1) * sizeof *ratt);
    if (!ratt) {
        s = JAM_FAIL(JAM_ERR_NOMEM, "rattler flags");
        goto done;
    }
    for (int i = 0; i < st->n; i++)
        ratt[i] = st->rattler[i];
    TRY(jam_h5_write_int(parts, "rattler", ratt, st->n, 1));
done:
    free(ratt);
    hid_t gs[] = {sc, net, parts, diag};
    for (size_t k = 0; k < sizeof gs / sizeof *gs; k++)
        if (gs[k] >= 0)
            H5Gclose(gs[k]);
    return s;
}

typedef struct {
    const jam_contact_stats *st;
    const char *input;
} cs_body_ctx;

static jam_status cs_body(hid_t f, const void *ctx)
{
    const cs_body_ctx *c = ctx;
    return write_body(f, c->st, c->input);
}

jam_status jam_contact_stats_write(const char *path, const jam_contact_stats *st,
                        const char *input)
{
    cs_body_ctx c = {st, input};
    return jam_h5_in_file(jam_h5_write_atomic(path, "file", cs_body, &c), path);
}

/* A count stored as a double must be a non-negative integer that fits. */
static jam_status as_count(double v, const char *what, int *out)
{
    if (!(v >= 0 && v <= 1e9) || v != floor(v))
        return JAM_FAIL(JAM_ERR_INPUT, "scalars/%s = %g is not a count", what, v);
    *out = (int)v;
    return JAM_OK;
}

jam_status jam_contact_stats_set_row(jam_contact_stats *st, const double *row)
{
    jam_status s = JAM_OK;
    const jam_quantity *q[JAM_QUANTITY_MAX];
    int n = stats_quantities(q);
    for (int k = 0; k < n; k++) {
        char *at = (char *)st + q[k]->at;
        switch (q[k]->kind) {
        case JAM_Q_REAL: *(double *)at = row[k]; break;
        case JAM_Q_COUNT: TRY(as_count(row[k], q[k]->name, (int *)at)); break;
        case JAM_Q_FLAG: *(int *)at = row[k] != 0; break;
        case JAM_Q_INDEX: *(long *)at = (long)row[k]; break;
        case JAM_Q_DISTANCE: break;   /* not a stats column */
        }
    }
    if (st->n_i > st->n || st->n_rattlers != st->n - st->n_i || st->n <= 0)
        s = JAM_FAIL(JAM_ERR_INPUT, "inconsistent counts N = %d, N_i = %d, N_rattlers = %d",
                     st->n, st->n_i, st->n_rattlers);
done:
    return s;
}

/* The network arrays of the summary form (contact_stats.h): the counts,
 * and the scatter samples where kept. */
static jam_status read_summary(hid_t f, jam_contact_stats *st)
{
    jam_status s = JAM_OK;
    long bins;
    int rows, cols;
    hid_t net = H5Gopen2(f, "network", H5P_DEFAULT);
    if (net < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "group /network missing");
    TRY(jam_h5_get_attr_int(net, "m_count_bins", &bins));
    if (bins < 2 || bins > 1000000) {
        s = JAM_FAIL(JAM_ERR_INPUT, "/network@m_count_bins = %ld is not a bin count", bins);
        goto done;
    }
    st->m_count_bins = (int)bins;
    if (!(st->m_count = malloc((size_t)(bins + 1) * sizeof *st->m_count))) {
        s = JAM_FAIL(JAM_ERR_NOMEM, "mobilisation counts");
        goto done;
    }
    TRY(jam_h5_read_dbl(f, "/network/m_count", st->m_count, (int)bins + 1, 1));
    if (H5Lexists(net, "fn_norm", H5P_DEFAULT) <= 0)
        goto done;
    TRY(jam_h5_read_dims(f, "/network/fn_norm", &rows, &cols));
    size_t m1 = (size_t)(st->n_c > 0 ? st->n_c : 1);
    st->fn_norm = malloc(m1 * sizeof *st->fn_norm);
    st->ft_mu_norm = malloc(m1 * sizeof *st->ft_mu_norm);
    if (!st->fn_norm || !st->ft_mu_norm) {
        s = JAM_FAIL(JAM_ERR_NOMEM, "scatter samples");
        goto done;
    }
    TRY(jam_h5_read_dbl(f, "/network/fn_norm", st->fn_norm, st->n_c, 1));
    TRY(jam_h5_read_dbl(f, "/network/ft_mu_norm", st->ft_mu_norm, st->n_c, 1));
done:
    H5Gclose(net);
    return s;
}

/* The root attributes: the format and the analysis parameters. */
static jam_status read_params(hid_t f, const char *path, jam_contact_stats *st)
{
    jam_status s = JAM_OK;
    long v;
    TRY(jam_h5_check_format(f, path, JAM_STATS_FORMAT, JAM_STATS_VERSION));
    TRY(jam_h5_get_attr_dbl(f, "weak_cut", &st->par.weak_cut));
    TRY(jam_h5_get_attr_int(f, "z_min", &v));
    st->par.z_min = (int)v;
    TRY(jam_h5_get_attr_dbl(f, "nm_eps", &st->par.nm_eps));
    TRY(jam_h5_get_attr_dbl(f, "iso_tol", &st->par.iso_tol));
    TRY(jam_h5_get_attr_int(f, "mobilisation_defined", &v));
    st->mobilisation_defined = (int)v;
done:
    return s;
}

/* /diagnostics: its attributes, integer ones first, then the jump's reason. */
static jam_status read_diagnostics(hid_t f, jam_contact_stats *st)
{
    jam_status s = JAM_OK;
    double dv[JAM_CS_NDIAG];
    long v;
    hid_t diag = H5Gopen2(f, "diagnostics", H5P_DEFAULT);
    if (diag < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "group /diagnostics missing");
    for (int k = 0; k < JAM_CS_NDIAG; k++) {
        if (k < JAM_CS_NDIAG_INT) {
            TRY(jam_h5_get_attr_int(diag, jam_contact_stats_diag_name[k], &v));
            dv[k] = (double)v;
        } else {
            TRY(jam_h5_get_attr_dbl(diag, jam_contact_stats_diag_name[k], &dv[k]));
        }
    }
    jam_contact_stats_set_diag(st, dv);
    TRY(jam_h5_get_attr_str(diag, JAM_CS_DIAG_JUMP_REASON, st->jump_why, sizeof st->jump_why));
done:
    H5Gclose(diag);
    return s;
}

/* The full form's arrays: every network contact, every particle's flag. */
static jam_status read_contacts(hid_t f, jam_contact_stats *st)
{
    jam_status s = JAM_OK;
    size_t m1 = (size_t)(st->n_c > 0 ? st->n_c : 1);
    st->net_index = malloc(m1 * sizeof *st->net_index);
    st->m = malloc(m1 * sizeof *st->m);
    st->fn_norm = malloc(m1 * sizeof *st->fn_norm);
    st->ft_mu_norm = malloc(m1 * sizeof *st->ft_mu_norm);
    st->rattler = malloc((size_t)st->n);
    int *ratt = malloc((size_t)st->n * sizeof *ratt);
    if (!st->net_index || !st->m || !st->fn_norm || !st->ft_mu_norm || !st->rattler ||
        !ratt) {
        s = JAM_FAIL(JAM_ERR_NOMEM, "stats arrays");
        goto done;
    }
    /* The readers check that each array has exactly N_c (or N) entries, so a
     * file whose scalars and arrays disagree is refused. */
    TRY(jam_h5_read_int(f, "/network/contact_index", st->net_index, st->n_c, 1));
    TRY(jam_h5_read_dbl(f, "/network/m", st->m, st->n_c, 1));
    TRY(jam_h5_read_dbl(f, "/network/fn_norm", st->fn_norm, st->n_c, 1));
    TRY(jam_h5_read_dbl(f, "/network/ft_mu_norm", st->ft_mu_norm, st->n_c, 1));
    TRY(jam_h5_read_int(f, "/particles/rattler", ratt, st->n, 1));
    int nr = 0;
    for (int i = 0; i < st->n; i++) {
        st->rattler[i] = ratt[i] != 0;
        nr += st->rattler[i];
    }
    if (nr != st->n_rattlers)
        s = JAM_FAIL(JAM_ERR_INPUT, "/particles/rattler flags %d rattlers, scalars say %d",
                     nr, st->n_rattlers);
done:
    free(ratt);
    return s;
}

static jam_status read_body(hid_t f, const char *path, jam_contact_stats *st)
{
    jam_status s = JAM_OK;
    double row[JAM_QUANTITY_MAX];
    TRY(read_params(f, path, st));
    hid_t sc = H5Gopen2(f, "scalars", H5P_DEFAULT);
    if (sc < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "group /scalars missing");
    H5Gclose(sc);
    for (int k = 0; k < jam_contact_stats_ncols(); k++)
        TRY(read_scalar(f, jam_contact_stats_col_name(k), &row[k]));
    TRY(jam_contact_stats_set_row(st, row));
    TRY(read_diagnostics(f, st));
    if (H5Lexists(f, "network", H5P_DEFAULT) > 0 &&
        H5Lexists(f, "/network/m_count", H5P_DEFAULT) > 0)
        return read_summary(f, st);
    return read_contacts(f, st);
done:
    return s;
}

jam_status jam_contact_stats_read(const char *path, jam_contact_stats *st)
{
    memset(st, 0, sizeof *st);
    if (access(path, R_OK) != 0)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot read file", path);
    hid_t f = jam_h5_open_read(path);
    if (f < 0)
        return JAM_FAIL(JAM_ERR_INPUT, "%s: not an HDF5 file, or truncated/corrupt", path);
    jam_status s = read_body(f, path, st);
    H5Fclose(f);
    if (s)
        jam_contact_stats_free(st);
    return jam_h5_in_file(s, path);
}

/* ---- mobilisation histogram ------------------------------------------ */

jam_status jam_contact_stats_mhist_alloc(int nbins, double eps, gsl_histogram **h)
{
    *h = NULL;
    if (nbins < 2 || nbins > 1000000)
        return JAM_FAIL(JAM_ERR_USAGE, "mobilisation histogram: %d bins (need >= 2)", nbins);
    if (!(eps > 0 && eps < 1.0 / nbins))
        return JAM_FAIL(JAM_ERR_USAGE, "mobilisation histogram: eps %g not in (0, 1/%d)",
                        eps, nbins);
    double *r = malloc((size_t)(nbins + 2) * sizeof *r);
    gsl_histogram *g = gsl_histogram_alloc((size_t)nbins + 1);
    if (!r || !g) {
        free(r);
        if (g)
            gsl_histogram_free(g);
        return JAM_FAIL(JAM_ERR_NOMEM, "mobilisation histogram");
    }
    for (int k = 0; k < nbins; k++)
        r[k] = (double)k / nbins;
    r[nbins] = 1.0 - eps;
    /* gsl bins are [lo, hi): the top edge sits just above 1 so that m = 1
     * falls in the last bin; values above 1 are clipped into it. */
    r[nbins + 1] = nextafter(1.0, 2.0);
    gsl_histogram_set_ranges(g, r, (size_t)nbins + 2);
    free(r);
    *h = g;
    return JAM_OK;
}

void jam_contact_stats_mhist_add(gsl_histogram *h, const double *m, int n)
{
    for (int k = 0; k < n; k++) {
        double x = m[k];
        if (isnan(x))
            continue;
        if (x > 1.0)
            x = 1.0;
        if (x < 0.0)
            x = 0.0;
        gsl_histogram_increment(h, x);
    }
}

double jam_contact_stats_mhist_upper(const gsl_histogram *h, size_t k)
{
    if (k + 1 >= gsl_histogram_bins(h))
        return 1.0;
    double lo, hi;
    gsl_histogram_get_range(h, k, &lo, &hi);
    return hi;
}

/* ---- one-row table ------------------------------------------------------ */

jam_status jam_contact_stats_write_tsv(const char *path, const char *input,
                                       const char *code_version, const jam_contact_stats *st)
{
    jam_tsv_writer w = {0};
    jam_status s = jam_tsv_open(&w, path);
    if (s)
        return s;
    jam_tsv_comment(&w, "tool: jam_extract");
    jam_tsv_comment(&w, "code_version: %s", code_version);
    jam_tsv_input(&w, "inputs", input, "");
    jam_tsv_comment(&w, "weak_cut: %.10g (relative to mean F_n over all contacts, "
                    "before any removal)", st->par.weak_cut);
    jam_tsv_comment(&w, "z_min: %d (iterative rattler removal)", st->par.z_min);
    jam_tsv_comment(&w, "nm_eps: %.10g (n_m counts m >= 1 - nm_eps)", st->par.nm_eps);
    jam_tsv_comment(&w, "iso_tol: %.10g", st->par.iso_tol);
    jam_tsv_comment(&w, "counting rules: n_m_e<eps> counts m >= 1 - eps; n_m_jump = (z/2) jump, "
                    "jump extrapolated from C on 0.2 <= m <= 0.9 (docs/MODEL.md, 'Definitions')");
    if (st->jump_why[0])
        jam_tsv_comment(&w, "jump: nan: %s", st->jump_why);
    const jam_quantity *q[JAM_QUANTITY_MAX];
    const char *names[JAM_QUANTITY_MAX], *docs[JAM_QUANTITY_MAX];
    int n = stats_quantities(q);
    for (int k = 0; k < n; k++) {
        names[k] = q[k]->name;
        docs[k] = q[k]->doc;
    }
    jam_tsv_columns(&w, n, names, docs);
    double row[JAM_QUANTITY_MAX];
    jam_contact_stats_row(st, row);
    jam_tsv_row(&w, row);
    return jam_tsv_commit(&w);
}
