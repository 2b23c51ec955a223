/* bench_sweep: 1001 cases (thickness 0.30 .. 1.20 mm in 0.01 mm steps x 11 materials, 45 s
 * each, summaries only) through the `sweep` command, on 1 .. N threads: wall time, cases per
 * second and the speed-up over one thread. Usage: bench_sweep [REPEATS] */
#include "fingerbench/session.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"

static void count_lines(void *user, fb_output_kind kind, const char *line)
{
    (void)kind;
    (void)line;
    ++*(int *)user;
}

static void run(fb_session *s, const char *line)
{
    fb_error err = {{0}, 0};
    fb_source where = {"bench", 0, NULL, false, NULL};
    if (session_execute(s, line, &where, &err)) {
        fprintf(stderr, "bench_sweep: %s\n", err.msg);
        exit(1);
    }
}

int main(int argc, char **argv)
{
    int repeats = argc > 1 ? atoi(argv[1]) : 3;
    if (repeats < 1)
        repeats = 1;
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    int lines = 0;
    session_set_output(s, count_lines, &lines);
    /* Six more materials beside the five built in, spread over the printable range. */
    const char *extra[] = {
        "material define m1 E=0.5GPa rho=1.1g/cm3", "material define m2 E=1.0GPa rho=1.1g/cm3",
        "material define m3 E=1.3GPa rho=1.1g/cm3", "material define m4 E=2.5GPa rho=1.2g/cm3",
        "material define m5 E=3.0GPa rho=1.2g/cm3", "material define m6 E=4.0GPa rho=1.3g/cm3"};
    for (size_t i = 0; i < sizeof extra / sizeof extra[0]; i++)
        run(s, extra[i]);
    run(s, "power 3.4W/cm");
    run(s, "at 20s power off");
    const char *sweep = "sweep thickness 0.30mm 1.20mm step 0.01mm "
                        "material abs,nylon,pla,petg,tpu,m1,m2,m3,m4,m5,m6 run 45s";
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    double one_thread = 0.0;
    printf("sweep of 1001 cases (91 thicknesses x 11 materials, 45 s each), %d repeats\n", repeats);
    for (long threads = 1; threads <= (cores > 1 ? cores : 1); threads++) {
        char set[32];
        snprintf(set, sizeof set, "set threads %ld", threads);
        run(s, set);
        double t[16];
        for (int r = 0; r < repeats && r < 16; r++) {
            lines = 0;
            double t0 = bench_now();
            run(s, sweep);
            t[r] = bench_now() - t0;
            if (lines != 1002) {
                fprintf(stderr, "bench_sweep: %d table lines, expected 1002\n", lines);
                return 1;
            }
        }
        bench_sort(t, repeats < 16 ? repeats : 16);
        double median = t[(repeats < 16 ? repeats : 16) / 2];
        if (threads == 1)
            one_thread = median;
        printf("%2ld thread%s  median %6.3f s (min %6.3f)  %7.1f cases/s  speed-up x%.2f\n",
               threads, threads > 1 ? "s" : " ", median, t[0], 1001.0 / median,
               one_thread / median);
    }
    session_destroy(s);
    return 0;
}
