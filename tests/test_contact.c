/* The links against objects (README, The model: Objects): the torques are the Jacobian transpose
 * of the contact point (the gradient of K delta^2 / 2 without damping), energy is conserved with
 * no damping anywhere, contact onset lands on the root of the penetration of the free motion,
 * and a stiff object is integrated without the step collapsing. */
#include "helpers.h"

#include "fingerbench/model/contact.h"

#include <math.h>
#include <string.h>

static const double DEG = M_PI / 180.0;

/* An object just above the fingertip's path as the finger flexes (x = 30 mm, y = 10 mm). */
static fb_object object_above(double stiffness, double damping)
{
    return (fb_object){.radius = 4e-3,
                       .x = 0.030,
                       .y = 0.010,
                       .stiffness = stiffness,
                       .damping = damping,
                       .pad = 1e-3};
}

static fb_config one_object(fb_object o)
{
    fb_config cfg;
    config_defaults(&cfg);
    cfg.objects[0] = o;
    cfg.object_count = 1;
    return cfg;
}

static void torques_are_the_gradient_of_the_contact_energy(void **state)
{
    (void)state;
    fb_config cfg = one_object(object_above(500.0, 0.0));
    fb_finger f;
    fb_error err;
    assert_int_equal(finger_build(&cfg, &f, &err), 0);
    const double still[3] = {0, 0, 0};
    int pressing = 0;
    for (int k = 0; k < 200; k++) {
        double q[3] = {0.02 * k * DEG * 5, 0.01 * (k % 17) * DEG * 10, 0.01 * (k % 7) * DEG * 20};
        fb_contact_sides sides = contact_sides(&f, q, still);
        double tau[3] = {0, 0, 0};
        contact_add_torques(&f, &sides, q, still, tau);
        for (int j = 0; j < 3; j++) {
            double qp[3], qm[3], h = 1e-7;
            memcpy(qp, q, sizeof qp);
            memcpy(qm, q, sizeof qm);
            qp[j] += h;
            qm[j] -= h;
            double grad = (contact_energy(&f, qp) - contact_energy(&f, qm)) / (2 * h);
            assert_near(tau[j], -grad, 1e-7 * (1e-6 + fabs(grad)) + 1e-12);
        }
        pressing += fabs(tau[0]) > 0.0;
    }
    assert_true(pressing > 20); /* the sweep of angles does reach the object */
}

static void energy_is_conserved_against_an_undamped_object(void **state)
{
    (void)state;
    /* Released from 20 deg, the finger swings down (gravity) and up onto the object. */
    fb_config cfg = one_object(object_above(300.0, 0.0));
    cfg.damping = 0.0;
    cfg.limits_on = false;
    cfg.rtol = 1e-10;
    cfg.atol = 1e-12;
    fb_error err;
    fb_sim *sim = sim_create(&cfg, &err);
    assert_non_null(sim);
    const double q[3] = {20 * DEG, 10 * DEG, 10 * DEG}, qd[3] = {0, 0, 0};
    assert_int_equal(sim_set_joints(sim, q, qd, &err), 0);
    double e0 = sim_energy(sim), worst = 0.0, peak = 0.0;
    for (int i = 1; i <= 400; i++) {
        assert_int_equal(sim_advance_to(sim, 0.005 * i, &err), 0);
        worst = fmax(worst, fabs(sim_energy(sim) - e0) / fabs(e0));
        fb_sample s;
        sim_sample_now(sim, &s);
        peak = fmax(peak, s.contact_n);
    }
    assert_true(peak > 0.01);                /* it does press on the object */
    assert_true(sim_stats(sim).events >= 2); /* and leaves it again */
    assert_true(worst < 1e-6);
    sim_destroy(sim);
}

typedef struct root_finder {
    const fb_finger *finger;
    fb_object object;
    double last_t, last_delta, root;
} root_finder;

/* The free motion's penetration of the object, sample after sample: its first root. */
static void watch_penetration(const fb_sample *s, void *user)
{
    root_finder *r = user;
    double q[3], qd[3] = {0, 0, 0}, delta = -INFINITY;
    for (int i = 0; i < 3; i++)
        q[i] = s->q_deg[i] * DEG;
    for (int link = 0; link < 3; link++) {
        fb_contact_point c;
        contact_point(r->finger, &r->object, link, q, qd, &c);
        delta = fmax(delta, c.delta);
    }
    if (isnan(r->root) && r->last_delta <= 0.0 && delta > 0.0)
        r->root = r->last_t + (s->t - r->last_t) * (-r->last_delta) / (delta - r->last_delta);
    r->last_t = s->t;
    r->last_delta = delta;
}

static void onset_lands_on_the_root_of_the_penetration(void **state)
{
    (void)state;
    fb_object o = object_above(200.0, 0.05);
    fb_config free_cfg;
    config_defaults(&free_cfg);
    free_cfg.gravity_on = false;
    free_cfg.rtol = 1e-12;
    free_cfg.atol = 1e-14;
    free_cfg.sample_hz = 1e6;
    fb_error err;
    fb_sim *ref = sim_create(&free_cfg, &err);
    assert_non_null(ref);
    root_finder r = {sim_finger(ref), o, 0.0, -1.0, NAN};
    sim_set_sink(ref, watch_penetration, &r);
    fb_schedule input = schedule_constant(2.0);
    assert_int_equal(sim_set_input(ref, FB_INPUT_FORCE, &input, &err), 0);
    assert_int_equal(sim_advance_to(ref, 0.3, &err), 0);
    assert_false(isnan(r.root));

    fb_config cfg = free_cfg;
    cfg.rtol = 1e-7;
    cfg.atol = 1e-8;
    cfg.sample_hz = 100;
    cfg.objects[0] = o;
    cfg.object_count = 1;
    fb_sim *sim = sim_create(&cfg, &err);
    assert_non_null(sim);
    assert_int_equal(sim_set_input(sim, FB_INPUT_FORCE, &input, &err), 0);
    for (int i = 1; i <= 300 && sim_stats(sim).events == 0; i++)
        assert_int_equal(sim_advance_to(sim, 0.001 * i, &err), 0);
    assert_int_equal(sim_stats(sim).events, 1);
    assert_near(sim_stats(sim).last_event_t, r.root, 1e-6);
    sim_destroy(sim);
    sim_destroy(ref);
}

/* K = 1e5 N/m: the contact's own mode is some 4000 rad/s, far past the finger's. */
static void a_stiff_object_is_integrated_with_rodas4(void **state)
{
    (void)state;
    fb_config cfg = one_object(object_above(1e5, 0.05));
    fb_sim *sim = run_constant(&cfg, FB_INPUT_FORCE, 2.0, 10.0);
    fb_sample s;
    sim_sample_now(sim, &s);
    assert_true(s.contact_n > 0.02); /* it holds the finger at rest, about 0.047 N */
    assert_true(sim_stats(sim).steps < 20000);
    sim_destroy(sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(torques_are_the_gradient_of_the_contact_energy),
        cmocka_unit_test(energy_is_conserved_against_an_undamped_object),
        cmocka_unit_test(onset_lands_on_the_root_of_the_penetration),
        cmocka_unit_test(a_stiff_object_is_integrated_with_rodas4),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
