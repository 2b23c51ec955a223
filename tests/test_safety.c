/* What a session does with hostile or endless work: a raised cancel flag stops runs, sweeps,
 * include expansion and every reader at once; scheduled lines are checked and saved in a form that
 * replays. */
#include "helpers.h"

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/clock.h"
#include "fingerbench/lang/studies/job.h"
#include "fingerbench/lang/interpreter/session.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static const fb_source CMD = {"command line", 0, NULL, false, NULL};

static fb_session *plain_session(void)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    if (!s)
        fail_msg("%s", err.msg);
    return s;
}

static void must(fb_session *s, const char *line)
{
    fb_error err = {{0}, 0};
    if (session_execute(s, line, &CMD, &err))
        fail_msg("'%s' failed: %s", line, err.msg);
}

typedef struct raiser {
    fb_cancel_flag *flag;
    double after_s;
} raiser;

static void *raise_later(void *arg)
{
    const raiser *r = arg;
    usleep((useconds_t)(r->after_s * 1e6));
    cancel_raise(r->flag);
    return NULL;
}

/* Runs `line`, raising the flag 0.2 s in; returns how long the line took to give up. */
static double time_to_cancel(fb_session *s, const char *line, fb_error *err)
{
    fb_cancel_flag flag = 0;
    session_set_cancel(s, &flag);
    raiser r = {&flag, 0.2};
    pthread_t thread;
    assert_int_equal(pthread_create(&thread, NULL, raise_later, &r), 0);
    double start = clock_now();
    int rc = session_execute(s, line, &CMD, err);
    double took = clock_now() - start;
    pthread_join(thread, NULL);
    assert_int_equal(rc, -1);
    assert_true(session_cancelled(s));
    session_set_cancel(s, NULL);
    return took - r.after_s;
}

static void a_raised_flag_stops_a_tiny_step_run(void **state)
{
    (void)state;
    fb_session *s = plain_session();
    must(s, "set hfixed 1e-9");
    fb_error err = {{0}, 0};
    double late = time_to_cancel(s, "run 100s", &err);
    assert_true(late < 1.0); /* generous: the flag is read after every step */
    assert_non_null(strstr(err.msg, "cancelled"));
    assert_true(sim_time(session_sim(s)) < 1.0);
    session_destroy(s);
}

/* The sweep's cases hold at 1 s of model time until cancelled (FINGERBENCH_HOLD_AT), so the
 * flag raised 0.2 s in meets them in progress however fast the engine is. */
static void a_raised_flag_stops_a_sweep_in_progress(void **state)
{
    (void)state;
    fb_session *s = plain_session();
    must(s, "set threads 2");
    fb_error err = {{0}, 0};
    setenv("FINGERBENCH_HOLD_AT", "1", 1);
    double late = time_to_cancel(s, "sweep thickness 0.3mm 0.6mm step 0.1mm run 20s", &err);
    unsetenv("FINGERBENCH_HOLD_AT");
    assert_true(late < 1.0);
    assert_non_null(strstr(err.msg, "sweep cancelled: 0 of 4 cases done"));
    session_destroy(s);
}

/* FINGERBENCH_CANCEL_AT raises a rerun's flag at that model time: a sweep, a solve and a replay
 * stop there, every time; a bad value is refused with its name. */
