/* What a session does with hostile or endless work: a raised cancel flag stops runs, sweeps and
 * include expansion at once; scheduled lines are checked and saved in a form that replays. */
#include "helpers.h"

#include "fingerbench/cancel.h"
#include "fingerbench/session.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static const fb_source CMD = {"command line", 0, NULL, false};

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static fb_session *new_session(void)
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
    double start = wall_now();
    int rc = session_execute(s, line, &CMD, err);
    double took = wall_now() - start;
    pthread_join(thread, NULL);
    assert_int_equal(rc, -1);
    assert_true(session_cancelled(s));
    session_set_cancel(s, NULL);
    return took - r.after_s;
}

static void a_raised_flag_stops_a_tiny_step_run(void **state)
{
    (void)state;
    fb_session *s = new_session();
    must(s, "set hfixed 1e-9");
    fb_error err = {{0}, 0};
    double late = time_to_cancel(s, "run 100s", &err);
    assert_true(late < 1.0); /* generous: the flag is read after every step */
    assert_non_null(strstr(err.msg, "cancelled"));
    assert_true(sim_time(session_sim(s)) < 1.0);
    session_destroy(s);
}

static void a_raised_flag_stops_a_sweep_of_long_runs(void **state)
{
    (void)state;
    fb_session *s = new_session();
    must(s, "set threads 2");
    fb_error err = {{0}, 0};
    double late = time_to_cancel(s, "sweep thickness 0.3mm 0.6mm step 0.01mm run 2000s", &err);
    assert_true(late < 1.0);
    assert_non_null(strstr(err.msg, "cancelled"));
    session_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_raised_flag_stops_a_tiny_step_run),
        cmocka_unit_test(a_raised_flag_stops_a_sweep_of_long_runs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
