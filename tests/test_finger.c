/* The finger of README, The model: Finger, checked against independent forms of the same equations:
 * D typed from that section, Christoffel symbols and gravity from finite differences, energy,
 * statics. */
#include "helpers.h"

#include "fingerbench/model/finger.h"

#include <math.h>
#include <string.h>

static const double DEG = M_PI / 180.0;

static fb_finger build(const fb_config *cfg)
{
    fb_finger f;
    fb_error err;
    if (finger_build(cfg, &f, &err))
        fail_msg("finger_build: %s", err.msg);
    return f;
}

static fb_config defaults(void)
{
    fb_config cfg;
    config_defaults(&cfg);
    return cfg;
}

static void inertia_matrix_matches_model_md(void **state)
{
    (void)state;
    fb_config cfg = defaults();
    fb_finger f = build(&cfg);
    const double q[3] = {0.3, 0.7, -0.4};
    double d[3][3];
    finger_inertia_matrix(&f, q, d);
    const double *m = cfg.mass_kg, *l = cfg.length_m, *in = cfg.inertia_kgm2;
    double lc1 = l[0] / 2, lc2 = l[1] / 2, lc3 = l[2] / 2;
    double c2 = cos(q[1]), c3 = cos(q[2]), c23 = cos(q[1] + q[2]);
    double d11 = m[0] * lc1 * lc1 + m[1] * (l[0] * l[0] + lc2 * lc2 + 2 * l[0] * lc2 * c2) +
                 m[2] * (l[0] * l[0] + l[1] * l[1] + lc3 * lc3 + 2 * l[0] * l[1] * c2 +
                         2 * l[1] * lc3 * c3 + 2 * l[0] * lc3 * c23) +
                 in[0] + in[1] + in[2];
    double d12 = m[1] * (lc2 * lc2 + l[0] * lc2 * c2) +
                 m[2] * (l[1] * l[1] + lc3 * lc3 + l[0] * l[1] * c2 + 2 * l[1] * lc3 * c3 +
                         l[0] * lc3 * c23) +
                 in[1] + in[2];
    double d13 = m[2] * (lc3 * lc3 + l[0] * lc3 * c23 + l[1] * lc3 * c3) + in[2];
    double d22 =
        m[1] * lc2 * lc2 + m[2] * (l[1] * l[1] + lc3 * lc3 + 2 * l[1] * lc3 * c3) + in[1] + in[2];
    double d23 = m[2] * (lc3 * lc3 + l[1] * lc3 * c3) + in[2];
    double d33 = m[2] * lc3 * lc3 + in[2];
    const double want[3][3] = {{d11, d12, d13}, {d12, d22, d23}, {d13, d23, d33}};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            assert_near(d[i][j], want[i][j], 1e-18);
}

static void coriolis_matches_christoffel_symbols(void **state)
{
    (void)state;
    fb_config cfg = defaults();
    config_apply_preset(&cfg, FB_PRESET_PHYSICAL); /* small I: the m terms dominate */
    fb_finger f = build(&cfg);
    const double q[3] = {0.2, 0.9, 0.5}, qd[3] = {1.5, -2.0, 3.0};
    double dd[3][3][3]; /* dd[k] = dD/dq_k by central differences */
    const double step = 1e-6;
    for (int k = 0; k < 3; k++) {
        double qp[3], qm[3], dp[3][3], dm[3][3];
        memcpy(qp, q, sizeof qp);
        memcpy(qm, q, sizeof qm);
        qp[k] += step;
        qm[k] -= step;
        finger_inertia_matrix(&f, qp, dp);
        finger_inertia_matrix(&f, qm, dm);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                dd[k][i][j] = (dp[i][j] - dm[i][j]) / (2 * step);
    }
    double h[3];
    finger_coriolis(&f, q, qd, h);
    for (int k = 0; k < 3; k++) {
        double want = 0.0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                want += 0.5 * (dd[i][k][j] + dd[j][k][i] - dd[k][i][j]) * qd[i] * qd[j];
        assert_true(fabs(h[k] - want) <= 1e-6 * fabs(want) + 1e-15);
    }
}

