/* Commands that change settings: set, get, material, thickness, stiffness, model, preset,
 * initial. Each builds a new config and applies it whole, or reports why not. */
#include "cmd_settings.h"
#include "fingerbench/lang/spring_export.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/params.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static const fb_param *find_param(fb_call *c, int i, fb_error *err)
{
    if (call_need(c, i, "a parameter name (`help set` lists them)", err))
        return NULL;
    const fb_param *p = params_find(c->words->word[i]);
    if (p)
        return p;
    c->bad_word = i;
    char shown[96];
    str_printable(c->words->word[i], shown, sizeof shown);
    const char *close = params_closest(c->words->word[i]);
    if (close)
        fb_fail(err, "no parameter '%s' (did you mean '%s'?)", shown, close);
    else
        fb_fail(err, "no parameter '%s' (`help set` lists them)", shown);
    return NULL;
}

/* Sets parameter p from words[i] (and a unit word after it), applying the result. */
static int set_from_words(fb_session *s, fb_call *c, const fb_param *p, int i, fb_error *err)
{
    if (call_need(c, i, "a value", err))
        return -1;
    const fb_words *w = c->words;
    const char *unit = i + 1 < w->count && unit_is_known(w->word[i + 1]) ? w->word[i + 1] : NULL;
    if (call_end(c, i + (unit ? 2 : 1), err))
        return -1;
    fb_config cfg = *session_config(s);
    c->bad_word = i;
    if (params_set_text(&cfg, p, w->word[i], unit, &s->materials, err))
        return -1;
    return session_apply_config(s, &cfg, err);
}

int cmd_set(fb_session *s, fb_call *c, fb_error *err)
{
    const fb_param *p = find_param(c, 1, err);
    return p ? set_from_words(s, c, p, 2, err) : -1;
}

int cmd_get(fb_session *s, fb_call *c, fb_error *err)
{
    const fb_param *p = find_param(c, 1, err);
    if (!p || call_end(c, 2, err))
        return -1;
    char value[64], range[96];
    params_format(session_config(s), p, value, sizeof value);
    if (p->kind == FB_PARAM_NUMBER) {
        params_format_range(p, range, sizeof range);
        session_printf(s, "%s = %s  (valid %s; %s)", p->name, value, range, p->source);
    } else {
        session_printf(s, "%s = %s  (%s)", p->name, value, p->source);
    }
    const fb_config *cfg = session_config(s);
    int joint = p->name[1] - '1';
    if (p->name[0] == 'k' && joint >= 0 && joint < 3 && !p->name[2] &&
        cfg->stiffness_source[joint] == FB_STIFFNESS_GEOMETRY) {
        char geometry[200];
        spring_describe_geometry(cfg, joint, geometry, sizeof geometry);
        session_printf(s, "  joint %d's spiral: %s", joint + 1, geometry);
    }
    return 0;
}

/* The key of a `material define` word KEY=VALUE: 0 E, 1 rho, 2 yield; -1 unknown. */
static int define_key(const char *w, const char *eq)
{
    static const char *const KEYS[] = {"E", "rho", "yield"};
    for (int k = 0; k < 3; k++)
        if ((size_t)(eq - w) == strlen(KEYS[k]) && strncasecmp(w, KEYS[k], strlen(KEYS[k])) == 0)
            return k;
    return -1;
}

static int material_define(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 2, "a name for the material", err))
        return -1;
    double value[3] = {NAN, NAN, NAN};
    const fb_dim dims[3] = {FB_DIM_MODULUS, FB_DIM_DENSITY, FB_DIM_MODULUS};
    for (int i = 3; i < c->words->count; i++) {
        const char *w = c->words->word[i];
        const char *eq = strchr(w, '=');
        c->bad_word = i;
        if (!eq)
            return fb_fail(err,
                           "material define: expected E=VALUE, rho=VALUE or yield=VALUE, "
                           "got '%s'",
                           w);
        int key = define_key(w, eq);
        if (key < 0)
            return fb_fail(err, "material define: known keys are E, rho and yield, not '%.*s'",
                           (int)(eq - w), w);
        if (unit_parse(eq + 1, NULL, dims[key], &value[key], err))
            return -1;
    }
    if (isnan(value[0]) || isnan(value[1])) {
        c->bad_word = c->words->count - 1;
        return fb_fail(err, "material define %s: give both E=... and rho=...", c->words->word[2]);
    }
    c->bad_word = 2;
    snprintf(c->key, sizeof c->key, "define %s", c->words->word[2]);
    return materials_define(&s->materials, c->words->word[2], value[0], value[1], value[2], err);
}

