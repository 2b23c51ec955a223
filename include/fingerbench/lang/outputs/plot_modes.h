/* plot_modes.h - what each plot shows (its name, quantity and unit, and the sample values of its
 * series), one table for the workbench's Tab modes and the exported figures alike. */
#ifndef FINGERBENCH_PLOT_MODES_H
#define FINGERBENCH_PLOT_MODES_H

#include "fingerbench/lang/outputs/chart.h"
#include "fingerbench/lang/words/columns.h"
#include "fingerbench/model/sample.h"

#include <stdbool.h>
#include <stddef.h>

typedef enum fb_plot_mode {
    PLOT_ANGLES,
    PLOT_ANGLES_STACKED, /* the three joint angles, each in a panel of its own */
    PLOT_VELOCITIES,
    PLOT_FORCES,
    PLOT_TEMPERATURE,
    PLOT_POWER,
    PLOT_DEFLECTION,
    PLOT_SWEEP, /* the last sweep's column against its parameter: no samples of the run */
    PLOT_MODE_COUNT
} fb_plot_mode;

/* Series -1 is the control target, shown where the plot has what the controller holds. */
enum { PLOT_MAX_SERIES = 3, PLOT_SERIES_TARGET = -1 };

typedef struct fb_plot_mode_info {
    const char *name;     /* as `plot` and `export plot FILE MODE` take it */
    const char *title;    /* "joint angles, deg" */
    const char *quantity; /* "joint angles" */
    const char *unit;     /* "deg" */
    int series;
    const char *names[PLOT_MAX_SERIES]; /* legend labels */
    bool stacked;
    fb_column_id columns[PLOT_MAX_SERIES]; /* each series' column of the column table */
} fb_plot_mode_info;

const fb_plot_mode_info *plot_mode_info(fb_plot_mode mode);

/* The line style of series k (or the target), the same in every trace, on the screen and in a
 * figure: q1 solid, q2 dashed, q3 dotted, the target dash-dot; a sweep's lines go round them. */
fb_chart_style plot_series_style(int series);

/* The mode of that name, or -1. */
int plot_mode_by_name(const char *name);

/* "angles, stacked, ..., sweep": the names, for messages. */
void plot_mode_list(char *out, size_t len);

double plot_series_value(fb_plot_mode mode, int series, const fb_sample *s);

/* A chart of this mode against time, without series or axes yet: its title, panels (a panel
 * per series when stacked) and their labels with the unit. */
void plot_mode_chart(fb_plot_mode mode, fb_chart *out);

#endif
