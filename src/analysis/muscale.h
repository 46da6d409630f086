/* muscale.h — the friction scaling laws of Fig. 4 of Shundyak, van Hecke
 * & van Saarloos 2007 from the zero-pressure table (docs/FORMATS.md §6):
 *
 *   (a) small mu:  z(mu)      = z00   - A mu^a     (z00, A, a free)
 *   (b) small mu:  phi_pR(mu) = phi00 - B mu^b     (phi00, B, b free)
 *   (c)            z00 - z    = C (phi00 - phi)^c  (phi00, z00 from a, b)
 *   (d) large mu:  z - zinf   = D (phi - phiinf)^e
 * where z, phi are the p -> 0 values z0, phi_pR0 of extrapolate.h.
 *
 * Each law has an outcome (mulaw.h): ok, no data, refused (the data
 * contradict its form) or undetermined, written as the column <law>_fit
 * with its reason as the comment "<law>_fit: ..."; jam_verify turns them
 * into verdicts.  Only bad input is an error.
 *
 * Choices (all recorded in the output):
 *  - point errors: X0_se of zero.tsv (95% half-width / 1.96, p0fit.h); a
 *    mu whose p -> 0 value has no error (no data) is left out, said in a
 *    comment;
 *  - errors of every law scaled by sqrt(chi2/dof) when that exceeds 1;
 *  - small-mu range mu <= 0.1: the paper's Fig. 4a-b power laws hold for
 *    mu << 1 and it says the data deviate "when mu approaches one";
 *  - the z-phi relation (c) is fitted up to mu <= 1: the paper's point is
 *    that z and phi deviate from (a), (b) in the same way, so the relation
 *    holds beyond the small-mu range;
 *  - zinf, phiinf: the limits mu -> infinity cannot be fitted from the
 *    z-phi curve itself (an end point of a curve is not determined by its
 *    shape), so they are the weighted means of the plateau points
 *    mu >= 100 (the paper's largest friction is 1e3, where sliding is
 *    essentially absent), with the error scaled up by sqrt(chi2/dof) when
 *    the plateau scatters more than its errors (Birge ratio);
 *  - (d) is fitted on 1 <= mu < plateau: plateau points define the limits
 *    and would enter the fit with deviations ~ 0 (double counting);
 *  - the limits in (c), (d) carry their errors into c and e (fits.h),
 *    treated as independent of the points (they come from other fits or
 *    other points; the small residual correlation in (c) is neglected). */
#ifndef JAM_MUSCALE_H
#define JAM_MUSCALE_H

#include "status.h"
#include "tsv.h"

#define JAM_MUSCALE_SMALL_MU_MAX 0.1
#define JAM_MUSCALE_C_MU_MAX 1.0
#define JAM_MUSCALE_LARGE_MU_MIN 1.0
#define JAM_MUSCALE_PLATEAU_MU_MIN 100.0

typedef struct {
    double small_mu_max, c_mu_max, large_mu_min, plateau_mu_min;
} jam_muscale_params;

jam_muscale_params jam_muscale_defaults(void);

/* The columns of the one output row: FORMATS.md §6 first, in its order,
 * then additions (names: jam_muscale_col_name). */
enum {
    JAM_MS_Z00, JAM_MS_Z00_SE, JAM_MS_A, JAM_MS_A_SE, JAM_MS_A_CHI2DOF, JAM_MS_PHI00,
    JAM_MS_PHI00_SE, JAM_MS_B, JAM_MS_B_SE, JAM_MS_B_CHI2DOF, JAM_MS_C, JAM_MS_C_SE,
    JAM_MS_C_CHI2DOF, JAM_MS_ZINF, JAM_MS_ZINF_SE, JAM_MS_PHIINF, JAM_MS_PHIINF_SE, JAM_MS_E,
    JAM_MS_E_SE, JAM_MS_E_CHI2DOF, JAM_MS_SMALL_MU_MAX, JAM_MS_LARGE_MU_MIN, JAM_MS_C_MU_MAX,
    JAM_MS_PLATEAU_MU_MIN, JAM_MS_A_AMP, JAM_MS_A_AMP_SE, JAM_MS_B_AMP, JAM_MS_B_AMP_SE,
    JAM_MS_C_AMP, JAM_MS_C_AMP_SE, JAM_MS_E_AMP, JAM_MS_E_AMP_SE, JAM_MS_N_SMALL, JAM_MS_N_C,
    JAM_MS_N_LARGE, JAM_MS_N_PLATEAU, JAM_MS_A_FIT, JAM_MS_B_FIT, JAM_MS_C_FIT, JAM_MS_INF_FIT,
    JAM_MS_E_FIT, JAM_MUSCALE_NCOL
};
extern const char *const jam_muscale_col_name[JAM_MUSCALE_NCOL];

/* The zero-pressure series sorted by mu: the rows whose z0 and phi_pR0
 * both have a value and an error. */
typedef struct {
    int n;
    double *mu, *z, *sz, *phi, *sphi;
} jam_muscale_series;

/* Read ZERO (columns mu, z0, z0_se, z_fit, phi_pR0, phi_pR0_se,
 * phi_pR_fit); each row left out goes to W as a "left out: ..." comment.
 * JAM_ERR_INPUT: a missing column, a negative or non-finite mu, two rows of
 * one mu.  On error nothing is left allocated. */
jam_status jam_muscale_series_read(const char *zero, jam_tsv_writer *w, jam_muscale_series *s);
void jam_muscale_series_free(jam_muscale_series *s);

/* Every law on the series: ROW (JAM_MUSCALE_NCOL values, NaN where a law
 * has no number), the reasons and left-out points as comments to W (a
 * writer not opened, {0}, takes none). */
jam_status jam_muscale_fit(const jam_muscale_series *s, const jam_muscale_params *par,
                           jam_tsv_writer *w, double *row);

/* The whole table from ZERO to OUT (atomic; nothing left on error).
 * JAM_ERR_USAGE if large_mu_min is not below plateau_mu_min. */
jam_status jam_muscale_write(const char *zero, const jam_muscale_params *par, const char *out);

#endif
