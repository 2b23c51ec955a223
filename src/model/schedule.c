#include "fingerbench/model/schedule.h"

#include <math.h>
#include <stdbool.h>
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

static int check_points(const double *times, const double *values, int stride, int count,
                        fb_error *err)
{
    if (count < 1)
        return fb_fail(err, "a schedule needs at least one point, not %d", count);
    if (count > FB_SCHEDULE_MAX_POINTS)
        return fb_fail(err, "%d points is more than the %d a schedule takes", count,
                       FB_SCHEDULE_MAX_POINTS);
    for (int i = 0; i < count; i++) {
        double t = times[i * stride], v = values[i * stride];
        if (!isfinite(t) || !isfinite(v))
            return fb_fail(err, "point %d: time and value must be finite numbers", i + 1);
        if (i > 0 && !(t > times[(i - 1) * stride]))
            return fb_fail(err, "point %d: time %g s is not after the previous %g s", i + 1, t,
                           times[(i - 1) * stride]);
    }
    return 0;
}

/* Copies count points read every `stride` doubles from times and values. */
static int own_points(fb_schedule *out, fb_schedule_kind kind, const double *times,
                      const double *values, int stride, int count, fb_error *err)
{
    if (check_points(times, values, stride, count, err))
        return -1;
    *out = (fb_schedule){.kind = kind, .count = count};
    out->times = malloc(sizeof(double) * (size_t)count);
    out->values = malloc(sizeof(double) * (size_t)count);
    if (!out->times || !out->values) {
        schedule_free(out);
        return fb_fail(err, "out of memory for %d schedule points", count);
    }
    for (int i = 0; i < count; i++) {
        out->times[i] = times[i * stride];
        out->values[i] = values[i * stride];
    }
    return 0;
}

int schedule_steps(fb_schedule *out, const double *times, const double *values, int count,
                   fb_error *err)
{
    if (count < 1)
        return fb_fail(err, "steps need at least one time and value");
    return own_points(out, FB_SCHEDULE_STEPS, times, values, 1, count, err);
}

int schedule_samples(fb_schedule *out, const double *times, const double *values, int count,
                     fb_error *err)
{
    if (count < 2)
        return fb_fail(err, "samples need at least two rows (time, value), got %d", count);
    return own_points(out, FB_SCHEDULE_SAMPLES, times, values, 1, count, err);
}

int schedule_copy(fb_schedule *dst, const fb_schedule *src, fb_error *err)
{
    if (src->count == 0) {
        *dst = *src;
        dst->times = dst->values = NULL;
        return 0;
    }
    if (own_points(dst, src->kind, src->times, src->values, 1, src->count, err))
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
    if (!s->linear)
        return flat(s->times[i], s->times[i + 1], s->values[i]);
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

static const char *const ROLE_UNIT[] = {
    [FB_ROLE_LEVEL] = "", [FB_ROLE_TIME] = " s", [FB_ROLE_FREQ] = " Hz", [FB_ROLE_RATIO] = ""};

static double param_of(const fb_schedule *s, const fb_schedule_param *p)
{
    return *(const double *)((const char *)s + p->offset);
}

/* Every parameter finite, and those that are not levels within their row's range. */
static int check_shape(const fb_schedule *s, fb_error *err)
{
    const fb_schedule_class *c = schedule_class_of(s->kind);
    if (!isfinite(s->origin_s))
        return fb_fail(err, "schedule numbers must be finite");
    for (int i = 0; c->shape == FB_SHAPE_NUMBERS && i < c->param_count; i++) {
        const fb_schedule_param *p = &c->params[i];
        double v = param_of(s, p);
        if (!isfinite(v))
            return fb_fail(err, "schedule numbers must be finite");
        if (p->role != FB_ROLE_LEVEL && !(v >= p->lo && v <= p->hi))
            return fb_fail(err, "%s: %s must be %g .. %g%s, got %g%s", c->word, p->what, p->lo,
                           p->hi, ROLE_UNIT[p->role], v, ROLE_UNIT[p->role]);
    }
    return 0;
}

int schedule_check_range(const fb_schedule *s, double lo, double hi, fb_error *err)
{
    if (check_shape(s, err))
        return -1;
    double vmin = 0.0, vmax = 0.0;
    schedule_class_of(s->kind)->extremes(s, &vmin, &vmax);
    if (vmin < lo || vmax > hi)
        return fb_fail(err, "the schedule reaches %g..%g, outside the valid %g..%g", vmin, vmax, lo,
                       hi);
    return 0;
}

/* ---- The kinds: constructor from the parsed numbers, pieces, value range, description. */

static int make_constant(fb_schedule *out, double origin_s, const double *p, int count,
                         fb_error *err)
{
    (void)origin_s, (void)count, (void)err;
    *out = schedule_constant(p[0]);
    return 0;
}

static fb_piece constant_piece(const fb_schedule *s, double t)
{
    (void)t;
    return flat(-FOREVER, FOREVER, s->level);
}

static void constant_extremes(const fb_schedule *s, double *lo, double *hi)
{
    *lo = *hi = s->level;
}

static void constant_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    if (s->level == 0.0)
        snprintf(out, outlen, "off");
    else
        snprintf(out, outlen, "%g %s", s->level, unit);
}

