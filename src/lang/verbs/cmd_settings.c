/* Commands that change settings: set, get, material, thickness, stiffness, model, preset,
 * initial. Each builds a new config and applies it whole, or reports why not. */
#include "cmd_settings.h"
#include "fingerbench/lang/outputs/spring_export.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/words/params.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int set_from(fb_session *s, fb_call *c, const fb_param *p, const char *label, fb_error *err)
{
    const fb_arg *value = call_arg(c, label);
    fb_config cfg = *session_config(s);
    if (value->has_si ? params_set_number(&cfg, p, value->si, err)
                      : params_set_text(&cfg, p, value->word, value->next, &s->materials, err))
        return -1;
    return session_apply_config(s, &cfg, err);
}

int cmd_set(fb_session *s, fb_call *c, fb_error *err)
{
    return set_from(s, c, params_find(args_word(&c->args, "NAME")), "VALUE", err);
}

int cmd_get(fb_session *s, fb_call *c, fb_error *err)
{
    (void)err;
    const fb_param *p = params_find(args_word(&c->args, "NAME"));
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

static int material_define(fb_session *s, fb_call *c, fb_error *err)
{
    double youngs = 0.0, density = 0.0, yield = NAN; /* no yield: the strength check fails */
    args_number(&c->args, "E", &youngs); /* in Pa and kg/m3, the grammar's E= and rho= */
    args_number(&c->args, "rho", &density);
    args_number(&c->args, "yield", &yield);
    const char *name = call_arg(c, "NAME")->word;
    snprintf(c->key, sizeof c->key, "define %s", name);
    return materials_define(&s->materials, name, youngs, density, yield, err);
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
    if (args_has(&c->args, "define"))
        return material_define(s, c, err);
    if (args_has(&c->args, "list")) {
        c->no_record = true;
        material_list(s);
        return 0;
    }
    return set_from(s, c, params_find("material"), "NAME", err);
}

/* "thickness 2 0.6mm" names a joint (its key is its own); without one, all three. */
static int joint_of(fb_call *c, const char *command)
{
    double joint = 0.0;
    if (!args_number(&c->args, "JOINT", &joint))
        return 0;
    snprintf(c->key, sizeof c->key, "%s %d", command, (int)joint);
    return (int)joint;
}

int cmd_thickness(fb_session *s, fb_call *c, fb_error *err)
{
    int joint = joint_of(c, "thickness");
    char name[16] = "thickness";
    if (joint)
        snprintf(name, sizeof name, "t%d", joint);
    return set_from(s, c, params_find(name), "VALUE", err);
}

/* `stiffness [J] geometry r0 R0 rout ROUT turns N width W thickness T`: the spiral's dimensions
 * (each optional) for joint J, or all three; what `design ... apply` writes. */
static int geometry_args(fb_call *c, fb_config *cfg, int joint, fb_error *err)
{
    static const char *const LABELS[] = {"R0", "ROUT", "N", "W", "T"};
    static const char *const PARAMS[] = {"r0", "rout", "turns", "width", "t1"};
    for (int k = 0; k < 5; k++) {
        if (!args_word(&c->args, LABELS[k]))
            continue;
        const fb_param *p = params_find(PARAMS[k]);
        double v = 0.0;
        if (call_number_in(c, LABELS[k], p->dim, p->min_si, p->max_si, p->name, &v, err))
            return -1;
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

/* The dimensions belong to the geometry convention alone. */
static int geometry_only(fb_call *c, fb_error *err)
{
    static const char *const LABELS[] = {"R0", "ROUT", "N", "W", "T"};
    for (int k = 0; k < 5; k++)
        if (args_word(&c->args, LABELS[k])) {
            call_arg(c, LABELS[k]);
            return fb_fail(err, "stiffness: r0, rout, turns, width and thickness go with "
                                "`geometry` only");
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
    int joint = joint_of(c, "stiffness");
    const char *source = args_word(&c->args, "source");
    fb_config cfg = *session_config(s);
    if (source) {
        const fb_stiffness_choice *choice = config_stiffness_choices;
        while (strcmp(choice->name, source) != 0)
            choice++;
        set_stiffness_source(&cfg, joint, choice->source, choice->fixed_nm_per_rad, choice->label);
        if (choice->source == FB_STIFFNESS_GEOMETRY ? geometry_args(c, &cfg, joint, err)
                                                    : geometry_only(c, err))
            return -1;
    } else {
        double k = 0.0;
        if (geometry_only(c, err))
            return -1;
        const fb_param *p = params_find("k1");
        if (call_number_in(c, "VALUE", FB_DIM_STIFFNESS, p->min_si, p->max_si, "stiffness", &k,
                           err))
            return -1;
        set_stiffness_source(&cfg, joint, FB_STIFFNESS_FIXED, k, "set");
    }
    return session_apply_config(s, &cfg, err);
}

int cmd_model(fb_session *s, fb_call *c, fb_error *err)
{
    return set_from(s, c, params_find("model"), "variant", err);
}

int cmd_preset(fb_session *s, fb_call *c, fb_error *err)
{
    const char *name = args_word(&c->args, "preset");
    int i = 0;
    while (strcmp(name, config_preset_names[i]) != 0)
        i++;
    fb_config cfg = *session_config(s);
    config_apply_preset(&cfg, (fb_preset)i);
    return session_apply_config(s, &cfg, err);
}

/* `initial q1 A1 w2 V2 ..`: joint angles (A) and speeds (V), each after its keyword, in the
 * line's order (the last of a joint's holds). */
int cmd_initial(fb_session *s, fb_call *c, fb_error *err)
{
    double q[3] = {0, 0, 0}, w[3] = {0, 0, 0};
    for (int k = 1; k < c->args.count; k++) {
        const fb_arg *a = &c->args.arg[k];
        if (a->kind != FB_ARG_NUMBER)
            continue;
        bool angle = a->label[0] == 'A';
        int joint = a->label[1] - '1';
        const char *name = c->args.arg[k - 1].label;
        if (angle ? call_arg_in(c, a, FB_DIM_ANGLE, -M_PI, M_PI, name, &q[joint], err)
                  : call_arg_in(c, a, FB_DIM_ANGVEL, -1e4, 1e4, name, &w[joint], err))
            return -1;
    }
    return sim_set_joints(s->sim, q, w, err);
}
