/* point_stats.c — mean, error and bootstrap interval over realizations, and
 * the pooled mobilisation distribution of one (mu, p) point. */
#include "point_stats.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "contact_stats.h"

jam_point_stats_params jam_point_stats_defaults(void)
{
    jam_point_stats_params p = {.n_boot = JAM_PS_DEFAULT_BOOT, .seed = JAM_PS_DEFAULT_SEED,
                       .nbins = JAM_PS_DEFAULT_BINS, .scatter_max = 0};
    return p;
}

jam_status jam_point_stats_summarise(int n, int nx, const double *const *x, int n_boot,
                            gsl_rng *r, jam_point_stats_summary *out)
{
    if (n < 0 || nx < 0 || n_boot < 1)
        return JAM_FAIL(JAM_ERR_USAGE, "summary of %d values x %d with %d "
                        "bootstrap replicates", n, nx, n_boot);
    int *bad = calloc((size_t)nx + 1, sizeof *bad);
    if (!bad)
        return JAM_FAIL(JAM_ERR_NOMEM, "summary flags");
    for (int j = 0; j < nx; j++) {
        jam_point_stats_summary *o = &out[j];
        o->mean = o->se = o->lo = o->hi = NAN;
        for (int i = 0; i < n; i++)
            if (isnan(x[j][i]))
                bad[j] = 1;
        if (n == 0)
            continue;
        o->mean = gsl_stats_mean(x[j], 1, (size_t)n);
        if (n >= 2)
            o->se = gsl_stats_sd_m(x[j], 1, (size_t)n, o->mean) / sqrt((double)n);
    }
    if (n == 0) {
        free(bad);
        return JAM_OK;
    }
    double *boot = malloc((size_t)n_boot * (size_t)(nx > 0 ? nx : 1) * sizeof *boot);
    size_t *idx = malloc((size_t)n * sizeof *idx);
    if (!boot || !idx) {
        free(bad); free(boot); free(idx);
        return JAM_FAIL(JAM_ERR_NOMEM, "bootstrap of %d x %d replicates", nx, n_boot);
    }
    for (int b = 0; b < n_boot; b++) {
        for (int i = 0; i < n; i++)
            idx[i] = (size_t)gsl_rng_uniform_int(r, (unsigned long)n);
        for (int j = 0; j < nx; j++) {
            double s = 0;
            for (int i = 0; i < n; i++)
                s += x[j][idx[i]];
            boot[(size_t)j * n_boot + b] = s / n;
        }
    }
    for (int j = 0; j < nx; j++) {
        if (bad[j])
            continue;   /* a NaN has no place in an order statistic */
        double *bj = boot + (size_t)j * n_boot;
        gsl_sort(bj, 1, (size_t)n_boot);
        out[j].lo = gsl_stats_quantile_from_sorted_data(bj, 1, (size_t)n_boot, 0.025);
        out[j].hi = gsl_stats_quantile_from_sorted_data(bj, 1, (size_t)n_boot, 0.975);
    }
    free(bad); free(boot); free(idx);
    return JAM_OK;
}

void jam_point_stats_free(jam_point_stats *pt)
{
    for (int i = 0; i < pt->n_dropped; i++)
        free(pt->dropped[i]);
    for (int i = 0; i < pt->n_real; i++)
        free(pt->used[i]);
    free(pt->dropped);
    free(pt->used);
    if (pt->mhist)
        gsl_histogram_free(pt->mhist);
    free(pt->sc_fn);
    free(pt->sc_ft);
    memset(pt, 0, sizeof *pt);
}

typedef struct {
    jam_contact_stats st;
    const char *path;
} item;

static int cmp_item(const void *pa, const void *pb)
{
    const item *a = pa, *b = pb;
    if (a->st.realization != b->st.realization)
        return a->st.realization < b->st.realization ? -1 : 1;
    return strcmp(a->path, b->path);
}

/* Scene values are parsed from the same text, so they agree exactly; the
 * relative slack only forgives a last-digit difference of a re-typed value. */
static int same(double a, double b)
{
    return a == b || fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b));
}

static jam_status check_same(const item *ref, const item *it)
{
    struct { const char *name; double a, b; } f[] = {
        {"mu", ref->st.mu, it->st.mu},
        {"p_target", ref->st.p_target, it->st.p_target},
        {"weak_cut", ref->st.par.weak_cut, it->st.par.weak_cut},
        {"z_min", ref->st.par.z_min, it->st.par.z_min},
        {"nm_eps", ref->st.par.nm_eps, it->st.par.nm_eps},
    };
    for (size_t k = 0; k < sizeof f / sizeof *f; k++)
        if (!same(f[k].a, f[k].b))
            return JAM_FAIL(JAM_ERR_INPUT, "%s: %s = %.10g differs from %.10g in %s "
                            "(all inputs of a point must share mu, p_target and "
                            "the analysis parameters)",
                            it->path, f[k].name, f[k].b, f[k].a, ref->path);
    return JAM_OK;
}

