/* scene.c — the parameter table drives parsing, range checks, --help,
 * provenance and the per-point stamps. */
#include "scene.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "parse_num.h"

typedef enum { T_INT, T_LONG, T_ULONG, T_DBL, T_ENUM, T_LIST } param_type;

typedef struct {
    const char *name;
    param_type type;
    size_t offset;
    const char *def;
    const char *unit;
    double min, max;
    int physics;            /* 1: changes a packing (goes into the stamp);
                             * 2: the same, but in the stamp only when not
                             * its default (a piece that is off by default
                             * leaves the stamps of scenes without it alone) */
    const char *choices;    /* T_ENUM: space-separated, index = value     */
    const char *doc;
} param_row;

#define OFF(f) offsetof(jam_scene, f)
static const param_row TABLE[] = {
    {"n", T_INT, OFF(n), "1000", "1", 2, 1e6, 1, NULL, "number of grains"},
    {"poly_shape", T_ENUM, OFF(poly_shape), "flat", "-", 0, 0, 1, "flat gaussian",
     "diameter distribution shape"},
    {"poly_width", T_DBL, OFF(poly_width), "0.2", "<d>", 0, 0.6, 1, NULL,
     "flat: half-width of the diameter band; gaussian: sigma (both over <d>)"},
    {"mass_model", T_ENUM, OFF(mass_model), "sphere", "-", 0, 0, 1, "sphere disk",
     "sphere: m=pi d^3/6, I=2/5 m R^2; disk: m=pi R^2, I=1/2 m R^2"},
    {"normal_law", T_ENUM, OFF(normal_law), "hertz", "-", 0, 0, 1, "hertz linear",
     "hertz: F=(2/3)sqrt(R*) delta^1.5 (E=1, nu=0); linear: F=k_n delta"},
    {"k_n", T_DBL, OFF(k_n), "1", "E<d>", 1e-12, 1e12, 1, NULL,
     "linear-spring normal stiffness (linear law only)"},
    {"kt_ratio", T_DBL, OFF(kt_ratio), "1", "1", 0, 10, 1, NULL,
     "tangential/normal stiffness k_t/k_n (1 = Mindlin at nu=0)"},
    {"mindlin_rescale", T_INT, OFF(mindlin_rescale), "1", "1", 0, 1, 1, NULL,
     "hertz: on unloading scale F_t by a/a_prev (no energy gain; LAMMPS mindlin_rescale/force)"},
    {"mu_roll", T_DBL, OFF(mu_roll), "0", "1", 0, 1e12, 2, NULL,
     "rolling friction: contact torque capped at mu_roll R* F_n (elastic-plastic rolling spring; 0 = none; only where mu > 0)"},
    {"kr_ratio", T_DBL, OFF(kr_ratio), "1", "1", 1e-6, 10, 2, NULL,
     "rolling spring stiffness k_r / (k R*^2), k the normal stiffness (mu_roll > 0 only)"},
    {"damp_initial", T_DBL, OFF(damp_initial), "0.1", "1/t_c", 0, 10, 1, NULL,
     "global viscous drag gamma*t_c while the packing forms (default: one drag throughout)"},
    {"damp_final", T_DBL, OFF(damp_final), "0.1", "1/t_c", 0, 10, 1, NULL,
     "global viscous drag gamma*t_c in the last (quench) stage"},
    {"damp_switch_ke", T_DBL, OFF(damp_switch_ke), "0.1", "p", 0, 1e6, 1, NULL,
     "switch to damp_final once KE/N < damp_switch_ke * p_target"},
    {"damp_contact", T_DBL, OFF(damp_contact), "0", "1", 0, 10, 1, NULL,
     "normal/tangential contact dashpot damping ratio (0 = none)"},
    {"settle_hold", T_LONG, OFF(settle_hold), "0", "steps", 0, 1e9, 1, NULL,
     "settling stage: from the quench stage, switch to damp_settle once |p/p_t - 1| < tol_pressure has held this many steps (0 = never)"},
    {"damp_settle", T_DBL, OFF(damp_settle), "0.1", "1/t_c", 0, 10, 1, NULL,
     "global viscous drag gamma*t_c in the settling stage (settle_hold > 0)"},
    {"settle_contact", T_DBL, OFF(settle_contact), "0", "1", 0, 10, 1, NULL,
     "contact dashpot damping ratio in the settling stage (0 = damp_contact throughout)"},
    {"drag_off", T_INT, OFF(drag_off), "0", "1", 0, 1, 1, NULL,
     "1: once the stopping rule holds, switch the global drag off and run until it holds again (contact dashpots only; Somfai et al. 2007)"},
    {"omega0", T_DBL, OFF(omega0), "0.06", "1/t0", 1e-6, 10, 1, NULL,
     "radius controller: rs''=-4 w0 rs' - w0^2 (p/p_t - 1) rs"},
    {"controller_dt", T_DBL, OFF(controller_dt), "1", "1", 0.01, 1.9, 1, NULL,
     "time step bound: Omega_c dt <= this, Omega_c the controller's own frequency (unstable above 2)"},
    {"phi_init", T_DBL, OFF(phi_init), "0.3", "1", 0.01, 0.7, 1, NULL,
     "packing fraction of the random dilute start"},
    {"phi_guess", T_DBL, OFF(phi_guess), "0.8", "1", 0.3, 0.95, 1, NULL,
     "expected jammed fraction: sets the box so that the final rescale is near 1"},
    {"v_init", T_DBL, OFF(v_init), "1e-3", "sqrt(E/rho)", 0, 1, 1, NULL,
     "rms initial velocity per component of the dilute gas"},
    {"dt_fraction", T_DBL, OFF(dt_fraction), "0.02", "1", 1e-4, 0.15, 1, NULL,
     "time step as a fraction of the shortest contact period (0.2 heated dense frictionless packings)"},
    {"skin", T_DBL, OFF(skin), "0.1", "<d>", 0.01, 2, 0, NULL,
     "Verlet-list skin (cost only: results do not depend on it)"},
    {"tol_pressure", T_DBL, OFF(tol_pressure), "1e-4", "1", 1e-12, 1, 1, NULL,
     "stop: |p/p_t - 1| below this"},
    {"tol_force", T_DBL, OFF(tol_force), "1e-5", "F_mean", 1e-14, 1, 1, NULL,
     "stop: max net force/F_mean and torque/(F_mean <R>) below this"},
    {"tol_ke", T_DBL, OFF(tol_ke), "1e-10", "F_mean delta", 1e-20, 1, 1, NULL,
     "stop: KE per grain / (F_mean delta_mean) below this"},
    {"tol_rs", T_DBL, OFF(tol_rs), "1e-9", "1/t0", 1e-16, 1, 1, NULL,
     "stop: |rs'|/rs below this"},
    {"stop_rule", T_ENUM, OFF(stop_rule), "forces", "-", 0, 0, 1, "forces accel",
     "forces: tol_force, tol_ke, tol_rs and an unchanged contact list; accel: every grain's acceleration below tol_accel (Somfai et al. 2005); both with tol_pressure"},
    {"tol_accel", T_DBL, OFF(tol_accel), "1e-10", "E/(rho<d>)", 1e-20, 1, 1, NULL,
     "stop (accel): max over grains of |a| and R|alpha|, drag included"},
    {"hold_steps", T_LONG, OFF(hold_steps), "10000", "steps", 1, 1e9, 1, NULL,
     "stop: all criteria (and an unchanged contact list) hold this many steps"},
    {"max_steps", T_LONG, OFF(max_steps), "20000000", "steps", 1, 1e12, 1, NULL,
     "cap: a run that reaches it is written as not converged"},
    {"checkpoint_every", T_LONG, OFF(checkpoint_every), "200000", "steps", 0, 1e12, 0, NULL,
     "steps between checkpoints (0 = only on SIGINT/SIGTERM)"},
    {"seed", T_ULONG, OFF(seed), "20070101", "-", 0, 1.8e19, 1, NULL,
     "scene seed; each packing's seed hashes (seed, mu, p, realization)"},
    {"realizations", T_INT, OFF(realizations), "3", "1", 1, 10000, 0, NULL,
     "packings per (mu, p) point"},
    {"mu_list", T_LIST, OFF(mu_list), "", "1", 0, 1e12, 0, NULL,
     "friction coefficients of the grid (0 = frictionless)"},
    {"p_list", T_LIST, OFF(p_list), "", "E<d>", 1e-12, 1, 0, NULL,
     "target pressures p/(E<d>) of the grid"},
    {"extrapolate_p_max", T_DBL, OFF(extrapolate_p_max), "1", "E<d>", 1e-12, 1, 0, NULL,
     "analysis: only pressures <= this are candidates of the p -> 0 range rule (default: all; no shipped scene sets it)"},
};
#define NROWS ((int)(sizeof TABLE / sizeof *TABLE))

