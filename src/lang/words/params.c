#include "fingerbench/lang/words/params.h"
#include "fingerbench/base/angle.h"

#include "fingerbench/base/strutil.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#define FIELD(member) offsetof(fb_config, member)

static double *field_of(fb_config *cfg, const fb_param *p)
{
    return (double *)((char *)cfg + p->offset) + p->index;
}

static double get_field(const fb_config *cfg, const fb_param *p)
{
    return ((const double *)((const char *)cfg + p->offset))[p->index];
}

static void put_field(fb_config *cfg, const fb_param *p, double si)
{
    field_of(cfg, p)[0] = si;
}

static double get_switch(const fb_config *cfg, const fb_param *p)
{
    return *(const bool *)((const char *)cfg + p->offset) ? 1.0 : 0.0;
}

static void put_switch(fb_config *cfg, const fb_param *p, double on)
{
    *(bool *)((char *)cfg + p->offset) = on != 0.0;
}

static double get_thickness(const fb_config *cfg, const fb_param *p)
{
    (void)p;
    return cfg->thickness_m[0];
}

static void put_all_thickness(fb_config *cfg, const fb_param *p, double si)
{
    (void)p;
    for (int i = 0; i < 3; i++)
        cfg->thickness_m[i] = si;
}

static double get_stiffness(const fb_config *cfg, const fb_param *p)
{
    double k = NAN;
    return config_joint_stiffness(cfg, p->index, &k, NULL) ? NAN : k;
}

static void put_stiffness(fb_config *cfg, const fb_param *p, double si)
{
    cfg->stiffness_source[p->index] = FB_STIFFNESS_FIXED;
    cfg->stiffness_fixed[p->index] = si;
    snprintf(cfg->stiffness_label[p->index], sizeof cfg->stiffness_label[p->index], "set");
}

static double get_com(const fb_config *cfg, const fb_param *p)
{
    return config_com(cfg, p->index);
}

static void put_com(fb_config *cfg, const fb_param *p, double si)
{
    cfg->com_fraction[p->index] = si / cfg->length_m[p->index];
}

static double get_inertia(const fb_config *cfg, const fb_param *p)
{
    return config_inertia(cfg, p->index);
}

/* Setting one inertia ends the physical preset's derivation for all three, keeping the others
 * at the values they had. */
static void put_inertia(fb_config *cfg, const fb_param *p, double si)
{
    for (int i = 0; i < 3; i++)
        cfg->inertia_kgm2[i] = config_inertia(cfg, i);
    cfg->inertia_from_links = false;
    cfg->inertia_kgm2[p->index] = si;
}

/* The spiral's parameters set all three joints' spirals, as `thickness` does, and read joint
 * 1's; `stiffness J geometry r0 ..` gives one joint its own. `offset` is the member's place in
 * fb_spiral. */
static double get_spiral(const fb_config *cfg, const fb_param *p)
{
    return *(const double *)((const char *)&cfg->spiral[0] + p->offset);
}

static void put_spiral(fb_config *cfg, const fb_param *p, double si)
{
    for (int i = 0; i < 3; i++)
        *(double *)((char *)&cfg->spiral[i] + p->offset) = si;
}

static double get_pitch(const fb_config *cfg, const fb_param *p)
{
    (void)p;
    return spiral_pitch(&cfg->spiral[0]);
}

static void put_pitch(fb_config *cfg, const fb_param *p, double si)
{
    (void)p;
    for (int i = 0; i < 3; i++)
        cfg->spiral[i].outer_radius_m = cfg->spiral[i].inner_radius_m + si * cfg->spiral[i].turns;
}

static double get_variant(const fb_config *cfg, const fb_param *p)
{
    (void)p;
    return cfg->variant;
}

static void put_variant(fb_config *cfg, const fb_param *p, double v)
{
    (void)p;
    cfg->variant = (fb_variant)(int)v;
}

static double get_muscle_model(const fb_config *cfg, const fb_param *p)
{
    (void)p;
    return cfg->heat.model;
}

static void put_muscle_model(fb_config *cfg, const fb_param *p, double v)
{
    (void)p;
    cfg->heat.model = (fb_muscle_model)(int)v;
}

