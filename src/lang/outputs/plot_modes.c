#include "fingerbench/lang/outputs/plot_modes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* One entry a line reads better than reflowed. */
/* clang-format off */
static const fb_plot_mode_info MODES[PLOT_MODE_COUNT] = {
    [PLOT_ANGLES] = {"angles", "joint angles, deg", "joint angles", "deg", 3, {"q1", "q2", "q3"}, false, {FB_COL_Q1, FB_COL_Q2, FB_COL_Q3}},
    [PLOT_ANGLES_STACKED] = {"stacked", "joint angles, deg, per joint", "joint angles", "deg", 3, {"q1", "q2", "q3"}, true, {FB_COL_Q1, FB_COL_Q2, FB_COL_Q3}},
    [PLOT_VELOCITIES] = {"velocities", "joint speeds, deg/s", "joint speeds", "deg/s", 3, {"w1", "w2", "w3"}, false, {FB_COL_W1, FB_COL_W2, FB_COL_W3}},
    [PLOT_FORCES] = {"forces", "muscle and tendon force, N", "muscle and tendon force", "N", 2, {"F", "Ft"}, false, {FB_COL_FORCE, FB_COL_TENDON}},
    [PLOT_TEMPERATURE] = {"temperature", "muscle temperature rise, K", "muscle temperature rise", "K", 1, {"T"}, false, {FB_COL_TEMP}},
    [PLOT_POWER] = {"power", "input power, W/cm", "input power", "W/cm", 1, {"P"}, false, {FB_COL_POWER}},
    [PLOT_DEFLECTION] = {"deflection", "fingertip deflection, mm", "fingertip deflection", "mm", 1, {"defl"}, false, {FB_COL_DEFL}},
    [PLOT_SWEEP] = {"sweep", "the last sweep", "the last sweep", "", 0, {NULL}, false, {FB_COL_T}},
};
/* clang-format on */

const fb_plot_mode_info *plot_mode_info(fb_plot_mode mode)
{
    return &MODES[mode >= 0 && mode < PLOT_MODE_COUNT ? mode : PLOT_ANGLES];
}

fb_chart_style plot_series_style(int series)
{
    static const fb_chart_style STYLES[] = {CHART_LINE, CHART_DASHED, CHART_DOTTED};
    return series < 0 ? CHART_DASH_DOT : STYLES[series % 3];
}

int plot_mode_by_name(const char *name)
{
    for (int m = 0; m < PLOT_MODE_COUNT; m++)
        if (strcmp(name, MODES[m].name) == 0)
            return m;
    return -1;
}

void plot_mode_list(char *out, size_t len)
{
    size_t n = 0;
    out[0] = '\0';
    for (int m = 0; m < PLOT_MODE_COUNT && n < len; m++)
        n += (size_t)snprintf(out + n, len - n, "%s%s", m ? ", " : "", MODES[m].name);
}

double plot_series_value(fb_plot_mode mode, int series, const fb_sample *s)
{
    if (series == PLOT_SERIES_TARGET)
        return s->target;
    const fb_plot_mode_info *m = plot_mode_info(mode);
    if (series < 0 || series >= m->series)
        return NAN;
    return column_value(column_of(m->columns[series]), s);
}

void plot_mode_chart(fb_plot_mode mode, fb_chart *out)
{
    const fb_plot_mode_info *m = plot_mode_info(mode);
    char title[CHART_TEXT];
    snprintf(title, sizeof title, "fingerbench: %s", m->quantity);
    chart_init(out, title, "t (s)");
    out->panels = m->stacked ? m->series : 1;
    for (int p = 0; p < out->panels; p++)
        snprintf(out->ylabel[p], sizeof out->ylabel[p], "%s (%s)",
                 m->stacked ? m->names[p] : m->quantity, m->unit);
}