/* A packing's mobilisations into the pooled histogram: its contacts, or
 * the counts of a statistics file restored from a results ledger, which
 * must be on the same grid (the sums of whole counts are exact, so both
 * give the same bins). */
static jam_status add_mobilisation(gsl_histogram *h, const jam_contact_stats *st,
                                   const char *path)
{
    if (!st->m_count) {
        jam_contact_stats_mhist_add(h, st->m, st->n_c);
        return JAM_OK;
    }
    if ((size_t)st->m_count_bins + 1 != gsl_histogram_bins(h))
        return JAM_FAIL(JAM_ERR_INPUT, "%s: holds the mobilisations as counts in %d bins; "
                        "the aggregation asks for %zu (--bins)", path,
                        st->m_count_bins, gsl_histogram_bins(h) - 1);
    for (size_t k = 0; k < gsl_histogram_bins(h); k++) {
        double lo, hi;
        gsl_histogram_get_range(h, k, &lo, &hi);
        gsl_histogram_accumulate(h, lo, st->m_count[k]);
    }
    return JAM_OK;
}

static char *dup_or_null(const char *s) { return s ? strdup(s) : NULL; }

/* Read the N inputs into IT (*NREAD of them read, to be freed), check that
 * they agree, and sort them by (realization, path). */
static jam_status read_inputs(int n, const char *const *paths, item *it, int *nread)
{
    jam_status s;
    for (int i = 0; i < n; i++) {
        it[i].path = paths[i];
        if ((s = jam_contact_stats_read(paths[i], &it[i].st)) != JAM_OK)
            return s;
        (*nread)++;
        if (i > 0 && (s = check_same(&it[0], &it[i])) != JAM_OK)
            return s;
    }
    qsort(it, (size_t)n, sizeof *it, cmp_item);
    /* The same realization twice means the same packing counted twice (a
     * repeated argument, or two runs of one seed): refuse rather than bias. */
    for (int i = 1; i < n; i++)
        if (it[i].st.realization >= 0 && it[i].st.realization == it[i - 1].st.realization)
            return JAM_FAIL(JAM_ERR_INPUT, "%s: realization %ld also in %s",
                            it[i].path, it[i].st.realization, it[i - 1].path);
    return JAM_OK;
}

/* The converged inputs' quantities Q into XBUF (quantity j of used
 * realization r at j n + r) and their mobilisations into the pooled
 * histogram; the others named as dropped. */
static jam_status pool(const item *it, int n, const jam_quantity *const *q, double *xbuf,
                       jam_point_stats *pt)
{
    jam_status s;
    for (int i = 0; i < n; i++) {
        const jam_contact_stats *st = &it[i].st;
        if (!st->converged) {
            if (!(pt->dropped[pt->n_dropped] = dup_or_null(it[i].path)))
                return JAM_FAIL(JAM_ERR_NOMEM, "names");
            pt->n_dropped++;
            continue;
        }
        int r = pt->n_real;
        if (!(pt->used[r] = dup_or_null(it[i].path)))
            return JAM_FAIL(JAM_ERR_NOMEM, "names");
        pt->n_real++;
        for (int j = 0; j < pt->nx; j++)
            xbuf[(size_t)j * n + r] = jam_contact_stats_value(st, q[j]);
        if (pt->mobilisation_defined && (s = add_mobilisation(pt->mhist, st, it[i].path)))
            return s;
        pt->n_pooled += st->n_c;
        pt->n_m_pooled += st->n_m_nm;
    }
    return JAM_OK;
}

/* The summaries of the pooled quantities (XBUF as pool() fills it). */
static jam_status summarise_pooled(int n, const double *xbuf, const jam_point_stats_params *par,
                                   jam_point_stats *pt)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!rng)
        return JAM_FAIL(JAM_ERR_NOMEM, "random number generator");
    gsl_rng_set(rng, par->seed);
    const double *xs[JAM_QUANTITY_MAX];
    for (int j = 0; j < pt->nx; j++)
        xs[j] = xbuf + (size_t)j * n;
    jam_status s = jam_point_stats_summarise(pt->n_real, pt->nx, xs, par->n_boot, rng, pt->x);
    gsl_rng_free(rng);
    return s;
}

/* Scatter: every network contact of every used packing, or, if capped,
 * an evenly strided subset (deterministic, spread over all packings). */
/* (a statistics file restored from a ledger carries no samples unless
 * a figure uses its point: src/studies/ledger.h) */
