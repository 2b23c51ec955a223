/* config.h - every setting of the model in SI units, with the paper's defaults and the presets.
 * Derived values (stiffness per joint, centre of mass, inertia) are computed here, once. */
#ifndef FINGERBENCH_CONFIG_H
#define FINGERBENCH_CONFIG_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/materials.h"
#include "fingerbench/model/muscle.h"
#include "fingerbench/model/spring.h"
#include "fingerbench/model/thermal.h"

#include <stdbool.h>

typedef enum fb_variant { FB_VARIANT_FULL, FB_VARIANT_PAPER } fb_variant;

typedef enum fb_stepper {
    FB_STEPPER_RKF45,
    FB_STEPPER_RKCK,
    FB_STEPPER_RK8PD,
    FB_STEPPER_RK4,
    FB_STEPPER_RK2,
    FB_STEPPER_MSBDF,
    FB_STEPPER_RK4IMP,
    FB_STEPPER_BSIMP,
    FB_STEPPER_RODAS4, /* ours (rosenbrock.h), with dense output */
    FB_STEPPER_COUNT
} fb_stepper;

typedef enum fb_preset { FB_PRESET_DEFAULT, FB_PRESET_PAPER, FB_PRESET_PHYSICAL } fb_preset;

/* A fixed circular object in the finger's plane (a cylinder seen end-on), SI, in the frame of
 * the joint columns: the links press on it through a frictionless spring-damper (contact.h). */
enum { FB_OBJECTS_MAX = 4 };
typedef struct fb_object {
    double radius, x, y;
    double stiffness; /* N/m */
    double damping;   /* N s/m */
    double pad;       /* the finger's half-thickness, added to the radius for contact */
} fb_object;
/* How one printed part departs from what was asked of the printer: x' = x (1 + rel) + abs. */
typedef struct fb_deviation {
    double rel, abs;
} fb_deviation;

/* A joint's printed spring as made: its modulus, strip thickness t and width h. All zero (the
 * defaults) is the part as asked; a spread's draw sets them per case (spread.h). */
typedef struct fb_part {
    fb_deviation youngs, thickness, width;
} fb_part;

double deviation_apply(const fb_deviation *d, double nominal);

typedef struct fb_config {
    fb_material material;
    double thickness_m[3];
    fb_stiffness_source stiffness_source[3];
    double stiffness_fixed[3];   /* N m/rad, used where the source is FB_STIFFNESS_FIXED */
    char stiffness_label[3][24]; /* names a fixed value: "Table 2 measured", "user" */
    fb_spiral spiral[3]; /* each joint's own, used where its source is FB_STIFFNESS_GEOMETRY */
    double hub_bore_m;   /* printed spring: hole through the hub (diameter) */
    double ring_width_m; /* printed spring: radial width of the mounting ring outside rout */
    double nozzle_m;     /* printed spring: the nozzle width its printability checks use */
    fb_part part[3];     /* each joint's printed spring as made: it moves the stiffness only */

    double mass_kg[3];
    double length_m[3];
    double com_fraction[3];  /* l_ci / l_i */
    double inertia_kgm2[3];  /* used unless inertia_from_links */
    bool inertia_from_links; /* the physical preset: I_i = m_i l_i^2 / 12 */
    double damping;          /* N m s/rad, every joint */
    double offset_m;         /* tendon offset e */
    double share[3];         /* alpha, beta, gamma */
    double gravity;          /* m/s^2 */
    bool gravity_on;
    double phi0_rad;
    bool limits_on;
    double q_min_rad[3], q_max_rad[3];
    double stop_stiffness; /* N m/rad */
    double stop_damping;   /* N m s/rad */
    fb_variant variant;
    fb_muscle_coeffs muscle;
    fb_object objects[FB_OBJECTS_MAX];
    int object_count;
    fb_thermal heat; /* ambient, tmax and its limit, the thermal model */

    fb_stepper stepper;
    double rtol, atol;
    double sample_hz;
    double fixed_step_s;    /* 0: adaptive steps under rtol/atol */
    double max_steps_per_s; /* work bound before a run is called too stiff */
    double sweep_threads;   /* threads a sweep runs its cases on; 0: one per core */
} fb_config;

/* The built-in defaults: Table 2, ABS 0.4 mm in the paper convention, limits on. */
void config_defaults(fb_config *cfg);

/* Applies a preset's finger values (Table 2 masses and lengths, inertias, limits). */
void config_apply_preset(fb_config *cfg, fb_preset preset);

/* Joint i's spring stiffness in N m/rad, from its source. */
int config_joint_stiffness(const fb_config *cfg, int joint, double *k_nm_per_rad, fb_error *err);

double config_com(const fb_config *cfg, int link);
double config_inertia(const fb_config *cfg, int link);

/* Cross-field checks (centre of mass on the link, limits ordered, spiral sane). */
int config_check(const fb_config *cfg, fb_error *err);

const char *config_stepper_name(fb_stepper stepper);
const char *config_variant_name(fb_variant variant);

/* The words for the steppers, variants and presets, in enum order and NULL-ended: the one list
 * that `set`, the commands, help and completion read. */
extern const char *const config_stepper_names[FB_STEPPER_COUNT + 1];
extern const char *const config_variant_names[];
extern const char *const config_preset_names[];

/* The words that choose a joint's spring stiffness: the two computed sources, and the paper's
 * Table 2 values, which fix it. NULL-ended. */
typedef struct fb_stiffness_choice {
    const char *name;
    fb_stiffness_source source;
    double fixed_nm_per_rad; /* the value, for FB_STIFFNESS_FIXED */
    const char *label;       /* what a fixed value is called on screen */
} fb_stiffness_choice;
extern const fb_stiffness_choice config_stiffness_choices[];

#endif