static void material_list(fb_session *s)
{
    for (int i = 0; i < s->materials.count; i++) {
        const fb_material *m = &s->materials.items[i];
        char yield[32] = "  yield ?     ";
        if (!isnan(m->yield_pa))
            snprintf(yield, sizeof yield, "  yield %3.0f MPa", m->yield_pa * 1e-6);
        session_printf(s, "%-8s E = %7.4g GPa  rho = %5.3g g/cm3%s  %s%s", m->name,
                       m->youngs_pa / 1e9, m->density_kgm3 / 1e3, yield, m->source,
                       strcmp(m->name, session_config(s)->material.name) == 0 ? "  (in use)" : "");
    }
}

int cmd_material(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a material name, `list` or `define`", err))
        return -1;
    const char *what = c->words->word[1];
    if (strcmp(what, "define") == 0)
        return material_define(s, c, err);
    if (strcmp(what, "list") == 0) {
        c->no_record = true;
        material_list(s);
        return call_end(c, 2, err);
    }
    return set_from_words(s, c, params_find("material"), 1, err);
}

/* "thickness 2 0.6mm" names a joint; "thickness 2 mm" is a value with its unit; a whole
 * number other than 1..3 before a value is a joint that does not exist. */
static int joint_word(fb_call *c, int i, int *joint, fb_error *err)
{
    const fb_words *w = c->words;
    *joint = 0;
    if (i + 1 >= w->count || unit_is_known(w->word[i + 1]))
        return 0;
    const char *j = w->word[i];
    char *end = NULL;
    strtol(j, &end, 10);
    if (end == j || *end)
        return 0;
    if (j[0] >= '1' && j[0] <= '3' && j[1] == '\0') {
        *joint = j[0] - '0';
        return 0;
    }
    c->bad_word = i;
    char shown[96];
    str_printable(j, shown, sizeof shown);
    return fb_fail(err, "%s: the joint must be 1..3 (MCP, PIP, DIP), not '%s'", w->word[0], shown);
}

int cmd_thickness(fb_session *s, fb_call *c, fb_error *err)
{
    int joint = 0;
    if (joint_word(c, 1, &joint, err))
        return -1;
    char name[16] = "thickness";
    if (joint) {
        snprintf(name, sizeof name, "t%d", joint);
        snprintf(c->key, sizeof c->key, "thickness %d", joint);
    }
    return set_from_words(s, c, params_find(name), joint ? 2 : 1, err);
}

/* `stiffness [J] geometry r0 R rout R turns N width W thickness T`: the spiral's dimensions
 * (each optional) for joint J, or all three; what `design ... apply` writes. */
static int geometry_words(fb_call *c, int *i, fb_config *cfg, int joint, fb_error *err)
{
    static const char *const NAMES[] = {"r0", "rout", "turns", "width", "thickness"};
    while (*i + 1 < c->words->count) {
        int at = *i + 1, k = 0;
        while (k < 5 && strcmp(c->words->word[at], NAMES[k]) != 0)
            k++;
        c->bad_word = at;
        if (k == 5)
            return fb_fail(err, "stiffness geometry: r0, rout, turns, width or thickness, not '%s'",
                           c->words->word[at]);
        const fb_param *p = params_find(k == 4 ? "t1" : NAMES[k]);
        double v = 0.0;
        *i = at + 1;
        if (call_need(c, *i, NAMES[k], err) ||
            call_value_in(c, i, p->dim, p->min_si, p->max_si, NAMES[k], &v, err))
            return -1;
        (*i)--;
        for (int j = 0; j < 3; j++) {
            if (joint && j != joint - 1)
                continue;
            fb_spiral *sp = &cfg->spiral[j];
            double *field[] = {&sp->inner_radius_m, &sp->outer_radius_m, &sp->turns, &sp->width_m,
                               &cfg->thickness_m[j]};
            *field[k] = v;
        }
    }
    return 0;
}