static const param_row *find_row(const char *key)
{
    for (int k = 0; k < NROWS; k++)
        if (strcmp(TABLE[k].name, key) == 0)
            return &TABLE[k];
    return NULL;
}

static jam_status set_row(jam_scene *s, const param_row *r, const char *value)
{
    char *base = (char *)s + r->offset;
    double v;
    if (r->type == T_ENUM) {
        char buf[128];
        snprintf(buf, sizeof buf, "%s", r->choices);
        int idx = 0;
        for (char *tok = strtok(buf, " "); tok; tok = strtok(NULL, " "), idx++)
            if (strcmp(tok, value) == 0) {
                *(int *)base = idx;
                return JAM_OK;
            }
        return JAM_FAIL(JAM_ERR_INPUT, "key '%s': '%s' is not one of: %s", r->name,
                        value, r->choices);
    }
    if (r->type == T_LIST) {
        int is_mu = r->offset == OFF(mu_list);
        double *list = is_mu ? s->mu_list : s->p_list;
        char(*text)[32] = is_mu ? s->mu_text : s->p_text;
        int *count = is_mu ? &s->n_mu : &s->n_p;
        char buf[4096];
        snprintf(buf, sizeof buf, "%s", value);
        *count = 0;
        for (char *tok = strtok(buf, " \t,"); tok; tok = strtok(NULL, " \t,")) {
            if (*count >= JAM_MAX_GRID)
                return JAM_FAIL(JAM_ERR_INPUT, "key '%s': more than %d values",
                                r->name, JAM_MAX_GRID);
            if (!jam_parse_double(tok, &v) || v < r->min || v > r->max ||
                strlen(tok) >= sizeof text[0])
                return JAM_FAIL(JAM_ERR_INPUT,
                                "key '%s': value '%s' is not a number in [%g, %g]",
                                r->name, tok, r->min, r->max);
            for (int k = 0; k < *count; k++)
                if (list[k] == v)
                    return JAM_FAIL(JAM_ERR_INPUT, "key '%s': value '%s' repeated",
                                    r->name, tok);
            list[*count] = v;
            snprintf(text[*count], sizeof text[0], "%s", tok);
            (*count)++;
        }
        return JAM_OK;
    }
    if (!jam_parse_double(value, &v))
        return JAM_FAIL(JAM_ERR_INPUT, "key '%s': '%s' is not a number", r->name, value);
    if (v < r->min || v > r->max)
        return JAM_FAIL(JAM_ERR_INPUT, "key '%s': %s is out of range [%g, %g]",
                        r->name, value, r->min, r->max);
    if (r->type != T_DBL && v != floor(v))
        return JAM_FAIL(JAM_ERR_INPUT, "key '%s': %s is not an integer", r->name, value);
    switch (r->type) {
    case T_INT: *(int *)base = (int)v; break;
    case T_LONG: *(long *)base = (long)v; break;
    case T_ULONG: {
        /* all digits: exact up to 2^64; otherwise (e.g. 2.385e6) the checked
         * double, exact below 2^53 */
        size_t nd = strspn(value, "0123456789");
        if (value[nd] == '\0' || isspace((unsigned char)value[nd]))
            *(unsigned long *)base = strtoul(value, NULL, 10);
        else if (v < 9007199254740992.0)
            *(unsigned long *)base = (unsigned long)v;
        else
            return JAM_FAIL(JAM_ERR_INPUT, "key '%s': %s: write integers above 2^53 in digits",
                            r->name, value);
        break;
    }
    case T_DBL: *(double *)base = v; break;
    default: break;
    }
    return JAM_OK;
}