static double get_stepper(const fb_config *cfg, const fb_param *p)
{
    (void)p;
    return cfg->stepper;
}

static void put_stepper(fb_config *cfg, const fb_param *p, double v)
{
    (void)p;
    cfg->stepper = (fb_stepper)(int)v;
}

/* One entry a line reads better than reflowed. */
/* clang-format off */
#define NUM(n, d, lo, hi, member, idx, src, desc)                                                 \
    {n, FB_PARAM_NUMBER, d, lo, hi, desc, src, FIELD(member), idx, NULL, get_field, put_field, false}
#define RUN_SETTING(n, d, lo, hi, member, src, desc)                                              \
    {n, FB_PARAM_NUMBER, d, lo, hi, desc, src, FIELD(member), 0, NULL, get_field, put_field, true}
#define CUSTOM(n, d, lo, hi, idx, get, put, src, desc)                                            \
    {n, FB_PARAM_NUMBER, d, lo, hi, desc, src, 0, idx, NULL, get, put, false}
#define SPIRAL(n, d, lo, hi, member, src, desc)                                                   \
    {n, FB_PARAM_NUMBER, d, lo, hi, desc, src, offsetof(fb_spiral, member), 0, NULL, get_spiral,   \
     put_spiral, false}
#define SWITCH(n, member, src, desc)                                                              \
    {n, FB_PARAM_SWITCH, FB_DIM_NONE, 0, 1, desc, src, FIELD(member), 0, NULL, get_switch,        \
     put_switch, false}
#define PER_JOINT(macro, stem) macro(stem "1", 0), macro(stem "2", 1), macro(stem "3", 2)

#define T_(n, i) NUM(n, FB_DIM_LENGTH, 0.05e-3, 5e-3, thickness_m, i, "paper Table 3 (0.4/0.6/0.8)", "spring strip thickness t of this joint")
#define K_(n, i) CUSTOM(n, FB_DIM_STIFFNESS, 1e-11 / FB_RAD_PER_DEG, 2.0 / FB_RAD_PER_DEG, i, get_stiffness, put_stiffness, "from the stiffness convention", "spring stiffness of this joint (setting it fixes the value)")
#define M_(n, i) NUM(n, FB_DIM_MASS, 1e-6, 1.0, mass_kg, i, "paper Table 2", "mass of this link")
#define L_(n, i) NUM(n, FB_DIM_LENGTH, 1e-3, 0.5, length_m, i, "paper Table 2", "length of this link")
#define LC_(n, i) CUSTOM(n, FB_DIM_LENGTH, 1e-5, 0.5, i, get_com, put_com, "our choice (l/2; the paper has none)", "distance from the joint to this link's centre of mass")
#define I_(n, i) CUSTOM(n, FB_DIM_INERTIA, 1e-14, 1.0, i, get_inertia, put_inertia, "paper Table 2, or m l^2/12 in the physical preset", "moment of inertia of this link about its centre of mass")
#define QMIN_(n, i) NUM(n, FB_DIM_ANGLE, -M_PI, M_PI, q_min_rad, i, "our choice (the paper has none)", "lower joint limit")
#define QMAX_(n, i) NUM(n, FB_DIM_ANGLE, -M_PI, M_PI, q_max_rad, i, "our choice (the paper has none)", "upper joint limit")
#define SHARE_(n, member, idx) NUM(n, FB_DIM_RATIO, 0.0, 1.0, share, idx, "paper Eq. 10 (fitted)", "share of the tendon torque at " member)
#define TF_(n, member, lo, desc) NUM(n, FB_DIM_NONE, lo, 1e6, muscle.member, 0, "paper Eq. 6", desc)

