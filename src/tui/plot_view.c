#include "plot_view.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const fb_plot_mode_info MODES[PLOT_MODE_COUNT] = {
    [PLOT_ANGLES] = {"joint angles, deg", 3, {"q1", "q2", "q3"}, false},
    [PLOT_ANGLES_STACKED] = {"joint angles, deg, per joint", 3, {"q1", "q2", "q3"}, true},
    [PLOT_VELOCITIES] = {"joint speeds, deg/s", 3, {"w1", "w2", "w3"}, false},
    [PLOT_FORCES] = {"muscle and tendon force, N", 2, {"F", "Ft"}, false},
    [PLOT_TEMPERATURE] = {"muscle temperature rise, K", 1, {"T"}, false},
    [PLOT_POWER] = {"input power, W/cm", 1, {"P"}, false},
    [PLOT_DEFLECTION] = {"fingertip deflection, mm", 1, {"defl"}, false},
};

const fb_plot_mode_info *plot_mode_info(fb_plot_mode mode)
{
    return &MODES[mode >= 0 && mode < PLOT_MODE_COUNT ? mode : PLOT_ANGLES];
}

double plot_series_value(fb_plot_mode mode, int series, const fb_sample *s)
{
    if (series == PLOT_SERIES_TARGET)
        return s->target;
    switch (mode) {
    case PLOT_ANGLES:
    case PLOT_ANGLES_STACKED:
        return s->q_deg[series];
    case PLOT_VELOCITIES:
        return s->w_degs[series];
    case PLOT_FORCES:
        return series == 0 ? s->force : s->tendon;
    case PLOT_TEMPERATURE:
        return s->temp;
    case PLOT_POWER:
        return s->power;
    case PLOT_DEFLECTION:
    case PLOT_MODE_COUNT:
        break;
    }
    return s->defl_mm;
}

bool plot_view_shows_target(const fb_plot_view *v, const fb_sample *s)
{
    if (!s || !s->control_on)
        return false;
    if (s->control_measure == 3)
        return v->mode == PLOT_DEFLECTION;
    return v->mode == PLOT_ANGLES || v->mode == PLOT_ANGLES_STACKED;
}

int plot_view_target_panel(const fb_plot_view *v, const fb_sample *s)
{
    bool stacked = plot_mode_info(v->mode)->stacked;
    return stacked && s->control_measure >= 0 && s->control_measure < 3 ? s->control_measure : 0;
}

void plot_view_rescale(fb_plot_view *v)
{
    memset(v->y_set, 0, sizeof v->y_set);
}

void plot_view_init(fb_plot_view *v, double window_s)
{
    memset(v, 0, sizeof *v);
    plot_view_set_window(v, window_s);
}

void plot_view_next_mode(fb_plot_view *v)
{
    v->mode = (fb_plot_mode)((v->mode + 1) % PLOT_MODE_COUNT);
    plot_view_rescale(v);
}

void plot_view_set_window(fb_plot_view *v, double seconds)
{
    v->window_s = fmin(PLOT_MAX_WINDOW_S, fmax(PLOT_MIN_WINDOW_S, seconds));
    v->show_all = false;
    v->t_left = 0.0;
    plot_view_rescale(v);
}

void plot_view_show_all(fb_plot_view *v)
{
    v->show_all = true;
    plot_view_rescale(v);
}

void plot_view_follow(fb_plot_view *v)
{
    plot_view_set_window(v, v->window_s);
}

static double history_span(const fb_history *h)
{
    return h->count ? history_last(h)->t - history_at(h, 0)->t : 0.0;
}

void plot_view_zoom(fb_plot_view *v, bool in, const fb_history *h)
{
    double shown = v->show_all ? fmax(history_span(h), PLOT_MIN_WINDOW_S) : v->window_s;
    if (in) {
        plot_view_set_window(v, shown / 2.0);
    } else if (!v->show_all) {
        if (2.0 * shown >= history_span(h))
            plot_view_show_all(v);
        else
            plot_view_set_window(v, 2.0 * shown);
    }
}

void plot_view_describe(const fb_plot_view *v, char *out, int len)
{
    if (v->show_all)
        snprintf(out, (size_t)len, "all of the kept trace");
    else
        snprintf(out, (size_t)len, "%g s, following the newest sample", v->window_s);
}

int plot_view_panels(const fb_plot_view *v)
{
    const fb_plot_mode_info *m = plot_mode_info(v->mode);
    return m->stacked ? m->series : 1;
}

int plot_view_panel_of(const fb_plot_view *v, int series)
{
    return plot_mode_info(v->mode)->stacked ? series : 0;
}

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

static void set_x(fb_plot_view *v, const fb_history *h)
{
    const fb_sample *last = history_last(h);
    double latest = last ? last->t : 0.0;
    if (v->show_all) {
        double first = h->count ? history_at(h, 0)->t : 0.0;
        axis_ticks(first, fmax(latest, first + PLOT_MIN_WINDOW_S), 6, &v->x);
        return;
    }
    /* Paging forward by a quarter: most frames then only add dots at the right, cheap to send. */
    if (latest < v->t_left)
        v->t_left = 0.0;
    while (latest > v->t_left + v->window_s)
        v->t_left += v->window_s / 4.0;
    axis_ticks(v->t_left, v->t_left + v->window_s, 6, &v->x);
}

static void data_range(const fb_plot_view *v, const fb_history *h, int panel, double *lo,
                       double *hi)
{
    const fb_plot_mode_info *m = plot_mode_info(v->mode);
    for (int i = 0; h && i < h->count; i++) {
        const fb_sample *s = history_at(h, i);
        if (s->t < v->x.lo || s->t > v->x.hi)
            continue;
        bool target = plot_view_shows_target(v, s) && plot_view_target_panel(v, s) == panel;
        for (int k = target ? PLOT_SERIES_TARGET : 0; k < m->series; k++) {
            if (k != PLOT_SERIES_TARGET && plot_view_panel_of(v, k) != panel)
                continue;
            double value = plot_series_value(v->mode, k, s);
            *lo = fmin(*lo, value);
            *hi = fmax(*hi, value);
        }
    }
}

/* Keeps a panel's scale while the data fill it well, so that it does not jump every frame. */
static void set_y(fb_plot_view *v, int panel, double lo, double hi, int max_ticks)
{
    fb_axis *y = &v->y[panel];
    bool fits = v->y_set[panel] && lo >= y->lo && hi <= y->hi && (hi - lo) > 0.4 * (y->hi - y->lo);
    if (fits)
        return;
    axis_fit(lo, hi, max_ticks, y);
    v->y_set[panel] = true;
}

void plot_view_update(fb_plot_view *v, const fb_history *h, const fb_history *const *ghosts,
                      int ghost_count, int panel_rows)
{
    set_x(v, h);
    int max_ticks = panel_rows >= 10 ? 6 : panel_rows >= 5 ? 4 : 3;
    for (int panel = 0; panel < plot_view_panels(v); panel++) {
        double lo = INFINITY, hi = -INFINITY;
        data_range(v, h, panel, &lo, &hi);
        for (int g = 0; g < ghost_count; g++)
            data_range(v, ghosts[g], panel, &lo, &hi);
        set_y(v, panel, lo, hi, max_ticks);
    }
}
