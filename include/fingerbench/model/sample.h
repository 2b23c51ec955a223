/* sample.h - one row of output: the state and everything derived from it at one model time.
 * In display units (deg, mm); the column table (lang/words/columns.h) names and writes each field. */
#ifndef FINGERBENCH_SAMPLE_H
#define FINGERBENCH_SAMPLE_H

#include <stddef.h>

typedef struct fb_sample {
    double t;
    double power;  /* W/cm; 0 in force-input mode */
    double temp;   /* K above ambient; 0 in force-input mode */
    double temp_c; /* the muscle's own temperature, deg C: the ambient plus temp */
    double force;  /* N, the muscle's (or the scheduled) force, may be negative */
    double tendon; /* N, max(force, 0) */
    double tau[3]; /* N m */
    double q_deg[3];
    double w_degs[3];
    double joint_mm[4][2]; /* base, PIP, DIP, fingertip */
    double defl_mm;
    double target;            /* control: the target, deg or mm as the measure; 0 without control */
    double measured;          /* control: the controlled quantity's true value, deg or mm */
    double step_t;            /* control: when the target's present step began, s */
    double contact_n;         /* N, the objects' push summed over links and objects */
    double contact_link_n[3]; /* N, per link */
    int on_stop[3];           /* -1 on the lower stop, +1 on the upper, 0 free */
    int control_on;           /* closed-loop control sets the power */
    int control_measure;      /* what it holds: 0..2 q1..q3, 3 the fingertip deflection */
    int saturated;            /* the controller asked for power outside 0 .. pmax */
    int hot;                  /* the muscle is above its tmax */
    int cut;                  /* the thermal limit holds the power at 0 */
    int objects;              /* objects are set (contact.h): the trace has the contact columns */
} fb_sample;

/* The doubles come first, then the ints, `objects` the last: the summary folds each by its
 * place (summary.h), and counts the ints up to it, not to the struct's end, whose padding is
 * no field. */
enum {
    FB_SAMPLE_DOUBLES = offsetof(fb_sample, on_stop) / sizeof(double),
    FB_SAMPLE_INTS =
        (offsetof(fb_sample, objects) + sizeof(int) - offsetof(fb_sample, on_stop)) / sizeof(int)
};

#endif
