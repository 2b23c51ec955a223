/* Input schedules: each kind's value at and around its edges (inputs are right-continuous),
 * and the sim's restart at every edge, so a step lands exactly on its sample. */
#include "helpers.h"

#include "fingerbench/model/schedule.h"

#include <math.h>
#include <string.h>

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
    /* held by default: a row's value until the next row, a jump there */
    assert_near(schedule_value(&sm, 1.5), 3.0, 0.0);
    assert_near(schedule_value(&sm, 2.0 - EPS), 3.0, 0.0);
    assert_near(schedule_value(&sm, 3.0), 1.0, 0.0);
    assert_true(schedule_last_jump(&sm, 3.0, 0.0) == 2.0);
    assert_near(schedule_value(&sm, 9.0), 5.0, 0.0);
    sm.linear = true;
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

/* Every row of the kind table is whole: a word (but the constant's), parameters with a symbol,
 * a role and, for all but levels, a range; help; and each behaviour the sim and language call. */
static void kind_table_rows_are_whole(void **state)
{
    (void)state;
    int count = 0;
    const fb_schedule_class *kinds = schedule_kinds(&count);
    assert_int_equal(count, FB_SCHEDULE_KIND_COUNT);
    for (int k = 0; k < count; k++) {
        const fb_schedule_class *c = &kinds[k];
        assert_ptr_equal(schedule_class_of((fb_schedule_kind)k), c);
        assert_true((c->word == NULL) == (k == FB_SCHEDULE_CONSTANT));
        assert_non_null(c->help);
        assert_non_null(c->piece_at);
        assert_non_null(c->extremes);
        assert_non_null(c->describe);
        assert_true((c->make == NULL) == (c->shape == FB_SHAPE_FILE));
        assert_in_range(c->param_count, 0, FB_SCHEDULE_MAX_PARAMS);
        for (int i = 0; i < c->param_count; i++) {
            const fb_schedule_param *p = &c->params[i];
            assert_non_null(p->symbol);
            assert_non_null(p->what);
            assert_true(p->offset + sizeof(double) <= sizeof(fb_schedule));
            if (p->role != FB_ROLE_LEVEL)
                assert_true(p->lo < p->hi);
        }
    }
}

/* A schedule made through its row is the one its own constructor makes: same kind, same
 * values on and around the edges. */
static void table_constructors_match_the_direct_ones(void **state)
{
    (void)state;
    const double p[] = {2.0, 0.5, 0.25};
    fb_schedule direct[] = {schedule_constant(2.0), schedule_pwm(1.0, 2.0, 0.5, 0.25),
                            schedule_sine(1.0, 2.0, 0.5, 0.25), schedule_ramp(1.0, 2.0, 0.5, 0.25)};
    const fb_schedule_kind kinds[] = {FB_SCHEDULE_CONSTANT, FB_SCHEDULE_PWM, FB_SCHEDULE_SINE,
                                      FB_SCHEDULE_RAMP};
    fb_error err;
    for (int k = 0; k < 4; k++) {
        fb_schedule made;
        assert_int_equal(schedule_class_of(kinds[k])->make(&made, 1.0, p, 1, &err), 0);
        assert_int_equal(made.kind, kinds[k]);
        for (double t = 0.0; t < 3.0; t += 0.0625)
            assert_near(schedule_value(&made, t), schedule_value(&direct[k], t), 0.0);
    }
    const double pairs[] = {1.0, 3.0, 2.0, 0.5}, times[] = {1.0, 2.0}, values[] = {3.0, 0.5};
    fb_schedule made, steps;
    assert_int_equal(schedule_class_of(FB_SCHEDULE_STEPS)->make(&made, 0.0, pairs, 2, &err), 0);
    assert_int_equal(schedule_steps(&steps, times, values, 2, &err), 0);
    assert_int_equal(made.kind, FB_SCHEDULE_STEPS);
    for (double t = 0.0; t < 3.0; t += 0.125)
        assert_near(schedule_value(&made, t), schedule_value(&steps, t), 0.0);
    assert_int_equal(schedule_class_of(FB_SCHEDULE_STEPS)->make(&made, 0.0, pairs, 0, &err), -1);
    schedule_free(&made);
    schedule_free(&steps);
}

/* The range check reads each row's parameter ranges; a level is left to the caller's range. */
static void shape_check_uses_the_rows_ranges(void **state)
{
    (void)state;
    fb_error err;
    fb_schedule short_period = schedule_pwm(0.0, 1.0, 1e-4, 0.5);
    assert_int_equal(schedule_check_range(&short_period, 0, 10, &err), -1);
    assert_non_null(strstr(err.msg, "pwm: the period must be 0.001 .. 10000 s"));
    fb_schedule slow = schedule_sine(0.0, 2.0, 1.0, 1e-5), ramp = schedule_ramp(0, 0, 1, 0);
    assert_int_equal(schedule_check_range(&slow, 0, 10, &err), -1);
    assert_int_equal(schedule_check_range(&ramp, 0, 10, &err), -1);
    fb_schedule nan_level = schedule_constant(NAN);
    assert_int_equal(schedule_check_range(&nan_level, 0, 10, &err), -1);
    fb_schedule fine = schedule_pwm(0.0, 1.0, 2.0, 1.0);
    assert_int_equal(schedule_check_range(&fine, 0, 10, &err), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_and_ramp),
        cmocka_unit_test(pwm_edges),
        cmocka_unit_test(sine_values),
        cmocka_unit_test(steps_and_samples),
        cmocka_unit_test(sim_lands_on_edges),
        cmocka_unit_test(kind_table_rows_are_whole),
        cmocka_unit_test(table_constructors_match_the_direct_ones),
        cmocka_unit_test(shape_check_uses_the_rows_ranges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