static int make_pwm(fb_schedule *out, double origin_s, const double *p, int count, fb_error *err)
{
    (void)count, (void)err;
    *out = schedule_pwm(origin_s, p[0], p[1], p[2]);
    return 0;
}

static void pwm_extremes(const fb_schedule *s, double *lo, double *hi)
{
    *lo = fmin(0.0, s->level);
    *hi = fmax(0.0, s->level);
}

static void pwm_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    snprintf(out, outlen, "pwm %g %s, %g s, %g%%", s->level, unit, s->period_s, s->duty * 100.0);
}

static int make_sine(fb_schedule *out, double origin_s, const double *p, int count, fb_error *err)
{
    (void)count, (void)err;
    *out = schedule_sine(origin_s, p[0], p[1], p[2]);
    return 0;
}

static fb_piece sine_piece(const fb_schedule *s, double t)
{
    (void)t;
    return (fb_piece){.start = -FOREVER,
                      .end = FOREVER,
                      .base = s->offset,
                      .amp = s->amplitude,
                      .omega = 2.0 * M_PI * s->frequency_hz,
                      .origin = s->origin_s};
}

static void sine_extremes(const fb_schedule *s, double *lo, double *hi)
{
    *lo = s->offset - fabs(s->amplitude);
    *hi = s->offset + fabs(s->amplitude);
}

static void sine_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    snprintf(out, outlen, "sine %g%+g %s, %g Hz", s->offset, s->amplitude, unit, s->frequency_hz);
}

static int make_ramp(fb_schedule *out, double origin_s, const double *p, int count, fb_error *err)
{
    (void)count, (void)err;
    *out = schedule_ramp(origin_s, p[0], p[1], p[2]);
    return 0;
}

static void ramp_extremes(const fb_schedule *s, double *lo, double *hi)
{
    *lo = fmin(s->from, s->to);
    *hi = fmax(s->from, s->to);
}

static void ramp_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    snprintf(out, outlen, "ramp %g..%g %s over %g s", s->from, s->to, unit, s->duration_s);
}

/* p holds `count` (time, value) pairs. */
static int make_steps(fb_schedule *out, double origin_s, const double *p, int count, fb_error *err)
{
    (void)origin_s;
    if (count < 1)
        return fb_fail(err, "steps need at least one time and value");
    return own_points(out, FB_SCHEDULE_STEPS, p, p + 1, 2, count, err);
}

/* Steps start from 0 before the first; samples are held at their first value. */
static void points_extremes(const fb_schedule *s, double *lo, double *hi)
{
    *lo = *hi = s->kind == FB_SCHEDULE_STEPS ? 0.0 : s->values[0];
    for (int i = 0; i < s->count; i++) {
        *lo = fmin(*lo, s->values[i]);
        *hi = fmax(*hi, s->values[i]);
    }
}

static void steps_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    (void)unit;
    snprintf(out, outlen, "steps (%d)", s->count);
}

static void samples_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    (void)unit;
    snprintf(out, outlen, "file %s (%d rows%s)", s->path, s->count, s->linear ? ", linear" : "");
}