jam_status jam_scene_set(jam_scene *s, const char *key, const char *value)
{
    const param_row *r = find_row(key);
    if (!r)
        return JAM_FAIL(JAM_ERR_INPUT, "unknown key '%s' (see jam_simulate --help-scene)", key);
    return set_row(s, r, value);
}

jam_status jam_scene_number(const jam_scene *s, const char *key, double *v)
{
    if (strcmp(key, "mu") == 0 || strcmp(key, "p_target") == 0) {
        *v = key[0] == 'm' ? s->mu : s->p_target;
        return JAM_OK;
    }
    const param_row *r = find_row(key);
    if (!r || r->type == T_LIST)
        return JAM_FAIL(JAM_ERR_INPUT, "'%s' is not a numeric scene key", key);
    const char *base = (const char *)s + r->offset;
    switch (r->type) {
    case T_INT: case T_ENUM: *v = *(const int *)base; break;
    case T_LONG: *v = (double)*(const long *)base; break;
    case T_ULONG: *v = (double)*(const unsigned long *)base; break;
    default: *v = *(const double *)base; break;
    }
    return JAM_OK;
}

jam_status jam_scene_parse_arg(const char *option, const char *key, const char *text,
                               double *v)
{
    int is_index = strcmp(key, "realization") == 0;
    const char *row_key = is_index ? "realizations"
                          : strcmp(key, "mu") == 0 ? "mu_list"
                          : strcmp(key, "p") == 0  ? "p_list"
                                                   : key;
    const param_row *r = find_row(row_key);
    if (!r || r->type == T_ENUM)   /* a caller's mistake, not the user's */
        return JAM_FAIL(JAM_ERR_USAGE, "%s: '%s' is not a numeric scene quantity", option, key);
    /* an index runs from 0 to the largest count minus one */
    double lo = is_index ? 0 : r->min, hi = is_index ? r->max - 1 : r->max;
    int integer = r->type != T_DBL && r->type != T_LIST;
    char why[64];
    if (is_index)
        snprintf(why, sizeof why, "a packing index");
    else if (r->type == T_LIST)
        snprintf(why, sizeof why, "the range of %s", row_key);
    else
        snprintf(why, sizeof why, "the range of scene key %s", row_key);
    if (!jam_parse_double(text, v) || *v < lo || *v > hi || (integer && *v != floor(*v)))
        return JAM_FAIL(JAM_ERR_INPUT, "%s '%s': not %s in [%g, %g] (%s)", option, text,
                        integer ? "an integer" : "a number", lo, hi, why);
    return JAM_OK;
}