static double gravity_potential(const fb_config *cfg, const double q[3])
{
    const double *m = cfg->mass_kg, *l = cfg->length_m;
    double p1 = cfg->phi0_rad + q[0], p2 = p1 + q[1], p3 = p2 + q[2];
    double y1 = l[0] / 2 * sin(p1);
    double y2 = l[0] * sin(p1) + l[1] / 2 * sin(p2);
    double y3 = l[0] * sin(p1) + l[1] * sin(p2) + l[2] / 2 * sin(p3);
    return cfg->gravity * (m[0] * y1 + m[1] * y2 + m[2] * y3);
}

static void gravity_is_gradient_of_potential(void **state)
{
    (void)state;
    fb_config cfg = defaults();
    cfg.phi0_rad = -0.6;
    fb_finger f = build(&cfg);
    const double q[3] = {0.4, -0.3, 1.1};
    double g[3];
    finger_gravity(&f, q, g);
    for (int k = 0; k < 3; k++) {
        double qp[3], qm[3];
        memcpy(qp, q, sizeof qp);
        memcpy(qm, q, sizeof qm);
        qp[k] += 1e-6;
        qm[k] -= 1e-6;
        double want = (gravity_potential(&cfg, qp) - gravity_potential(&cfg, qm)) / 2e-6;
        assert_near(g[k], want, 1e-10);
    }
}

static void paper_variant_drops_coupling(void **state)
{
    (void)state;
    fb_config cfg = defaults();
    fb_finger full = build(&cfg);
    cfg.variant = FB_VARIANT_PAPER;
    fb_finger paper = build(&cfg);
    const double q[3] = {0.3, 0.6, 0.2}, qd[3] = {1, 2, 3};
    double df[3][3], dp[3][3], h[3];
    finger_inertia_matrix(&full, q, df);
    finger_inertia_matrix(&paper, q, dp);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            assert_near(dp[i][j], i == j ? df[i][j] : 0.0, 0.0);
    finger_coriolis(&paper, q, qd, h);
    assert_near(fabs(h[0]) + fabs(h[1]) + fabs(h[2]), 0.0, 0.0);
}

static void kinematics_straight_and_pointing_down(void **state)
{
    (void)state;
    fb_config cfg = defaults();
    fb_finger f = build(&cfg);
    const double zero[3] = {0, 0, 0};
    double xy[4][2];
    finger_positions(&f, zero, xy);
    assert_near(xy[3][0], 33e-3, 1e-15);
    assert_near(xy[3][1], 0.0, 1e-15);
    assert_near(finger_tip_deflection(&f, xy[3]), 0.0, 1e-15);
    cfg.phi0_rad = -90 * DEG;
    f = build(&cfg);
    const double bent[3] = {90 * DEG, 0, 0};
    finger_positions(&f, bent, xy);
    assert_near(xy[3][0], 33e-3, 1e-12);
    assert_near(finger_tip_deflection(&f, xy[3]), 33e-3 * sqrt(2.0), 1e-12);
}

static fb_sim *free_swing(fb_variant variant)
{
    fb_config cfg = defaults();
    cfg.damping = 0.0;
    cfg.limits_on = false;
    cfg.rtol = 1e-11;
    cfg.atol = 1e-13;
    cfg.variant = variant;
    fb_error err;
    fb_sim *sim = sim_create(&cfg, &err);
    const double q0[3] = {30 * DEG, 20 * DEG, 10 * DEG}, w0[3] = {0, 0, 0};
    assert_int_equal(sim_set_joints(sim, q0, w0, &err), 0);
    return sim;
}

