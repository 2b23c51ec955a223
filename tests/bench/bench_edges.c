/* bench_edges: runs whose input jumps often, where each step after an edge used to start from
 * the size suggested before it and be refused: the 90 s PID demo (controller updates at 10 Hz),
 * a 90 s PWM run of 0.1 s period, and `tune control` on the PID demo. For each: steps (and of
 * them rejected), restarts, median CPU time and wall time.
 * Usage: bench_edges [REPEATS] */
#include "fingerbench/lang/interpreter/session.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_util.h"

static void quiet(void *user, fb_output_kind kind, const char *line)
{
    (void)user;
    (void)kind;
    (void)line;
}

static fb_session *session_running(const char *commands)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    if (!s || (session_set_output(s, quiet, NULL), session_run_text(s, commands, "bench", &err))) {
        fprintf(stderr, "bench_edges: %s\n", err.msg);
        exit(1);
    }
    return s;
}

/* The commands `repeats` times in fresh sessions: median CPU and wall time, last run's stats. */
static void report(const char *name, const char *commands, int repeats)
{
    double cpu[64], wall[64];
    int n = repeats < 64 ? repeats : 64;
    fb_sim_stats st = {0};
    for (int r = 0; r < n; r++) {
        double t0 = bench_now(), c0 = bench_cpu_now(CLOCK_PROCESS_CPUTIME_ID);
        fb_session *s = session_running(commands);
        cpu[r] = bench_cpu_now(CLOCK_PROCESS_CPUTIME_ID) - c0;
        wall[r] = bench_now() - t0;
        st = sim_stats(session_sim(s));
        session_destroy(s);
    }
    bench_sort(cpu, n);
    bench_sort(wall, n);
    printf("%-34s steps %6lu (%5lu rejected)  restarts %5lu  cpu %7.2f ms  wall %7.2f ms\n", name,
           st.steps, st.rejected, st.restarts, 1e3 * cpu[n / 2], 1e3 * wall[n / 2]);
}

int main(int argc, char **argv)
{
    int repeats = argc > 1 ? atoi(argv[1]) : 5;
    if (repeats < 1)
        repeats = 1;
    printf("runs with input edges, median of %d (steps of the run's last session)\n", repeats);
    report("PID demo, 90 s, 10 Hz updates",
           "material abs\nthickness 0.4mm\ncontrol q1 pid rate 10Hz target 20deg\nrun 90s\n",
           repeats);
    report("PWM 3.4 W/cm, 0.1 s period, 90 s", "power pwm 3.4W/cm period 0.1s duty 50%\nrun 90s\n",
           repeats);
    report("open loop, 3.4 W/cm, 90 s", "power 3.4W/cm\nrun 90s\n", repeats);
    report("tune control (PID demo)",
           "material abs\nthickness 0.4mm\ncontrol q1 pid rate 10Hz target 20deg\nrun 90s\n"
           "tune control\n",
           repeats);
    return 0;
}
