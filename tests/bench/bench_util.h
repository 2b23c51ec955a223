/* bench_util.h - what the benchmark programs share: a monotonic clock in seconds and sorting
 * timings to read medians and percentiles. Header-only; each benchmark is one file. */
#ifndef FINGERBENCH_BENCH_UTIL_H
#define FINGERBENCH_BENCH_UTIL_H

#include <stdlib.h>
#include <time.h>

static inline double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static inline int bench_compare(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Sorts the n timings in place, so t[0] is the minimum and t[n / 2] the median. */
static inline void bench_sort(double *t, int n)
{
    qsort(t, (size_t)n, sizeof(double), bench_compare);
}

#endif
