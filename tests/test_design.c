/* The spring designer and the printability checks of README, Printable springs: each check
 * passes one print and fails another; designs meet k; an unreachable k is refused with what the
 * envelope reaches and a thickness that does reach it. */
#include "helpers.h"

#include "fingerbench/base/angle.h"
#include "fingerbench/model/spring_design.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The Fig. 1 spiral of ABS 0.4 mm, 5 mm wide, a 3 mm bore, a 1 mm ring, a 0.4 mm nozzle. */
static fb_spring_print fig1(void)
{
    fb_spring_print p = {{7e-3, 19e-3, 3.0, 5e-3}, 0.4e-3, 3e-3, 1e-3, 0.4e-3, 180};
    return p;
}

static fb_spring_request abs_request(void)
{
    fb_spring_request rq;
    spring_request_defaults(&rq);
    rq.youngs_pa = 1.607e9;
    rq.yield_pa = 33e6;
    rq.thickness_m = 0.4e-3;
    rq.upper_stop_rad = 90.0 * FB_RAD_PER_DEG;
    rq.bore_m = 3e-3;
    rq.ring_m = 1e-3;
    rq.nozzle_m = 0.4e-3;
    return rq;
}

static fb_spring_checks checks_of(const fb_spring_print *p, const fb_spring_request *rq)
{
    fb_spring_checks c;
    fb_error err;
    if (spring_checks_run(p, rq, &c, &err))
        fail_msg("%s", err.msg);
    return c;
}

static void fig1_passes_every_check(void **state)
{
    (void)state;
    fb_spring_print p = fig1();
    fb_spring_request rq = abs_request();
    fb_spring_checks c = checks_of(&p, &rq);
    assert_int_equal(c.failed, 0);
    /* pitch 4 mm over 3.25 turns at the stop: 12/3.25 - 0.4 mm between the turns */
    assert_near(c.value[FB_CHECK_GAP], 12e-3 / 3.25 - 2.0 * spring_print_half_width(&p, 7e-3),
                1e-12);
    assert_near(c.value[FB_CHECK_LAYERS], 20.0, 1e-9);
}

static void each_check_fails_alone(void **state)
{
    (void)state;
    fb_spring_request rq = abs_request();
    struct {
        fb_spring_check check;
        fb_spring_print p;
    } cases[] = {
        /* pitch 1 mm: 0.89 mm at rest less the strip, 0.49 mm at 90 deg */
        {FB_CHECK_GAP, {{7e-3, 9e-3, 2.0, 5e-3}, 0.4e-3, 3e-3, 1e-3, 0.4e-3, 180}},
        {FB_CHECK_THICKNESS, {{7e-3, 19e-3, 3.0, 5e-3}, 0.3e-3, 3e-3, 1e-3, 0.4e-3, 180}},
        /* 20.4 layers */
        {FB_CHECK_LAYERS, {{7e-3, 19e-3, 3.0, 5.1e-3}, 0.4e-3, 3e-3, 1e-3, 0.4e-3, 180}},
        /* r0 2.3 mm round a 3 mm bore: the hub's 0.4 mm wall leaves a 0.2 mm gap */
        {FB_CHECK_CREVICE, {{2.3e-3, 19e-3, 3.0, 5e-3}, 0.4e-3, 3e-3, 1e-3, 0.4e-3, 180}},
        /* one short turn of 12 mm: sigma = E t theta / (2 L) = 43 MPa */
        {FB_CHECK_STRESS, {{2.6e-3, 4.4e-3, 0.5, 5e-3}, 0.4e-3, 3e-3, 1e-3, 0.4e-3, 180}},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fb_spring_checks c = checks_of(&cases[i].p, &rq);
        for (int k = 0; k < FB_CHECK_COUNT; k++)
            if (c.passed[k] != (k != (int)cases[i].check))
                fail_msg("case %zu: check %d %s", i, k, c.passed[k] ? "passed" : "failed");
        assert_int_equal(c.failed, 1);
    }
}

