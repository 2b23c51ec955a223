/* The stepping loop, driven from this thread as the UI drives it: samples arrive in order,
 * live commands take effect between slices, pause stops time, the status is consistent. Built a
 * second time with -fsanitize=thread, where any data race fails the test. */
#include "helpers.h"

#include "loop.h"

#include "fingerbench/base/clock.h"

#include <errno.h>
#include <math.h>
#include <poll.h>
#include <stdlib.h>
#include <pthread.h>
#include <string.h>
#include <time.h>

static void sleep_s(double s)
{
    struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
    nanosleep(&ts, NULL);
}

static fb_loop *start(const char *scene)
{
    fb_script script;
    script_init(&script);
    fb_error err = {{0}, 0};
    if (script_add_text(&script, scene, "test", ".", &err))
        fail_msg("%s", err.msg);
    fb_loop *loop = loop_start(&script, NULL, NULL, NULL, 0.0, &err);
    if (!loop)
        fail_msg("%s", err.msg);
    return loop;
}

/* Reads samples for `seconds` of wall time, checking they come on the grid in order. */
static int drain(fb_loop *loop, uint64_t *cursor, double seconds, double *last_t)
{
    static fb_sample chunk[512];
    int total = 0;
    for (double waited = 0.0; waited < seconds; waited += 0.01) {
        struct pollfd p = {loop_wake_fd(loop), POLLIN, 0};
        poll(&p, 1, 10);
        loop_drain_wakeups(loop);
        int n = loop_read_samples(loop, cursor, chunk, 512);
        for (int i = 0; i < n; i++) {
            assert_true(chunk[i].t > *last_t - 1e-12);
            assert_near(chunk[i].t * 100.0, round(chunk[i].t * 100.0), 1e-6);
            *last_t = chunk[i].t;
        }
        total += n;
    }
    return total;
}

static void samples_follow_wall_time_and_commands_apply(void **state)
{
    (void)state;
    fb_loop *loop = start("power 3.4W/cm\nrun 1000s\n");
    loop_set_speed(loop, 8.0);
    uint64_t cursor = 0;
    double last_t = -1.0;
    int n = drain(loop, &cursor, 0.5, &last_t);
    assert_true(n > 100); /* ~4 model seconds at 100 Hz */
    loop_submit(loop, "thickness 0.6mm", true);
    loop_submit(loop, "material nylon", true);
    drain(loop, &cursor, 0.3, &last_t);
    fb_status st;
    loop_status(loop, &st);
    assert_near(st.cfg.thickness_m[1], 0.6e-3, 1e-15);
    assert_string_equal(st.cfg.material.name, "nylon");
    assert_true(st.unsaved);
    assert_near(st.speed, 8.0, 0.0);
    assert_near(st.now.power, 3.4, 0.0);
    /* A status is whole: its sample is the state at its own time. */
    assert_near(st.now.tendon, fmax(st.now.force, 0.0), 0.0);
    loop_stop(loop);
}

static void pause_stops_model_time(void **state)
{
    (void)state;
    fb_loop *loop = start("run 1000s\n");
    uint64_t cursor = 0;
    double last_t = -1.0;
    drain(loop, &cursor, 0.2, &last_t);
    loop_set_paused(loop, true);
    drain(loop, &cursor, 0.1, &last_t);
    fb_status a, b;
    loop_status(loop, &a);
    sleep_s(0.3);
    loop_status(loop, &b);
    assert_true(b.paused);
    assert_near(a.now.t, b.now.t, 0.0);
    assert_int_equal(drain(loop, &cursor, 0.1, &last_t), 0);
    loop_set_paused(loop, false);
    assert_true(drain(loop, &cursor, 0.3, &last_t) > 0);
    loop_stop(loop);
}

static void errors_come_back_as_messages(void **state)
{
    (void)state;
    fb_loop *loop = start("run 1000s\n");
    loop_submit(loop, "thickness 9mm", true);
    loop_submit(loop, "bogus", true);
    fb_message m[8];
    int n = 0;
    for (int i = 0; i < 100 && n < 2; i++) {
        sleep_s(0.01);
        n += loop_take_messages(loop, m + n, 8 - n);
    }
    assert_int_equal(n, 2);
    assert_true(m[0].error && strstr(m[0].text, "out of range"));
    assert_true(m[1].error && strstr(m[1].text, "unknown command"));
    loop_stop(loop);
}

/* A scene's view commands reach the UI thread, in order and as lines it can run; the loop
 * acts on none itself, nor says "type it at the command line". */
