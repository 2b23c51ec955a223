/* The links against objects (README, The model: Objects): the torques are the Jacobian transpose
 * of the contact point (the gradient of K delta^2 / 2 without damping), energy is conserved with
 * no damping anywhere, contact onset lands on the root of the penetration of the free motion,
 * a stiff object is integrated without the step collapsing, and the statics of a finger held by
 * one balance from the trace's own columns. */
#include "helpers.h"

#include "fingerbench/lang/outputs/trace_file.h"
#include "fingerbench/model/contact.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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

static fb_finger finger_of(const fb_config *cfg)
{
    fb_finger f;
    fb_error err;
    if (finger_build(cfg, &f, &err))
        fail_msg("finger_build: %s", err.msg);
    return f;
}

static void torques_are_the_gradient_of_the_contact_energy(void **state)
{
    (void)state;
    fb_config cfg = one_object(object_above(500.0, 0.0));
    fb_finger f = finger_of(&cfg);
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

/* The material point of link `link` at distance s from its joint, at angles q, m. */
static void material_point(const fb_finger *f, int link, double s, const double q[3], double p[2])
{
    double xy[4][2];
    finger_positions(f, q, xy);
    double dx = xy[link + 1][0] - xy[link][0], dy = xy[link + 1][1] - xy[link][1];
    double len = hypot(dx, dy);
    p[0] = xy[link][0] + s * dx / len;
    p[1] = xy[link][1] + s * dy / len;
}

/* delta' is -n . v_p for the link's material point at p: against its motion by differences. */
static void the_damper_sees_the_material_point_s_speed(void **state)
{
    (void)state;
    fb_config cfg = one_object(object_above(500.0, 0.1));
    fb_finger f = finger_of(&cfg);
    for (int k = 0; k < 50; k++) {
        double q[3] = {0.03 * k, 0.02 * (k % 9) - 0.05, 0.04 * (k % 5)};
        double qd[3] = {1.0 - 0.04 * k, 0.5 * (k % 3) - 0.5, 0.3 * (k % 7) - 1.0};
        for (int link = 0; link < 3; link++) {
            fb_contact_point c;
            contact_point(&f, &cfg.objects[0], link, q, qd, &c);
            double xy[4][2];
            finger_positions(&f, q, xy);
            double s = hypot(c.p[0] - xy[link][0], c.p[1] - xy[link][1]), h = 1e-7;
            double qp[3], qm[3], pp[2], pm[2];
            for (int j = 0; j < 3; j++) {
                qp[j] = q[j] + h * qd[j];
                qm[j] = q[j] - h * qd[j];
            }
            material_point(&f, link, s, qp, pp);
            material_point(&f, link, s, qm, pm);
            double rate = -(c.n[0] * (pp[0] - pm[0]) + c.n[1] * (pp[1] - pm[1])) / (2 * h);
            assert_near(c.delta_rate, rate, 1e-8);
        }
    }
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

/* The first root of the penetration of o along the motion of the finger without it, on a
 * reference run (rtol 1e-12) sampled at `hz`. */
static double free_motion_root(const fb_config *base, fb_object o, fb_input_mode mode, double level,
                               double t_end, double hz)
{
    fb_config free_cfg = *base;
    free_cfg.rtol = 1e-12;
    free_cfg.atol = 1e-14;
    free_cfg.sample_hz = hz;
    free_cfg.object_count = 0;
    fb_error err;
    fb_sim *ref = sim_create(&free_cfg, &err);
    assert_non_null(ref);
    root_finder r = {sim_finger(ref), o, 0.0, -1.0, NAN};
    sim_set_sink(ref, watch_penetration, &r);
    fb_schedule input = schedule_constant(level);
    assert_int_equal(sim_set_input(ref, mode, &input, &err), 0);
    assert_int_equal(sim_advance_to(ref, t_end, &err), 0);
    sim_destroy(ref);
    assert_false(isnan(r.root));
    return r.root;
}

/* The time of the event after the first `events_before` of a run with o set (default tolerances).
 */
static double onset_time(const fb_config *base, fb_object o, fb_input_mode mode, double level,
                         double t_end, unsigned long events_before)
{
    fb_config cfg = *base;
    cfg.objects[0] = o;
    cfg.object_count = 1;
    fb_error err;
    fb_sim *sim = sim_create(&cfg, &err);
    assert_non_null(sim);
    fb_schedule input = schedule_constant(level);
    assert_int_equal(sim_set_input(sim, mode, &input, &err), 0);
    for (int i = 1; i <= 1000 && sim_stats(sim).events <= events_before; i++)
        assert_int_equal(sim_advance_to(sim, t_end * i / 1000, &err), 0);
    assert_int_equal(sim_stats(sim).events, events_before + 1);
    double t = sim_stats(sim).last_event_t;
    sim_destroy(sim);
    return t;
}

static void onset_lands_on_the_root_of_the_penetration(void **state)
{
    (void)state;
    fb_object o = object_above(200.0, 0.05);
    fb_config cfg;
    config_defaults(&cfg);
    cfg.gravity_on = false;
    double root = free_motion_root(&cfg, o, FB_INPUT_FORCE, 2.0, 0.3, 1e6);
    assert_near(onset_time(&cfg, o, FB_INPUT_FORCE, 2.0, 0.3, 0), root, 1e-6);
}

/* A 10 um object just ahead of link 3's middle at t = 40 s of the default run: late, where
 * the steps are longest, the link would cross all of it within one step and its end would show
 * no contact; the step is looked into, and the onset found. */
static void a_thin_object_crossed_within_a_step_is_caught(void **state)
{
    (void)state;
    fb_object o = {.radius = 1e-5,
                   .x = 0.025273169704,
                   .y = 0.008729127990,
                   .stiffness = 200.0,
                   .damping = 0.05};
    fb_config cfg;
    config_defaults(&cfg);
    double root = free_motion_root(&cfg, o, FB_INPUT_POWER, 3.4, 45.0, 1e4);
    assert_true(root > 40.0);
    /* the tendon takes up at 0.52 s: the onset is the second event */
    assert_near(onset_time(&cfg, o, FB_INPUT_POWER, 3.4, 45.0, 1), root, 1e-6);
}

typedef struct trace_angles {
    double q[8192][3];
    int count;
    double peak_contact;
} trace_angles;

static void keep_angles(const fb_sample *s, void *user)
{
    trace_angles *t = user;
    if (t->count < 8192)
        memcpy(t->q[t->count++], s->q_deg, sizeof t->q[0]);
    t->peak_contact = fmax(t->peak_contact, s->contact_n);
}

static void run_angles(const fb_config *cfg, fb_input_mode mode, double level, double t_end,
                       trace_angles *out)
{
    fb_error err;
    fb_sim *sim = sim_create(cfg, &err);
    assert_non_null(sim);
    out->count = 0;
    out->peak_contact = 0.0;
    sim_set_sink(sim, keep_angles, out);
    fb_schedule input = schedule_constant(level);
    assert_int_equal(sim_set_input(sim, mode, &input, &err), 0);
    assert_int_equal(sim_advance_to(sim, t_end, &err), 0);
    sim_flush(sim);
    sim_destroy(sim);
}

/* The default solver against rk8pd at rtol 1e-11 (another method, stopping at every sample,
 * locating events by integrating again): contact, release and rest agree sample by sample. */
static void traces_agree_with_a_tight_reference(void **state)
{
    (void)state;
    static trace_angles fast, tight;
    const struct {
        fb_object o;
        fb_input_mode mode;
        double level, t_end;
    } CASES[] = {
        {{5e-3, 0.031, 0.014, 200.0, 0.05, 1e-3}, FB_INPUT_POWER, 3.4, 60.0},
        {{4e-3, 0.030, 0.010, 1e4, 0.05, 1e-3}, FB_INPUT_FORCE, 2.0, 5.0},
        {{2e-3, 0.020, -0.0022, 300.0, 0.0, 0.0}, FB_INPUT_FORCE, 0.0, 5.0}, /* sagging onto it */
    };
    for (size_t k = 0; k < sizeof CASES / sizeof CASES[0]; k++) {
        fb_config cfg = one_object(CASES[k].o);
        run_angles(&cfg, CASES[k].mode, CASES[k].level, CASES[k].t_end, &fast);
        cfg.stepper = FB_STEPPER_RK8PD;
        cfg.rtol = 1e-11;
        cfg.atol = 1e-13;
        cfg.max_steps_per_s = 1e7;
        run_angles(&cfg, CASES[k].mode, CASES[k].level, CASES[k].t_end, &tight);
        assert_int_equal(fast.count, tight.count);
        double worst = 0.0;
        for (int i = 0; i < fast.count; i++)
            for (int j = 0; j < 3; j++)
                worst = fmax(worst, fabs(fast.q[i][j] - tight.q[i][j]));
        print_message("case %zu: worst %.3g deg over %d samples, peak contact %.3g N\n", k, worst,
                      fast.count, fast.peak_contact);
        assert_true(worst < 1e-4);
        assert_true(fast.peak_contact > 1e-3);
    }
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

/* z of (a - b) x f, from positions in mm. */
static double moment(const double a[2], const double b[2], const double f[2])
{
    return ((a[0] - b[0]) * f[1] - (a[1] - b[1]) * f[0]) * 1e-3;
}

/* The force on link `link` of the trace's last row: its magnitude from the row's contactN_N
 * column, its point and direction from the row's joint positions and the object it presses on
 * (the one it is closest to pressing). */
static void link_force(const fb_sample *row, const fb_config *cfg, int link, double p[2],
                       double f[2])
{
    const double *a = row->joint_mm[link], *b = row->joint_mm[link + 1];
    double u[2] = {b[0] - a[0], b[1] - a[1]}, len = hypot(u[0], u[1]), best = -INFINITY;
    for (int k = 0; k < cfg->object_count; k++) {
        const fb_object *o = &cfg->objects[k];
        double c[2] = {o->x * 1e3, o->y * 1e3}, at[2];
        double s = ((c[0] - a[0]) * u[0] + (c[1] - a[1]) * u[1]) / len;
        s = fmin(fmax(s, 0.0), len);
        at[0] = a[0] + s * u[0] / len;
        at[1] = a[1] + s * u[1] / len;
        double d = hypot(at[0] - c[0], at[1] - c[1]);
        if ((o->radius + o->pad) * 1e3 - d < best)
            continue;
        best = (o->radius + o->pad) * 1e3 - d;
        memcpy(p, at, sizeof at);
        f[0] = row->contact_link_n[link] * (at[0] - c[0]) / d;
        f[1] = row->contact_link_n[link] * (at[1] - c[1]) / d;
    }
}

/* Force input, gravity and stops off, a stiff object: at rest K q = tau_tendon + J^T f. */
static void statics_balance_from_the_trace_columns(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-contact-XXXXXX", line[512], path[64];
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/statics.csv", dir);
    output out;
    fb_session *s = new_session(&out);
    run(s, "set gravity off");
    run(s, "set limits off");
    /* One above link 1, one in the way of link 3 as it flexes. */
    run(s, "object circle 2mm at 8mm 3mm stiffness 1e5N/m pad 0.5mm");
    run(s, "object circle 3mm at 14.35mm 14.3mm stiffness 1e5N/m pad 1mm");
    snprintf(line, sizeof line, "csv! %s", path);
    run(s, line);
    run(s, "force 10N");
    run(s, "run 30s");
    run(s, "csv off");
    const fb_config *cfg = session_config(s);
    const fb_finger *finger = sim_finger(session_sim(s));
    fb_trace t;
    fb_error err = {{0}, 0};
    assert_int_equal(trace_file_read(path, NULL, &t, &err), 0);
    const fb_sample *row = &t.samples[t.count - 1];
    /* held by both objects, and not simply at rest on the tendon's own balance */
    assert_true(row->contact_link_n[0] > 0.5 && row->contact_link_n[2] > 0.1);
    double p[3][2], f[3][2];
    for (int link = 0; link < 3; link++)
        link_force(row, cfg, link, p[link], f[link]);
    double worst = 0.0;
    for (int j = 0; j < 3; j++) {
        double spring = finger->stiffness[j] * row->q_deg[j] * DEG;
        double tendon = cfg->share[j] * row->tendon * cfg->offset_m, pushed = 0.0;
        for (int i = j; i < 3; i++)
            pushed += moment(p[i], row->joint_mm[j], f[i]);
        double scale = fabs(spring) + fabs(tendon) + fabs(pushed);
        worst = fmax(worst, fabs(spring - tendon - pushed) / scale);
    }
    print_message("statics: worst relative residual %.3g\n", worst);
    assert_true(worst < 1e-9);
    trace_free(&t);
    session_destroy(s);
    unlink(path);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(torques_are_the_gradient_of_the_contact_energy),
        cmocka_unit_test(the_damper_sees_the_material_point_s_speed),
        cmocka_unit_test(energy_is_conserved_against_an_undamped_object),
        cmocka_unit_test(onset_lands_on_the_root_of_the_penetration),
        cmocka_unit_test(a_thin_object_crossed_within_a_step_is_caught),
        cmocka_unit_test(traces_agree_with_a_tight_reference),
        cmocka_unit_test(a_stiff_object_is_integrated_with_rodas4),
        cmocka_unit_test(statics_balance_from_the_trace_columns),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
