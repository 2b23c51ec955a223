/* DESIGN
 * The controller is sampled: the sim stops at each measurement time k / rate - delay (clamped to
 * 0) and each update time k / rate, hands the true measured value in, and holds the power the
 * update computes until the next one (zero-order hold). Measurements wait in a FIFO for the
 * update they belong to, so any delay works, not only whole periods.
 *
 * The law is a PID with the derivative on the measurement (no kick when the target moves) and
 * anti-windup by clamping: the integral stops growing while the output is saturated and the
 * error pushes further into the saturation. */
#include "fingerbench/model/control.h"

#include "fingerbench/model/muscle.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double TIME_TOL_S = 1e-9;

void control_law_defaults(fb_control_law *law)
{
    memset(law, 0, sizeof *law);
    law->rate_hz = 10.0;
    law->seed = 1;
    law->pmax = 10.0;
    law->derived_gains = true;
}

/* Distance from joint i to the fingertip along the straight finger: how far the tip moves per
 * radian of joint i at rest. */
static double lever_to_tip(const fb_config *cfg, int joint)
{
    double d = 0.0;
    for (int j = joint; j < 3; j++)
        d += cfg->length_m[j];
    return d;
}

int control_plant_gain(const fb_config *cfg, fb_control_measure measure, double *gain,
                       fb_error *err)
{
    double per_newton = 0.0;
    for (int i = 0; i < 3; i++) {
        if (measure != FB_CONTROL_DEFL && (int)measure != i)
            continue;
        double k = 0.0;
        if (config_joint_stiffness(cfg, i, &k, err))
            return -1;
        double q_per_newton = cfg->share[i] * cfg->offset_m / k;
        per_newton +=
            measure == FB_CONTROL_DEFL ? lever_to_tip(cfg, i) * q_per_newton : q_per_newton;
    }
    *gain = per_newton * muscle_dc_gain_chain(&cfg->muscle);
    if (!(*gain > 0.0) || !isfinite(*gain))
        return fb_fail(err,
                       "the muscle does not move this joint at steady state (gain %g): "
                       "no gains can be derived",
                       *gain);
    return 0;
}

/* The loop crosses over at two thirds of the muscle's middle pole (TF2's, 0.29 rad/s with the
 * paper's coefficients): slow enough that the pole and TF1's right-half-plane zero (3.2 rad/s)
 * cost little phase, fast enough to settle (time constant about 5 s) long before 90 s. */
static double design_crossover(const double pole_magnitude[3])
{
    return 2.0 / 3.0 * pole_magnitude[1];
}

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int control_derive_gains(const fb_config *cfg, fb_control_measure measure, fb_control_law *law,
                         fb_error *err)
{
    double gain = 0.0, re[3], im[3], mag[3];
    if (control_plant_gain(cfg, measure, &gain, err) || muscle_poles(&cfg->muscle, re, im, err))
        return -1;
    for (int i = 0; i < 3; i++)
        mag[i] = hypot(re[i], im[i]);
    qsort(mag, 3, sizeof mag[0], compare_double);
    if (!(mag[0] > 0.0))
        return fb_fail(err, "the muscle has a pole at 0: no gains can be derived");
    double crossover = design_crossover(mag);
    /* C(s) = ki (s / p_slow + 1) / s cancels the slowest pole p_slow; what is left of the loop
     * is about ki G(0) / s at low frequency, which crosses over at ki G(0). */
    law->ki = crossover / gain;
    law->kp = law->ki / mag[0];
    law->kd = 0.0;
    return 0;
}

static long first_index_at_or_after(double t, double rate_hz)
{
    return (long)ceil(t * rate_hz - TIME_TOL_S * rate_hz);
}

static void reset_at(fb_controller *c, double t)
{
    c->integral = 0.0;
    c->have_last = false;
    c->last_measured = 0.0;
    c->power = 0.0;
    c->saturated = false;
    c->t_on = t;
    c->next_update = first_index_at_or_after(t, c->law.rate_hz);
    c->next_measure = c->next_update;
    c->fifo_head = 0;
    c->fifo_count = 0;
    if (c->rng)
        gsl_rng_set(c->rng, c->law.seed);
}

void control_reset(fb_controller *c)
{
    reset_at(c, 0.0);
    c->step_t = c->target_set_t = 0.0;
}

static int check_law(const fb_control_law *law, fb_error *err)
{
    if (!(law->rate_hz >= 0.1 && law->rate_hz <= 10000.0))
        return fb_fail(err, "control: the rate must be 0.1 .. 10000 Hz");
    if (!(law->delay_s >= 0.0 && law->delay_s <= 10.0))
        return fb_fail(err, "control: the delay must be 0 .. 10 s");
    if (!(law->delay_s * law->rate_hz <= 100000.0))
        return fb_fail(err, "control: a delay of more than 100000 samples");
    if (!(law->pmax > 0.0 && law->pmax <= FB_INPUT_MAX))
        return fb_fail(err, "control: pmax must be above 0 and at most %d W/cm", FB_INPUT_MAX);
    if (!isfinite(law->kp + law->ki + law->kd) || !(law->noise >= 0.0) || !isfinite(law->noise))
        return fb_fail(err, "control: gains and noise must be finite (noise >= 0)");
    return 0;
}