static const fb_param TABLE[] = {
    {"material", FB_PARAM_MATERIAL, FB_DIM_NONE, 0, 0, "spring material (built-in: `material list`; or defined)", "paper Table 1 / typical", 0, 0, NULL, NULL, NULL, false},
    CUSTOM("thickness", FB_DIM_LENGTH, 0.05e-3, 5e-3, 0, get_thickness, put_all_thickness, "paper Table 3 (0.4/0.6/0.8)", "spring strip thickness t of all three joints"),
    PER_JOINT(T_, "t"),
    PER_JOINT(K_, "k"),
    SPIRAL("r0", FB_DIM_LENGTH, 0.5e-3, 0.1, inner_radius_m, "paper Fig. 1", "spiral inner radius (geometry convention), all joints"),
    SPIRAL("rout", FB_DIM_LENGTH, 1e-3, 0.2, outer_radius_m, "paper Fig. 1", "spiral outer radius (geometry convention), all joints"),
    SPIRAL("turns", FB_DIM_NONE, 0.25, 50.0, turns, "paper Fig. 1 (3 turns)", "spiral turns n (geometry convention), all joints"),
    CUSTOM("pitch", FB_DIM_LENGTH, 0.05e-3, 0.1, 0, get_pitch, put_pitch, "derived: (rout - r0) / turns", "radial gap per turn; setting it moves rout"),
    SPIRAL("width", FB_DIM_LENGTH, 0.1e-3, 0.05, width_m, "our choice (not in the paper)", "spring strip width h (geometry convention), all joints"),
    NUM("bore", FB_DIM_LENGTH, 0.1e-3, 0.2, hub_bore_m, 0, "our choice (M3 shaft)", "printed spring: diameter of the hole through the hub"),
    NUM("ring", FB_DIM_LENGTH, 0.1e-3, 0.05, ring_width_m, 0, "our choice", "printed spring: radial width of the mounting ring"),
    NUM("nozzle", FB_DIM_LENGTH, 0.1e-3, 2e-3, nozzle_m, 0, "our choice (the common 0.4 mm)", "printed spring: nozzle width of the printability checks and the lead-in gaps"),
    PER_JOINT(M_, "m"),
    PER_JOINT(L_, "l"),
    PER_JOINT(LC_, "lc"),
    PER_JOINT(I_, "i"),
    NUM("damping", FB_DIM_ROT_DAMPING, 0.0, 1.0, damping, 0, "paper Table 2", "joint damping c_d, every joint"),
    NUM("e", FB_DIM_LENGTH, 0.1e-3, 0.05, offset_m, 0, "paper Table 2", "tendon offset distance e"),
    SHARE_("alpha", "MCP", 0),
    SHARE_("beta", "PIP", 1),
    SHARE_("gamma", "DIP", 2),
    NUM("g", FB_DIM_ACCEL, 0.0, 100.0, gravity, 0, "standard gravity", "gravitational acceleration"),
    SWITCH("gravity", gravity_on, "paper Eq. 16-19 (on)", "gravity on or off"),
    NUM("phi0", FB_DIM_ANGLE, -M_PI, M_PI, phi0_rad, 0, "paper (0: horizontal)", "base direction from the horizontal"),
    SWITCH("limits", limits_on, "our choice (on; off in the paper preset)", "joint stops on or off"),
    PER_JOINT(QMIN_, "qmin"),
    PER_JOINT(QMAX_, "qmax"),
    NUM("stop_k", FB_DIM_STIFFNESS, 0.0, 20.0 / FB_RAD_PER_DEG, stop_stiffness, 0, "our choice (the paper has none)", "stiffness of a joint stop"),
    NUM("stop_c", FB_DIM_ROT_DAMPING, 0.0, 10.0, stop_damping, 0, "our choice (the paper has none)", "damping of a joint stop"),
    {"model", FB_PARAM_CHOICE, FB_DIM_NONE, 0, 1, "model variant: full, or paper (diagonal D, no Coriolis)", "full: ours; paper: the paper's text after Eq. 9", 0, 0, config_variant_names, get_variant, put_variant, false},
    TF_("tf1_n1", tf1_n1, -1e6, "TF1 numerator, s coefficient"),
    TF_("tf1_n0", tf1_n0, -1e6, "TF1 numerator, constant"),
    TF_("tf1_d1", tf1_d1, 0.0, "TF1 denominator, s coefficient"),
    TF_("tf1_d0", tf1_d0, 1e-9, "TF1 denominator, constant (> 0: a stable muscle)"),
    TF_("tf2_n1", tf2_n1, -1e6, "TF2 numerator, s coefficient"),
    TF_("tf2_n0", tf2_n0, -1e6, "TF2 numerator, constant"),
    TF_("tf2_d0", tf2_d0, 1e-9, "TF2 pole magnitude (> 0)"),
    NUM("ambient", FB_DIM_CELSIUS, -50.0, 200.0, heat.ambient_c, 0, "our choice (a 25 C room)", "the room's temperature around the muscle"),
    NUM("tmax", FB_DIM_CELSIUS, -50.0, 400.0, heat.tmax_c, 0, "nylon 6,6 TCP muscles (README: Muscle)", "the highest temperature the muscle may reach"),
    SWITCH("tlimit", heat.limit_on, "our choice (off: the paper as printed)", "the thermal limit: cut the power so the muscle never passes tmax"),
    NUM("band", FB_DIM_TEMP, 1e-3, 100.0, heat.band_k, 0, "our choice (5 K)", "the thermal limit gives the power back at tmax - band"),
    {"muscle", FB_PARAM_CHOICE, FB_DIM_NONE, 0, 1, "muscle model: tf (the paper's TF1, TF2) or thermal (C dT/dt = P - lambda T, then TF2)", "tf: paper Eq. 6; thermal: README, Muscle", 0, 0, thermal_model_names, get_muscle_model, put_muscle_model, false},
    NUM("heatcap", FB_DIM_NONE, 1e-6, 1e3, heat.heat_capacity, 0, "derived from TF1 (README, Muscle)", "thermal model: heat capacity C, J/(K cm)"),
    NUM("lambda", FB_DIM_NONE, 1e-6, 1e3, heat.lambda, 0, "derived from TF1 (README, Muscle)", "thermal model: heat loss in still air, W/(K cm)"),
    NUM("cooling", FB_DIM_NONE, 0.01, 1e3, heat.cooling, 0, "natural 1, water 25 (README, Muscle)", "thermal model: the factor on lambda (cooling natural|fan F|water)"),
    {"stepper", FB_PARAM_CHOICE, FB_DIM_NONE, 0, FB_STEPPER_COUNT - 1, "ODE stepper (GSL's explicit rkf45/rkck/rk8pd/rk4/rk2, implicit msbdf/rk4imp/bsimp; rodas4, Rosenbrock with dense output)", "our choice", 0, 0, config_stepper_names, get_stepper, put_stepper, true},
    RUN_SETTING("rtol", FB_DIM_NONE, 1e-14, 1e-2, rtol, "our choice", "solver relative tolerance"),
    RUN_SETTING("atol", FB_DIM_NONE, 1e-16, 1.0, atol, "our choice", "solver absolute tolerance"),
    RUN_SETTING("rate", FB_DIM_FREQ, 1.0, 10000.0, sample_hz, "our choice (100 Hz)", "output sample rate"),
    RUN_SETTING("hfixed", FB_DIM_TIME, 0.0, 1.0, fixed_step_s, "our choice (0: adaptive)", "fixed solver step, no error control (0 = adaptive)"),
    RUN_SETTING("maxsteps", FB_DIM_NONE, 1e3, 1e9, max_steps_per_s, "our choice", "most solver steps per model second before a run is called too stiff"),
    RUN_SETTING("threads", FB_DIM_NONE, 0, 256, sweep_threads, "our choice (0: one per core)", "threads a sweep runs its cases on"),
};