static jam_status sample_scatter(const item *it, int n, long scatter_max, jam_point_stats *pt)
{
    pt->scatter_total = 0;
    for (int i = 0; i < n; i++)
        if (it[i].st.converged && it[i].st.fn_norm)
            pt->scatter_total += it[i].st.n_c;
    pt->n_scatter = pt->scatter_total;
    if (scatter_max > 0 && pt->n_scatter > scatter_max)
        pt->n_scatter = scatter_max;
    size_t m1 = (size_t)(pt->n_scatter > 0 ? pt->n_scatter : 1);
    pt->sc_fn = malloc(m1 * sizeof *pt->sc_fn);
    pt->sc_ft = malloc(m1 * sizeof *pt->sc_ft);
    if (!pt->sc_fn || !pt->sc_ft)
        return JAM_FAIL(JAM_ERR_NOMEM, "%ld scatter samples", pt->n_scatter);
    long g = 0, next = 0, k = 0;   /* g: pooled index, k: samples taken */
    for (int i = 0; i < n && k < pt->n_scatter; i++) {
        const jam_contact_stats *st = &it[i].st;
        if (!st->converged || !st->fn_norm)
            continue;
        for (int c = 0; c < st->n_c && k < pt->n_scatter; c++, g++)
            if (g == next) {
                pt->sc_fn[k] = st->fn_norm[c];
                pt->sc_ft[k] = st->ft_mu_norm[c];
                k++;
                next = (long)((long long)k * pt->scatter_total / pt->n_scatter);
            }
    }
    return JAM_OK;
}

jam_status jam_point_stats_aggregate(int n, const char *const *paths,
                            const jam_point_stats_params *par, jam_point_stats *pt)
{
    memset(pt, 0, sizeof *pt);
    if (n < 1)
        return JAM_FAIL(JAM_ERR_USAGE, "no input stats files");
    if (par->n_boot < 1 || par->scatter_max < 0)
        return JAM_FAIL(JAM_ERR_USAGE, "bootstrap replicates %d (need >= 1), "
                        "scatter cap %ld (need >= 0)", par->n_boot, par->scatter_max);
    item *it = calloc((size_t)n, sizeof *it);
    double *xbuf = NULL;
    int nread = 0;
    if (!it)
        return JAM_FAIL(JAM_ERR_NOMEM, "aggregate of %d inputs", n);
    jam_status s = read_inputs(n, paths, it, &nread);
    if (s)
        goto done;

    pt->mu = it[0].st.mu;
    pt->p_target = it[0].st.p_target;
    pt->weak_cut = it[0].st.par.weak_cut;
    pt->z_min = it[0].st.par.z_min;
    pt->nm_eps = it[0].st.par.nm_eps;
    pt->mobilisation_defined = it[0].st.mobilisation_defined;
    pt->n_inputs = n;
    pt->used = calloc((size_t)n, sizeof *pt->used);
    pt->dropped = calloc((size_t)n, sizeof *pt->dropped);
    const jam_quantity *q[JAM_QUANTITY_MAX];
    pt->nx = jam_quantities(JAM_QT_POINT, q);
    xbuf = malloc((size_t)n * (size_t)pt->nx * sizeof *xbuf);
    if (!pt->used || !pt->dropped || !xbuf) {
        s = JAM_FAIL(JAM_ERR_NOMEM, "aggregate of %d inputs", n);
        goto done;
    }
    if ((s = jam_contact_stats_mhist_alloc(par->nbins, pt->nm_eps, &pt->mhist)) ||
        (s = pool(it, n, q, xbuf, pt)) || (s = summarise_pooled(n, xbuf, par, pt)))
        goto done;
    s = sample_scatter(it, n, par->scatter_max, pt);
done:
    free(xbuf);
    for (int i = 0; i < nread; i++)
        jam_contact_stats_free(&it[i].st);
    free(it);
    if (s)
        jam_point_stats_free(pt);
    return s;
}

int jam_point_stats_cm_rows(const jam_point_stats *pt)
{
    return pt->mhist ? (int)gsl_histogram_bins(pt->mhist) : 0;
}

void jam_point_stats_cm_row(const jam_point_stats *pt, int k, double *m, double *c, double *p)
{
    const gsl_histogram *h = pt->mhist;
    size_t nb = gsl_histogram_bins(h);
    double lo, hi, cum = 0;
    *m = jam_contact_stats_mhist_upper(h, (size_t)k);
    gsl_histogram_get_range(h, (size_t)k, &lo, &hi);
    /* the top edge is stored just above 1 so that m = 1 is inside; the bin's
     * width is nm_eps */
    double width = (size_t)k + 1 == nb ? 1.0 - lo : hi - lo;
    for (int q = 0; q <= k; q++)
        cum += gsl_histogram_get(h, (size_t)q);
    double tot = gsl_histogram_sum(h);
    if (!pt->mobilisation_defined || !(tot > 0)) {
        *c = *p = NAN;
        return;
    }
    *c = cum / tot;
    *p = gsl_histogram_get(h, (size_t)k) / (tot * width);
}