int control_set(fb_controller *c, const fb_control_law *law, const fb_schedule *target, double now,
                fb_error *err)
{
    if (check_law(law, err))
        return -1;
    bool keep = c->on && c->law.measure == law->measure && c->law.rate_hz == law->rate_hz &&
                c->law.delay_s == law->delay_s;
    int cap = (int)ceil(law->delay_s * law->rate_hz) + 2;
    double *fifo = keep ? NULL : malloc(sizeof(double) * (size_t)cap);
    if (!keep && !fifo)
        return fb_fail(err, "out of memory for the controller");
    /* a new step when the target jumps now; new gains or a new waveform from the value the
     * target has keep the step going */
    bool new_step = !c->on || c->law.measure != law->measure ||
                    schedule_value(&c->target, now) != schedule_value(target, now);
    fb_schedule copy;
    if (schedule_copy(&copy, target, err) ||
        (!c->rng && !(c->rng = gsl_rng_alloc(gsl_rng_mt19937)))) {
        free(fifo);
        return fb_fail(err, "out of memory for the controller");
    }
    if (c->on)
        schedule_free(&c->target);
    c->target = copy;
    c->law = *law;
    if (!keep) {
        free(c->fifo);
        c->fifo = fifo;
        c->fifo_cap = cap;
        reset_at(c, now);
    }
    c->target_set_t = now;
    if (new_step)
        c->step_t = now;
    c->on = true;
    return 0;
}

void control_off(fb_controller *c)
{
    if (c->on)
        schedule_free(&c->target);
    c->on = false;
    c->power = 0.0;
    c->saturated = false;
}

void control_free(fb_controller *c)
{
    control_off(c);
    free(c->fifo);
    if (c->rng)
        gsl_rng_free(c->rng);
    memset(c, 0, sizeof *c);
}

static double measure_time(const fb_controller *c, long k)
{
    return fmax(c->t_on, (double)k / c->law.rate_hz - c->law.delay_s);
}

static double update_time(const fb_controller *c, long k)
{
    return (double)k / c->law.rate_hz;
}

double control_next_time(const fb_controller *c)
{
    if (!c->on)
        return INFINITY;
    return fmin(measure_time(c, c->next_measure), update_time(c, c->next_update));
}

bool control_due(const fb_controller *c, double t)
{
    return c->on && control_next_time(c) <= t + TIME_TOL_S;
}

double control_target(const fb_controller *c, double t)
{
    return c->on ? schedule_value(&c->target, t) : NAN;
}

double control_step_start(const fb_controller *c, double t)
{
    return fmax(c->step_t, schedule_last_jump(&c->target, t, c->target_set_t));
}

static void measure(fb_controller *c, double measured)
{
    double noise = c->law.noise > 0.0 ? gsl_ran_gaussian(c->rng, c->law.noise) : 0.0;
    if (c->fifo_count < c->fifo_cap) {
        c->fifo[(c->fifo_head + c->fifo_count) % c->fifo_cap] = measured + noise;
        c->fifo_count++;
    }
    c->next_measure++;
}

static void update(fb_controller *c, double t)
{
    const fb_control_law *law = &c->law;
    double y = c->last_measured;
    if (c->fifo_count > 0) {
        y = c->fifo[c->fifo_head];
        c->fifo_head = (c->fifo_head + 1) % c->fifo_cap;
        c->fifo_count--;
    }
    double period = 1.0 / law->rate_hz, error = control_target(c, t) - y;
    double derivative = c->have_last ? -law->kd * (y - c->last_measured) / period : 0.0;
    double proportional = law->kp * error, step = law->ki * period * error;
    double unclamped = proportional + c->integral + step + derivative;
    bool pushing_out = (unclamped > law->pmax && error > 0.0) || (unclamped < 0.0 && error < 0.0) ||
                       (c->held_off && error > 0.0);
    if (!pushing_out)
        c->integral += step;
    double u = proportional + c->integral + derivative;
    c->saturated = u > law->pmax || u < 0.0;
    c->power = fmin(fmax(u, 0.0), law->pmax);
    c->last_measured = y;
    c->have_last = true;
    c->next_update++;
}

void control_advance(fb_controller *c, double t, double measured)
{
    while (c->on && measure_time(c, c->next_measure) <= t + TIME_TOL_S &&
           c->next_measure <= c->next_update + c->fifo_cap - 1)
        measure(c, measured);
    if (c->on && update_time(c, c->next_update) <= t + TIME_TOL_S)
        update(c, t);
}
