#include "plot.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { AXIS_WIDTH = 8 };

/* Where the data go: text rows [top, top + rows) of the window, split into equal panels. */
typedef struct area {
    int top, rows, cols, panels, panel_rows;
} area;

void plot_init(fb_plot *p, double window_s)
{
    memset(p, 0, sizeof *p);
    plot_view_init(&p->view, window_s);
}

void plot_free(fb_plot *p)
{
    canvas_free(&p->canvas);
    plot_view_free(&p->view);
}

/* A pen drawing a line through points (x, y) on these axes, in a panel of ht dots from top:
 * lifted, its next point is a dot; down, a line from the last. */
typedef struct pen {
    fb_canvas *canvas;
    const fb_axis *x, *y;
    int top, ht, at_x, at_y;
    bool down;
    uint8_t ink;
} pen;

static void pen_to(pen *p, double x, double y)
{
    int dx = (int)lround((x - p->x->lo) / (p->x->hi - p->x->lo) * (canvas_width(p->canvas) - 1));
    int dy = p->top + (int)lround((p->y->hi - y) / (p->y->hi - p->y->lo) * (p->ht - 1));
    if (p->down)
        canvas_line(p->canvas, p->at_x, p->at_y, dx, dy, p->ink);
    else
        canvas_dot(p->canvas, dx, dy, p->ink);
    p->at_x = dx;
    p->at_y = dy;
    p->down = true;
}

static void plot_series(fb_plot *p, const area *a, const fb_history *h, int series, uint8_t ink)
{
    const fb_plot_view *v = &p->view;
    int ht = a->panel_rows * (canvas_height(&p->canvas) / a->rows);
    pen line = {.canvas = &p->canvas, .x = &v->x, .ht = ht, .ink = ink};
    for (int i = 0; i < h->count; i++) {
        const fb_sample *s = history_at(h, i);
        bool target = series == PLOT_SERIES_TARGET;
        if (s->t < v->x.lo || s->t > v->x.hi || (target && !plot_view_shows_target(v, s))) {
            line.down = false;
            continue;
        }
        int panel = target ? plot_view_target_panel(v, s) : plot_view_panel_of(v, series);
        line.y = &v->y[panel];
        line.top = panel * ht;
        pen_to(&line, s->t, plot_series_value(v->mode, series, s));
    }
}

/* A line of the sweep's chart, its points joined in order. */
static void plot_chart_series(fb_plot *p, const fb_chart_series *series, uint8_t ink)
{
    pen line = {.canvas = &p->canvas,
                .x = &p->view.x,
                .y = &p->view.y[0],
                .ht = canvas_height(&p->canvas),
                .ink = ink};
    for (long k = 0; k < series->count; k++) {
        if (isfinite(series->y[k]))
            pen_to(&line, series->x[k], series->y[k]);
        else
            line.down = false;
    }
}

/* Seven inks tell the lines of a sweep apart: the series' three, then the pins' four. */
enum { CHART_LINES_DRAWN = 7 };
static int chart_line_ink(int i)
{
    return i < 3 ? INK_SERIES1 + i : INK_PIN1 + i - 3;
}

static void draw_title(const fb_plot *p, WINDOW *w, const fb_theme *theme, bool target,
                       int width)
{
    const fb_plot_mode_info *m = plot_mode_info(p->view.mode);
    char title[2 * CHART_TEXT + 8];
    const fb_chart *chart = &p->view.sweep;
    if (p->view.mode == PLOT_SWEEP)
        snprintf(title, sizeof title, "%s vs %s", chart->ylabel[0], chart->xlabel);
    else
        snprintf(title, sizeof title, "%s", m->title);
    mvwaddnstr(w, 0, 0, title, width);
    int x = (int)strlen(title) + 2;
    for (int k = 0; k < m->series; k++) {
        int ink = INK_SERIES1 + k, len = theme_sample_width(theme, ink) + (int)strlen(m->names[k]);
        if (x + len > width)
            break;
        wattron(w, theme_attr(theme, ink));
        mvwprintw(w, 0, x, "%s%s", theme_sample(theme, ink), m->names[k]);
        wattroff(w, theme_attr(theme, ink));
        x += len + 2;
    }
    int len = theme_sample_width(theme, INK_TARGET) + 6;
    if (target && x + len <= width) {
        wattron(w, theme_attr(theme, INK_TARGET));
        mvwprintw(w, 0, x, "%starget", theme_sample(theme, INK_TARGET));
        wattroff(w, theme_attr(theme, INK_TARGET));
        x += len + 2;
    }
    if (x + 11 <= width)
        mvwaddstr(w, 0, width - 10, "[Tab] next");
}

