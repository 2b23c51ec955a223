/* bench_agenda: n `at` lines given in reverse order of time (each lands at the head of the
 * agenda), as a scene or a typed session would give them: the median over the repeats of the
 * wall time and of the processor time (what a loaded machine does not inflate), and the part
 * of it spent splitting the lines into words. Usage: bench_agenda [N [REPEATS]] */
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/interpreter/session.h"

#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"

static const fb_source WHERE = {"bench", 0, NULL, false, NULL};

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Wall seconds; the processor's in *cpu. */
static double give_in_reverse(int n, double *cpu)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    if (!s) {
        fprintf(stderr, "bench_agenda: %s\n", err.msg);
        exit(1);
    }
    double t0 = bench_now(), c0 = cpu_now();
    for (int i = n; i > 0; i--) {
        char line[64];
        snprintf(line, sizeof line, "at %ds power 1W/cm", i);
        if (session_execute(s, line, &WHERE, &err)) {
            fprintf(stderr, "bench_agenda: '%s': %s\n", line, err.msg);
            exit(1);
        }
    }
    double took = bench_now() - t0;
    *cpu = cpu_now() - c0;
    session_destroy(s);
    return took;
}

static double split_only(int n)
{
    static fb_words w;
    fb_error err = {{0}, 0};
    double t0 = bench_now();
    for (int i = n; i > 0; i--) {
        char line[64];
        int column = 0;
        snprintf(line, sizeof line, "at %ds power 1W/cm", i);
        if (lexer_split(line, &w, &column, &err)) {
            fprintf(stderr, "bench_agenda: %s\n", err.msg);
            exit(1);
        }
    }
    return bench_now() - t0;
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 50000, repeats = argc > 2 ? atoi(argv[2]) : 5;
    if (n < 1 || repeats < 1) {
        fprintf(stderr, "usage: bench_agenda [N [REPEATS]]\n");
        return 2;
    }
    double *t = malloc(sizeof *t * (size_t)repeats * 3);
    if (!t)
        return 1;
    double *cpu = t + repeats, *split = cpu + repeats;
    for (int r = 0; r < repeats; r++) {
        t[r] = give_in_reverse(n, &cpu[r]);
        split[r] = split_only(n);
    }
    bench_sort(t, repeats);
    bench_sort(cpu, repeats);
    bench_sort(split, repeats);
    printf("%d at lines in reverse order: median %.3f s wall (min %.3f, max %.3f), %.3f s of "
           "processor (min %.3f) over %d runs; splitting the lines into words: %.3f s\n",
           n, t[repeats / 2], t[0], t[repeats - 1], cpu[repeats / 2], cpu[0], repeats,
           split[repeats / 2]);
    free(t);
    return 0;
}