void jam_scene_defaults(jam_scene *s)
{
    memset(s, 0, sizeof *s);
    for (int k = 0; k < NROWS; k++)
        if (TABLE[k].type != T_LIST)
            set_row(s, &TABLE[k], TABLE[k].def);
    snprintf(s->name, sizeof s->name, "unnamed");
}

static char *trim(char *p)
{
    while (isspace((unsigned char)*p))
        p++;
    char *e = p + strlen(p);
    while (e > p && isspace((unsigned char)e[-1]))
        *--e = '\0';
    return p;
}

/* One "key = value" assignment; names the file and line on error.  With
 * set_at (the line each key was given on, 0 if not yet), a key given again
 * is an error naming both lines: the last one winning silently would hide a
 * typo or a forgotten line, and override lines vary a key per point. */
static jam_status assign(jam_scene *s, const char *path, int lineno, char *text, int *set_at)
{
    char *eq = strchr(text, '=');
    if (!eq)
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%d: expected 'key = value', got '%s'",
                        path, lineno, text);
    *eq = '\0';
    char *key = trim(text), *val = trim(eq + 1);
    if (!*key || !*val)
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%d: empty key or value", path, lineno);
    jam_status st = jam_scene_set(s, key, val);
    if (st) {
        char msg[900];
        snprintf(msg, sizeof msg, "%s", jam_last_error());
        return JAM_FAIL(st, "%s:%d: %s", path, lineno, msg);
    }
    if (set_at) {
        const long k = find_row(key) - TABLE;
        if (set_at[k])
            return JAM_FAIL(JAM_ERR_INPUT,
                            "%s:%d: key '%s' given twice (first on line %d); a scene gives "
                            "each key once ('override MU P %s = ...' varies it per point)",
                            path, lineno, key, set_at[k], key);
        set_at[k] = lineno;
    }
    return JAM_OK;
}