typedef struct legend_item {
    int ink;
    const char *label;
} legend_item;

/* Names each item in its ink's style, on as many lines from `row` as it takes; with no window,
 * only counts them. Returns the lines used. */
static int legend(WINDOW *w, int row, int width, const legend_item *items, int n,
                  const fb_theme *theme)
{
    int x = 0, lines = 0;
    for (int i = 0; i < n; i++) {
        int ink = items[i].ink;
        int len = theme_sample_width(theme, ink) + 1 + (int)strlen(items[i].label);
        if (lines == 0 || (x > 0 && x + len > width)) {
            lines++;
            x = 0;
        }
        if (w) {
            wattron(w, theme_attr(theme, ink));
            mvwaddstr(w, row + lines - 1, x, theme_sample(theme, ink));
            wattroff(w, theme_attr(theme, ink));
            wprintw(w, " %.*s", width - x - 2 > 0 ? width - x - 2 : 0, items[i].label);
        }
        x += len + 2;
    }
    return lines;
}

/* The pinned traces (at most PINS_MAX), or in the sweep mode the sweep's lines; how many. */
static int legend_items(const fb_plot *p, const fb_pins *pins, legend_item *out)
{
    int n = 0;
    if (p->view.mode == PLOT_SWEEP) {
        for (int i = 0; i < p->view.sweep.count && i < CHART_LINES_DRAWN; i++)
            out[n++] = (legend_item){chart_line_ink(i), p->view.sweep.series[i].label};
        return n;
    }
    for (int i = 0; i < PINS_MAX; i++)
        if (pins->slot[i].used)
            out[n++] = (legend_item){INK_PIN1 + i, pins->slot[i].label};
    return n;
}

static void draw_y_axis(const fb_plot *p, WINDOW *w, const area *a, int panel, bool unicode)
{
    const fb_axis *y = &p->view.y[panel];
    int d = axis_decimals(y->step), top = a->top + panel * a->panel_rows, last = -1;
    for (int k = y->ticks - 1; k >= 0; k--) {
        double v = y->tick[k];
        int row = top + (int)lround((y->hi - v) / (y->hi - y->lo) * (a->panel_rows - 1));
        if (row == last)
            continue;
        char label[32];
        int n = snprintf(label, sizeof label, "%.*f", d, v);
        if (n > AXIS_WIDTH - 2)
            snprintf(label, sizeof label, "%.2g", v);
        mvwprintw(w, row, 0, "%*s", AXIS_WIDTH - 2, label);
        mvwaddstr(w, row, AXIS_WIDTH - 1, unicode ? "\u2524" : "|");
        last = row;
    }
}

/* In a panel per series, the series' name sits in the axis column, on a row free of ticks. */
static void draw_panel_names(const fb_plot *p, WINDOW *w, const area *a, const fb_theme *theme)
{
    const fb_plot_mode_info *m = plot_mode_info(p->view.mode);
    if (!m->stacked || a->panel_rows < 3)
        return;
    for (int k = 0; k < m->series; k++) {
        int row = a->top + k * a->panel_rows + 1;
        for (int r = row; r < row + a->panel_rows - 1; r++)
            if ((mvwinch(w, r, AXIS_WIDTH - 1) & A_CHARTEXT) == ' ') {
                row = r;
                break;
            }
        wattron(w, theme_attr(theme, INK_SERIES1 + k) | A_BOLD);
        mvwprintw(w, row, 0, "%*s", AXIS_WIDTH - 2, m->names[k]);
        wattroff(w, theme_attr(theme, INK_SERIES1 + k) | A_BOLD);
    }
}