static void a_rerun_raises_its_flag_at_the_model_time_asked(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-cancel-at-XXXXXX", replay[64];
    assert_non_null(mkdtemp(dir));
    snprintf(replay, sizeof replay, "export plot %s/replay.svg angles", dir);
    const char *const LINES[] = {
        "sweep thickness 0.3mm 0.6mm step 0.1mm run 20s",
        "solve thickness for peak q1 = 40deg in 0.3mm 0.6mm",
        replay,
    };
    for (size_t i = 0; i < sizeof LINES / sizeof LINES[0]; i++) {
        fb_session *s = plain_session();
        fb_cancel_flag flag = 0;
        session_set_cancel(s, &flag);
        must(s, "power 3.4W/cm");
        must(s, "run 2s");
        setenv("FINGERBENCH_CANCEL_AT", "1s", 1);
        fb_error err = {{0}, 0};
        int rc = session_execute(s, LINES[i], &CMD, &err);
        unsetenv("FINGERBENCH_CANCEL_AT");
        if (rc != -1 || !cancel_raised(&flag) || !strstr(err.msg, "cancel"))
            fail_msg("'%s': rc %d, flag %d: %s", LINES[i], rc, (int)flag, err.msg);
        session_destroy(s);
    }
    assert_int_equal(rmdir(dir), 0); /* the cancelled export left no file */
    setenv("FINGERBENCH_HOLD_AT", "soon", 1);
    fb_session *s = plain_session();
    fb_error err = {{0}, 0};
    assert_int_equal(
        session_execute(s, "solve thickness for peak q1 = 40deg in 0.3mm 0.6mm", &CMD, &err), -1);
    unsetenv("FINGERBENCH_HOLD_AT");
    assert_non_null(strstr(err.msg, "FINGERBENCH_HOLD_AT='soon'"));
    session_destroy(s);
}

static char *render(fb_session *s)
{
    char *text = session_scene_text(s);
    if (!text)
        fail_msg("out of memory");
    return text;
}

/* Save, load and save again give the same bytes, for every command form, however hostile its
 * strings; and a save never holds a line a shell would run. */
static void saved_scenes_replay_byte_for_byte(void **state)
{
    (void)state;
    static const char *const FORMS[][3] = {
        {"at 99999s echo ;echo PWNED >/tmp/pwned;", NULL, NULL},
        {"at 20s echo \"a \\\" quote\" $(touch x) `id` \\ back", NULL, NULL},
        {"set damping 2e-3", "at 12.34s set damping 1e-3", "run 13s"},
        {"material nylon", "at 120s material abs", "run 1s"},
        {"material define soft E=1GPa rho=1.1", "at 5s material soft", NULL},
        {"thickness 2 0.45mm", "at +3s thickness 0.5mm", "run 4s"},
        {"power pwm 3.4 period 2s duty 0.5", "at 1s power ramp 0 3 over 2s", "run 2s"},
        {"force 0.5", "at 0.5s force sine 0.2 0.1 1", "run 1s"},
        {"initial q1 10deg w2 1", "at 2s stiffness 1 geometry", "run 2.5s"},
        {"model paper", "at 1s preset physical", NULL},
        {"at 3s csv \"a \\\"b.csv\"", "at 4s save! \"my scene#1.scene\"", NULL},
        {"at 1s expect q1 < 90deg", "at 2s keep k q1", "at 3s echo tab\there"},
    };
    for (size_t f = 0; f < sizeof FORMS / sizeof FORMS[0]; f++) {
        fb_session *a = plain_session();
        session_set_no_writes(a, true);
        for (int i = 0; i < 3 && FORMS[f][i]; i++)
            must(a, FORMS[f][i]);
        char *first = render(a);
        fb_session *b = plain_session();
        session_set_no_writes(b, true);
        fb_error err = {{0}, 0};
        if (session_run_text(b, first, "saved.scene", &err))
            fail_msg("form %zu: the save does not load: %s\n%s", f, err.msg, first);
        char *second = render(b);
        if (strcmp(first, second) != 0)
            fail_msg("form %zu differs:\n%s---\n%s", f, first, second);
        assert_null(strstr(first, "e+"));
        assert_null(strstr(first, " ;echo"));
        free(first);
        free(second);
        session_destroy(a);
        session_destroy(b);
    }
}

static void an_at_line_is_checked_in_full_when_given(void **state)
{
    (void)state;
    fb_session *s = plain_session();
    static const char *const BAD[] = {"at 5s set k1 banana", "at 5s material unobtainium",
                                      "at 5s thickness 9mm", "at 5s power ramp 0 3 over",
                                      "at 5s expect q1 <",   "at 5s run 1s"};
    for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; i++) {
        fb_error err = {{0}, 0};
        assert_int_equal(session_execute(s, BAD[i], &CMD, &err), -1);
        assert_non_null(strstr(err.msg, "command line: "));
    }
    char *text = render(s);
    assert_null(strstr(text, "\nat ")); /* nothing of them was kept */
    free(text);
    session_destroy(s);
}

