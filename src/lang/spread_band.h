/* spread_band.h - the p5..p95 band of a plot's series over a spread's drawn parts, for a figure:
 * each edge a thin dashed line in the series' ink, the lower one named in the legend. */
#ifndef FINGERBENCH_SPREAD_BAND_H
#define FINGERBENCH_SPREAD_BAND_H

#include "fingerbench/lang/chart.h"
#include "fingerbench/lang/plot_modes.h"
#include "session_internal.h"

/* Replays the run so far with the parts of the spread's first cases (at most SPREAD_BAND_CASES)
 * and adds the band of each of the mode's series to chart, at SPREAD_BAND_POINTS times. */
enum { SPREAD_BAND_CASES = 1000, SPREAD_BAND_POINTS = 200 };
int spread_band_add(fb_session *s, fb_plot_mode mode, fb_chart *chart, fb_error *err);

#endif
