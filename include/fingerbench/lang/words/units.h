/* units.h - physical dimensions, the unit words users type (mm, deg, GPa, W/cm ...) and SI scaling.
 * A value is parsed strictly: no hex, no nan/inf, no overflow, and a unit of the right dimension.
 */
#ifndef FINGERBENCH_UNITS_H
#define FINGERBENCH_UNITS_H

#include "fingerbench/base/error.h"

#include <stddef.h>

typedef enum fb_dim {
    FB_DIM_NONE,
    FB_DIM_LENGTH,
    FB_DIM_ANGLE,
    FB_DIM_MASS,
    FB_DIM_INERTIA,
    FB_DIM_STIFFNESS,
    FB_DIM_ROT_DAMPING,
    FB_DIM_ACCEL,
    FB_DIM_MODULUS,
    FB_DIM_DENSITY,
    FB_DIM_TIME,
    FB_DIM_FREQ,
    FB_DIM_POWER,
    FB_DIM_FORCE,
    FB_DIM_RATIO,
    FB_DIM_ANGVEL,
    FB_DIM_TEMP, /* a temperature rise (a difference), K */
    FB_DIM_TORQUE,
    FB_DIM_LIN_STIFFNESS, /* an object's contact stiffness, N/m */
    FB_DIM_LIN_DAMPING,   /* and its damping, N s/m */
    FB_DIM_CELSIUS, /* an absolute temperature, kept in degrees Celsius; K is read with -273.15 */
    FB_DIM_COUNT
} fb_dim;

/* The unit a bare number of this dimension is read in, and shown in ("mm", "deg", ""). */
const char *unit_display(fb_dim dim);
double unit_display_scale(fb_dim dim); /* SI value = display value * scale */
/* "thickness_mm", "power_Wcm": a name followed by the unit of a dimension, letters only. */
void unit_header(const char *name, fb_dim dim, char *out, size_t len);

/* Parses "0.4", "0.4mm" or (number, unit) given as two words into SI. `unit` may be NULL.
 * The message says what was wrong and which units this dimension takes. */
int unit_parse(const char *number, const char *unit, fb_dim dim, double *si, fb_error *err);

/* True if `word` is a unit of any dimension (so "0.4 mm" can be read as one value). */
int unit_is_known(const char *word);

/* The unit word whose scale is exactly 1 (m, rad, kg ...), or "" for plain numbers: what
 * exact values are written with. */
const char *unit_si_word(fb_dim dim);

/* Formats an SI value in the display unit with %g-like precision, e.g. "0.4 mm". */
void unit_format(double si, fb_dim dim, char *out, size_t outlen);

/* 0 if si lies within [lo, hi]; else -1 and "the span -1 s is out of range (valid: 1 s ..
 * 3600 s)", the value called `what`. */
int unit_check_range(double si, fb_dim dim, double lo, double hi, const char *what, fb_error *err);

/* The units accepted for a dimension, comma-separated, for help and errors. */
void unit_list(fb_dim dim, char *out, size_t outlen);

#endif