static int set_stiffness_source(fb_config *cfg, int joint, fb_stiffness_source src, double fixed,
                                const char *label)
{
    for (int i = 0; i < 3; i++) {
        if (joint && i != joint - 1)
            continue;
        cfg->stiffness_source[i] = src;
        if (src == FB_STIFFNESS_FIXED) {
            cfg->stiffness_fixed[i] = fixed;
            snprintf(cfg->stiffness_label[i], sizeof cfg->stiffness_label[i], "%s", label);
        }
    }
    return 0;
}

int cmd_stiffness(fb_session *s, fb_call *c, fb_error *err)
{
    int joint = 0;
    if (joint_word(c, 1, &joint, err))
        return -1;
    int i = joint ? 2 : 1;
    if (joint)
        snprintf(c->key, sizeof c->key, "stiffness %d", joint);
    char sources[128];
    str_join_words(config_stiffness_choices, sizeof config_stiffness_choices[0], ", ", sources,
                   sizeof sources);
    snprintf(sources + strlen(sources), sizeof sources - strlen(sources), " or a value");
    if (call_need(c, i, sources, err))
        return -1;
    const char *word = c->words->word[i];
    fb_config cfg = *session_config(s);
    c->bad_word = i;
    const fb_stiffness_choice *choice = config_stiffness_choices;
    while (choice->name && strcmp(choice->name, word) != 0)
        choice++;
    if (choice->name) {
        set_stiffness_source(&cfg, joint, choice->source, choice->fixed_nm_per_rad, choice->label);
        if (choice->source == FB_STIFFNESS_GEOMETRY && geometry_words(c, &i, &cfg, joint, err))
            return -1;
    } else {
        double k = 0.0;
        const fb_param *p = params_find("k1");
        if (call_value_in(c, &i, FB_DIM_STIFFNESS, p->min_si, p->max_si, "stiffness", &k, err))
            return -1;
        set_stiffness_source(&cfg, joint, FB_STIFFNESS_FIXED, k, "set");
        i--;
    }
    if (call_end(c, i + 1, err))
        return -1;
    return session_apply_config(s, &cfg, err);
}

int cmd_model(fb_session *s, fb_call *c, fb_error *err)
{
    return set_from_words(s, c, params_find("model"), 1, err);
}

int cmd_preset(fb_session *s, fb_call *c, fb_error *err)
{
    char presets[96], need[128];
    str_join_words(config_preset_names, sizeof config_preset_names[0], " or ", presets,
                   sizeof presets);
    snprintf(need, sizeof need, "a preset: %s", presets);
    if (call_need(c, 1, need, err) || call_end(c, 2, err))
        return -1;
    for (int i = 0; config_preset_names[i]; i++)
        if (strcmp(c->words->word[1], config_preset_names[i]) == 0) {
            fb_config cfg = *session_config(s);
            config_apply_preset(&cfg, (fb_preset)i);
            return session_apply_config(s, &cfg, err);
        }
    c->bad_word = 1;
    return fb_fail(err, "no preset '%s' (%s)", c->words->word[1], presets);
}

int cmd_initial(fb_session *s, fb_call *c, fb_error *err)
{
    double q[3] = {0, 0, 0}, w[3] = {0, 0, 0};
    for (int i = 1; i < c->words->count;) {
        const char *name = c->words->word[i];
        int joint = (name[0] == 'q' || name[0] == 'w') && name[1] >= '1' && name[1] <= '3' &&
                            name[2] == '\0'
                        ? name[1] - '1'
                        : -1;
        if (joint < 0) {
            c->bad_word = i;
            return fb_fail(err, "initial: expected q1..q3 or w1..w3, got '%s'", name);
        }
        i++;
        int is_angle = name[0] == 'q';
        double *slot = is_angle ? &q[joint] : &w[joint];
        if (is_angle ? call_value_in(c, &i, FB_DIM_ANGLE, -M_PI, M_PI, name, slot, err)
                     : call_value_in(c, &i, FB_DIM_ANGVEL, -1e4, 1e4, name, slot, err))
            return -1;
    }
    return sim_set_joints(s->sim, q, w, err);
}
