/* chart.h - a plot as data (its axes with ticks, one to three panels, labelled series of points)
 * and its SVG: what an exported figure holds, whether a replay or the workbench's screen made it.
 */
#ifndef FINGERBENCH_CHART_H
#define FINGERBENCH_CHART_H

#include "fingerbench/lang/outputs/plot_axis.h"

#include <stdio.h>

enum { CHART_MAX_PANELS = 3, CHART_TEXT = 96, CHART_INKS = 10 };

/* A line's style. The first four tell the series of a plot apart without colour (q1, q2, q3
 * and the control target), here and on the workbench's screen alike (chart_style_dots). */
typedef enum fb_chart_style {
    CHART_LINE,     /* solid */
    CHART_DASHED,   /* long dashes */
    CHART_DOTTED,   /* dots */
    CHART_DASH_DOT, /* dash, dot */
    CHART_TRAIL,    /* thin grey dashes (the fingertip's path) */
    CHART_JOINTS    /* a heavy line with a mark at every point (the finger) */
} fb_chart_style;

/* The Okabe-Ito colours, which people with any colour vision tell apart. */
typedef enum fb_okabe_ito {
    OKABE_BLACK,
    OKABE_ORANGE,
    OKABE_SKY_BLUE,
    OKABE_GREEN, /* bluish green */
    OKABE_YELLOW,
    OKABE_BLUE,
    OKABE_VERMILLION,
    OKABE_PURPLE, /* reddish purple */
    OKABE_COUNT
} fb_okabe_ito;

/* "#E69F00" for OKABE_ORANGE. */
const char *okabe_ito_hex(fb_okabe_ito colour);

/* A style's dashes as 8 dots a period (bit i set: dot i drawn; 0xFF solid). */
unsigned chart_style_dots(fb_chart_style style);

typedef struct fb_chart_series {
    char id[CHART_TEXT];    /* unique in the figure: the SVG element's id */
    char label[CHART_TEXT]; /* in the legend; "" for none */
    int panel, ink;         /* ink: 0 .. CHART_INKS-1 */
    fb_chart_style style;
    double *x, *y;
    long count, cap;
} fb_chart_series;

typedef struct fb_chart {
    char title[CHART_TEXT], xlabel[CHART_TEXT], note[CHART_TEXT];
    int panels;
    char ylabel[CHART_MAX_PANELS][CHART_TEXT];
    fb_axis x, y[CHART_MAX_PANELS];
    bool equal_scale; /* one millimetre is as long both ways (x widened to fit) */
    fb_chart_series *series;
    int count, cap;
} fb_chart;

void chart_init(fb_chart *c, const char *title, const char *xlabel);
void chart_free(fb_chart *c);
/* dst becomes a copy of src; -1 (dst empty) when out of memory. */
int chart_copy(fb_chart *dst, const fb_chart *src);

/* A new empty series; NULL when out of memory. */
fb_chart_series *chart_add_series(fb_chart *c, const char *id, const char *label, int panel,
                                  int ink, fb_chart_style style);
/* Appends a point; -1 when out of memory. */
int chart_push(fb_chart_series *s, double x, double y);

/* Each panel's y axis fitted to its series' points (round ends, at most max_ticks). */
void chart_fit_y(fb_chart *c, int max_ticks);

/* An ink's colour, "#0072B2" (for other writers of the same figure: gnuplot). The inks are the
 * Okabe-Ito colours but yellow, which a white page washes out: the series' three, then the
 * pins' four (as the workbench's light theme has them), then grey. */
const char *chart_ink_color(int ink);

/* The figure as a whole SVG document. */
void chart_write_svg(const fb_chart *c, FILE *out);

#endif
