/* bench_process: the whole process `fingerbench --headless --quiet --csv /dev/null` on the
 * default scene, started again and again: median wall time from fork to exit, and its spread;
 * then to a file; and, given the default scene's file, the same run under rkf45 at rtol 1e-8
 * (the scheme before rodas4) for the ratio. Usage: bench_process FINGERBENCH [REPEATS [SCENE]] */
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"

static const char *const OLD_SOLVER = "set stepper rkf45; set rtol 1e-8; set atol 1e-10";

/* One process; with a scene, under the old solver. */
static double one(const char *bin, const char *csv, const char *scene)
{
    double t0 = bench_now();
    pid_t pid = fork();
    if (pid == 0) {
        if (scene)
            execl(bin, bin, "--headless", "--quiet", "--csv", csv, "-c", OLD_SOLVER, scene,
                  (char *)NULL);
        else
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

static double report(const char *label, const char *bin, const char *csv, const char *scene,
                     double *t, int n, double baseline)
{
    for (int i = 0; i < n; i++)
        t[i] = one(bin, csv, scene);
    bench_sort(t, n);
    printf("%-42s median %6.2f ms (min %5.2f, p10 %5.2f, p90 %5.2f) over %d runs", label,
           t[n / 2] * 1e3, t[0] * 1e3, t[n / 10] * 1e3, t[n * 9 / 10] * 1e3, n);
    if (baseline > 0.0)
        printf("  x%.2f faster than rkf45", baseline / t[n / 2]);
    printf("\n");
    return t[n / 2];
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_process FINGERBENCH [REPEATS [SCENE]]\n");
        return 2;
    }
    int n = argc > 2 ? atoi(argv[2]) : 101;
    if (n < 3)
        n = 3;
    const char *scene = argc > 3 ? argv[3] : NULL;
    double *t = malloc(sizeof(double) * (size_t)n);
    double base = 0.0;
    if (scene)
        base = report("rkf45 1e-8: --headless --csv /dev/null", argv[1], "/dev/null", scene, t, n,
                      0.0);
    report("fingerbench --headless --csv /dev/null", argv[1], "/dev/null", NULL, t, n, base);
    char path[] = "/tmp/bench_process_XXXXXX";
    int fd = mkstemp(path);
    if (fd >= 0) {
        close(fd);
        report("fingerbench --headless --csv FILE", argv[1], path, NULL, t, n, 0.0);
        remove(path);
    }
    free(t);
    return 0;
}