/* The override lines for the point being loaded, applied after every base
 * line, so that a base line further down cannot undo an override. */
enum { MAX_OVERRIDES = 32 };
typedef struct {
    int want;                   /* a point was asked for */
    double mu, p;               /* ... this one */
    int n, line[MAX_OVERRIDES];
    char (*text)[512];
} point_overrides;

/* An 'override MU P key = value' line (rest: what follows the word):
 * checked whatever its point, kept when it is the one asked for. */
static jam_status override_line(const jam_scene *s, const char *path, int lineno,
                                const char *rest, point_overrides *o)
{
    char mus[64], ps[64];
    int used = 0;
    double omu, op;
    if (sscanf(rest, "%63s %63s %n", mus, ps, &used) != 2 || !jam_parse_double(mus, &omu) ||
        !jam_parse_double(ps, &op))
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%d: expected 'override MU P key = value'", path,
                        lineno);
    char text[512], probe_text[512];
    snprintf(text, sizeof text, "%s", rest + used);  /* assign() cuts its input */
    snprintf(probe_text, sizeof probe_text, "%s", rest + used);
    jam_scene probe = *s;   /* check the assignment even if not ours */
    jam_status st = assign(&probe, path, lineno, probe_text, NULL);
    if (st || !(o->want && omu == o->mu && op == o->p))
        return st;
    if (o->n == MAX_OVERRIDES)
        return JAM_FAIL(JAM_ERR_INPUT, "%s:%d: more than %d overrides for one point", path,
                        lineno, MAX_OVERRIDES);
    o->line[o->n] = lineno;
    snprintf(o->text[o->n++], sizeof o->text[0], "%s", text);
    return JAM_OK;
}

/* The scene's name: its file name without folder and extension. */
static void name_from_path(jam_scene *s, const char *path)
{
    const char *base = strrchr(path, '/');
    snprintf(s->name, sizeof s->name, "%s", base ? base + 1 : path);
    char *dot = strrchr(s->name, '.');
    if (dot)
        *dot = '\0';
}

