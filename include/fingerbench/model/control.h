/* control.h - a sampled PID that sets the muscle power from a measured joint angle or fingertip
 * deflection: zero-order hold, sensor delay, seeded noise, 0..pmax actuator with anti-windup. */
#ifndef FINGERBENCH_CONTROL_H
#define FINGERBENCH_CONTROL_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/config.h"
#include "fingerbench/model/schedule.h"

#include <stdbool.h>

typedef enum fb_control_measure {
    FB_CONTROL_Q1,
    FB_CONTROL_Q2,
    FB_CONTROL_Q3,
    FB_CONTROL_DEFL
} fb_control_measure;

/* Gains act on the measure in SI (rad or m): kp W/cm per unit, ki per unit second, kd W/cm s
 * per unit. Noise is the standard deviation added to each measurement, in the same unit. */
typedef struct fb_control_law {
    fb_control_measure measure;
    double kp, ki, kd;
    bool derived_gains; /* kp, ki, kd follow the configuration (control_derive_gains) */
    double rate_hz;     /* controller samples per second, at t = k / rate */
    double delay_s;     /* sensor latency: the update at t uses the measurement at t - delay */
    double noise;
    unsigned long seed;
    double pmax; /* W/cm; the actuator gives 0 .. pmax (it can only heat) */
} fb_control_law;

typedef struct fb_controller {
    bool on;
    fb_control_law law;
    fb_schedule target; /* SI */
    double integral;    /* W/cm */
    double last_measured;
    bool have_last;
    double t_on;         /* when it was switched on: no measurement before that */
    double step_t;       /* when the target last changed by a command (or control came on) */
    double target_set_t; /* when the target schedule was given: its own jumps count from then */
    double power;        /* held until the next update */
    bool saturated;
    bool held_off; /* the thermal limit holds the power at 0: the integral must not wind up */
    long next_measure, next_update; /* sample indices k */
    double *fifo;                   /* measurements taken, not yet used */
    int fifo_cap, fifo_head, fifo_count;
    void *rng; /* gsl_rng, seeded from law.seed at every reset */
} fb_controller;

/* The defaults of `control`: rate 10 Hz, no delay or noise, seed 1, pmax 10 W/cm. */
void control_law_defaults(fb_control_law *law);

/* The design gains for the configuration (see the README, Closed-loop control): a PI whose zero
 * cancels the muscle's slowest pole and whose loop crosses over at `crossover` rad/s. */
int control_derive_gains(const fb_config *cfg, fb_control_measure measure, fb_control_law *law,
                         fb_error *err);

/* The measure's steady-state gain per W/cm of power (rad or m), linear, gravity aside. */
int control_plant_gain(const fb_config *cfg, fb_control_measure measure, double *gain,
                       fb_error *err);

/* Switches on (or replaces law and target of) a controller; the running state is kept when the
 * measure is unchanged, so a new target or gain takes over without a bump. */
int control_set(fb_controller *c, const fb_control_law *law, const fb_schedule *target, double now,
                fb_error *err);
void control_off(fb_controller *c);
void control_free(fb_controller *c);

/* Back to t = 0: state cleared, random numbers reseeded; law and target kept. */
void control_reset(fb_controller *c);

/* The next time >= 0 at which the controller measures or updates; INFINITY when off. */
double control_next_time(const fb_controller *c);

/* Is there a measurement or update due at t (within the grid tolerance)? */
bool control_due(const fb_controller *c, double t);

/* At a due time: takes the measurement(s) due (true value `measured`, noise added) and runs the
 * update due, which sets the held power. */
void control_advance(fb_controller *c, double t, double measured);

/* The target at t (SI). */
double control_target(const fb_controller *c, double t);

/* When the step the target is in at t began: the last change by a command, or a jump of the
 * target's own schedule (a step, a PWM edge) since it was given, whichever is later. */
double control_step_start(const fb_controller *c, double t);

#endif
