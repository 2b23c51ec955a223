/* A figure's spread band: each drawn case is a replay of the run so far with its parts, read at
 * fixed times (the first sample at or after each), and at every time the p5 and p95 over the
 * cases are the band's edges. */
#include "spread_band.h"

#include "fingerbench/lang/rerun.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct band_case {
    fb_plot_mode mode;
    int series;
    double t_end;
    double *at; /* (SPREAD_BAND_POINTS + 1) x series of this case */
    int next;   /* the next time to read */
} band_case;

static void read_sample(const fb_sample *sample, void *user)
{
    band_case *b = user;
    while (b->next <= SPREAD_BAND_POINTS &&
           sample->t >= b->t_end * b->next / SPREAD_BAND_POINTS - 1e-9) {
        for (int i = 0; i < b->series; i++)
            b->at[b->next * b->series + i] = plot_series_value(b->mode, i, sample);
        b->next++;
    }
}

/* Case k's values at the band's times into b->at (NAN where the replay did not reach). */
static int run_case(const fb_scene_copy *copy, const fb_spread *sp, long k, band_case *b,
                    fb_error *err)
{
    fb_part parts[3];
    if (spread_draw(sp, 0, k, parts))
        return fb_fail(err, "export: out of memory for the spread");
    for (int i = 0; i < (SPREAD_BAND_POINTS + 1) * b->series; i++)
        b->at[i] = NAN;
    b->next = 0;
    fb_rerun how = {NULL, -1.0, read_sample, b, NULL, NULL};
    fb_session *child = scene_copy_rerun_parts(copy, &how, parts, err);
    if (!child)
        return -1;
    fb_sample now;
    sim_sample_now(session_sim(child), &now);
    read_sample(&now, b); /* the run's last instant, when it is not on the sample grid */
    session_destroy(child);
    return 0;
}

/* The band's two edges of series i: values[case][point][series] over `cases`. Adding a series
 * may move the chart's array, so the line is copied and the edges found again by index. */
static int add_edges(fb_chart *chart, int i, const band_case *b, const double *values, long cases,
                     fb_error *err)
{
    fb_chart_series line = chart->series[i];
    char id[CHART_TEXT], label[CHART_TEXT];
    int first = chart->count;
    for (int e = 0; e < 2; e++) {
        snprintf(id, sizeof id, "%.60s_%s", line.id, e ? "p95" : "p5");
        snprintf(label, sizeof label, "%.40s p5..p95 (%ld parts)", line.label, cases);
        if (!chart_add_series(chart, id, e ? "" : label, line.panel, line.ink, CHART_TRAIL))
            return fb_fail(err, "export: out of memory for the figure");
    }
    double *column = malloc((size_t)cases * sizeof *column);
    if (!column)
        return fb_fail(err, "export: out of memory for the figure");
    int rc = 0;
    for (int p = 0; rc == 0 && p <= SPREAD_BAND_POINTS; p++) {
        for (long k = 0; k < cases; k++)
            column[k] = values[((size_t)k * (SPREAD_BAND_POINTS + 1) + (size_t)p) * b->series + i];
        double t = b->t_end * p / SPREAD_BAND_POINTS;
        double lo = spread_percentile(column, (size_t)cases, spread_percentiles[0]);
        double hi = spread_percentile(column, (size_t)cases, spread_percentiles[2]);
        if (chart_push(&chart->series[first], t, lo) ||
            chart_push(&chart->series[first + 1], t, hi))
            rc = fb_fail(err, "export: out of memory for the figure");
    }
    free(column);
    return rc;
}

int spread_band_add(fb_session *s, fb_plot_mode mode, fb_chart *chart, fb_error *err)
{
    const fb_plot_mode_info *m = plot_mode_info(mode);
    long cases = s->spread.n < SPREAD_BAND_CASES ? s->spread.n : SPREAD_BAND_CASES;
    size_t per_case = (size_t)(SPREAD_BAND_POINTS + 1) * (size_t)m->series;
    band_case b = {mode, m->series, sim_time(s->sim), NULL, 0};
    double *values = malloc((size_t)cases * per_case * sizeof *values);
    fb_scene_copy *copy = values ? scene_copy_make(s, -1.0, err) : NULL;
    int rc = copy ? 0 : values ? -1 : fb_fail(err, "export: out of memory for the spread");
    for (long k = 0; rc == 0 && k < cases; k++) {
        b.at = values + (size_t)k * per_case;
        rc = run_case(copy, &s->spread, k + 1, &b, err);
    }
    int lines = chart->count;
    for (int i = 0; rc == 0 && i < lines && i < m->series; i++)
        rc = add_edges(chart, i, &b, values, cases, err);
    scene_copy_free(copy);
    free(values);
    return rc;
}
