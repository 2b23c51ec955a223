/* bench_process: the whole process `fingerbench --headless --quiet --csv /dev/null` on the
 * default scene, started again and again: median wall time from fork to exit, and its spread.
 * Usage: bench_process FINGERBENCH [REPEATS] */
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"

static double one(const char *bin, const char *csv)
{
    double t0 = bench_now();
    pid_t pid = fork();
    if (pid == 0) {
        execl(bin, bin, "--headless", "--quiet", "--csv", csv, (char *)NULL);
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "bench_process: %s failed\n", bin);
        exit(1);
    }
    return bench_now() - t0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_process FINGERBENCH [REPEATS]\n");
        return 2;
    }
    int n = argc > 2 ? atoi(argv[2]) : 101;
    if (n < 3)
        n = 3;
    double *t = malloc(sizeof(double) * (size_t)n);
    const char *sinks[2] = {"/dev/null", NULL};
    char path[] = "/tmp/bench_process_XXXXXX";
    int fd = mkstemp(path);
    if (fd >= 0) {
        close(fd);
        sinks[1] = path;
    }
    for (int k = 0; k < 2 && sinks[k]; k++) {
        for (int i = 0; i < n; i++)
            t[i] = one(argv[1], sinks[k]);
        bench_sort(t, n);
        printf("fingerbench --headless --csv %-10s median %6.2f ms (min %5.2f, p10 %5.2f, p90 "
               "%5.2f) over %d runs\n",
               k ? "FILE" : "/dev/null", t[n / 2] * 1e3, t[0] * 1e3, t[n / 10] * 1e3,
               t[n * 9 / 10] * 1e3, n);
    }
    if (sinks[1])
        remove(path);
    free(t);
    return 0;
}
