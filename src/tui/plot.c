#include "plot.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { AXIS_WIDTH = 8, MAX_SERIES = 3 };

typedef struct mode_info {
    const char *title;
    int series;
    const char *names[MAX_SERIES];
} mode_info;

static const mode_info MODES[PLOT_MODE_COUNT] = {
    [PLOT_ANGLES] = {"joint angles, deg", 3, {"q1", "q2", "q3"}},
    [PLOT_VELOCITIES] = {"joint speeds, deg/s", 3, {"w1", "w2", "w3"}},
    [PLOT_FORCES] = {"muscle and tendon force, N", 2, {"F", "Ft"}},
    [PLOT_TEMPERATURE] = {"muscle temperature rise, K", 1, {"T"}},
    [PLOT_POWER] = {"input power, W/cm", 1, {"P"}},
    [PLOT_DEFLECTION] = {"fingertip deflection, mm", 1, {"defl"}},
};

/* Series -1 is the control target, drawn where the plot shows what the controller holds. */
enum { SERIES_TARGET = -1 };

static bool shows_target(fb_plot_mode mode, const fb_sample *s)
{
    return s && s->control_on &&
           (s->control_measure == 3 ? mode == PLOT_DEFLECTION : mode == PLOT_ANGLES);
}

static double series_value(fb_plot_mode mode, int series, const fb_sample *s)
{
    if (series == SERIES_TARGET)
        return s->target;
    switch (mode) {
    case PLOT_ANGLES:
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

void plot_init(fb_plot *p, double window_s)
{
    memset(p, 0, sizeof *p);
    p->window_s = window_s;
}

void plot_free(fb_plot *p)
{
    canvas_free(&p->canvas);
}

void plot_next_mode(fb_plot *p)
{
    p->mode = (fb_plot_mode)((p->mode + 1) % PLOT_MODE_COUNT);
    p->scaled = false;
}

/* Pages the window forward by a quarter when the newest sample runs off its right edge:
 * most frames then only add dots at the right, which is cheap to send. */
static void follow(fb_plot *p, const fb_history *h)
{
    const fb_sample *last = history_last(h);
    double latest = last ? last->t : 0.0;
    if (latest < p->t_left)
        p->t_left = 0.0;
    while (latest > p->t_left + p->window_s)
        p->t_left += p->window_s / 4.0;
}

static void data_range(const fb_plot *p, const fb_history *h, double *lo, double *hi)
{
    for (int i = 0; h && i < h->count; i++) {
        const fb_sample *s = history_at(h, i);
        if (s->t < p->t_left || s->t > p->t_left + p->window_s)
            continue;
        for (int k = shows_target(p->mode, s) ? SERIES_TARGET : 0; k < MODES[p->mode].series;
             k++) {
            double v = series_value(p->mode, k, s);
            *lo = fmin(*lo, v);
            *hi = fmax(*hi, v);
        }
    }
}

static double nice_step(double span)
{
    double raw = span / 4.0, mag = pow(10.0, floor(log10(raw)));
    double f = raw / mag;
    return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

/* Keeps the scale while the data fit it well, so the plot does not jump every frame. */
static void autoscale(fb_plot *p, const fb_history *h, const fb_history *ghost)
{
    double lo = INFINITY, hi = -INFINITY;
    data_range(p, h, &lo, &hi);
    data_range(p, ghost, &lo, &hi);
    if (!isfinite(lo)) {
        lo = 0.0;
        hi = 1.0;
    }
    bool fits =
        p->scaled && lo >= p->y_lo && hi <= p->y_hi && (hi - lo) > 0.4 * (p->y_hi - p->y_lo);
    if (fits)
        return;
    if (hi - lo < 1e-9) {
        double pad = fmax(fabs(hi) * 0.1, 1e-3);
        lo -= pad;
        hi += pad;
    }
    double step = nice_step(hi - lo);
    p->y_lo = floor(lo / step) * step;
    p->y_hi = ceil(hi / step) * step;
    p->y_step = step;
    p->scaled = true;
}

static void plot_series(fb_plot *p, const fb_history *h, int series, uint8_t ink)
{
    fb_canvas *c = &p->canvas;
    int w = canvas_width(c), ht = canvas_height(c);
    int px = 0, py = 0;
    bool have = false;
    for (int i = 0; i < h->count; i++) {
        const fb_sample *s = history_at(h, i);
        if (s->t < p->t_left || s->t > p->t_left + p->window_s ||
            (series == SERIES_TARGET && !shows_target(p->mode, s))) {
            have = false;
            continue;
        }
        double v = series_value(p->mode, series, s);
        int x = (int)lround((s->t - p->t_left) / p->window_s * (w - 1));
        int y = (int)lround((p->y_hi - v) / (p->y_hi - p->y_lo) * (ht - 1));
        if (have)
            canvas_line(c, px, py, x, y, ink);
        else
            canvas_dot(c, x, y, ink);
        px = x;
        py = y;
        have = true;
    }
}

static void draw_title(const fb_plot *p, WINDOW *w, const fb_theme *theme, bool ghost, bool target,
                       int width)
{
    const mode_info *m = &MODES[p->mode];
    mvwprintw(w, 0, 0, "%.*s", width, m->title);
    int x = (int)strlen(m->title) + 2;
    for (int k = 0; k < m->series && x + 6 < width; k++) {
        wattron(w, theme_attr(theme, INK_SERIES1 + k));
        mvwprintw(w, 0, x, "%s%s", theme_sample(theme, INK_SERIES1 + k), m->names[k]);
        wattroff(w, theme_attr(theme, INK_SERIES1 + k));
        x += theme_sample_width(theme, INK_SERIES1 + k) + (int)strlen(m->names[k]) + 2;
    }
    if (ghost && x + 7 < width) {
        mvwprintw(w, 0, x, "%s ghost", theme_sample(theme, INK_PIN1));
        x += theme_sample_width(theme, INK_PIN1) + 7;
    }
    if (target && x + 8 < width) {
        wattron(w, theme_attr(theme, INK_PIN2));
        mvwprintw(w, 0, x, "%starget", theme_sample(theme, INK_PIN2));
        wattroff(w, theme_attr(theme, INK_PIN2));
        x += theme_sample_width(theme, INK_PIN2) + 8;
    }
    mvwprintw(w, 0, width - 11 > x + 8 ? width - 11 : width, "[Tab] next");
}

static void draw_axes(const fb_plot *p, WINDOW *w, int rows, int width, bool unicode)
{
    int plot_rows = rows - 2;
    int ticks = (int)lround((p->y_hi - p->y_lo) / p->y_step);
    for (int k = 0; k <= ticks; k++) {
        double v = p->y_lo + k * p->y_step;
        int row = 1 + (int)lround((p->y_hi - v) / (p->y_hi - p->y_lo) * (plot_rows - 1));
        mvwprintw(w, row, 0, "%*.4g", AXIS_WIDTH - 2, fabs(v) < p->y_step * 1e-6 ? 0.0 : v);
        mvwaddstr(w, row, AXIS_WIDTH - 1, unicode ? "\u2524" : "|");
    }
    int cols = width - AXIS_WIDTH;
    for (int k = 0; k <= 3; k++) {
        double t = p->t_left + p->window_s * k / 3.0;
        char label[24];
        int n = snprintf(label, sizeof label, "%gs", t);
        int col = AXIS_WIDTH + (int)lround((double)(cols - 1) * k / 3.0) - (k ? n - 1 : 0);
        mvwprintw(w, rows - 1, col < AXIS_WIDTH ? AXIS_WIDTH : col, "%s", label);
    }
}

void plot_draw(fb_plot *p, void *window, const fb_history *h, const fb_history *ghost,
               const fb_theme *theme)
{
    WINDOW *w = window;
    int rows = getmaxy(w), width = getmaxx(w);
    werase(w);
    if (rows < 5 || width < AXIS_WIDTH + 10)
        return;
    bool braille = theme->braille;
    if (p->canvas.cols != width - AXIS_WIDTH || p->canvas.rows != rows - 2 ||
        p->canvas.braille != braille)
        canvas_resize(&p->canvas, width - AXIS_WIDTH, rows - 2, braille);
    follow(p, h);
    autoscale(p, h, ghost);
    canvas_clear(&p->canvas);
    if (ghost && ghost->count)
        for (int k = 0; k < MODES[p->mode].series; k++)
            plot_series(p, ghost, k, INK_PIN1);
    bool target = shows_target(p->mode, history_last(h));
    if (target)
        plot_series(p, h, SERIES_TARGET, INK_PIN2);
    for (int k = 0; k < MODES[p->mode].series; k++)
        plot_series(p, h, k, (uint8_t)(INK_SERIES1 + k));
    draw_title(p, w, theme, ghost && ghost->count, target, width);
    draw_axes(p, w, rows, width, theme->unicode);
    canvas_render(&p->canvas, w, 1, AXIS_WIDTH, &theme->inks);
}
