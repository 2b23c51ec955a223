/* Memory: a sweep's cases reuse theirs, the program's page faults growing by less than one per
 * case (under the C library's default trimming each case handed its summary back to the kernel
 * and faulted it in again, about 19 faults a case); and a run's memory is flat in the sample
 * rate (450 s at 10 kHz with the power on took 390 MB, its rise records and their copy).
 * Usage: test_heap FINGERBENCH */
#include <stdio.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* The program's use of the machine for `commands`, or -1. */
static int run_program(const char *exe, const char *commands, struct rusage *use)
{
    fflush(stdout); /* or the child would write what is buffered again */
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout))
            _exit(127);
        execl(exe, exe, "--headless", "--quiet", "-c", commands, (char *)NULL);
        _exit(127);
    }
    int status = 0;
    if (pid < 0 || wait4(pid, &status, 0, use) != pid || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0)
        return -1;
    return 0;
}

/* The program's minor page faults for a sweep of `cases` cases, or -1. */
static long sweep_faults(const char *exe, int cases)
{
    char commands[256];
    snprintf(commands, sizeof commands,
             "power 3.4W/cm; at 20s power off; set threads 1; "
             "sweep thickness 0.30mm %.2fmm step 0.01mm run 45s",
             0.30 + 0.01 * (cases - 1));
    struct rusage use;
    return run_program(exe, commands, &use) ? -1 : use.ru_minflt;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_heap FINGERBENCH\n");
        return 2;
    }
    long few = sweep_faults(argv[1], 10), many = sweep_faults(argv[1], 110);
    if (few < 0 || many < 0) {
        fprintf(stderr, "test_heap: the sweep failed\n");
        return 1;
    }
    printf("page faults: 10 cases %ld, 110 cases %ld\n", few, many);
    if (many - few > 100) {
        fprintf(stderr, "test_heap: 100 more cases took %ld more page faults\n", many - few);
        return 1;
    }
    struct rusage use;
    if (run_program(argv[1], "set rate 10000; power 3.4W/cm; run 450s; summary", &use)) {
        fprintf(stderr, "test_heap: the 10 kHz run failed\n");
        return 1;
    }
    printf("450 s at 10 kHz: peak RSS %ld KB\n", use.ru_maxrss);
    if (use.ru_maxrss > 16 * 1024) {
        fprintf(stderr, "test_heap: 450 s at 10 kHz took %ld KB\n", use.ru_maxrss);
        return 1;
    }
    return 0;
}
