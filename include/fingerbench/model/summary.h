/* summary.h - per-run figures folded from the sampled trace: peaks, minima, t90, finals.
 * t90 needs the final peak, so the running maxima are kept as they rise. */
#ifndef FINGERBENCH_SUMMARY_H
#define FINGERBENCH_SUMMARY_H

#include "fingerbench/model/sample.h"

typedef struct fb_rise {
    double *t, *value;
    int count, cap;
} fb_rise;

/* The step response of the controlled quantity since the target last jumped (display units). */
typedef struct fb_control_summary {
    int active;
    double start_t, start_value, target;
    double peak_excursion;  /* furthest move towards (and past) the target */
    double t10, t90;        /* first times 10 % and 90 % of the step were covered; NAN before */
    double settled_since_t; /* since when it has stayed within 2 % of the target; NAN if not */
    double final_error;     /* target - value at the last sample */
    long samples, saturated_samples;
} fb_control_summary;

typedef struct fb_summary {
    long count;
    double q_peak[3], q_min[3];
    double w_peak[3], w_min[3];
    double defl_peak, defl_peak_t;
    fb_sample final;
    fb_rise rise[3];
    fb_control_summary control;
} fb_summary;

void summary_init(fb_summary *s);
void summary_free(fb_summary *s);

/* A deep copy (the rise records too); -1 with dst empty when memory runs out. */
int summary_copy(fb_summary *dst, const fb_summary *src);

/* Folds one sample in; -1 only when memory for the rise record runs out. */
int summary_add(fb_summary *s, const fb_sample *sample);

/* The first sample time at which angle `joint` reached 90 % of its peak; NAN if the peak
 * is not positive or no sample was taken. */
double summary_t90(const fb_summary *s, int joint);

/* Control figures of the current step: rise (10-90 %) and settling (2 % of the target) times
 * from the step, overshoot as a fraction of the step; NAN where undefined (not yet reached). */
double summary_control_rise(const fb_summary *s);
double summary_control_settle(const fb_summary *s);
double summary_control_overshoot(const fb_summary *s);

#endif
