#include "fingerbench/lang/outputs/plot_axis.h"

#include <math.h>
#include <stddef.h>

static double nice_step(double span, int max_ticks)
{
    if (!(span > 0.0) || !isfinite(span))
        return 1.0;
    int intervals = max_ticks > 2 ? max_ticks - 1 : 1;
    double raw = span / intervals, mag = pow(10.0, floor(log10(raw)));
    static const double STEPS[] = {1.0, 2.0, 5.0, 10.0};
    for (size_t i = 0; i < sizeof STEPS / sizeof STEPS[0]; i++)
        if (STEPS[i] * mag >= raw * (1.0 - 1e-9))
            return STEPS[i] * mag;
    return 10.0 * mag;
}

static void fill_ticks(double lo, double hi, double step, fb_axis *out)
{
    out->lo = lo;
    out->hi = hi;
    out->step = step;
    out->ticks = 0;
    for (double k = ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k++) {
        if (out->ticks == AXIS_MAX_TICKS)
            break;
        double t = k * step;
        out->tick[out->ticks++] = fabs(t) < step * 1e-9 ? 0.0 : t;
    }
}

static int clamp_ticks(int max_ticks)
{
    return max_ticks > AXIS_MAX_TICKS ? AXIS_MAX_TICKS : max_ticks < 2 ? 2 : max_ticks;
}

void axis_ticks(double lo, double hi, int max_ticks, fb_axis *out)
{
    fill_ticks(lo, hi, nice_step(hi - lo, clamp_ticks(max_ticks)), out);
}

/* The next round step above `step`: 1 -> 2 -> 5 -> 10 (times a power of ten). */
static double next_step(double step)
{
    double mag = pow(10.0, floor(log10(step) + 1e-9)), f = step / mag;
    return (f < 1.5 ? 2.0 : f < 3.5 ? 5.0 : 10.0) * mag;
}

void axis_fit(double lo, double hi, int max_ticks, fb_axis *out)
{
    if (!isfinite(lo) || !isfinite(hi) || lo > hi) {
        lo = 0.0;
        hi = 1.0;
    }
    if (hi - lo < 1e-9 * fmax(1.0, fabs(hi))) {
        double pad = fmax(fabs(hi) * 0.1, 1e-3);
        lo -= pad;
        hi += pad;
    }
    /* Two ticks cannot hold data that straddle one; three always can. */
    max_ticks = clamp_ticks(max_ticks < 3 ? 3 : max_ticks);
    /* Widening the ends out to whole steps can take a tick more: then a larger step. */
    double step = nice_step(hi - lo, max_ticks), a, b;
    for (int guard = 0; guard < 64; guard++) {
        a = floor(lo / step + 1e-9) * step;
        b = ceil(hi / step - 1e-9) * step;
        if ((b - a) / step + 1.0 <= max_ticks + 1e-6)
            break;
        step = next_step(step);
    }
    fill_ticks(a, b, step, out);
}

int axis_decimals(double step)
{
    int d = (int)ceil(-log10(step) - 1e-9);
    return d < 0 ? 0 : d > 6 ? 6 : d;
}

void axis_time_window(bool show_all, double window_s, double first, double latest, double *t_left,
                      fb_axis *out)
{
    if (show_all) {
        axis_ticks(first, fmax(latest, first + PLOT_MIN_WINDOW_S), 6, out);
        return;
    }
    /* Paging forward by a quarter: most frames then only add dots at the right, cheap to send. */
    if (latest < *t_left)
        *t_left = 0.0;
    while (latest > *t_left + window_s)
        *t_left += window_s / 4.0;
    axis_ticks(*t_left, *t_left + window_s, 6, out);
}

int plot_window_span(const fb_arg *duration, double *span, fb_error *err)
{
    if (arg_value(duration, FB_DIM_TIME, span, err))
        return -1;
    return unit_check_range(*span, FB_DIM_TIME, PLOT_MIN_WINDOW_S, PLOT_MAX_WINDOW_S, "the span",
                            err);
}
