/* schedule.h - input schedules over model time: constant, steps, ramp, PWM, sine, file samples.
 * A schedule is cut into smooth pieces so the integrator can restart exactly at every edge. */
#ifndef FINGERBENCH_SCHEDULE_H
#define FINGERBENCH_SCHEDULE_H

#include "fingerbench/base/error.h"

#include <stdbool.h>
#include <stddef.h>

/* The kinds, in the order the command language lists them; each has its row in the table of
 * schedule_kinds() (schedule.c), which is all a new waveform needs besides its functions. */
typedef enum fb_schedule_kind {
    FB_SCHEDULE_CONSTANT,
    FB_SCHEDULE_PWM,     /* level for duty*period, then 0, repeating from `origin` */
    FB_SCHEDULE_SINE,    /* offset + amplitude sin(2 pi f (t - origin)) */
    FB_SCHEDULE_RAMP,    /* from -> to, linearly over a duration that starts at `origin` */
    FB_SCHEDULE_STEPS,   /* value v_i from time t_i on; 0 before the first */
    FB_SCHEDULE_SAMPLES, /* (t_i, v_i) each held to the next (or linear), flat outside */
    FB_SCHEDULE_KIND_COUNT
} fb_schedule_kind;

/* The longest one run may take, and so the latest time a schedule, `at` or a file read back
 * may name (+-); a macro so help text can print it. */
#define FB_MAX_RUN_S 1e5

enum { FB_SCHEDULE_PATH_LEN = 512, FB_SCHEDULE_MAX_POINTS = 1000000 };

/* The largest level an input takes, in its own unit: 50 W/cm of power, 50 N of force. */
enum { FB_INPUT_MAX = 50 };

typedef struct fb_schedule {
    fb_schedule_kind kind;
    double origin_s; /* model time the schedule was started at */
    double level;    /* constant, PWM on-level */
    double from, to, duration_s;
    double period_s, duty;
    double offset, amplitude, frequency_hz;
    int count; /* steps and samples: points owned by the schedule */
    double *times;
    double *values;
    char path[FB_SCHEDULE_PATH_LEN]; /* samples: the file they came from */
    /* samples: interpolated linearly between rows (a smooth signal) instead of each row held
     * until the next (a stepped one, as a PWM sampled by a logger) */
    bool linear;
} fb_schedule;

/* One smooth stretch [start, end): value(t) = base + slope (t - start) + amp sin(omega (t -
 * origin)). */
typedef struct fb_piece {
    double start, end;
    double base, slope;
    double amp, omega, origin;
} fb_piece;

/* What a parameter measures: the input's own level (W/cm or N: the user of the schedule gives
 * its range), a time in s, a frequency in Hz or a fraction 0 .. 1. */
typedef enum fb_schedule_role {
    FB_ROLE_LEVEL,
    FB_ROLE_TIME,
    FB_ROLE_FREQ,
    FB_ROLE_RATIO
} fb_schedule_role;

typedef struct fb_schedule_param {
    const char *symbol;  /* its place holder in the usage line: "T" */
    const char *keyword; /* the word typed before it ("period"), or NULL */
    const char *what;    /* "the period", for errors and help */
    fb_schedule_role role;
    double lo, hi; /* valid range in SI; levels take the range their user gives */
    size_t offset; /* where it lives in fb_schedule (offsetof), for the generic checks */
} fb_schedule_param;

/* How a kind is written: a fixed list of numbers, repeated (time, value) pairs, or a file. */
typedef enum fb_schedule_shape {
    FB_SHAPE_NUMBERS,
    FB_SHAPE_PAIRS,
    FB_SHAPE_FILE
} fb_schedule_shape;

enum { FB_SCHEDULE_MAX_PARAMS = 4 };

/* One row per kind: its word, parameters and behaviour. */
typedef struct fb_schedule_class {
    const char *word; /* the command language's word; NULL for the constant, a bare value */
    fb_schedule_shape shape;
    int param_count; /* pairs: 2 (a time, then a level) */
    fb_schedule_param params[FB_SCHEDULE_MAX_PARAMS];
    const char *help; /* what it does, in its usage's symbols: "V from time T on" */
    /* Numbers: p[0 .. param_count-1]. Pairs: count (time, value) pairs in p. Files: NULL. */
    int (*make)(fb_schedule *out, double origin_s, const double *p, int count, fb_error *err);
    fb_piece (*piece_at)(const fb_schedule *s, double t);
    void (*extremes)(const fb_schedule *s, double *lo, double *hi);
    void (*describe)(const fb_schedule *s, const char *unit, char *out, size_t outlen);
} fb_schedule_class;

/* The table, indexed by fb_schedule_kind. */
const fb_schedule_class *schedule_kinds(int *count);
const fb_schedule_class *schedule_class_of(fb_schedule_kind kind);

fb_schedule schedule_constant(double value);
fb_schedule schedule_ramp(double origin_s, double from, double to, double duration_s);
fb_schedule schedule_pwm(double origin_s, double level, double period_s, double duty);
fb_schedule schedule_sine(double origin_s, double offset, double amplitude, double frequency_hz);

/* Steps and samples copy the points; times must be finite and strictly increasing. */
int schedule_steps(fb_schedule *out, const double *times, const double *values, int count,
                   fb_error *err);
int schedule_samples(fb_schedule *out, const double *times, const double *values, int count,
                     fb_error *err);

/* Checks a schedule's numbers (finite, durations and periods > 0, duty in [0, 1]) and that
 * its values stay within [lo, hi]. */
int schedule_check_range(const fb_schedule *s, double lo, double hi, fb_error *err);

/* Deep copy and release of the owned points. */
int schedule_copy(fb_schedule *dst, const fb_schedule *src, fb_error *err);
void schedule_free(fb_schedule *s);

/* The piece that holds t; inputs are right-continuous, so t on an edge gets the later piece. */
fb_piece schedule_piece_at(const fb_schedule *s, double t);
double piece_value(const fb_piece *p, double t);
/* d value / dt within the piece. */
double piece_rate(const fb_piece *p, double t);
double schedule_value(const fb_schedule *s, double t);

/* The latest time in (since, t] at which the value jumps (a step's or a PWM edge's), or
 * -INFINITY when it does not jump there. */
double schedule_last_jump(const fb_schedule *s, double t, double since);

/* Writes the schedule in the command language's words, e.g. "pwm 3.4 period 2 duty 40%";
 * `unit` is appended to levels. */
void schedule_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen);

#endif