/* Time ticks end in "s"; a sweep's parameter has its unit in the title. */
static void draw_x_axis(const fb_plot *p, WINDOW *w, int row, int width)
{
    const fb_axis *x = &p->view.x;
    const char *unit = p->view.mode == PLOT_SWEEP ? "" : "s";
    int cols = width - AXIS_WIDTH, d = axis_decimals(x->step), next_free = AXIS_WIDTH;
    for (int k = 0; k < x->ticks; k++) {
        char label[32];
        int n = snprintf(label, sizeof label, "%.*f%s", d, x->tick[k], unit);
        int at = AXIS_WIDTH + (int)lround((x->tick[k] - x->lo) / (x->hi - x->lo) * (cols - 1));
        int col = at - n / 2 < AXIS_WIDTH ? AXIS_WIDTH : at - n / 2;
        if (col + n > width)
            col = width - n;
        if (col < next_free)
            continue;
        mvwaddstr(w, row, col, label);
        next_free = col + n + 1;
    }
}

static area layout_area(const fb_plot *p, int rows, int width, int legend_lines)
{
    area a = {.top = 1 + legend_lines, .cols = width - AXIS_WIDTH};
    a.rows = rows - a.top - 1;
    a.panels = plot_view_panels(&p->view);
    a.panel_rows = a.rows / a.panels;
    a.rows = a.panel_rows * a.panels;
    return a;
}

void plot_draw(fb_plot *p, void *window, const fb_history *h, const fb_pins *pins,
               const fb_theme *theme)
{
    WINDOW *w = window;
    int rows = getmaxy(w), width = getmaxx(w);
    werase(w);
    if (rows < 6 + PINS_MAX || width < AXIS_WIDTH + 10)
        return;
    const fb_history *ghosts[PINS_MAX];
    int slots[PINS_MAX], n_pins = pins_traces(pins, ghosts, slots);
    legend_item items[(int)CHART_LINES_DRAWN + (int)PINS_MAX];
    int n_items = legend_items(p, pins, items);
    int legend_lines = legend(NULL, 1, width, items, n_items, theme);
    area a = layout_area(p, rows, width, legend_lines);
    if (p->canvas.cols != a.cols || p->canvas.rows != a.rows || p->canvas.braille != theme->braille)
        canvas_resize(&p->canvas, a.cols, a.rows, theme->braille);
    plot_view_update(&p->view, h, ghosts, n_pins, a.panel_rows);
    canvas_clear(&p->canvas);
    int series = plot_mode_info(p->view.mode)->series;
    for (int i = 0; p->view.mode == PLOT_SWEEP && i < n_items; i++)
        plot_chart_series(p, &p->view.sweep.series[i], (uint8_t)chart_line_ink(i));
    for (int g = 0; p->view.mode != PLOT_SWEEP && g < n_pins; g++)
        for (int k = 0; k < series; k++)
            plot_series(p, &a, ghosts[g], k, (uint8_t)(INK_PIN1 + slots[g]));
    bool target = plot_view_shows_target(&p->view, history_last(h));
    if (target)
        plot_series(p, &a, h, PLOT_SERIES_TARGET, INK_TARGET);
    for (int k = 0; k < series; k++)
        plot_series(p, &a, h, k, (uint8_t)(INK_SERIES1 + k));
    draw_title(p, w, theme, target, width);
    legend(w, 1, width, items, n_items, theme);
    for (int panel = 0; panel < a.panels; panel++)
        draw_y_axis(p, w, &a, panel, theme->unicode);
    draw_panel_names(p, w, &a, theme);
    draw_x_axis(p, w, a.top + a.rows, width);
    canvas_render(&p->canvas, w, a.top, AXIS_WIDTH, &theme->inks);
}
