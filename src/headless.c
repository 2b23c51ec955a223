#include "headless.h"

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/strutil.h"
#include "fingerbench/base/textfile.h"
#include "fingerbench/lang/studies/job.h"
#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/lang/outputs/shard.h"
#include "key_text.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* A signal asks the run to stop: the session notices within a step and the trace is closed
 * with the rows it has. Process-wide, as signals are. */
static fb_cancel_flag stop_requested;
static volatile sig_atomic_t stop_signal;

static void on_stop_signal(int sig)
{
    stop_signal = sig;
    cancel_raise(&stop_requested);
}

static void catch_stop_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    const int signals[] = {SIGINT, SIGTERM, SIGHUP};
    for (size_t i = 0; i < sizeof signals / sizeof signals[0]; i++)
        sigaction(signals[i], &sa, NULL);
}

typedef struct printer {
    FILE *out;
    bool quiet;
    bool terminal;   /* control characters from a scene are shown escaped, not obeyed */
    int write_errno; /* the first write error on `out` (EPIPE: its reader has gone), or 0 */
} printer;

/* Prints a line; on a terminal, escape sequences a scene could hide in it (ESC]52 to the
 * clipboard, ESC[2J) are shown as \x1B. */
static void print_safely(FILE *out, bool terminal, const char *line)
{
    if (!terminal) {
        fprintf(out, "%s\n", line);
        return;
    }
    char shown[FB_ERROR_LEN * 4];
    str_printable(line, shown, sizeof shown);
    fprintf(out, "%s\n", shown);
}

static void print_line(void *user, fb_output_kind kind, const char *line)
{
    printer *p = user;
    if (p->quiet && kind == FB_OUTPUT_INFO)
        return;
    print_safely(p->out, p->terminal, line);
    if (!p->write_errno && ferror(p->out))
        p->write_errno = errno ? errno : EIO;
}

/* On a terminal's stderr, one line rewritten in place; cleared when the work is done. */
static void show_progress(void *user, const char *what, long done, long total, double left)
{
    (void)user;
    if (done >= total) {
        fprintf(stderr, "\r\033[K");
        return;
    }
    if (isnan(left))
        fprintf(stderr, "\r%s: %ld of %ld cases\033[K", what, done, total);
    else
        fprintf(stderr, "\r%s: %ld of %ld cases, about %.0f s left\033[K", what, done, total,
                ceil(left));
    fflush(stderr);
}

static void report(const char *msg)
{
    char line[FB_ERROR_LEN + 16];
    snprintf(line, sizeof line, "fingerbench: %s", msg);
    print_safely(stderr, isatty(STDERR_FILENO), line);
}

/* A write error on standard output or error (a full disk, a closed pipe) fails the run:
 * what was asked for was not all delivered. `first` is the error the printer met, if any. */
static bool output_failed(int first)
{
    errno = 0;
    bool out = fflush(stdout) != 0 || ferror(stdout);
    int e = first ? first : errno;
    bool err = fflush(stderr) != 0 || ferror(stderr);
    if (out && !err)
        fprintf(stderr, "fingerbench: standard output: %s\n", strerror(e ? e : EIO));
    return out || err;
}

/* "7 expectations: 6 passed, 1 failed" when there were any; --quiet says it only on a failure. */
static void print_tally(const printer *p, const fb_session *s)
{
    int count = session_expect_count(s), failed = session_expect_failures(s);
    if (count == 0 || (p->quiet && failed == 0))
        return;
    fprintf(p->out, "%d expectation%s: %d passed, %d failed\n", count, count == 1 ? "" : "s",
            count - failed, failed);
}

int headless_merge(const fb_options *opts)
{
    fb_error err = {{0}, 0};
    if (shard_merge(opts->merge_out, opts->merge_paths, opts->merge_count, &err)) {
        fprintf(stderr, "fingerbench: %s\n", err.msg);
        return 2;
    }
    return 0;
}

