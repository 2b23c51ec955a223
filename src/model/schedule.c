#include "fingerbench/model/schedule.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double FOREVER = INFINITY;

fb_schedule schedule_constant(double value)
{
    return (fb_schedule){.kind = FB_SCHEDULE_CONSTANT, .level = value};
}

fb_schedule schedule_ramp(double origin_s, double from, double to, double duration_s)
{
    return (fb_schedule){.kind = FB_SCHEDULE_RAMP,
                         .origin_s = origin_s,
                         .from = from,
                         .to = to,
                         .duration_s = duration_s};
}

fb_schedule schedule_pwm(double origin_s, double level, double period_s, double duty)
{
    return (fb_schedule){.kind = FB_SCHEDULE_PWM,
                         .origin_s = origin_s,
                         .level = level,
                         .period_s = period_s,
                         .duty = duty};
}

fb_schedule schedule_sine(double origin_s, double offset, double amplitude, double frequency_hz)
{
    return (fb_schedule){.kind = FB_SCHEDULE_SINE,
                         .origin_s = origin_s,
                         .offset = offset,
                         .amplitude = amplitude,
                         .frequency_hz = frequency_hz};
}

static int check_points(const double *times, const double *values, int count, fb_error *err)
{
    if (count > FB_SCHEDULE_MAX_POINTS)
        return fb_fail(err, "%d points is more than the %d a schedule takes", count,
                       FB_SCHEDULE_MAX_POINTS);
    for (int i = 0; i < count; i++) {
        if (!isfinite(times[i]) || !isfinite(values[i]))
            return fb_fail(err, "point %d: time and value must be finite numbers", i + 1);
        if (i > 0 && !(times[i] > times[i - 1]))
            return fb_fail(err, "point %d: time %g s is not after the previous %g s", i + 1,
                           times[i], times[i - 1]);
    }
    return 0;
}

static int own_points(fb_schedule *out, fb_schedule_kind kind, const double *times,
                      const double *values, int count, fb_error *err)
{
    if (check_points(times, values, count, err))
        return -1;
    *out = (fb_schedule){.kind = kind, .count = count};
    out->times = malloc(sizeof(double) * (size_t)count);
    out->values = malloc(sizeof(double) * (size_t)count);
    if (!out->times || !out->values) {
        schedule_free(out);
        return fb_fail(err, "out of memory for %d schedule points", count);
    }
    memcpy(out->times, times, sizeof(double) * (size_t)count);
    memcpy(out->values, values, sizeof(double) * (size_t)count);
    return 0;
}

int schedule_steps(fb_schedule *out, const double *times, const double *values, int count,
                   fb_error *err)
{
    if (count < 1)
        return fb_fail(err, "steps need at least one time and value");
    return own_points(out, FB_SCHEDULE_STEPS, times, values, count, err);
}

int schedule_samples(fb_schedule *out, const double *times, const double *values, int count,
                     fb_error *err)
{
    if (count < 2)
        return fb_fail(err, "samples need at least two rows (time, value), got %d", count);
    return own_points(out, FB_SCHEDULE_SAMPLES, times, values, count, err);
}

int schedule_copy(fb_schedule *dst, const fb_schedule *src, fb_error *err)
{
    if (src->count == 0) {
        *dst = *src;
        dst->times = dst->values = NULL;
        return 0;
    }
    if (own_points(dst, src->kind, src->times, src->values, src->count, err))
        return -1;
    fb_schedule copy = *src;
    copy.times = dst->times;
    copy.values = dst->values;
    *dst = copy;
    return 0;
}

void schedule_free(fb_schedule *s)
{
    free(s->times);
    free(s->values);
    s->times = s->values = NULL;
    s->count = 0;
}