static void stress_is_six_k_theta_over_h_t2(void **state)
{
    (void)state;
    fb_spring_print p = {{2.6e-3, 4.4e-3, 0.5, 5e-3}, 0.4e-3, 3e-3, 1e-3, 0.4e-3, 180};
    fb_spring_request rq = abs_request();
    fb_spring_checks c = checks_of(&p, &rq);
    double sigma = 6.0 * c.stiffness_nm_per_rad * rq.upper_stop_rad / (5e-3 * 0.4e-3 * 0.4e-3);
    assert_near(c.value[FB_CHECK_STRESS], sigma, 1e-6 * sigma);
    /* and the same as E t theta / (2 L): h cancels */
    assert_near(sigma, 1.607e9 * 0.4e-3 * rq.upper_stop_rad / (2.0 * c.length_m), 1e-6 * sigma);
    assert_near(c.yield_angle_rad, rq.upper_stop_rad * 33e6 / sigma, 1e-9);
    rq.yield_pa = NAN;
    c = checks_of(&p, &rq);
    assert_false(c.passed[FB_CHECK_STRESS]);
}

static void designs_meet_k_in_whole_layers(void **state)
{
    (void)state;
    const double k_deg[] = {2e-5, 8.4e-5, 1.714e-4, 8.678e-4};
    for (size_t i = 0; i < sizeof k_deg / sizeof k_deg[0]; i++) {
        fb_spring_request rq = abs_request();
        rq.k_nm_per_rad = k_deg[i] / FB_RAD_PER_DEG;
        rq.thickness_m = i == 3 ? 0.6e-3 : 0.4e-3;
        fb_spring_print p;
        fb_spring_checks c;
        fb_error err;
        if (spring_design(&rq, &p, &c, &err))
            fail_msg("k %g: %s", k_deg[i], err.msg);
        double length = spiral_length_closed_form(&p.spiral);
        double k = 1.607e9 * p.spiral.width_m * pow(rq.thickness_m, 3) / (12.0 * length);
        assert_near(k, rq.k_nm_per_rad, 1e-6 * rq.k_nm_per_rad);
        assert_true(c.passed[FB_CHECK_LAYERS]);
        assert_true(spring_print_diameter(&p) <= FB_SPRING_ENVELOPE_M * (1.0 + 1e-9));
        assert_true(p.spiral.width_m <= FB_SPRING_ENVELOPE_M * (1.0 + 1e-9));
    }
}

static void given_dimensions_are_kept(void **state)
{
    (void)state;
    fb_spring_request rq = abs_request();
    rq.k_nm_per_rad = 1.5e-5 / FB_RAD_PER_DEG;
    rq.width_m = 3e-3;
    rq.turns = 1.5;
    fb_spring_print p;
    fb_spring_checks c;
    fb_error err;
    if (spring_design(&rq, &p, &c, &err))
        fail_msg("%s", err.msg);
    assert_near(p.spiral.width_m, 3e-3, 1e-15);
    assert_near(p.spiral.turns, 1.5, 1e-15);
    assert_near(c.stiffness_nm_per_rad, rq.k_nm_per_rad, 1e-6 * rq.k_nm_per_rad);
}

/* Too stiff for the envelope: refused with the reach, and the thickness it names does it. */
static void unreachable_k_names_the_thickness_that_reaches_it(void **state)
{
    (void)state;
    fb_spring_request rq = abs_request();
    rq.k_nm_per_rad = 5e-3 / FB_RAD_PER_DEG;
    fb_spring_print p;
    fb_spring_checks c;
    fb_error err;
    assert_int_equal(spring_design(&rq, &p, &c, &err), -1);
    assert_non_null(strstr(err.msg, "it reaches"));
    const char *t = strstr(err.msg, "; t = ");
    assert_non_null(t);
    double t_mm = atof(t + 6);
    assert_true(t_mm > 0.4);
    rq.thickness_m = t_mm * 1.01e-3; /* a little thicker, within reach */
    if (spring_design(&rq, &p, &c, &err))
        fail_msg("at t = %g mm: %s", t_mm * 1.01, err.msg);
    rq.k_nm_per_rad = 1e-9;
    assert_int_equal(spring_design(&rq, &p, &c, &err), -1);
    assert_non_null(strstr(err.msg, "it reaches"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fig1_passes_every_check),
        cmocka_unit_test(each_check_fails_alone),
        cmocka_unit_test(stress_is_six_k_theta_over_h_t2),
        cmocka_unit_test(designs_meet_k_in_whole_layers),
        cmocka_unit_test(given_dimensions_are_kept),
        cmocka_unit_test(unreachable_k_names_the_thickness_that_reaches_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