/* --csv may replace a file, but never a scene this run reads. */
static int csv_spares_inputs(const fb_options *opts, fb_error *err)
{
    struct stat out, in;
    if (strcmp(opts->csv_path, "-") == 0 || stat(opts->csv_path, &out) != 0)
        return 0;
    for (int i = 0; i < opts->input_count; i++)
        if (!opts->inputs[i].is_commands && stat(opts->inputs[i].text, &in) == 0 &&
            in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            return fb_fail(err, "--csv %s: that is the scene %s; the trace would replace it",
                           opts->csv_path, opts->inputs[i].text);
    return 0;
}

static int apply_policy(fb_session *s, const fb_options *opts, fb_error *err)
{
    session_set_line_budget(s, opts->max_lines);
    session_set_csv_budget(s, opts->csv_max);
    for (int i = 0; opts->allow_write[i]; i++)
        if (session_allow_write(s, opts->allow_write[i], err))
            return -1;
    return opts->csv_path ? csv_spares_inputs(opts, err) : 0;
}

/* A scene on standard input (`-`, for a heredoc or a pipe) plays as typed commands would, its
 * lines named stdin:LINE. */
static int play_stdin(fb_session *s, fb_error *err)
{
    char *text = NULL;
    if (text_read_stream(STDIN_FILENO, "stdin", &text, err))
        return -1;
    int rc = session_run_text(s, text, "stdin", err);
    free(text);
    return rc;
}

static int play_inputs(fb_session *s, const fb_options *opts, fb_error *err)
{
    if (opts->input_count == 0)
        return session_run_text(s, fb_default_scene, "default scene", err);
    for (int i = 0; i < opts->input_count; i++) {
        const fb_input_item *item = &opts->inputs[i];
        int rc = item->is_commands ? session_run_text(s, item->text, "command line", err)
                 : strcmp(item->text, "-") == 0 ? play_stdin(s, err)
                                                : session_run_file(s, item->text, err);
        if (rc)
            return -1;
    }
    return 0;
}

/* What a signal stopped, in the words of the work it stopped (a sweep says how many cases it
 * kept and where), and what the trace holds. */
static void report_stop(const fb_options *opts, const fb_error *err, double t)
{
    char line[FB_ERROR_LEN * 2];
    int n = snprintf(line, sizeof line, "stopped by signal %d: ", (int)stop_signal);
    if (err->msg[0])
        snprintf(line + n, sizeof line - (size_t)n, "%s", err->msg);
    else
        snprintf(line + n, sizeof line - (size_t)n, "at t = %g s", t);
    if (opts->csv_path) {
        size_t used = strlen(line);
        snprintf(line + used, sizeof line - used, "; the trace %s holds the rows up to there",
                 opts->csv_path);
    }
    report(line);
}

int headless_run(const fb_options *opts)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    if (!s) {
        fprintf(stderr, "fingerbench: %s\n", err.msg);
        return 2;
    }
    /* With the trace on standard output, everything else goes to standard error. */
    bool csv_on_stdout = opts->csv_path && strcmp(opts->csv_path, "-") == 0;
    printer p = {csv_on_stdout ? stderr : stdout, opts->quiet,
                 isatty(csv_on_stdout ? STDERR_FILENO : STDOUT_FILENO), 0};
    session_set_output(s, print_line, &p);
    /* No screen, but the workbench's keys, for `help keys` (the README and man page check them). */
    session_set_view(s, &(fb_view_hooks){.keys = keys_help_text});
    catch_stop_signals();
    /* A reader of standard output that has gone is a write error, reported at the end, not a
     * death by SIGPIPE that would leave the trace in its temporary file. */
    signal(SIGPIPE, SIG_IGN);
    session_set_cancel(s, &stop_requested);
    if (isatty(STDERR_FILENO))
        session_set_progress(s, show_progress, NULL);
    if (opts->shard_n)
        session_set_shard(s, opts->shard_k, opts->shard_n);
    int rc = apply_policy(s, opts, &err);
    if (rc == 0 && opts->csv_path && session_open_csv(s, opts->csv_path, &err))
        rc = -1;
    if (rc == 0)
        rc = play_inputs(s, opts, &err);
    if (rc && stop_signal)
        report_stop(opts, &err, sim_time(session_sim(s)));
    else if (rc)
        report(err.msg);
    fb_error finish_err = {{0}, 0};
    if (session_finish(s, &finish_err)) {
        report(finish_err.msg);
        rc = -1;
    }
    /* the run's summary, if anything ran: after `help` alone an empty table says nothing */
    if (!stop_signal && session_has_run(s))
        session_warn_hot(s);
    if (rc == 0 && !opts->quiet && !stop_signal && session_has_run(s))
        session_print_summary(s);
    if (!stop_signal)
        print_tally(&p, s);
    if (rc == 0 && output_failed(p.write_errno))
        rc = -1;
    int failures = session_expect_failures(s);
    session_destroy(s);
    if (stop_signal)
        return 128 + stop_signal; /* what a shell reports for a program the signal ended */
    if (rc)
        return 2;
    return failures ? 1 : 0;
}
