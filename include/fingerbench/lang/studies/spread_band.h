/* spread_band.h - the p5..p95 band of every plot mode's series over a spread's drawn parts: what
 * the workbench draws around the live trace and `export plot` around the replayed one, each edge
 * a thin dashed line in its series' ink. */
#ifndef FINGERBENCH_SPREAD_BAND_H
#define FINGERBENCH_SPREAD_BAND_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/lang/outputs/chart.h"
#include "fingerbench/lang/outputs/plot_modes.h"
#include "fingerbench/lang/studies/rerun.h"
#include "fingerbench/model/spread.h"

enum { SPREAD_BAND_CASES = 200, SPREAD_BAND_POINTS = 200 };

typedef struct fb_spread_band {
    long cases;   /* drawn parts it holds: the spread's first, at most SPREAD_BAND_CASES */
    double t_end; /* its times are t_end * i / SPREAD_BAND_POINTS */
    double lo[PLOT_MODE_COUNT][PLOT_MAX_SERIES][SPREAD_BAND_POINTS + 1]; /* p5 */
    double hi[PLOT_MODE_COUNT][PLOT_MAX_SERIES][SPREAD_BAND_POINTS + 1]; /* p95 */
} fb_spread_band;

/* Replays the copy to t_end with the parts of each of the band's cases (read at its times: the
 * first sample at or after each) and takes p5 and p95 over them; cancel (may be NULL) stops it. */
int spread_band_compute(const fb_scene_copy *copy, const fb_spread *spread, double t_end,
                        fb_cancel_flag *cancel, fb_spread_band *out, fb_error *err);

/* Adds the band of the mode's series to the chart, whose series from `first` on are the mode's
 * lines: two edges each ("q1_p5", "q1_p95"), the lower named in the legend, over the times
 * t_lo .. t_hi. */
int spread_band_chart(const fb_spread_band *b, fb_plot_mode mode, int first, double t_lo,
                      double t_hi, fb_chart *chart, fb_error *err);

/* The last run's band, when the front end asked for one (session_want_spread_band), or NULL;
 * its serial tells a new one (or none) from the last looked at. */
const fb_spread_band *session_spread_band(const fb_session *s, long *serial);
/* The front end draws the band: a run's spread computes it too (headless it is not needed). */
void session_want_spread_band(fb_session *s, bool want);

#endif
