# docs_fmt.awk — the number formats of the docs' tables, shared by the
# renderers of `make docs` (pipeline/study_docs.sh, pipeline/protocol_docs.sh,
# pipeline/verify_table.sh, verify_compare.sh, points_docs.sh, first_hour_docs.sh,
# scene_cost_docs.sh): mean ± s.e., signed differences, powers of ten as 10⁻³;
# the head of a cost table.  The caller's
# program sets c[name] = column index from the header row, `file` and `tool`
# (the renderer's name, for messages).
function need(names,    n, k, i) {
    n = split(names, k, " ")
    for (i = 1; i <= n; i++) if (!(k[i] in c)) {
        print tool ": " file ": no column " k[i] > "/dev/stderr"; bad = 1; exit 3 }
}
function v(name) { return $c[name] }
# a power of ten as 10⁻³, anything else as %g
function num(x,    e, r, s, sup, d, i, out) {
    if (x <= 0 || (x >= 0.01 && x < 1000)) return sprintf("%g", x)
    e = log(x) / log(10); r = int(e + (e < 0 ? -0.5 : 0.5))
    if (e - r > 1e-9 || r - e > 1e-9) return sprintf("%g", x)
    s = sprintf("%d", r)
    split("⁰ ¹ ² ³ ⁴ ⁵ ⁶ ⁷ ⁸ ⁹", sup, " "); out = "10"
    for (i = 1; i <= length(s); i++) { d = substr(s, i, 1); out = out (d == "-" ? "⁻" : sup[d + 1]) }
    return out
}
function pm(x, se, f) {   # mean ± s.e. with format f; the mean alone without an s.e.
    if (x == "nan") return "—"
    if (se == "nan") return minus(sprintf(f, x))
    if (x + 0 == 0 && se + 0 == 0) return "0"
    return minus(sprintf(f " ± " f, x, se))
}
# a measured value ± its error as the verdict and points tables show it:
# 4 and 2 significant digits, an ASCII '-' (as verify.txt prints it)
function g4pm(x, e) { return sprintf("%.4g ± %.2g", x, e) }
function minus(s) { gsub(/-/, "−", s); return s }
function dpm(x, se, f,    m) {   # a signed difference ± s.e.; no sign where it rounds to zero
    if (x == "nan") return "—"
    if (x + 0 == 0 && se + 0 == 0) return "0"
    m = sprintf(f, x < 0 ? -x : x)
    return minus((m ~ /^[0.]*$/ ? "" : x < 0 ? "-" : "+") m " ± " sprintf(f, se))
}
function conv(s) { return v("n_dropped") > 0 ? s " (" v("n_real") " of " v("n_real") + v("n_dropped") ")" : s }
# the head lines of a jam_plan --actual table (a cost.tsv), called on each of
# its lines: the scene's name (cost_scene), the packings finished and in all
# (cost_done, cost_total), their CPU and the plan's prediction for them and
# for all (cost_cpu, cost_pred_done, cost_pred_total, in s).  cost_head_ok()
# says whether every one was found.
function cost_head(    w) {
    if (/^# scene: /) { cost_scene = $0; sub(/^# scene: /, "", cost_scene); sub(/^.*\//, "", cost_scene); sub(/\.scene$/, "", cost_scene) }
    else if (/^# done: /) { split($0, w, " "); cost_done = w[3]; cost_total = w[5] }
    else if (/^# cpu_done_s: /) { split($0, w, " "); cost_cpu = w[3] }
    else if (/^# pred_done_s: /) { split($0, w, " "); cost_pred_done = w[3] }
    else if (/^# pred_total_s: /) { split($0, w, " "); cost_pred_total = w[3] }
}
function cost_head_ok() {
    return cost_scene != "" && cost_done != "" && cost_cpu != "" && cost_pred_done != "" && cost_pred_total != ""
}
function cost_head_reset() { cost_scene = cost_done = cost_total = cost_cpu = cost_pred_done = cost_pred_total = "" }