/* Seconds to give n `at` lines in reverse order (each lands at the head of the agenda). */
static double at_lines_in_reverse(int n)
{
    fb_session *s = plain_session();
    double start = clock_now();
    for (int i = n; i > 0; i--) {
        char line[64];
        snprintf(line, sizeof line, "at %ds power 1W/cm", i);
        must(s, line);
    }
    double took = clock_now() - start;
    session_destroy(s);
    return took;
}

/* Judged by growth, not by a wall-clock figure that a sanitizer build or a loaded machine
 * would miss: ten times the lines in O(n log n) cost about 13 times the time; a sorted array
 * (the old agenda, 17 s for 50 000) costs 100 times. */
static void fifty_thousand_at_lines_in_reverse_are_quick(void **state)
{
    (void)state;
    double small = at_lines_in_reverse(5000), large = at_lines_in_reverse(50000);
    printf("# at lines in reverse order: 5000 in %.3f s, 50000 in %.3f s\n", small, large);
    assert_true(large < 40.0 * small + 0.05);
}

static int keep_job(void *user, fb_job *job, fb_error *err)
{
    (void)err;
    *(fb_job **)user = job;
    return 0;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

/* The workbench queues a sweep; before it opens its CSV the scene's sub/ becomes a link to
 * a folder outside. The file opened is the one checked: the link is not followed. */
static void a_queued_sweep_follows_no_link_swapped_in(void **state)
{
    (void)state;
    char dir[] = "/tmp/fingerbench-swap-XXXXXX", path[256], other[256];
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/pkg", dir);
    assert_int_equal(mkdir(path, 0700), 0);
    snprintf(path, sizeof path, "%s/pkg/sub", dir);
    assert_int_equal(mkdir(path, 0700), 0);
    snprintf(path, sizeof path, "%s/secret", dir);
    assert_int_equal(mkdir(path, 0700), 0);
    snprintf(path, sizeof path, "%s/pkg/q.scene", dir);
    write_text(path, "sweep thickness 0.4mm 0.5mm step 0.1mm run 0.05s csv sub/out.csv\n");
    fb_session *s = plain_session();
    fb_job *job = NULL;
    session_set_job_runner(s, keep_job, &job);
    fb_error err = {{0}, 0};
    if (session_run_file(s, path, &err))
        fail_msg("%s", err.msg);
    assert_non_null(job);
    snprintf(path, sizeof path, "%s/pkg/sub", dir);
    snprintf(other, sizeof other, "%s/pkg/sub.old", dir);
    assert_int_equal(rename(path, other), 0);
    assert_int_equal(symlink("../secret", path), 0);
    fb_job_io io = {NULL, NULL, NULL, NULL, NULL};
    assert_int_equal(job_run(job, &io, &err), -1);
    if (!strstr(err.msg, "'sub' is a symbolic link"))
        fail_msg("%s", err.msg);
    job_free(job);
    session_destroy(s);
    snprintf(path, sizeof path, "%s/secret/out.csv", dir);
    assert_int_equal(access(path, F_OK), -1);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

/* The fuzzers' setting: every writer checks its path and writes nothing. */
static void a_session_without_writes_writes_nothing(void **state)
{
    (void)state;
    char dir[] = "/tmp/fingerbench-nowrite-XXXXXX", old[4096];
    assert_non_null(mkdtemp(dir));
    assert_non_null(getcwd(old, sizeof old));
    assert_int_equal(chdir(dir), 0);
    fb_session *s = plain_session();
    session_set_no_writes(s, true);
    session_set_time_budget(s, 1.0);
    static const char *const LINES[] = {"csv a.csv",     "at 0.05s csv! d.csv",  "run 0.1s",
                                        "save! b.scene", "export! spring c.stl", "csv\v-"};
    for (size_t i = 0; i < sizeof LINES / sizeof LINES[0]; i++)
        must(s, LINES[i]);
    fb_error err = {{0}, 0};
    assert_int_equal(session_execute(s, "run\f1e5", &CMD, &err), -1);
    assert_non_null(strstr(err.msg, "budget"));
    assert_int_equal(session_finish(s, &err), 0);
    session_destroy(s);
    assert_int_equal(rmdir(dir), 0); /* only an empty folder can be removed */
    assert_int_equal(chdir(old), 0);
}

static void refused(fb_session *s, const char *line, const char *why)
{
    fb_error err = {{0}, 0};
    assert_int_equal(session_execute(s, line, &CMD, &err), -1);
    if (!strstr(err.msg, why))
        fail_msg("'%s': %s", line, err.msg);
}

/* /dev/null takes every output whole and stays the null device; other special files, and
 * paths that only look like it, are refused. */
static void dev_null_is_a_sink_and_other_devices_are_refused(void **state)
{
    (void)state;
    char dir[] = "/tmp/fingerbench-sink-XXXXXX", old[4096], fifo[64];
    assert_non_null(mkdtemp(dir));
    assert_non_null(getcwd(old, sizeof old));
    assert_int_equal(chdir(dir), 0);
    fb_session *s = plain_session();
    static const char *const LINES[] = {
        "csv /dev/null", "run 0.2s",       "csv /dev/null", /* no `csv!` needed: nothing kept */
        "run 0.1s",      "save /dev/null", "export plot /dev/null", "export gnuplot /dev/null"};
    for (size_t i = 0; i < sizeof LINES / sizeof LINES[0]; i++)
        must(s, LINES[i]);
    refused(s, "csv /dev/zero", "not a regular file");
    refused(s, "save! /dev/zero", "not a regular file");
    snprintf(fifo, sizeof fifo, "%s/fifo", dir);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    refused(s, "csv fifo", "not a regular file");
    refused(s, "export plot fifo", "not a regular file");
    fb_error err = {{0}, 0};
    assert_int_equal(session_finish(s, &err), 0);
    session_destroy(s);
    struct stat st;
    assert_int_equal(stat("/dev/null", &st), 0);
    assert_true(S_ISCHR(st.st_mode));
    assert_int_equal(unlink(fifo), 0);
    assert_int_equal(rmdir(dir), 0); /* nothing was left behind */
    assert_int_equal(chdir(old), 0);
}

/* A reader checks the flag at every row: raised before it starts, it reads nothing more. */
static void a_raised_flag_stops_every_reader(void **state)
{
    (void)state;
    char dir[] = "/tmp/fingerbench-readers-XXXXXX", old[4096];
    assert_non_null(mkdtemp(dir));
    assert_non_null(getcwd(old, sizeof old));
    assert_int_equal(chdir(dir), 0);
    fb_session *s = plain_session();
    must(s, "csv t.csv");
    must(s, "run 1s");
    must(s, "csv off");
    must(s, "ghost t.csv");
    must(s, "expect trace t.csv within 1e-9deg");
    write_text("p.txt", "0 1\n10 1\n");
    fb_cancel_flag flag = 0;
    cancel_raise(&flag);
    session_set_cancel(s, &flag);
    refused(s, "ghost t.csv", "t.csv:2: reading it was cancelled");
    refused(s, "expect trace t.csv within 1e-9deg", "t.csv:2: reading it was cancelled");
    refused(s, "power file p.txt", "p.txt:1: reading it was cancelled");
    refused(s, "export plot p.svg", "cancelled");
    assert_int_equal(access("p.svg", F_OK), -1);
    session_set_cancel(s, NULL);
    session_destroy(s);
    assert_int_equal(unlink("t.csv"), 0);
    assert_int_equal(unlink("p.txt"), 0);
    assert_int_equal(rmdir(dir), 0);
    assert_int_equal(chdir(old), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_raised_flag_stops_a_tiny_step_run),
        cmocka_unit_test(a_raised_flag_stops_a_sweep_in_progress),
        cmocka_unit_test(a_rerun_raises_its_flag_at_the_model_time_asked),
        cmocka_unit_test(saved_scenes_replay_byte_for_byte),
        cmocka_unit_test(an_at_line_is_checked_in_full_when_given),
        cmocka_unit_test(fifty_thousand_at_lines_in_reverse_are_quick),
        cmocka_unit_test(a_session_without_writes_writes_nothing),
        cmocka_unit_test(a_queued_sweep_follows_no_link_swapped_in),
        cmocka_unit_test(dev_null_is_a_sink_and_other_devices_are_refused),
        cmocka_unit_test(a_raised_flag_stops_every_reader),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
