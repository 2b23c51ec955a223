/* bench_terminal: the workbench in a pseudo-terminal on the default scene, live for a while and
 * then paused: bytes written per second and per frame, frames per second, write() calls per
 * frame, CPU % of one core (both threads), peak RSS, and the time from exec to the first
 * complete frame (the key bar drawn). Usage: bench_terminal FINGERBENCH [SECONDS] */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"

typedef struct usage {
    double cpu_s;
    long writes;
    long frames;
} usage;

static long proc_value(pid_t pid, const char *file, const char *key)
{
    char path[64], line[256];
    snprintf(path, sizeof path, "/proc/%d/%s", (int)pid, file);
    FILE *f = fopen(path, "r");
    long v = -1;
    size_t len = strlen(key);
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, key, len) == 0)
            v = strtol(line + len, NULL, 10);
    if (f)
        fclose(f);
    return v;
}

static double cpu_seconds(pid_t pid)
{
    char path[64], buf[1024];
    snprintf(path, sizeof path, "/proc/%d/stat", (int)pid);
    FILE *f = fopen(path, "r");
    if (!f || !fgets(buf, sizeof buf, f)) {
        if (f)
            fclose(f);
        return 0.0;
    }
    fclose(f);
    char *p = strrchr(buf, ')');
    unsigned long utime = 0, stime = 0;
    /* fields after the name: state(3) ... utime(14) stime(15) */
    sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime, &stime);
    return (double)(utime + stime) / (double)sysconf(_SC_CLK_TCK);
}

static long count_frames(const char *log)
{
    FILE *f = fopen(log, "r");
    long n = 0;
    int c;
    while (f && (c = fgetc(f)) != EOF)
        n += c == '\n';
    if (f)
        fclose(f);
    return n;
}

static usage measure(pid_t pid, const char *log)
{
    usage u = {cpu_seconds(pid), proc_value(pid, "io", "syscw: "), count_frames(log)};
    return u;
}

/* Reads the terminal for `seconds`, counting bytes; returns the time "q quit" first showed. */
static double pump(int fd, double seconds, long *bytes, double start, double *first_frame)
{
    char buf[65536];
    static char tail[16];
    double until = bench_now() + seconds;
    while (bench_now() < until) {
        struct pollfd p = {fd, POLLIN, 0};
        if (poll(&p, 1, 20) <= 0)
            continue;
        ssize_t n = read(fd, buf, sizeof buf);
        if (n <= 0)
            break;
        *bytes += n;
        if (*first_frame < 0) {
            char joined[sizeof tail + sizeof buf];
            size_t t = strlen(tail);
            memcpy(joined, tail, t);
            memcpy(joined + t, buf, (size_t)n);
            joined[t + (size_t)n] = '\0';
            if (memmem(joined, t + (size_t)n, "q quit", 6))
                *first_frame = bench_now() - start;
            size_t keep = (size_t)n < sizeof tail - 1 ? (size_t)n : sizeof tail - 1;
            memcpy(tail, buf + n - (ssize_t)keep, keep);
            tail[keep] = '\0';
        }
    }
    return *first_frame;
}

static void report(const char *phase, double seconds, long bytes, usage a, usage b)
{
    long frames = b.frames - a.frames;
    /* The frame log's own write per frame is not the terminal's. */
    long writes = b.writes - a.writes - frames;
    printf("  %-7s %8.0f B/s  %7.0f B/frame  %5.1f frames/s  %5.2f writes/frame  CPU %5.2f %%\n",
           phase, bytes / seconds, frames ? (double)bytes / frames : 0.0, frames / seconds,
           frames ? (double)writes / frames : 0.0, 100.0 * (b.cpu_s - a.cpu_s) / seconds);
}

static int bench(const char *bin, int cols, int rows, const char *term, const char *extra,
                 double seconds)
{
    char log[] = "/tmp/bench_terminal_XXXXXX", home[] = "/tmp/bench_home_XXXXXX";
    int lfd = mkstemp(log);
    if (lfd < 0 || !mkdtemp(home))
        return -1;
    close(lfd);
    struct winsize ws = {(unsigned short)rows, (unsigned short)cols, 0, 0};
    int fd = -1;
    double start = bench_now();
    pid_t pid = forkpty(&fd, NULL, NULL, &ws);
    if (pid == 0) {
        setenv("TERM", term, 1);
        setenv("HOME", home, 1);
        setenv("LANG", "C.UTF-8", 1);
        setenv("FINGERBENCH_FRAME_LOG", log, 1);
        execl(bin, bin, extra, (char *)NULL);
        _exit(127);
    }
    long live = 0, paused = 0;
    double first = -1.0;
    pump(fd, 1.0, &live, start, &first); /* start-up, not counted */
    usage a = measure(pid, log);
    live = 0;
    pump(fd, seconds, &live, start, &first);
    usage b = measure(pid, log);
    if (write(fd, " ", 1) != 1)
        return -1;
    pump(fd, 1.0, &paused, start, &first); /* the pause frame itself */
    usage c = measure(pid, log);
    paused = 0;
    pump(fd, seconds, &paused, start, &first);
    usage d = measure(pid, log);
    long rss_kb = proc_value(pid, "status", "VmHWM:");
    printf("%dx%d TERM=%s %s\n", cols, rows, term, extra ? extra : "");
    report("live", seconds, live, a, b);
    report("paused", seconds, paused, c, d);
    printf("  first complete frame %.1f ms after exec; peak RSS %.1f MB\n", first * 1e3,
           rss_kb / 1024.0);
    kill(pid, SIGTERM);
    waitpid(pid, NULL, 0);
    close(fd);
    unlink(log);
    char rm[128];
    snprintf(rm, sizeof rm, "rm -rf %s", home);
    return system(rm);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_terminal FINGERBENCH [SECONDS]\n");
        return 2;
    }
    double seconds = argc > 2 ? atof(argv[2]) : 10.0;
    int rc = bench(argv[1], 80, 24, "xterm-256color", NULL, seconds);
    rc |= bench(argv[1], 160, 48, "xterm-256color", NULL, seconds);
    rc |= bench(argv[1], 80, 24, "xterm-256color", "--ascii", seconds);
    rc |= bench(argv[1], 80, 24, "xterm", NULL, seconds);
    return rc ? 1 : 0;
}
