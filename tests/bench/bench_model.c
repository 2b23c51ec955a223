/* bench_model: the default scene's 45 s run (Table 2, ABS 0.4 mm, 3.4 W/cm for 20 s, full model)
 * in-process, repeated: median wall time per run and its spread, median CPU time, RHS
 * evaluations and steps, for the default solver and for rkf45 at rtol 1e-8 (the scheme before
 * rodas4, printed as the ratio against it); summaries only, then with the 100 Hz CSV to
 * /dev/null and to a file; then each stepper at the default tolerances.
 * Usage: bench_model [REPEATS [default|rkf45]]: with a solver named, only its summaries-only
 * row (for an instruction count: valgrind --tool=callgrind, 13 repeats less 3). */
#include "fingerbench/lang/outputs/csv.h"
#include "fingerbench/model/sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"

static void to_csv(const fb_sample *s, void *user)
{
    csv_write(user, s);
}

/* One default-scene run; returns its wall time, and its CPU time in *cpu. */
static double one_run(const fb_config *cfg, const char *csv_path, fb_sim_stats *stats, double *cpu)
{
    fb_error err = {{0}, 0};
    double t0 = bench_now(), c0 = bench_cpu_now(CLOCK_THREAD_CPUTIME_ID);
    fb_sim *sim = sim_create(cfg, &err);
    fb_csv *csv = csv_path ? csv_open(csv_path, true, &err) : NULL;
    if (!sim || (csv_path && !csv)) {
        fprintf(stderr, "bench_model: %s\n", err.msg);
        exit(1);
    }
    if (csv)
        sim_set_sink(sim, to_csv, csv);
    bench_default_scene(sim, "bench_model");
    csv_close(csv, NULL);
    *stats = sim_stats(sim);
    sim_destroy(sim);
    *cpu = bench_cpu_now(CLOCK_THREAD_CPUTIME_ID) - c0;
    return bench_now() - t0;
}

typedef struct timing {
    double wall, cpu; /* medians, s */
} timing;

/* Prints one row and returns its medians; with a baseline, also how many times faster. */
static timing report(const char *label, const fb_config *cfg, const char *csv_path, int repeats,
                     const timing *baseline)
{
    double *t = malloc(sizeof(double) * 2 * (size_t)repeats), *c = t + repeats;
    fb_sim_stats st = {0};
    for (int i = 0; i < repeats; i++)
        t[i] = one_run(cfg, csv_path, &st, &c[i]);
    bench_sort(t, repeats);
    bench_sort(c, repeats);
    timing m = {t[repeats / 2], c[repeats / 2]};
    printf("%-30s wall median %7.3f ms (min %6.3f, p90 %6.3f)  cpu median %7.3f ms"
           "  rhs %6lu  steps %5lu (+%lu rejected)",
           label, m.wall * 1e3, t[0] * 1e3, t[repeats * 9 / 10] * 1e3, m.cpu * 1e3, st.rhs_evals,
           st.steps - st.rejected, st.rejected);
    if (baseline)
        printf("\n%30s x%.1f faster than rkf45 by wall time, x%.1f by CPU time", "",
               baseline->wall / m.wall, baseline->cpu / m.cpu);
    printf("\n");
    free(t);
    return m;
}

int main(int argc, char **argv)
{
    int repeats = argc > 1 ? atoi(argv[1]) : 51;
    if (repeats < 3)
        repeats = 3;
    fb_config cfg;
    config_defaults(&cfg);
    fb_config old = cfg;
    old.stepper = FB_STEPPER_RKF45;
    old.rtol = 1e-8;
    old.atol = 1e-10;
    printf("default 45 s run, %d repeats each; default solver %s, rtol %g, atol %g\n", repeats,
           config_stepper_name(cfg.stepper), cfg.rtol, cfg.atol);
    const char *only = argc > 2 ? argv[2] : NULL;
    if (only && (strcmp(only, "default") == 0 || strcmp(only, "rkf45") == 0)) {
        report(only, strcmp(only, "rkf45") == 0 ? &old : &cfg, NULL, repeats, NULL);
        return 0;
    }
    timing base = report("rkf45 1e-8, summaries only", &old, NULL, repeats, NULL);
    report("default, summaries only", &cfg, NULL, repeats, &base);
    base = report("rkf45 1e-8, CSV to /dev/null", &old, "/dev/null", repeats, NULL);
    report("default, CSV to /dev/null", &cfg, "/dev/null", repeats, &base);
    char path[] = "/tmp/bench_model_XXXXXX";
    int fd = mkstemp(path);
    if (fd >= 0) {
        close(fd);
        report("default, CSV to a file", &cfg, path, repeats, NULL);
        remove(path);
    }
    for (int s = 0; s < FB_STEPPER_COUNT; s++) {
        fb_config c = cfg;
        c.stepper = (fb_stepper)s;
        if (c.stepper == FB_STEPPER_RK4)
            c.fixed_step_s = 1e-3; /* rk4 has no error estimate worth steering by */
        char label[64];
        snprintf(label, sizeof label, "%s%s, summaries only", config_stepper_name(c.stepper),
                 c.fixed_step_s > 0 ? " (fixed 1 ms)" : "");
        report(label, &c, NULL, repeats > 11 ? 11 : repeats, NULL);
    }
    return 0;
}
