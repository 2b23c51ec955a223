#include "figure.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>

enum { TRAIL_SAMPLES = 300, TRAIL_STRIDE = 6 };

/* Maps millimetres to dots. Braille dots are square; a plain cell is about twice as tall as
 * it is wide, so x counts double there. */
typedef struct view {
    double cx, cy, scale, aspect;
} view;

/* Fits the box the finger can reach, in its own frame from half a reach behind the base to a
 * reach ahead (flexion curls it towards +y), turned by phi0; the scale then never changes
 * while it moves. */
static view fit(const fb_canvas *c, double reach_mm, double phi0)
{
    const double lo = -0.5 * reach_mm, hi = 1.05 * reach_mm;
    const double corners[4][2] = {{lo, lo}, {lo, hi}, {hi, lo}, {hi, hi}};
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int i = 0; i < 4; i++) {
        double x = corners[i][0] * cos(phi0) - corners[i][1] * sin(phi0);
        double y = corners[i][0] * sin(phi0) + corners[i][1] * cos(phi0);
        x0 = fmin(x0, x);
        x1 = fmax(x1, x);
        y0 = fmin(y0, y);
        y1 = fmax(y1, y);
    }
    view v;
    v.aspect = c->braille ? 1.0 : 2.0;
    double w = canvas_width(c), h = canvas_height(c);
    v.scale = fmin((h - 1) / (y1 - y0), (w - 1) / ((x1 - x0) * v.aspect));
    v.cx = (w - (x1 - x0) * v.scale * v.aspect) / 2.0 - x0 * v.scale * v.aspect;
    v.cy = (h - (y1 - y0) * v.scale) / 2.0 + y1 * v.scale;
    return v;
}

static int dot_x(const view *v, double x_mm)
{
    return (int)lround(v->cx + x_mm * v->scale * v->aspect);
}

static int dot_y(const view *v, double y_mm)
{
    return (int)lround(v->cy - y_mm * v->scale);
}

static void segment(fb_canvas *c, const view *v, const double a[2], const double b[2], int ink)
{
    canvas_line(c, dot_x(v, a[0]), dot_y(v, a[1]), dot_x(v, b[0]), dot_y(v, b[1]), (uint8_t)ink);
}

static void blob(fb_canvas *c, const view *v, const double p[2], int ink)
{
    int x = dot_x(v, p[0]), y = dot_y(v, p[1]);
    int r = c->braille ? 1 : 0;
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++)
            canvas_dot(c, x + dx, y + dy, (uint8_t)ink);
}

/* The tendon runs along the flexion side of each link, offset e from it. */
static void tendon(fb_canvas *c, const view *v, const fb_sample *s, double e_mm)
{
    for (int i = 0; i < 3; i++) {
        const double *a = s->joint_mm[i], *b = s->joint_mm[i + 1];
        double dx = b[0] - a[0], dy = b[1] - a[1], len = hypot(dx, dy);
        if (len <= 0.0)
            continue;
        double nx = -dy / len * e_mm, ny = dx / len * e_mm;
        double p[2] = {a[0] + nx, a[1] + ny}, q[2] = {b[0] + nx, b[1] + ny};
        segment(c, v, p, q, INK_TENDON);
    }
}

static void trail(fb_canvas *c, const view *v, const fb_history *h)
{
    int first = h->count > TRAIL_SAMPLES ? h->count - TRAIL_SAMPLES : 0;
    for (int i = first; i < h->count; i += TRAIL_STRIDE) {
        const fb_sample *s = history_at(h, i);
        int ink = i - first > TRAIL_SAMPLES / 2 ? INK_TRAIL_NEW : INK_TRAIL_OLD;
        canvas_dot(c, dot_x(v, s->joint_mm[3][0]), dot_y(v, s->joint_mm[3][1]), (uint8_t)ink);
    }
}

static void base(fb_canvas *c, const view *v, double phi0)
{
    /* A short wall across the base direction, behind the MCP joint. */
    double ux = cos(phi0), uy = sin(phi0), half = 4.0;
    double a[2] = {-uy * half - ux * 1.5, ux * half - uy * 1.5};
    double b[2] = {uy * half - ux * 1.5, -ux * half - uy * 1.5};
    segment(c, v, a, b, INK_BASE);
}

void figure_draw(void *window, fb_canvas *canvas, const fb_status *st, const fb_history *h,
                 const fb_theme *theme)
{
    WINDOW *w = window;
    int rows = getmaxy(w), cols = getmaxx(w);
    werase(w);
    if (rows < 4 || cols < 8)
        return;
    mvwprintw(w, 0, 0, "%.*s", cols, "finger");
    if (canvas->cols != cols || canvas->rows != rows - 1 || canvas->braille != theme->unicode)
        canvas_resize(canvas, cols, rows - 1, theme->unicode);
    canvas_clear(canvas);
    const fb_config *cfg = &st->cfg;
    double reach = (cfg->length_m[0] + cfg->length_m[1] + cfg->length_m[2]) * 1e3;
    view v = fit(canvas, reach, cfg->phi0_rad);
    const fb_sample *s = &st->now;
    trail(canvas, &v, h);
    base(canvas, &v, cfg->phi0_rad);
    tendon(canvas, &v, s, cfg->offset_m * 1e3);
    for (int i = 0; i < 3; i++)
        segment(canvas, &v, s->joint_mm[i], s->joint_mm[i + 1], INK_LINK);
    for (int i = 0; i < 3; i++)
        blob(canvas, &v, s->joint_mm[i], s->on_stop[i] ? INK_STOP : INK_JOINT);
    canvas_render(canvas, w, 1, 0, &theme->inks);
    int stops = 0;
    for (int i = 0; i < 3; i++)
        stops += s->on_stop[i] != 0;
    if (stops && cols > 20) {
        wattron(w, theme_attr(theme, INK_STOP));
        mvwprintw(w, 0, cols - 14, "%d on a stop", stops);
        wattroff(w, theme_attr(theme, INK_STOP));
    }
}
