/* plot.h - the plot pane: one chosen quantity (angles, speeds, forces, temperature, power,
 * deflection) against model time in a window that pages forward, with a sticky autoscale. */
#ifndef FINGERBENCH_TUI_PLOT_H
#define FINGERBENCH_TUI_PLOT_H

#include "canvas.h"
#include "history.h"
#include "theme.h"

#include <stdbool.h>

typedef enum fb_plot_mode {
    PLOT_ANGLES,
    PLOT_VELOCITIES,
    PLOT_FORCES,
    PLOT_TEMPERATURE,
    PLOT_POWER,
    PLOT_DEFLECTION,
    PLOT_MODE_COUNT
} fb_plot_mode;

typedef struct fb_plot {
    fb_plot_mode mode;
    double window_s;
    double t_left;
    double y_lo, y_hi, y_step;
    bool scaled;
    fb_canvas canvas;
} fb_plot;

void plot_init(fb_plot *p, double window_s);
void plot_free(fb_plot *p);
void plot_next_mode(fb_plot *p);

/* Draws the pane into window w (title, legend, axes, data and, if given, the ghost). */
void plot_draw(fb_plot *p, void *w, const fb_history *h, const fb_history *ghost,
               const fb_theme *theme);

#endif
