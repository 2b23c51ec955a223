/* Random but valid parameter sets (within the parameter table's ranges, both presets, rkf45,
 * msbdf and rodas4), a few model seconds each: every sample is finite, the energy balance holds
 * (energy gained <= work done by the tendon), and a case too stiff for its stepper ends in a
 * clear message, never a hang or a crash. */
#include "helpers.h"

#include "fingerbench/lang/words/params.h"

#include "random_cases.h"

#include <math.h>
#include <string.h>

typedef struct checks {
    int samples, non_finite;
    double work; /* J: the tendon's torques integrated over the joint angles, sum tau dq */
    double last_tau[3], last_q[3];
} checks;

static void check_sample(const fb_sample *s, void *user)
{
    checks *c = user;
    const double *v = &s->t;
    for (size_t i = 0; i < offsetof(fb_sample, on_stop) / sizeof(double); i++)
        if (!isfinite(v[i]))
            c->non_finite++;
    /* tau is smooth (it follows the muscle) even where q moves fast, so the trapezoid over
     * dq stays accurate at 100 Hz where one over tau * w dt would not. */
    for (int i = 0; i < 3; i++) {
        double q = s->q_deg[i] * M_PI / 180.0;
        if (c->samples > 0)
            c->work += 0.5 * (s->tau[i] + c->last_tau[i]) * (q - c->last_q[i]);
        c->last_tau[i] = s->tau[i];
        c->last_q[i] = q;
    }
    c->samples++;
}

static void random_parameter_sets_stay_finite_and_balanced(void **state)
{
    (void)state;
    unsigned long long rng = 20261212ULL;
    int finished = 0, refused = 0;
    for (int k = 0; k < 60; k++) {
        fb_config cfg;
        random_config(&cfg, &rng, k);
        fb_error err = {{0}, 0};
        fb_sim *sim = sim_create(&cfg, &err);
        if (!sim)
            fail_msg("case %d: %s", k, err.msg);
        checks c;
        memset(&c, 0, sizeof c);
        sim_set_sink(sim, check_sample, &c);
        double level = uniform(&rng) * 10.0;
        fb_schedule input = schedule_constant(level);
        fb_input_mode mode = k % 4 == 1 ? FB_INPUT_FORCE : FB_INPUT_POWER;
        assert_int_equal(sim_set_input(sim, mode, &input, &err), 0);
        double e0 = sim_energy(sim);
        int rc = sim_advance_to(sim, 3.0, &err);
        if (c.non_finite)
            fail_msg("case %d: %d non-finite values", k, c.non_finite);
        if (rc == 0) {
            finished++;
            /* In the full model springs, gravity and stops store energy, damping spends it and
             * only the tendon adds any. (The paper variant keeps angle-dependent inertias but
             * drops the Coriolis terms, so it is not conservative and is not checked.) 2 % and
             * a tenth of a microjoule allow for the trapezoid at 100 Hz. */
            double gained = sim_energy(sim) - e0;
            if (cfg.variant == FB_VARIANT_FULL && !(gained <= c.work + 0.02 * fabs(c.work) + 1e-7))
                fail_msg("case %d: energy rose by %g J, the tendon did %g J", k, gained, c.work);
        } else {
            refused++;
            if (!strstr(err.msg, "stiff") && !strstr(err.msg, "solver stopped"))
                fail_msg("case %d: unclear refusal: %s", k, err.msg);
        }
        sim_destroy(sim);
    }
    assert_true(finished > 40);
    print_message("%d cases ran, %d were refused as too stiff or failing\n", finished, refused);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_parameter_sets_stay_finite_and_balanced),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
