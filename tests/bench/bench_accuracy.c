/* bench_accuracy: the default 45 s run at rtol 1e-4 .. 1e-10 against the same run at 1e-12
 * (rk8pd): the largest angle error over the trace, and the time per run, so the default
 * tolerance is a measured choice. Usage: bench_accuracy [REPEATS] */
#include "fingerbench/sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"

enum { SAMPLES = 4600 };

typedef struct trace {
    double q[SAMPLES][3];
    int n;
} trace;

static void keep(const fb_sample *s, void *user)
{
    trace *t = user;
    if (t->n < SAMPLES)
        memcpy(t->q[t->n++], s->q_deg, sizeof t->q[0]);
}

static double run(const fb_config *cfg, trace *out, unsigned long *rhs)
{
    fb_error err = {{0}, 0};
    out->n = 0;
    double t0 = bench_now();
    fb_sim *sim = sim_create(cfg, &err);
    if (!sim) {
        fprintf(stderr, "bench_accuracy: %s\n", err.msg);
        exit(1);
    }
    sim_set_sink(sim, keep, out);
    bench_default_scene(sim, "bench_accuracy");
    *rhs = sim_stats(sim).rhs_evals;
    sim_destroy(sim);
    return bench_now() - t0;
}

int main(int argc, char **argv)
{
    int repeats = argc > 1 ? atoi(argv[1]) : 21;
    static trace reference, trial;
    fb_config cfg;
    config_defaults(&cfg);
    fb_config ref = cfg;
    ref.stepper = FB_STEPPER_RK8PD;
    ref.rtol = 1e-12;
    ref.atol = 1e-14;
    unsigned long rhs = 0;
    run(&ref, &reference, &rhs);
    printf("default 45 s run against rk8pd at rtol 1e-12 (%lu RHS evaluations)\n", rhs);
    const fb_stepper steppers[] = {FB_STEPPER_RKF45, FB_STEPPER_RKCK};
    for (int k = 0; k < 2; k++) {
        for (int e = 4; e <= 10; e++) {
            fb_config c = cfg;
            c.stepper = steppers[k];
            c.rtol = pow(10.0, -e);
            double best = INFINITY;
            for (int r = 0; r < repeats; r++)
                best = fmin(best, run(&c, &trial, &rhs));
            double worst = 0.0;
            for (int i = 0; i < reference.n && i < trial.n; i++)
                for (int j = 0; j < 3; j++)
                    worst = fmax(worst, fabs(trial.q[i][j] - reference.q[i][j]));
            printf("%-6s rtol 1e-%-2d  max angle error %9.2e deg  min time %6.3f ms  rhs %6lu\n",
                   config_stepper_name(c.stepper), e, worst, best * 1e3, rhs);
        }
    }
    return 0;
}
