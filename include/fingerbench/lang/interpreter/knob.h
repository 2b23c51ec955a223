/* knob.h - what a what-if command (sweep, solve, fit, tune) turns: a number parameter of the
 * model or the level of a constant input, with its range and the scene line that sets it. */
#ifndef FINGERBENCH_KNOB_H
#define FINGERBENCH_KNOB_H

#include "fingerbench/lang/words/params.h"
#include "fingerbench/model/schedule.h"

#include <stdbool.h>
#include <stddef.h>

/* What a what-if command varies: a number parameter, or the level of a constant input. */
typedef enum fb_knob_kind { FB_KNOB_PARAM, FB_KNOB_POWER, FB_KNOB_FORCE } fb_knob_kind;

typedef struct fb_knob {
    fb_knob_kind kind;
    const fb_param *param; /* FB_KNOB_PARAM only */
    const char *name;      /* "thickness", "power" */
    fb_dim dim;
    double min_si, max_si;
} fb_knob;

/* A knob's line goes in fb_rerun.held for a parameter, in .overrides for an input level. */
bool knob_is_held(const fb_knob *k);
/* Any number parameter of the model (`help set`; not a run setting, params.h), `power` or
 * `force`. */
int knob_find(const char *name, fb_knob *out, fb_error *err);

/* Whether si lies in the knob's range: the one check of it, for every command that turns one. */
bool knob_in_range(const fb_knob *k, double si);

/* Appends the scene line that sets the knob to si exactly ("set thickness 0.0004m\n",
 * "power 3.4W/cm\n") to out; returns -1 if it does not fit. */
int knob_line(const fb_knob *k, double si, char *out, size_t len);

#endif
