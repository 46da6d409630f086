# synth.sh — sourced by tests/e2e/figures.sh and verify.sh.
#
# synth DIR [PLIST] [NMU]: write small synthetic tables in the layouts of
# docs/FORMATS.md into DIR: points.tsv, zero.tsv, muscale.tsv, and for
# mu = 10^0, 10^-0.5, ..., 10^-3 the C(m) tables cm_J.tsv and scatter tables
# sc_J.tsv (J = 0..6, mu = 10^(-J/2)).  PLIST: the pressures (default the
# paper's six); NMU: number of mu = 10^-3, 10^-2.5, ... (default 13, up to
# 10^3).  The numbers follow the paper's trends (z from about 4 to 3,
# phi_+R from 0.8395 to 0.758, exponents 0.70, 0.77, 0.91, 1.7, p^{1/3} and
# p^{2/3} scaling) so that every target of paper_targets/targets.tsv passes.
synth() {
    local d=$1 plist=${2:-"4e-3 5e-4 2e-4 5e-5 2e-5 5e-6"} nmu=${3:-13}
    mkdir -p "$d"
    awk -v d="$d" -v plist="$plist" -v nmu="$nmu" '
    function nz(i, a) { return a * sin(12.9898 * i + 78.233) }   # deterministic "noise"
    function hdr(f, s) { print "# tool: synthetic test data" > f; print s > f }
    BEGIN {
        OFS = "\t"; np = split(plist, P, " ")
        X = "z n_m phi_pR phi_mR rattler_fraction pressure"; nx = split(X, XN, " ")
        h = "mu\tp_target\tn_real\tn_dropped"
        for (k = 1; k <= nx; k++) h = h "\t" XN[k] "\t" XN[k] "_se\t" XN[k] "_lo\t" XN[k] "_hi"
        hdr(d "/points.tsv", h)
        # the distance to the line by every counting rule too (synthetic: all equal to dml);
        # X0 is X_0 where X ends in a digit (FORMATS.md section 5)
        h = "mu\tn_p"; ny = split("z n_m phi_pR phi_mR dml dml_e1e-8 dml_e1e-4 dml_e1e-2 dml_e3e-2 dml_jump", Y, " ")
        for (k = 1; k <= ny; k++) { y = Y[k]; y0 = y (y ~ /[0-9]$/ ? "_0" : "0")
            h = h "\t" y0 "\t" y0 "_se\t" y0 "_se_fit\t" y0 "_se_boot\t" y "_amp\t" y "_amp_se\t" y "_beta\t" y "_np\t" y "_p_hi\t" y "_dof\t" y "_lof_p\t" y "_fit\t" y "_beta_free\t" y "_beta_free_se" }
        hdr(d "/zero.tsv", h)
        i = 0
        for (j = 0; j < nmu; j++) {
            mu = 10 ^ (-3 + 0.5 * j)
            s = exp(-mu ^ 0.7); sp = exp(-mu ^ 0.77)
            z0 = 3.0 + 0.975 * s + 0.1 * mu ^ (-0.6) / (1 + mu ^ (-2)); nm0 = (z0 - 3) * 0.98
            f0 = 0.758 + 0.0815 * sp + 0.01 * mu ^ (-0.35) / (1 + mu ^ (-2)); rf = 0.04 + 0.08 * (1 - s); g0 = f0 * (1 - rf)
            for (q = 1; q <= np; q++) {
                p = P[q]; t = p ^ (1/3); i++
                v["z"] = z0 + 3.2 * t + nz(i, 0.004);          e["z"] = 0.006
                v["n_m"] = nm0 * (1 - 1.5 * t) + nz(i+1, 0.004); e["n_m"] = 0.006
                v["phi_pR"] = f0 + 0.9 * t * t + nz(i+2, 0.0003); e["phi_pR"] = 0.0004
                v["phi_mR"] = g0 + 0.25 * t + nz(i+3, 0.0003);  e["phi_mR"] = 0.0004
                v["rattler_fraction"] = rf * (1 - 2 * t);       e["rattler_fraction"] = 0.002
                v["pressure"] = p * (1 + nz(i+4, 1e-5));        e["pressure"] = p * 1e-5
                line = mu OFS p OFS 30 OFS 0
                for (k = 1; k <= nx; k++) { x = XN[k]
                    line = line OFS v[x] OFS e[x] OFS v[x] - 2*e[x] OFS v[x] + 2*e[x] }
                print line > (d "/points.tsv")
            }
            A["z"] = z0; A["n_m"] = nm0; A["phi_pR"] = f0; A["phi_mR"] = g0; A["dml"] = z0 - 3 - nm0
            M["z"] = 3.2; M["n_m"] = -1.5 * nm0; M["phi_pR"] = 0.9; M["phi_mR"] = 0.25; M["dml"] = 3.2 + 1.5 * nm0
            B["z"] = 1/3; B["n_m"] = 1/3; B["phi_pR"] = 2/3; B["phi_mR"] = 1/3; B["dml"] = 1/3
            E["z"] = 0.005; E["n_m"] = 0.005; E["phi_pR"] = 0.0003; E["phi_mR"] = 0.0003; E["dml"] = 0.007
            for (k = 6; k <= ny; k++) { A[Y[k]] = A["dml"]; M[Y[k]] = M["dml"]; B[Y[k]] = B["dml"]; E[Y[k]] = E["dml"] }
            line = mu OFS np
            for (k = 1; k <= ny; k++) { y = Y[k]
                line = line OFS A[y] OFS E[y] OFS E[y] OFS 0.8 * E[y] OFS M[y] OFS 0.05 * (M[y] < 0 ? -M[y] : M[y]) \
                       OFS B[y] OFS np OFS P[1] OFS 30 * np - 2 OFS 0.5 OFS 1 OFS B[y] + nz(j + 7*k, 0.03) OFS 0.04 }
            print line > (d "/zero.tsv")
        }
        hdr(d "/muscale.tsv", "z00\tz00_se\ta\ta_se\ta_chi2dof\tphi00\tphi00_se\tb\tb_se\tb_chi2dof\tc\tc_se\tc_chi2dof\tzinf\tzinf_se\tphiinf\tphiinf_se\te\te_se\te_chi2dof\tsmall_mu_max\tlarge_mu_min\tc_mu_max\tplateau_mu_min\ta_amp\ta_amp_se\tb_amp\tb_amp_se\tc_amp\tc_amp_se\te_amp\te_amp_se\ta_fit\tb_fit\tc_fit\tinf_fit\te_fit")
        print 3.975, 0.008, 0.70, 0.04, 1.1, 0.8395, 0.0003, 0.77, 0.05, 0.9, 0.91, 0.05, 1.2, \
              3.00, 0.008, 0.758, 0.004, 1.7, 0.12, 1.0, 0.1, 1, 1, 100, \
              0.975, 0.05, 0.0815, 0.005, 9.5, 0.5, 267, 20, 1, 1, 1, 1, 1 > (d "/muscale.tsv")
        # C(m) and scatter for mu = 10^0 ... 10^-3 at p = 2e-5
        srand(12345)
        for (j = 0; j <= 6; j++) {
            mu = 10 ^ (-0.5 * j); s = exp(-mu ^ 0.7); fm = 0.5 * s
            f = sprintf("%s/cm_%d.tsv", d, j); hdr(f, "m\tC\tP")
            for (k = 0; k <= 100; k++) { m = k / 100
                print m, (k < 100 ? (1 - fm) * m : 1), (k < 100 ? 1 - fm : 100 * fm) > f }
            f = sprintf("%s/sc_%d.tsv", d, j); hdr(f, "fn\tft_mu")
            for (k = 0; k < 2000; k++) {
                fn = -log(1 - rand()) * (0.6 + 0.4 * rand())
                ft = (rand() < fm) ? (rand() < 0.5 ? -fn : fn) : fn * (2 * rand() - 1) * (0.3 + 0.7 * rand())
                print fn, ft > f }
        }
    }'
}
