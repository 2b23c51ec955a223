/* Input schedules: each kind's value at and around its edges (inputs are right-continuous),
 * and the sim's restart at every edge, so a step lands exactly on its sample. */
#include "helpers.h"

#include "fingerbench/model/schedule.h"

#include <math.h>

static const double EPS = 1e-9;

static void constant_and_ramp(void **state)
{
    (void)state;
    fb_schedule c = schedule_constant(3.4);
    assert_near(schedule_value(&c, -5.0), 3.4, 0.0);
    assert_near(schedule_value(&c, 1e6), 3.4, 0.0);
    fb_schedule r = schedule_ramp(2.0, 1.0, 3.0, 4.0);
    assert_near(schedule_value(&r, 2.0 - EPS), 1.0, 0.0);
    assert_near(schedule_value(&r, 2.0), 1.0, 1e-12);
    assert_near(schedule_value(&r, 4.0), 2.0, 1e-12);
    assert_near(schedule_value(&r, 6.0 - EPS), 3.0, 1e-8);
    assert_near(schedule_value(&r, 6.0), 3.0, 0.0);
    fb_piece p = schedule_piece_at(&r, 3.0);
    assert_near(p.start, 2.0, 0.0);
    assert_near(p.end, 6.0, 0.0);
}

static void pwm_edges(void **state)
{
    (void)state;
    fb_schedule s = schedule_pwm(1.0, 2.5, 0.4, 0.25); /* on 1.0..1.1, off 1.1..1.4, ... */
    assert_near(schedule_value(&s, 1.0), 2.5, 0.0);
    assert_near(schedule_value(&s, 1.1 - EPS), 2.5, 0.0);
    fb_piece on = schedule_piece_at(&s, 1.05);
    assert_near(schedule_value(&s, on.end), 0.0, 0.0);
    fb_piece off = schedule_piece_at(&s, on.end);
    assert_near(off.start, on.end, 0.0);
    assert_near(schedule_value(&s, off.end), 2.5, 0.0);
    assert_near(schedule_value(&s, off.end - EPS), 0.0, 0.0);
    /* 100 periods later the edges are still where the arithmetic says. */
    assert_near(schedule_value(&s, 1.0 + 100 * 0.4 + 0.05), 2.5, 0.0);
    assert_near(schedule_value(&s, 1.0 + 100 * 0.4 + 0.2), 0.0, 0.0);
    fb_error err;
    fb_schedule bad = schedule_pwm(0.0, 1.0, 1.0, 1.5);
    assert_int_equal(schedule_check_range(&bad, 0, 10, &err), -1);
}

static void sine_values(void **state)
{
    (void)state;
    fb_schedule s = schedule_sine(1.0, 2.0, 1.5, 0.25);
    assert_near(schedule_value(&s, 1.0), 2.0, 1e-15);
    assert_near(schedule_value(&s, 2.0), 3.5, 1e-12);
    assert_near(schedule_value(&s, 4.0), 0.5, 1e-12);
    fb_error err;
    assert_int_equal(schedule_check_range(&s, 0.0, 10.0, &err), 0);
    assert_int_equal(schedule_check_range(&s, 1.0, 10.0, &err), -1);
}

static void steps_and_samples(void **state)
{
    (void)state;
    const double t[3] = {1.0, 2.0, 4.0}, v[3] = {3.0, 1.0, 5.0};
    fb_schedule st, sm;
    fb_error err;
    assert_int_equal(schedule_steps(&st, t, v, 3, &err), 0);
    assert_near(schedule_value(&st, 1.0 - EPS), 0.0, 0.0);
    assert_near(schedule_value(&st, 1.0), 3.0, 0.0);
    assert_near(schedule_value(&st, 2.0 - EPS), 3.0, 0.0);
    assert_near(schedule_value(&st, 2.0), 1.0, 0.0);
    assert_near(schedule_value(&st, 100.0), 5.0, 0.0);
    assert_int_equal(schedule_samples(&sm, t, v, 3, &err), 0);
    assert_near(schedule_value(&sm, 0.0), 3.0, 0.0);
    assert_near(schedule_value(&sm, 1.5), 2.0, 1e-15);
    assert_near(schedule_value(&sm, 3.0), 3.0, 1e-15);
    assert_near(schedule_value(&sm, 9.0), 5.0, 0.0);
    fb_schedule copy;
    assert_int_equal(schedule_copy(&copy, &sm, &err), 0);
    assert_ptr_not_equal(copy.times, sm.times);
    assert_near(schedule_value(&copy, 3.0), 3.0, 1e-15);
    schedule_free(&copy);
    schedule_free(&st);
    schedule_free(&sm);
    const double unsorted[3] = {1.0, 3.0, 2.0};
    assert_int_equal(schedule_samples(&sm, unsorted, v, 3, &err), -1);
    assert_int_equal(schedule_samples(&sm, t, v, 1, &err), -1);
}

typedef struct trace {
    double power[64];
    double t[64];
    int n;
} trace;

static void record(const fb_sample *s, void *user)
{
    trace *tr = user;
    if (tr->n < 64) {
        tr->t[tr->n] = s->t;
        tr->power[tr->n++] = s->power;
    }
}

static void sim_lands_on_edges(void **state)
{
    (void)state;
    fb_config cfg;
    config_defaults(&cfg);
    fb_error err;
    fb_sim *sim = sim_create(&cfg, &err);
    trace tr = {{0}, {0}, 0};
    sim_set_sink(sim, record, &tr);
    fb_schedule pwm = schedule_pwm(0.0, 3.4, 0.1, 0.5);
    assert_int_equal(sim_set_input(sim, FB_INPUT_POWER, &pwm, &err), 0);
    assert_int_equal(sim_advance_to(sim, 0.3, &err), 0);
    sim_flush(sim);
    assert_int_equal(tr.n, 31);
    assert_near(tr.t[5], 0.05, 1e-12);
    assert_near(tr.power[4], 3.4, 0.0);
    assert_near(tr.power[5], 0.0, 0.0); /* on the falling edge: the value after it */
    assert_near(tr.power[10], 3.4, 0.0);
    assert_true(sim_stats(sim).restarts >= 6);
    sim_destroy(sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_and_ramp),  cmocka_unit_test(pwm_edges),
        cmocka_unit_test(sine_values),        cmocka_unit_test(steps_and_samples),
        cmocka_unit_test(sim_lands_on_edges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
