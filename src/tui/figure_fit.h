/* figure_fit.h - where the finger figure goes in its pane: millimetres to dots, zoomed to the
 * box the finger takes up, and kept while the finger stays well inside it (no curses here). */
#ifndef FINGERBENCH_TUI_FIGURE_FIT_H
#define FINGERBENCH_TUI_FIGURE_FIT_H

#include <stdbool.h>

/* A box in millimetres, x to the right and y up. */
typedef struct fb_box {
    double x0, y0, x1, y1;
} fb_box;

/* Dot x = cx + x_mm * scale * aspect, dot y = cy - y_mm * scale. */
typedef struct fb_figure_view {
    double cx, cy, scale, aspect;
    int width, height; /* the canvas, in dots */
    bool set;
} fb_figure_view;

fb_box box_empty(void);
void box_add(fb_box *b, double x, double y);

/* Centres the box (with a small margin) in a canvas of width x height dots, as large as fits;
 * `aspect` is a dot's height over its width (1 for braille, 2 for a plain cell). */
void figure_view_fit(fb_figure_view *v, const fb_box *box, int width, int height, double aspect);

/* Refits only when the box leaves the view, or has shrunk to under 75% of it: the scale then
 * stays put through small movements. Returns true when it refitted. */
bool figure_view_follow(fb_figure_view *v, const fb_box *box, int width, int height, double aspect);

int figure_dot_x(const fb_figure_view *v, double x_mm);
int figure_dot_y(const fb_figure_view *v, double y_mm);

#endif
