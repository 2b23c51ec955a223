/* plot_axis.h - the axes a plot shows, whoever draws it (the workbench's pane, an SVG figure):
 * round ticks (1, 2 or 5 times a power of ten) and the time window that follows the newest sample.
 */
#ifndef FINGERBENCH_PLOT_AXIS_H
#define FINGERBENCH_PLOT_AXIS_H

#include "fingerbench/lang/words/args.h"

#include <stdbool.h>

enum { AXIS_MAX_TICKS = 12, PLOT_MIN_WINDOW_S = 1, PLOT_MAX_WINDOW_S = 3600 };

/* An axis from lo to hi with ticks at the multiples of step that lie within it. */
typedef struct fb_axis {
    double lo, hi, step;
    int ticks;
    double tick[AXIS_MAX_TICKS];
} fb_axis;

/* Round ticks for [lo, hi]: at most max_ticks of them, the step 1, 2 or 5 x 10^n. */
void axis_ticks(double lo, double hi, int max_ticks, fb_axis *out);

/* Like axis_ticks, but the ends widened out to ticks (for a y axis). */
void axis_fit(double lo, double hi, int max_ticks, fb_axis *out);

/* Decimals enough to write the ticks of this step: 0.2 -> 1, 5 -> 0, 0.05 -> 2. */
int axis_decimals(double step);

/* The time axis: with show_all, first .. latest (at least PLOT_MIN_WINDOW_S); else a window of
 * window_s whose left edge *t_left pages forward by a quarter to keep the newest sample in. */
void axis_time_window(bool show_all, double window_s, double first, double latest, double *t_left,
                      fb_axis *out);

/* The span of `window DURATION` in s, checked against PLOT_MIN_WINDOW_S .. PLOT_MAX_WINDOW_S:
 * the one check of it, for the scene's line and the workbench's. */
int plot_window_span(const fb_arg *duration, double *span, fb_error *err);

#endif
