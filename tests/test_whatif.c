/* What-if numerics: `solve` against an independent bisection on a monotone case (peak q1 falls
 * as the springs thicken), its refusals, and the scene-rerun API it is built on. */
#include "helpers.h"

#include "fingerbench/rerun.h"
#include "fingerbench/session.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct output {
    char text[16384];
} output;

static void capture(void *user, fb_output_kind kind, const char *line)
{
    output *o = user;
    (void)kind;
    size_t used = strlen(o->text);
    snprintf(o->text + used, sizeof o->text - used, "%s\n", line);
}

static fb_session *new_session(output *out)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    if (!s)
        fail_msg("%s", err.msg);
    memset(out, 0, sizeof *out);
    session_set_output(s, capture, out);
    return s;
}

static const fb_source CMD = {"command line", 0, NULL, false, NULL};

static void run(fb_session *s, const char *line)
{
    fb_error err = {{0}, 0};
    if (session_execute(s, line, &CMD, &err))
        fail_msg("'%s': %s", line, err.msg);
}

/* Peak q1 (deg) of the case, run directly: a session of its own, no rerun involved. */
static double direct_peak_q1(double thickness_m)
{
    output out;
    fb_session *s = new_session(&out);
    char line[96];
    run(s, "material nylon");
    run(s, "force 2N");
    run(s, "at 5s force off");
    snprintf(line, sizeof line, "thickness %.17gm", thickness_m);
    run(s, line);
    run(s, "run 8s");
    double q = sim_summary(session_sim(s))->q_peak[0];
    session_destroy(s);
    return q;
}

static void solve_agrees_with_bisection(void **state)
{
    (void)state;
    const double target = 20.0;
    double lo = 0.2e-3, hi = 1.2e-3;
    assert_true(direct_peak_q1(lo) > target && direct_peak_q1(hi) < target);
    while (hi - lo > 1e-12) {
        double mid = 0.5 * (lo + hi);
        *(direct_peak_q1(mid) > target ? &lo : &hi) = mid;
    }
    output out;
    fb_session *s = new_session(&out);
    run(s, "material nylon");
    run(s, "force 2N");
    run(s, "at 5s force off");
    run(s, "solve thickness for peak q1 = 20deg in 0.2mm 1.2mm run 8s apply");
    double solved = session_config(s)->thickness_m[0];
    assert_near(solved, 0.5 * (lo + hi), 1e-8);
    assert_near(direct_peak_q1(solved), target, 1e-4);
    int runs = 0;
    const char *said = strstr(out.text, "runs)");
    assert_non_null(said);
    while (said > out.text && said[-1] == ' ')
        said--;
    while (said > out.text && said[-1] >= '0' && said[-1] <= '9')
        said--;
    runs = atoi(said);
    assert_true(runs >= 3 && runs <= 20);
    session_destroy(s);
}

static void solve_refuses_what_it_cannot_do(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    fb_error err = {{0}, 0};
    run(s, "force 2N");
    assert_int_equal(session_execute(s,
                                     "solve thickness for peak q1 = 170deg in 0.2mm 1.2mm run 8s",
                                     &CMD, &err),
                     -1);
    assert_non_null(strstr(err.msg, "does not bracket peak q1 = 170 deg"));
    assert_non_null(strstr(err.msg, "at thickness = 0.2 mm"));
    assert_int_equal(session_execute(s, "solve colour for peak q1 = 8deg in 1 2", &CMD, &err), -1);
    assert_non_null(strstr(err.msg, "not a number parameter"));
    assert_int_equal(session_execute(s, "solve thickness for q1 = 8deg in 2mm 1mm", &CMD, &err),
                     -1);
    assert_non_null(strstr(err.msg, "LO < HI"));
    session_destroy(s);
}

/* A rerun with an override equals a direct run with that setting. */
static void rerun_equals_direct_run(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run(s, "material nylon");
    run(s, "force 2N");
    run(s, "at 5s force off");
    fb_knob knob;
    fb_error err = {{0}, 0};
    assert_int_equal(knob_find("thickness", &knob, &err), 0);
    char overrides[128] = "";
    assert_int_equal(knob_line(&knob, 0.7e-3, overrides, sizeof overrides), 0);
    fb_rerun how = {overrides, 8.0, NULL, NULL};
    fb_session *child = session_rerun(s, &how, &err);
    assert_non_null(child);
    assert_near(sim_time(session_sim(child)), 8.0, 1e-12);
    assert_true(sim_summary(session_sim(child))->q_peak[0] == direct_peak_q1(0.7e-3));
    session_destroy(child);
    assert_int_equal(knob_find("power", &knob, &err), 0);
    assert_int_equal(knob.dim, FB_DIM_POWER);
    assert_int_equal(knob_find("material", &knob, &err), -1);
    session_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(solve_agrees_with_bisection),
        cmocka_unit_test(solve_refuses_what_it_cannot_do),
        cmocka_unit_test(rerun_equals_direct_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