static int finite_all(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

static int check_shape(const fb_schedule *s, fb_error *err)
{
    const double numbers[] = {s->origin_s, s->level, s->from,   s->to,        s->duration_s,
                              s->period_s, s->duty,  s->offset, s->amplitude, s->frequency_hz};
    if (!finite_all(numbers, (int)(sizeof numbers / sizeof numbers[0])))
        return fb_fail(err, "schedule numbers must be finite");
    if (s->kind == FB_SCHEDULE_RAMP && !(s->duration_s > 0.0))
        return fb_fail(err, "a ramp needs a duration > 0 s");
    if (s->kind == FB_SCHEDULE_PWM && !(s->period_s >= 1e-3))
        return fb_fail(err, "a PWM period must be at least 1 ms, got %g s", s->period_s);
    if (s->kind == FB_SCHEDULE_PWM && !(s->duty >= 0.0 && s->duty <= 1.0))
        return fb_fail(err, "a PWM duty must be between 0%% and 100%%, got %g%%", s->duty * 100);
    if (s->kind == FB_SCHEDULE_SINE && !(s->frequency_hz > 0.0 && s->frequency_hz <= 1000.0))
        return fb_fail(err, "a sine frequency must be in (0, 1000] Hz, got %g Hz", s->frequency_hz);
    return 0;
}

static void value_extremes(const fb_schedule *s, double *lo, double *hi)
{
    switch (s->kind) {
    case FB_SCHEDULE_CONSTANT:
        *lo = *hi = s->level;
        return;
    case FB_SCHEDULE_RAMP:
        *lo = fmin(s->from, s->to);
        *hi = fmax(s->from, s->to);
        return;
    case FB_SCHEDULE_PWM:
        *lo = fmin(0.0, s->level);
        *hi = fmax(0.0, s->level);
        return;
    case FB_SCHEDULE_SINE:
        *lo = s->offset - fabs(s->amplitude);
        *hi = s->offset + fabs(s->amplitude);
        return;
    case FB_SCHEDULE_STEPS:
    case FB_SCHEDULE_SAMPLES:
        *lo = *hi = s->kind == FB_SCHEDULE_STEPS ? 0.0 : s->values[0];
        for (int i = 0; i < s->count; i++) {
            *lo = fmin(*lo, s->values[i]);
            *hi = fmax(*hi, s->values[i]);
        }
        return;
    }
}

int schedule_check_range(const fb_schedule *s, double lo, double hi, fb_error *err)
{
    if (check_shape(s, err))
        return -1;
    double vmin = 0.0, vmax = 0.0;
    value_extremes(s, &vmin, &vmax);
    if (vmin < lo || vmax > hi)
        return fb_fail(err, "the schedule reaches %g..%g, outside the valid %g..%g", vmin, vmax, lo,
                       hi);
    return 0;
}

static fb_piece flat(double start, double end, double value)
{
    return (fb_piece){.start = start, .end = end, .base = value};
}

static fb_piece pwm_piece(const fb_schedule *s, double t)
{
    double k = floor((t - s->origin_s) / s->period_s);
    /* The edges are recomputed from k exactly as the piece reports them, so a time that
     * landed on an edge always falls in the later piece. */
    if (t < s->origin_s + k * s->period_s)
        k -= 1.0;
    if (t >= s->origin_s + (k + 1.0) * s->period_s)
        k += 1.0;
    double on_start = s->origin_s + k * s->period_s;
    double on_end = on_start + s->duty * s->period_s;
    double next = s->origin_s + (k + 1.0) * s->period_s;
    if (t < on_end)
        return flat(on_start, on_end, s->level);
    return flat(on_end, next, 0.0);
}

/* Index of the last point at or before t, or -1 when t is before all of them. */
static int point_at_or_before(const fb_schedule *s, double t)
{
    int lo = -1, hi = s->count - 1;
    while (lo < hi) {
        int mid = lo + (hi - lo + 1) / 2;
        if (s->times[mid] <= t)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

static fb_piece steps_piece(const fb_schedule *s, double t)
{
    int i = point_at_or_before(s, t);
    if (i < 0)
        return flat(-FOREVER, s->times[0], 0.0);
    double end = i + 1 < s->count ? s->times[i + 1] : FOREVER;
    return flat(s->times[i], end, s->values[i]);
}

static fb_piece samples_piece(const fb_schedule *s, double t)
{
    int i = point_at_or_before(s, t);
    if (i < 0)
        return flat(-FOREVER, s->times[0], s->values[0]);
    if (i == s->count - 1)
        return flat(s->times[i], FOREVER, s->values[i]);
    double dt = s->times[i + 1] - s->times[i];
    return (fb_piece){.start = s->times[i],
                      .end = s->times[i + 1],
                      .base = s->values[i],
                      .slope = (s->values[i + 1] - s->values[i]) / dt};
}

static fb_piece ramp_piece(const fb_schedule *s, double t)
{
    double end = s->origin_s + s->duration_s;
    if (t < s->origin_s)
        return flat(-FOREVER, s->origin_s, s->from);
    if (t >= end)
        return flat(end, FOREVER, s->to);
    return (fb_piece){.start = s->origin_s,
                      .end = end,
                      .base = s->from,
                      .slope = (s->to - s->from) / s->duration_s};
}

fb_piece schedule_piece_at(const fb_schedule *s, double t)
{
    switch (s->kind) {
    case FB_SCHEDULE_CONSTANT:
        break;
    case FB_SCHEDULE_STEPS:
        return steps_piece(s, t);
    case FB_SCHEDULE_RAMP:
        return ramp_piece(s, t);
    case FB_SCHEDULE_PWM:
        return pwm_piece(s, t);
    case FB_SCHEDULE_SINE:
        return (fb_piece){.start = -FOREVER,
                          .end = FOREVER,
                          .base = s->offset,
                          .amp = s->amplitude,
                          .omega = 2.0 * M_PI * s->frequency_hz,
                          .origin = s->origin_s};
    case FB_SCHEDULE_SAMPLES:
        return samples_piece(s, t);
    }
    return flat(-FOREVER, FOREVER, s->level);
}

double piece_value(const fb_piece *p, double t)
{
    double v = p->base;
    if (p->slope != 0.0)
        v += p->slope * (t - p->start);
    if (p->amp != 0.0)
        v += p->amp * sin(p->omega * (t - p->origin));
    return v;
}

double piece_rate(const fb_piece *p, double t)
{
    double r = p->slope;
    if (p->amp != 0.0)
        r += p->amp * p->omega * cos(p->omega * (t - p->origin));
    return r;
}

double schedule_value(const fb_schedule *s, double t)
{
    fb_piece p = schedule_piece_at(s, t);
    return piece_value(&p, t);
}

void schedule_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    switch (s->kind) {
    case FB_SCHEDULE_CONSTANT:
        if (s->level == 0.0)
            snprintf(out, outlen, "off");
        else
            snprintf(out, outlen, "%g %s", s->level, unit);
        return;
    case FB_SCHEDULE_STEPS:
        snprintf(out, outlen, "steps (%d)", s->count);
        return;
    case FB_SCHEDULE_RAMP:
        snprintf(out, outlen, "ramp %g..%g %s over %g s", s->from, s->to, unit, s->duration_s);
        return;
    case FB_SCHEDULE_PWM:
        snprintf(out, outlen, "pwm %g %s, %g s, %g%%", s->level, unit, s->period_s,
                 s->duty * 100.0);
        return;
    case FB_SCHEDULE_SINE:
        snprintf(out, outlen, "sine %g%+g %s, %g Hz", s->offset, s->amplitude, unit,
                 s->frequency_hz);
        return;
    case FB_SCHEDULE_SAMPLES:
        snprintf(out, outlen, "file %s (%d rows)", s->path, s->count);
        return;
    }
}