#define AT(field) offsetof(fb_schedule, field)
#define LEVEL(sym, what, field)                                                                    \
    {                                                                                              \
        sym, NULL, what, FB_ROLE_LEVEL, 0.0, 0.0, AT(field)                                        \
    }

/* One row a kind: word, shape, parameters, help, then constructor, pieces, range, description.
 * The command language reads its forms, usage, help and ranges from here. */
/* clang-format off */
static const fb_schedule_class KINDS[FB_SCHEDULE_KIND_COUNT] = {
    [FB_SCHEDULE_CONSTANT] = {NULL, FB_SHAPE_NUMBERS, 1,
        {LEVEL("VALUE", "the level", level)},
        "held from now on",
        make_constant, constant_piece, constant_extremes, constant_describe},
    [FB_SCHEDULE_PWM] = {"pwm", FB_SHAPE_NUMBERS, 3,
        {LEVEL("L", "the level", level),
         {"T", "period", "the period", FB_ROLE_TIME, 1e-3, 1e4, AT(period_s)},
         {"D", "duty", "the duty", FB_ROLE_RATIO, 0.0, 1.0, AT(duty)}},
        "L for D of each period T, then 0",
        make_pwm, pwm_piece, pwm_extremes, pwm_describe},
    [FB_SCHEDULE_SINE] = {"sine", FB_SHAPE_NUMBERS, 3,
        {LEVEL("O", "the offset", offset), LEVEL("A", "the amplitude", amplitude),
         {"F", NULL, "the frequency", FB_ROLE_FREQ, 1e-4, 1e3, AT(frequency_hz)}},
        "O + A sin(2 pi F t)",
        make_sine, sine_piece, sine_extremes, sine_describe},
    [FB_SCHEDULE_RAMP] = {"ramp", FB_SHAPE_NUMBERS, 3,
        {LEVEL("A", "the level", from), LEVEL("B", "the level", to),
         {"T", "over", "the ramp time", FB_ROLE_TIME, 1e-6, FB_MAX_RUN_S, AT(duration_s)}},
        "from A to B in T, then B",
        make_ramp, ramp_piece, ramp_extremes, ramp_describe},
    [FB_SCHEDULE_STEPS] = {"steps", FB_SHAPE_PAIRS, 2,
        {{"T", NULL, "the step time", FB_ROLE_TIME, 0.0, FB_MAX_RUN_S, 0}, LEVEL("V", "the level", level)},
        "V from time T on (0 before the first)",
        make_steps, steps_piece, points_extremes, steps_describe},
    [FB_SCHEDULE_SAMPLES] = {"file", FB_SHAPE_FILE, 0, {{0}},
        "rows of time and value, each held to the next (linear: interpolated)",
        NULL, samples_piece, points_extremes, samples_describe},
};
/* clang-format on */

#undef LEVEL
#undef AT

const fb_schedule_class *schedule_kinds(int *count)
{
    *count = FB_SCHEDULE_KIND_COUNT;
    return KINDS;
}

const fb_schedule_class *schedule_class_of(fb_schedule_kind kind)
{
    return &KINDS[kind];
}

fb_piece schedule_piece_at(const fb_schedule *s, double t)
{
    return KINDS[s->kind].piece_at(s, t);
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

/* How far back a search for the last jump looks: steps repeating one value are rare, and each
 * look is a piece lookup. */
enum { JUMP_LOOKBACK_PIECES = 64 };

static bool jumps_at(const fb_piece *before, const fb_piece *after)
{
    double a = piece_value(before, after->start), b = piece_value(after, after->start);
    /* a ramp's end reached by slope times duration may miss its level by a rounding */
    return fabs(a - b) > 1e-9 * (fabs(a) + fabs(b)) + 1e-300;
}

double schedule_last_jump(const fb_schedule *s, double t, double since)
{
    fb_piece p = schedule_piece_at(s, t);
    for (int n = 0; n < JUMP_LOOKBACK_PIECES && p.start > since && isfinite(p.start); n++) {
        fb_piece before = schedule_piece_at(s, nextafter(p.start, -INFINITY));
        if (jumps_at(&before, &p))
            return p.start;
        p = before;
    }
    return -INFINITY;
}

void schedule_describe(const fb_schedule *s, const char *unit, char *out, size_t outlen)
{
    KINDS[s->kind].describe(s, unit, out, outlen);
}