jam_status jam_scene_load(const char *path, jam_scene *s, const char *point_mu,
                          const char *point_p)
{
    jam_scene_defaults(s);
    FILE *f = fopen(path, "r");
    if (!f)
        return JAM_FAIL(JAM_ERR_IO, "%s: cannot open scene file: %s", path, strerror(errno));
    name_from_path(s, path);
    char line[8192];
    int lineno = 0, n_lines = 0;
    jam_status st = JAM_OK;
    static _Thread_local char over_text[MAX_OVERRIDES][512];
    point_overrides o = {.want = point_mu && point_p, .text = over_text};
    int set_at[NROWS] = {0};
    if (o.want && ((st = jam_scene_parse_arg("point mu", "mu", point_mu, &o.mu)) ||
                   (st = jam_scene_parse_arg("point p", "p", point_p, &o.p)))) {
        fclose(f);
        return st;
    }
    while (fgets(line, sizeof line, f)) {
        lineno++;
        if (!strchr(line, '\n') && !feof(f)) {
            st = JAM_FAIL(JAM_ERR_INPUT, "%s:%d: line too long", path, lineno);
            break;
        }
        char *hash = strchr(line, '#');
        if (hash)
            *hash = '\0';
        char *p = trim(line);
        if (!*p)
            continue;
        n_lines++;
        if (strncmp(p, "override", 8) == 0 && isspace((unsigned char)p[8]))
            st = override_line(s, path, lineno, p + 8, &o);
        else
            st = assign(s, path, lineno, p, set_at);
        if (st)
            break;
    }
    if (!st && ferror(f))
        st = JAM_FAIL(JAM_ERR_IO, "%s: read error", path);
    /* An empty file (a failed copy, a wrong path to a blank file) would
     * otherwise run every default: it is refused, not guessed at. */
    if (!st && n_lines == 0)
        st = JAM_FAIL(JAM_ERR_INPUT,
                      "%s: no 'key = value' line (the file is empty or only comments)", path);
    fclose(f);
    for (int k = 0; k < o.n && !st; k++)
        st = assign(s, path, o.line[k], o.text[k], NULL);
    if (!st)
        st = jam_scene_validate(s);
    if (!st && o.want) {
        s->mu = o.mu;
        s->p_target = o.p;
    }
    return st;
}

jam_status jam_scene_validate(const jam_scene *s)
{
    if (s->poly_shape == JAM_POLY_FLAT && s->poly_width >= 1)
        return JAM_FAIL(JAM_ERR_INPUT, "poly_width %g >= 1 gives non-positive diameters",
                        s->poly_width);
    if (s->phi_init >= s->phi_guess)
        return JAM_FAIL(JAM_ERR_INPUT, "phi_init %g must be below phi_guess %g",
                        s->phi_init, s->phi_guess);
    if (s->damp_final <= 0 && s->damp_initial <= 0 && s->damp_contact <= 0)
        return JAM_FAIL(JAM_ERR_INPUT, "all damping is zero: a packing can never come to rest");
    if (s->settle_hold > 0 && s->damp_settle <= 0 && s->damp_contact <= 0 &&
        s->settle_contact <= 0)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "settle_hold %ld with damp_settle 0 and no contact damping: a packing can never come to rest",
                        s->settle_hold);
    if (s->drag_off && s->damp_contact <= 0)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "drag_off 1 with damp_contact 0: without the drag nothing damps the grains");
    if (s->drag_off && s->stop_rule != JAM_STOP_ACCEL)
        return JAM_FAIL(JAM_ERR_INPUT,
                        "drag_off 1 needs stop_rule accel: without the drag a rattler keeps its speed, and the forces rule's kinetic-energy test never holds");
    if (s->drag_off && s->settle_hold > 0)
        return JAM_FAIL(JAM_ERR_INPUT, "drag_off 1 and settle_hold %ld: choose one last stage",
                        s->settle_hold);
    return JAM_OK;
}

