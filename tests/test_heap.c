/* A sweep's cases reuse their memory: the program's page faults grow by less than one per case
 * (under the C library's default trimming each case handed its summary back to the kernel and
 * faulted it in again, about 19 faults a case). Usage: test_heap FINGERBENCH */
#include <stdio.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* The program's minor page faults for a sweep of `cases` cases, or -1. */
static long sweep_faults(const char *exe, int cases)
{
    char commands[256];
    snprintf(commands, sizeof commands,
             "power 3.4W/cm; at 20s power off; set threads 1; "
             "sweep thickness 0.30mm %.2fmm step 0.01mm run 45s",
             0.30 + 0.01 * (cases - 1));
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout))
            _exit(127);
        execl(exe, exe, "--headless", "--quiet", "-c", commands, (char *)NULL);
        _exit(127);
    }
    int status = 0;
    struct rusage use;
    if (pid < 0 || wait4(pid, &status, 0, &use) != pid || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0)
        return -1;
    return use.ru_minflt;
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
    return 0;
}
