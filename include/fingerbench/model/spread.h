/* spread.h - the spread of printed parts: how far E, t and h of a printed spring stray (normal,
 * cut at 3 sigma), each case's parts drawn from a seed, and the percentiles of a figure. */
#ifndef FINGERBENCH_SPREAD_H
#define FINGERBENCH_SPREAD_H

#include "fingerbench/model/config.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

enum { FB_SPREAD_MAX_N = 100000 };

/* One property's sigma: a fraction of its value (relative), or an amount in SI. */
typedef struct fb_sigma {
    double value;
    bool relative;
} fb_sigma;

typedef struct fb_spread {
    bool on;
    fb_sigma youngs, thickness, width;
    long n;        /* cases drawn */
    uint64_t seed; /* the draws of case i depend on (seed, i) alone */
} fb_spread;

/* The percentiles reported, in percent. */
extern const double spread_percentiles[3]; /* 5, 50, 95 */

/* The parts of case `index` of a row (a sweep's case; 0 for a run): three joints' E, t and h,
 * each drawn on its own from N(0, sigma) cut at 3 sigma, in the same order every time, from a
 * generator seeded by (seed, row, index) only, so any thread or shard draws the same; -1 when
 * out of memory. */
int spread_draw(const fb_spread *s, long row, long index, fb_part part[3]);

/* The p-th percentile (0..100) of the finite values among n (sorted in place, NaNs last);
 * NAN when none is finite. */
double spread_percentile(double *values, size_t n, double p);

#endif