/* clang-format on */
enum { TABLE_COUNT = sizeof TABLE / sizeof TABLE[0] };

const fb_param *params_table(int *count)
{
    *count = TABLE_COUNT;
    return TABLE;
}

const fb_param *params_find(const char *name)
{
    for (int i = 0; i < TABLE_COUNT; i++)
        if (strcasecmp(TABLE[i].name, name) == 0)
            return &TABLE[i];
    return NULL;
}

bool params_is_model_number(const fb_param *p)
{
    return p->kind == FB_PARAM_NUMBER && !p->run_setting;
}

const char *params_closest(const char *name)
{
    return str_closest(name, TABLE, TABLE_COUNT, sizeof TABLE[0]);
}

double params_get(const fb_config *cfg, const fb_param *p)
{
    return p->get ? p->get(cfg, p) : NAN;
}

void params_format_range(const fb_param *p, char *out, size_t outlen)
{
    double scale = unit_display_scale(p->dim);
    const char *u = unit_display(p->dim);
    snprintf(out, outlen, "%g .. %g%s%s", p->min_si / scale, p->max_si / scale, *u ? " " : "", u);
}

int params_set_number(fb_config *cfg, const fb_param *p, double si, fb_error *err)
{
    char range[96];
    params_format_range(p, range, sizeof range);
    if (p->kind != FB_PARAM_NUMBER)
        return fb_fail(err, "%s takes a word, not a number", p->name);
    if (!isfinite(si))
        return fb_fail(err, "%s must be a finite number (valid: %s)", p->name, range);
    if (si < p->min_si || si > p->max_si) {
        char shown[64];
        unit_format(si, p->dim, shown, sizeof shown);
        return fb_fail(err, "%s = %s is out of range (valid: %s)", p->name, shown, range);
    }
    fb_config trial = *cfg;
    p->put(&trial, p, si);
    if (config_check(&trial, err)) {
        fb_error_prefix(err, "%s: ", p->name);
        return -1;
    }
    *cfg = trial;
    return 0;
}