static void energy_conserved_in_free_swing(void **state)
{
    (void)state;
    fb_sim *sim = free_swing(FB_VARIANT_FULL);
    double e0 = sim_energy(sim), worst = 0.0;
    fb_error err;
    for (int i = 1; i <= 50; i++) {
        assert_int_equal(sim_advance_to(sim, 0.1 * i, &err), 0);
        worst = fmax(worst, fabs(sim_energy(sim) - e0) / fabs(e0));
    }
    assert_true(worst < 1e-6);
    fb_sample s;
    sim_sample_now(sim, &s);
    assert_true(fabs(s.w_degs[0]) > 1.0); /* it really swings */
    sim_destroy(sim);
}

static void static_angles_are_torque_over_stiffness(void **state)
{
    (void)state;
    for (int v = 0; v < 2; v++) {
        fb_config cfg = defaults();
        cfg.gravity_on = false;
        cfg.variant = v ? FB_VARIANT_PAPER : FB_VARIANT_FULL;
        fb_sim *sim = run_constant(&cfg, FB_INPUT_FORCE, 3.0, 30.0);
        const fb_finger *f = sim_finger(sim);
        fb_sample s;
        sim_sample_now(sim, &s);
        for (int i = 0; i < 3; i++) {
            double want = cfg.share[i] * 3.0 * cfg.offset_m / f->stiffness[i] / DEG;
            assert_near(s.q_deg[i], want, 1e-6);
        }
        sim_destroy(sim);
    }
}

static void variants_differ_in_transient_only(void **state)
{
    (void)state;
    fb_config cfg = defaults();
    fb_sim *full = run_constant(&cfg, FB_INPUT_FORCE, 3.0, 0.05);
    cfg.variant = FB_VARIANT_PAPER;
    fb_sim *paper = run_constant(&cfg, FB_INPUT_FORCE, 3.0, 0.05);
    fb_sample a, b;
    sim_sample_now(full, &a);
    sim_sample_now(paper, &b);
    assert_true(fabs(a.q_deg[0] - b.q_deg[0]) > 0.01);
    fb_error err;
    assert_int_equal(sim_advance_to(full, 40.0, &err), 0);
    assert_int_equal(sim_advance_to(paper, 40.0, &err), 0);
    sim_sample_now(full, &a);
    sim_sample_now(paper, &b);
    for (int i = 0; i < 3; i++)
        assert_near(a.q_deg[i], b.q_deg[i], 1e-6);
    sim_destroy(full);
    sim_destroy(paper);
}

static void stop_holds_joint_past_its_limit(void **state)
{
    (void)state;
    fb_config cfg = defaults();
    cfg.gravity_on = false;
    cfg.q_max_rad[2] = 10 * DEG;
    fb_sim *sim = run_constant(&cfg, FB_INPUT_FORCE, 3.0, 30.0);
    fb_sample s;
    sim_sample_now(sim, &s);
    const fb_finger *f = sim_finger(sim);
    /* K q + k_stop (q - q_max) = tau at rest. */
    double tau = cfg.share[2] * 3.0 * cfg.offset_m;
    double want = (tau + cfg.stop_stiffness * cfg.q_max_rad[2]) /
                  (f->stiffness[2] + cfg.stop_stiffness) / DEG;
    assert_near(s.q_deg[2], want, 1e-6);
    assert_int_equal(s.on_stop[2], 1);
    assert_int_equal(s.on_stop[0], 0);
    assert_true(sim_stats(sim).events >= 1);
    sim_destroy(sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(inertia_matrix_matches_model_md),
        cmocka_unit_test(coriolis_matches_christoffel_symbols),
        cmocka_unit_test(gravity_is_gradient_of_potential),
        cmocka_unit_test(paper_variant_drops_coupling),
        cmocka_unit_test(kinematics_straight_and_pointing_down),
        cmocka_unit_test(energy_conserved_in_free_swing),
        cmocka_unit_test(static_angles_are_torque_over_stiffness),
        cmocka_unit_test(variants_differ_in_transient_only),
        cmocka_unit_test(stop_holds_joint_past_its_limit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
