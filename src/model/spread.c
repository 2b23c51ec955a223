/* The spread of printed parts: GSL's generators draw, GSL's statistics take the percentiles. */
#include "fingerbench/model/spread.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>

const double spread_percentiles[3] = {5.0, 50.0, 95.0};

/* splitmix64's finaliser: near seeds give unrelated streams. */
static uint64_t mix(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

/* A normal draw cut at 3 sigma by drawing again: the tails beyond are parts that fail QA. */
static double cut_normal(gsl_rng *r)
{
    double z;
    do
        z = gsl_ran_gaussian(r, 1.0);
    while (fabs(z) > 3.0);
    return z;
}

static fb_deviation draw_one(gsl_rng *r, const fb_sigma *sigma)
{
    double d = cut_normal(r) * sigma->value;
    return sigma->relative ? (fb_deviation){d, 0.0} : (fb_deviation){0.0, d};
}

int spread_draw(const fb_spread *s, long row, long index, fb_part part[3])
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (!r)
        return -1;
    uint64_t h = mix(mix(mix(s->seed) ^ (uint64_t)row) ^ (uint64_t)index);
    gsl_rng_set(r, (unsigned long)(h ^ (h >> 32)));
    for (int j = 0; j < 3; j++) {
        part[j].youngs = draw_one(r, &s->youngs);
        part[j].thickness = draw_one(r, &s->thickness);
        part[j].width = draw_one(r, &s->width);
    }
    gsl_rng_free(r);
    return 0;
}

double spread_percentile(double *values, size_t n, double p)
{
    size_t finite = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(values[i])) {
            double v = values[finite];
            values[finite++] = values[i];
            values[i] = v;
        }
    if (finite == 0)
        return NAN;
    gsl_sort(values, 1, finite);
    return gsl_stats_quantile_from_sorted_data(values, 1, finite, p / 100.0);
}