static int word_index(const char *const *words, const char *word)
{
    for (int i = 0; words[i]; i++)
        if (strcasecmp(words[i], word) == 0)
            return i;
    return -1;
}

static int switch_value(const char *word)
{
    static const char *const ON[] = {"on", "yes", "true", "1", NULL};
    static const char *const OFF[] = {"off", "no", "false", "0", NULL};
    if (word_index(ON, word) >= 0)
        return 1;
    return word_index(OFF, word) >= 0 ? 0 : -1;
}

int params_set_word(fb_config *cfg, const fb_param *p, const char *word,
                    const fb_material_table *materials, fb_error *err)
{
    if (p->kind == FB_PARAM_SWITCH) {
        int on = switch_value(word);
        if (on < 0)
            return fb_fail(err, "%s takes on or off, not '%s'", p->name, word);
        p->put(cfg, p, on);
        return 0;
    }
    if (p->kind == FB_PARAM_CHOICE) {
        int i = word_index(p->choices, word);
        if (i < 0) {
            char list[160];
            str_join_words(p->choices, sizeof p->choices[0], ", ", list, sizeof list);
            return fb_fail(err, "%s takes one of %s, not '%s'", p->name, list, word);
        }
        p->put(cfg, p, i);
        return 0;
    }
    if (p->kind == FB_PARAM_MATERIAL) {
        const fb_material *m = materials_find(materials, word);
        if (!m) {
            char list[FB_MATERIAL_NAMES_LEN];
            materials_list_names(materials, list, (int)sizeof list);
            if (strlen(list) > FB_ERROR_LEN / 2) /* leave room for a suggestion after it */
                return fb_fail(err,
                               "no material '%s' (`material list` shows the %d known; or "
                               "`material define`)",
                               word, materials->count);
            return fb_fail(err, "no material '%s' (known: %s; or `material define`)", word, list);
        }
        cfg->material = *m;
        return 0;
    }
    return fb_fail(err, "%s takes a number", p->name);
}

int params_set_text(fb_config *cfg, const fb_param *p, const char *value, const char *unit,
                    const fb_material_table *materials, fb_error *err)
{
    if (p->kind != FB_PARAM_NUMBER) {
        if (unit)
            return fb_fail(err, "%s takes one word, got '%s %s'", p->name, value, unit);
        return params_set_word(cfg, p, value, materials, err);
    }
    double si = 0.0;
    if (unit_parse(value, unit, p->dim, &si, err)) {
        fb_error_prefix(err, "%s: ", p->name);
        return -1;
    }
    return params_set_number(cfg, p, si, err);
}

void params_format(const fb_config *cfg, const fb_param *p, char *out, size_t outlen)
{
    switch (p->kind) {
    case FB_PARAM_NUMBER:
        unit_format(params_get(cfg, p), p->dim, out, outlen);
        return;
    case FB_PARAM_SWITCH:
        snprintf(out, outlen, "%s", params_get(cfg, p) != 0.0 ? "on" : "off");
        return;
    case FB_PARAM_CHOICE:
        snprintf(out, outlen, "%s", p->choices[(int)params_get(cfg, p)]);
        return;
    case FB_PARAM_MATERIAL:
        snprintf(out, outlen, "%s", cfg->material.name);
        return;
    }
}
