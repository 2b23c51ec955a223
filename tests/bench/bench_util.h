/* bench_util.h - what the benchmark programs share: a monotonic clock in seconds and sorting
 * timings to read medians and percentiles. Header-only; each benchmark is one file. */
#ifndef FINGERBENCH_BENCH_UTIL_H
#define FINGERBENCH_BENCH_UTIL_H

#include "fingerbench/model/sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static inline double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* CPU seconds: of this thread, or of the whole process (every thread). On a machine shared
 * with others, a run's CPU time leaves out the time it waited for a core; its wall time
 * does not, which lets a longer run look slower than it is. */
static inline double bench_cpu_now(clockid_t which)
{
    struct timespec ts;
    clock_gettime(which, &ts);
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

/* Six more materials beside the five built in, spread over the printable range: the
 * benchmark sweep's, which bench_accuracy checks case by case. */
enum { BENCH_EXTRA_MATERIALS = 6 };
static const char *const bench_extra_materials[BENCH_EXTRA_MATERIALS] = {
    "material define m1 E=0.5GPa rho=1.1g/cm3", "material define m2 E=1.0GPa rho=1.1g/cm3",
    "material define m3 E=1.3GPa rho=1.1g/cm3", "material define m4 E=2.5GPa rho=1.2g/cm3",
    "material define m5 E=3.0GPa rho=1.2g/cm3", "material define m6 E=4.0GPa rho=1.3g/cm3"};

/* The default scene on a sim that is already created (3.4 W/cm for 20 s, then off, to 45 s,
 * then the last sample); exits with the message on any error, as a benchmark cannot go on. */
static inline void bench_default_scene(fb_sim *sim, const char *who)
{
    fb_error err = {{0}, 0};
    fb_schedule on = schedule_constant(3.4), off = schedule_constant(0.0);
    if (sim_set_input(sim, FB_INPUT_POWER, &on, &err) || sim_advance_to(sim, 20.0, &err) ||
        sim_set_input(sim, FB_INPUT_POWER, &off, &err) || sim_advance_to(sim, 45.0, &err)) {
        fprintf(stderr, "%s: %s\n", who, err.msg);
        exit(1);
    }
    sim_flush(sim);
}

#endif