static void format_row(char *buf, size_t size, const jam_scene *s, const param_row *r)
{
    const char *base = (const char *)s + r->offset;
    switch (r->type) {
    case T_INT: snprintf(buf, size, "%d", *(const int *)base); break;
    case T_LONG: snprintf(buf, size, "%ld", *(const long *)base); break;
    case T_ULONG: snprintf(buf, size, "%lu", *(const unsigned long *)base); break;
    case T_DBL: snprintf(buf, size, "%.17g", *(const double *)base); break;
    case T_ENUM: {
        char tmp[128];
        snprintf(tmp, sizeof tmp, "%s", r->choices);
        int idx = *(const int *)base, k = 0;
        buf[0] = '\0';
        for (char *tok = strtok(tmp, " "); tok; tok = strtok(NULL, " "), k++)
            if (k == idx)
                snprintf(buf, size, "%s", tok);
        break;
    }
    case T_LIST: {
        int is_mu = r->offset == OFF(mu_list);
        int n = is_mu ? s->n_mu : s->n_p;
        buf[0] = '\0';
        for (int k = 0; k < n; k++) {
            size_t len = strlen(buf);
            snprintf(buf + len, size - len, "%s%s", k ? " " : "",
                     is_mu ? s->mu_text[k] : s->p_text[k]);
        }
        break;
    }
    }
}

/* Row r of s holds its default value (as written). */
static int at_default(const jam_scene *s, const param_row *r)
{
    jam_scene d;
    char now[4096], def[4096];
    set_row(&d, r, r->def);
    format_row(now, sizeof now, s, r);
    format_row(def, sizeof def, &d, r);
    return strcmp(now, def) == 0;
}

void jam_scene_write_physics(FILE *f, const jam_scene *s)
{
    char buf[4096];
    for (int k = 0; k < NROWS; k++) {
        if (!TABLE[k].physics || (TABLE[k].physics == 2 && at_default(s, &TABLE[k])))
            continue;
        format_row(buf, sizeof buf, s, &TABLE[k]);
        fprintf(f, "%s = %s\n", TABLE[k].name, buf);
    }
    fprintf(f, "mu = %.17g\np_target = %.17g\n", s->mu, s->p_target);
}

jam_status jam_scene_each_value(const jam_scene *s, jam_scene_put_fn put, void *ctx)
{
    char buf[4096];
    jam_status st = put(ctx, "scene", s->name);
    for (int k = 0; k < NROWS && !st; k++) {
        format_row(buf, sizeof buf, s, &TABLE[k]);
        st = put(ctx, TABLE[k].name, buf);
    }
    if (!st) {
        snprintf(buf, sizeof buf, "%.17g", s->mu);
        st = put(ctx, "mu", buf);
    }
    if (!st) {
        snprintf(buf, sizeof buf, "%.17g", s->p_target);
        st = put(ctx, "p_target", buf);
    }
    return st;
}

void jam_scene_print_help(FILE *f)
{
    fprintf(f, "Scene keys (key = value; '#' comments; 'override MU P key = value'):\n");
    for (int k = 0; k < NROWS; k++) {
        const param_row *r = &TABLE[k];
        char range[96];
        if (r->type == T_ENUM)
            snprintf(range, sizeof range, "{%s}", r->choices);
        else
            snprintf(range, sizeof range, "[%g, %g]", r->min, r->max);
        fprintf(f, "  %-17s default %-9s unit %-12s %-22s %s%s\n", r->name,
                *r->def ? r->def : "(none)", r->unit, range, r->doc,
                r->physics ? "" : " [no physics]");
    }
}

/* splitmix64: a well-mixed 64-bit hash step; the seed depends on the values
 * of mu and p (not their index), so adding grid points leaves others alone. */
static uint64_t mix(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

unsigned long jam_scene_point_seed(const jam_scene *s, double mu, double p, int r)
{
    uint64_t bm, bp;
    memcpy(&bm, &mu, sizeof bm);
    memcpy(&bp, &p, sizeof bp);
    uint64_t h = mix((uint64_t)s->seed);
    h = mix(h ^ bm);
    h = mix(h ^ bp);
    h = mix(h ^ (uint64_t)r);
    return (unsigned long)(h & 0xffffffffUL);   /* mt19937 takes 32 bits */
}
