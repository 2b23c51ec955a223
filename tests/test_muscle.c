/* The TCP muscle of README, The model: Muscle (paper Eq. 6a, 6b): gains, poles, zero, the dip
 * of T, the tendon's slack. */
#include "helpers.h"

#include "fingerbench/model/muscle.h"

#include <math.h>

static void dc_gains_match_model(void **state)
{
    (void)state;
    fb_muscle_coeffs c = muscle_coeffs_paper();
    assert_near(muscle_dc_gain_tf1(&c), 52.597, 5e-4);
    assert_near(muscle_dc_gain_tf2(&c), 0.0112589, 5e-8);
    assert_near(muscle_dc_gain_chain(&c), 0.592188, 5e-7);
    assert_near(3.4 * muscle_dc_gain_chain(&c), 2.0134, 5e-5);
}

static void poles_and_zero_match_model(void **state)
{
    (void)state;
    fb_muscle_coeffs c = muscle_coeffs_paper();
    double re[3], im[3];
    fb_error err;
    assert_int_equal(muscle_poles(&c, re, im, &err), 0);
    assert_near(re[0], -0.06140, 5e-6);
    assert_near(re[1], -2.05060, 5e-6);
    assert_near(re[2], -0.2947, 1e-12);
    for (int i = 0; i < 3; i++)
        assert_near(im[i], 0.0, 1e-12);
    assert_near(-1.0 / re[0], 16.3, 0.05);
    assert_near(-1.0 / re[1], 0.49, 0.005);
    assert_near(muscle_zero_tf1(&c), 3.196, 5e-4);
    assert_near(muscle_zero_tf2(&c), -0.003318 / 0.02032, 1e-12); /* -0.16329, left half plane */
    assert_true(muscle_zero_tf1(&c) > 0.0);
}

/* The realisation's steady state, solved from A x = -B P, must give the DC gains. */
static void realisation_steady_state_matches_gains(void **state)
{
    (void)state;
    fb_muscle_coeffs c = muscle_coeffs_paper();
    fb_muscle_ss ss;
    muscle_realise(&c, &ss);
    double power = 3.4;
    double x1 = power / c.tf1_d0, x2 = 0.0;
    double temp_from_x[3] = {x1, x2, 0.0};
    double temp = muscle_temperature(&ss, temp_from_x);
    double x[3] = {x1, x2, temp / c.tf2_d0};
    double dx[3];
    muscle_derivative(&ss, x, power, dx);
    for (int i = 0; i < 3; i++)
        assert_near(dx[i], 0.0, 1e-12);
    assert_near(temp, power * muscle_dc_gain_tf1(&c), 1e-9);
    assert_near(muscle_force(&ss, x), 2.0134, 5e-5);
}

static void power_step_dips_temperature_and_slackens_tendon(void **state)
{
    (void)state;
    fb_config cfg;
    config_defaults(&cfg);
    fb_sim *sim = run_constant(&cfg, FB_INPUT_POWER, 3.4, 0.2);
    fb_sample s;
    sim_sample_now(sim, &s);
    assert_true(s.temp < 0.0);
    assert_true(s.force < 0.0);
    assert_near(s.tendon, 0.0, 0.0);
    fb_error err;
    assert_int_equal(sim_advance_to(sim, 1.0, &err), 0);
    fb_sim_stats st = sim_stats(sim);
    assert_int_equal(st.events, 1);
    assert_near(st.last_event_t, 0.521, 5e-4);
    sim_sample_now(sim, &s);
    assert_true(s.tendon > 0.0);
    sim_destroy(sim);
}

static void settles_at_chain_gain(void **state)
{
    (void)state;
    fb_config cfg;
    config_defaults(&cfg);
    fb_sim *sim = run_constant(&cfg, FB_INPUT_POWER, 3.4, 400.0);
    fb_sample s;
    sim_sample_now(sim, &s);
    assert_near(s.force, 2.0134, 5e-5);
    assert_near(s.temp, 3.4 * 52.597, 0.01);
    sim_destroy(sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(dc_gains_match_model),
        cmocka_unit_test(poles_and_zero_match_model),
        cmocka_unit_test(realisation_steady_state_matches_gains),
        cmocka_unit_test(power_step_dips_temperature_and_slackens_tendon),
        cmocka_unit_test(settles_at_chain_gain),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
