#include "fingerbench/model/config.h"
#include "fingerbench/base/angle.h"
#include "fingerbench/model/contact.h"

#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* Table 2's measured mean and theoretical spring constants, N m/deg there, N m/rad here. */
#define TABLE2_MEASURED (6.12e-4 / FB_RAD_PER_DEG)
#define TABLE2_THEORETICAL (5.23e-4 / FB_RAD_PER_DEG)

const char *const config_stepper_names[FB_STEPPER_COUNT + 1] = {
    "rkf45", "rkck", "rk8pd", "rk4", "rk2", "msbdf", "rk4imp", "bsimp", "rodas4", NULL,
};
const char *const config_variant_names[] = {"full", "paper", NULL};
const char *const config_preset_names[] = {"default", "paper", "physical", NULL};

const fb_stiffness_choice config_stiffness_choices[] = {
    {"paper", FB_STIFFNESS_PAPER, 0.0, ""},
    {"geometry", FB_STIFFNESS_GEOMETRY, 0.0, ""},
    {"measured", FB_STIFFNESS_FIXED, TABLE2_MEASURED, "Table 2 measured"},
    {"theoretical", FB_STIFFNESS_FIXED, TABLE2_THEORETICAL, "Table 2 theoretical"},
    {NULL, FB_STIFFNESS_PAPER, 0.0, NULL},
};

static void table2_finger(fb_config *cfg)
{
    const double mass[3] = {5.85e-4, 4.50e-4, 3.91e-4};
    const double length[3] = {12e-3, 9e-3, 12e-3};
    const double inertia[3] = {6.26e-6, 5.55e-6, 6.76e-6};
    for (int i = 0; i < 3; i++) {
        cfg->mass_kg[i] = mass[i];
        cfg->length_m[i] = length[i];
        cfg->com_fraction[i] = 0.5;
        cfg->inertia_kgm2[i] = inertia[i];
    }
    cfg->inertia_from_links = false;
    cfg->damping = 1e-3;
    cfg->offset_m = 4.5e-3;
    cfg->share[0] = 0.25;
    cfg->share[1] = 0.22;
    cfg->share[2] = 0.20;
}

static void default_limits(fb_config *cfg)
{
    const double lo[3] = {-10.0, -5.0, -5.0};
    const double hi[3] = {90.0, 110.0, 90.0};
    for (int i = 0; i < 3; i++) {
        cfg->q_min_rad[i] = lo[i] * FB_RAD_PER_DEG;
        cfg->q_max_rad[i] = hi[i] * FB_RAD_PER_DEG;
    }
    cfg->stop_stiffness = 1.0;
    cfg->stop_damping = 2e-3;
    cfg->limits_on = true;
}

void config_defaults(fb_config *cfg)
{
    memset(cfg, 0, sizeof *cfg);
    fb_material_table table;
    materials_init(&table);
    cfg->material = *materials_find(&table, "abs");
    for (int i = 0; i < 3; i++) {
        cfg->thickness_m[i] = 0.4e-3;
        cfg->stiffness_source[i] = FB_STIFFNESS_PAPER;
        cfg->stiffness_fixed[i] = TABLE2_MEASURED;
        snprintf(cfg->stiffness_label[i], sizeof cfg->stiffness_label[i], "Table 2 measured");
    }
    /* The Fig. 1 test spring; the width h is ours, the paper does not give one. */
    for (int i = 0; i < 3; i++)
        cfg->spiral[i] = (fb_spiral){
            .inner_radius_m = 7e-3, .outer_radius_m = 19e-3, .turns = 3.0, .width_m = 5e-3};
    /* Mounting parts of a printed spring, ours: an M3 shaft, a ring of two and a half nozzle
     * widths (a designed spring is only 12 mm across), the common 0.4 mm nozzle. */
    cfg->hub_bore_m = 3e-3;
    cfg->ring_width_m = 1e-3;
    cfg->nozzle_m = 0.4e-3;
    table2_finger(cfg);
    default_limits(cfg);
    cfg->gravity = 9.81;
    cfg->gravity_on = true;
    cfg->phi0_rad = 0.0;
    cfg->variant = FB_VARIANT_FULL;
    cfg->muscle = muscle_coeffs_paper();
    thermal_defaults(&cfg->heat, &cfg->muscle);
    /* Measured by bench_accuracy: within 2.1e-6 deg of rk8pd at rtol 1e-12 over the shipped
     * scenes, the benchmark sweep and the property test's random sets. */
    cfg->stepper = FB_STEPPER_RODAS4;
    cfg->rtol = 1e-7;
    cfg->atol = 1e-8;
    cfg->sample_hz = 100.0;
    cfg->fixed_step_s = 0.0;
    cfg->max_steps_per_s = 2e5;
}

void config_apply_preset(fb_config *cfg, fb_preset preset)
{
    table2_finger(cfg);
    default_limits(cfg);
    if (preset == FB_PRESET_PAPER)
        cfg->limits_on = false;
    if (preset == FB_PRESET_PHYSICAL)
        cfg->inertia_from_links = true;
}