static void view_commands_are_handed_to_the_ui(void **state)
{
    (void)state;
    fb_loop *loop = start("plot forces\npin \"a b\"\nrun 0.05s\ntheme light\nrun 1000s\n");
    char *got[3] = {NULL, NULL, NULL};
    for (int i = 0, n = 0; i < 300 && n < 3; i++) {
        sleep_s(0.01);
        while (n < 3 && (got[n] = loop_take_view_line(loop)))
            n++;
    }
    assert_non_null(got[2]);
    assert_string_equal(got[0], "plot forces");
    assert_string_equal(got[1], "pin \"a b\"");
    assert_string_equal(got[2], "theme light");
    fb_message m[8];
    int n = loop_take_messages(loop, m, 8);
    for (int i = 0; i < n; i++)
        assert_null(strstr(m[i].text, "command line"));
    for (int i = 0; i < 3; i++)
        free(got[i]);
    loop_stop(loop);
}

/* What the loop's hook sees: how many works have begun. A decided cancel is held until the
 * loop begins its next work, which it can only do first if nothing keeps the two apart; with
 * the lock between them the wait ends by its bound, and the cancel lands where it was aimed. */
typedef struct meeting {
    pthread_mutex_t lock;
    pthread_cond_t begun;
    int begins;
} meeting;

static void hold_cancel(void *user, fb_loop_point point)
{
    meeting *m = user;
    pthread_mutex_lock(&m->lock);
    if (point == FB_LOOP_WORK_BEGUN) {
        m->begins++;
        pthread_cond_broadcast(&m->begun);
    } else {
        int seen = m->begins;
        struct timespec until = clock_deadline(3.0);
        while (m->begins == seen && pthread_cond_timedwait(&m->begun, &m->lock, &until) == 0)
            ;
    }
    pthread_mutex_unlock(&m->lock);
}

/* Plays `text` through at once, as a restore does (the path is never there to remove). */
static void play_at_once(fb_loop *loop, const char *text)
{
    fb_script scene;
    script_init(&scene);
    fb_error err = {{0}, 0};
    if (script_add_text(&scene, text, "test", ".", &err))
        fail_msg("%s", err.msg);
    loop_play(loop, &scene, "no-such-folder/restored.scene", false);
}

/* Esc pressed while one long command runs, handled as it ends: the next command runs whole. */
static void cancel_meant_for_ending_work_spares_the_next(void **state)
{
    (void)state;
    fb_loop *loop = start("");
    meeting m = {.begins = 0};
    pthread_mutex_init(&m.lock, NULL);
    assert_int_equal(clock_cond_init(&m.begun), 0);
    loop_set_hook(loop, hold_cancel, &m);
    /* The first runs long enough to be cancelled, the second to notice a cancel. */
    play_at_once(loop, "power 3.4W/cm\nrun 90000s\n");
    play_at_once(loop, "power 3.4W/cm\nrun 5000s\n");
    fb_status st = {0};
    while (!loop_cancel(loop)) {
        loop_status(loop, &st);
        if (st.commands_done > 0)
            fail_msg("the first command ended before a cancel could be aimed at it");
        sleep_s(0.001);
    }
    fb_message got[8];
    int n = 0;
    while (st.commands_done < 2) {
        sleep_s(0.01);
        n += loop_take_messages(loop, got + n, 8 - n);
        loop_status(loop, &st);
    }
    n += loop_take_messages(loop, got + n, 8 - n);
    bool second_whole = false;
    for (int i = 0; i < n; i++) {
        if (got[i].command == 2)
            assert_null(strstr(got[i].text, "cancelled"));
        second_whole |= got[i].command == 2 && strstr(got[i].text, "restored") != NULL;
    }
    assert_true(second_whole);
    loop_set_hook(loop, NULL, NULL);
    loop_stop(loop);
    pthread_cond_destroy(&m.begun);
    pthread_mutex_destroy(&m.lock);
}

/* The loop's and the sweep's timed waits run on the monotonic clock, which setting the date
 * does not move (a test cannot set it: that needs privileges and would upset the machine).
 * What a test can show: a deadline from clock_deadline is one the condition variable's own
 * clock understands. On a wall-clock condition variable this monotonic deadline lies decades
 * in the past, and the wait would end at once. */
static void timed_waits_run_on_the_monotonic_clock(void **state)
{
    (void)state;
    pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    pthread_cond_t cond;
    assert_int_equal(clock_cond_init(&cond), 0);
    double before = clock_now();
    struct timespec until = clock_deadline(0.2);
    pthread_mutex_lock(&lock);
    int rc = 0;
    while (rc == 0)
        rc = pthread_cond_timedwait(&cond, &lock, &until);
    pthread_mutex_unlock(&lock);
    assert_int_equal(rc, ETIMEDOUT);
    assert_true(clock_now() - before >= 0.2 - 1e-3);
    pthread_cond_destroy(&cond);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(samples_follow_wall_time_and_commands_apply),
        cmocka_unit_test(pause_stops_model_time),
        cmocka_unit_test(errors_come_back_as_messages),
        cmocka_unit_test(view_commands_are_handed_to_the_ui),
        cmocka_unit_test(cancel_meant_for_ending_work_spares_the_next),
        cmocka_unit_test(timed_waits_run_on_the_monotonic_clock),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