double deviation_apply(const fb_deviation *d, double nominal)
{
    return nominal * (1.0 + d->rel) + d->abs;
}

/* A typed or measured k is taken as a strip made for it: it moves as E h t^3 does. */
static double part_scale_fixed(const fb_config *cfg, int joint)
{
    const fb_part *p = &cfg->part[joint];
    double t = cfg->thickness_m[joint], h = cfg->spiral[joint].width_m;
    double dt = deviation_apply(&p->thickness, t) / t;
    return deviation_apply(&p->youngs, cfg->material.youngs_pa) / cfg->material.youngs_pa *
           (deviation_apply(&p->width, h) / h) * dt * dt * dt;
}

int config_joint_stiffness(const fb_config *cfg, int joint, double *k, fb_error *err)
{
    const fb_part *p = &cfg->part[joint];
    double youngs = deviation_apply(&p->youngs, cfg->material.youngs_pa);
    double t = deviation_apply(&p->thickness, cfg->thickness_m[joint]);
    fb_spiral spiral = cfg->spiral[joint];
    spiral.width_m = deviation_apply(&p->width, spiral.width_m);
    if (!(youngs > 0.0 && t > 0.0 && spiral.width_m > 0.0))
        return fb_fail(err, "joint %d: the printed part drawn has E, t or h <= 0", joint + 1);
    switch (cfg->stiffness_source[joint]) {
    case FB_STIFFNESS_PAPER:
        *k = spring_stiffness_paper(youngs, t);
        return 0;
    case FB_STIFFNESS_GEOMETRY:
        return spring_stiffness_geometry(youngs, t, &spiral, k, err);
    case FB_STIFFNESS_FIXED:
        *k = cfg->stiffness_fixed[joint] * part_scale_fixed(cfg, joint);
        return 0;
    }
    return fb_fail(err, "joint %d has no stiffness source", joint + 1);
}

double config_com(const fb_config *cfg, int link)
{
    return cfg->com_fraction[link] * cfg->length_m[link];
}

double config_inertia(const fb_config *cfg, int link)
{
    if (cfg->inertia_from_links)
        return cfg->mass_kg[link] * cfg->length_m[link] * cfg->length_m[link] / 12.0;
    return cfg->inertia_kgm2[link];
}

int config_check(const fb_config *cfg, fb_error *err)
{
    for (int i = 0; i < 3; i++) {
        if (!(cfg->q_min_rad[i] < cfg->q_max_rad[i]))
            return fb_fail(err, "joint %d: the lower limit %g deg must be below the upper %g deg",
                           i + 1, cfg->q_min_rad[i] / FB_RAD_PER_DEG,
                           cfg->q_max_rad[i] / FB_RAD_PER_DEG);
        if (!(cfg->com_fraction[i] > 0.0 && cfg->com_fraction[i] <= 1.0))
            return fb_fail(err, "link %d: the centre of mass must lie on the link (0 < lc <= l)",
                           i + 1);
    }
    for (int i = 0; i < 3; i++) {
        const fb_spiral *sp = &cfg->spiral[i];
        if (!(sp->outer_radius_m > sp->inner_radius_m))
            return fb_fail(err, "spiral: the outer radius %g mm must exceed the inner %g mm",
                           sp->outer_radius_m * 1e3, sp->inner_radius_m * 1e3);
        if (cfg->stiffness_source[i] == FB_STIFFNESS_GEOMETRY &&
            !(cfg->thickness_m[i] < spiral_pitch(sp)))
            return fb_fail(err, "joint %d: a %g mm strip does not fit the %g mm pitch", i + 1,
                           cfg->thickness_m[i] * 1e3, spiral_pitch(sp) * 1e3);
    }
    if (cfg->object_count < 0 || cfg->object_count > FB_OBJECTS_MAX)
        return fb_fail(err, "at most %d objects", FB_OBJECTS_MAX);
    for (int k = 0; k < cfg->object_count; k++)
        if (contact_check_object(&cfg->objects[k], err))
            return -1;
    if (cfg->heat.model == FB_MUSCLE_THERMAL &&
        !(cfg->heat.heat_capacity > 0.0 && thermal_loss(&cfg->heat) > 0.0))
        return fb_fail(err, "the thermal model needs a heat capacity and a loss above 0");
    if (cfg->heat.limit_on && !(thermal_restore_rise(&cfg->heat) > 0.0))
        return fb_fail(err, "limit tmax: tmax - band (%g C) must lie above the ambient %g C",
                       cfg->heat.tmax_c - cfg->heat.band_k, cfg->heat.ambient_c);
    return muscle_check(&cfg->muscle, err);
}

const char *config_stepper_name(fb_stepper stepper)
{
    return stepper < FB_STEPPER_COUNT ? config_stepper_names[stepper] : "?";
}

const char *config_variant_name(fb_variant variant)
{
    return config_variant_names[variant == FB_VARIANT_PAPER ? FB_VARIANT_PAPER : FB_VARIANT_FULL];
}
