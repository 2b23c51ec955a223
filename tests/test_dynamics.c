/* The analytic Jacobian of the nine-state right-hand side against central differences of that
 * right-hand side, in every regime (tendon taut or slack, joints on either stop, links pressing
 * on objects or not), both model
 * variants, power and force input; and the block solve with W = lambda I - J against the
 * full matrix. */
#include "helpers.h"

#include "fingerbench/model/dynamics.h"

#include <math.h>
#include <string.h>

static double uniform(unsigned long long *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*state >> 11) / 9007199254740992.0;
}

static double between(unsigned long long *rng, double lo, double hi)
{
    return lo + (hi - lo) * uniform(rng);
}

/* Objects near the finger for every third case, each (object, link) pair on a random side:
 * the contact torques' partials go into the Jacobian too. */
static void random_objects(fb_config *cfg, unsigned long long *rng, fb_regime *regime)
{
    cfg->object_count = 2;
    for (int k = 0; k < 2; k++)
        cfg->objects[k] = (fb_object){.radius = between(rng, 1e-3, 8e-3),
                                      .x = between(rng, 0.0, 0.033),
                                      .y = between(rng, -0.01, 0.01),
                                      .stiffness = between(rng, 0.0, 1e4),
                                      .damping = between(rng, 0.0, 0.1),
                                      .pad = between(rng, 0.0, 2e-3)};
    for (int pair = 0; pair < 6; pair++)
        regime->contacts.side[pair] = (signed char)(floor(between(rng, -1.0, 2.0)));
}

/* A random case: the physical preset's small inertias half the time, so that the mechanical
 * block has both the paper's scale and the stiff one. */
static void random_case(fb_dynamics *d, double y[FB_NSTATE], unsigned long long *rng, int k)
{
    fb_config cfg;
    config_defaults(&cfg);
    if (k % 2)
        config_apply_preset(&cfg, FB_PRESET_PHYSICAL);
    cfg.variant = k % 3 == 0 ? FB_VARIANT_PAPER : FB_VARIANT_FULL;
    cfg.phi0_rad = between(rng, -3.0, 3.0);
    cfg.limits_on = true;
    fb_error err;
    memset(d, 0, sizeof *d);
    if (k % 3 == 1)
        random_objects(&cfg, rng, &d->regime);
    if (finger_build(&cfg, &d->finger, &err))
        fail_msg("finger_build: %s", err.msg);
    muscle_realise(&cfg.muscle, &d->muscle);
    d->force_input = k % 4 == 1;
    /* A ramp plus a sine, so that df/dt has both parts. */
    d->piece = (fb_piece){.start = 0.0,
                          .end = 100.0,
                          .base = between(rng, 0.0, 3.0),
                          .slope = between(rng, -0.5, 0.5),
                          .amp = between(rng, 0.0, 1.0),
                          .omega = between(rng, 0.5, 5.0),
                          .origin = between(rng, -1.0, 1.0)};
    d->regime.pulling = k % 5 != 2;
    for (int i = 0; i < 3; i++)
        d->regime.stops.side[i] = (int)floor(between(rng, -1.0, 2.0)) % 2;
    for (int i = 0; i < 3; i++) {
        y[i] = between(rng, -5.0, 5.0);
        y[3 + i] = between(rng, -1.5, 1.5);
        y[6 + i] = between(rng, -20.0, 20.0);
    }
}

static void rhs_or_fail(const fb_dynamics *d, double t, const double *y, double *f)
{
    if (dynamics_rhs(d, t, y, f))
        fail_msg("rhs failed");
}

static void jacobian_matches_central_differences(void **state)
{
    (void)state;
    unsigned long long rng = 13;
    for (int k = 0; k < 60; k++) {
        fb_dynamics d;
        double y[FB_NSTATE], t = between(&rng, 0.0, 10.0);
        random_case(&d, y, &rng, k);
        fb_jacobian j;
        assert_int_equal(dynamics_jacobian(&d, t, y, &j), 0);
        double dense[FB_NSTATE * FB_NSTATE];
        dynamics_jacobian_dense(&d, &j, dense);
        double f[FB_NSTATE], fp[FB_NSTATE], fm[FB_NSTATE];
        rhs_or_fail(&d, t, y, f);
        for (int i = 0; i < 3; i++)
            assert_near(j.acc.qdd[i], f[6 + i], 1e-12 * (1.0 + fabs(f[6 + i])));
        for (int c = 0; c <= FB_NSTATE; c++) { /* column 9 is d/dt */
            double yp[FB_NSTATE], ym[FB_NSTATE];
            memcpy(yp, y, sizeof yp);
            memcpy(ym, y, sizeof ym);
            double step = 1e-6 * (c < FB_NSTATE ? fmax(1.0, fabs(y[c])) : 1.0);
            if (c < FB_NSTATE) {
                yp[c] += step;
                ym[c] -= step;
            }
            rhs_or_fail(&d, c < FB_NSTATE ? t : t + step, yp, fp);
            rhs_or_fail(&d, c < FB_NSTATE ? t : t - step, ym, fm);
            for (int r = 0; r < FB_NSTATE; r++) {
                double numeric = (fp[r] - fm[r]) / (2.0 * step);
                double analytic = c < FB_NSTATE ? dense[r * FB_NSTATE + c] : j.dfdt[r];
                double scale = 1e-6 * (1.0 + fabs(numeric)) + 1e-9 * fabs(f[r]) / step;
                if (!(fabs(analytic - numeric) <= scale))
                    fail_msg("case %d: df%d/d%s%d = %.10g, differences give %.10g", k, r,
                             c < FB_NSTATE ? "y" : "t", c, analytic, numeric);
            }
        }
    }
}

static void block_solve_inverts_the_full_matrix(void **state)
{
    (void)state;
    unsigned long long rng = 29;
    for (int k = 0; k < 40; k++) {
        fb_dynamics d;
        double y[FB_NSTATE];
        random_case(&d, y, &rng, k);
        fb_jacobian j;
        assert_int_equal(dynamics_jacobian(&d, 1.0, y, &j), 0);
        double dense[FB_NSTATE * FB_NSTATE];
        dynamics_jacobian_dense(&d, &j, dense);
        /* From tiny steps (lambda large) to steps of seconds. */
        double lambda = pow(10.0, between(&rng, -0.5, 5.0));
        fb_wmatrix w;
        assert_int_equal(dynamics_factor(&d, &j, lambda, &w), 0);
        double b[FB_NSTATE], x[FB_NSTATE];
        for (int i = 0; i < FB_NSTATE; i++)
            b[i] = x[i] = between(&rng, -1.0, 1.0);
        dynamics_solve(&w, x);
        for (int r = 0; r < FB_NSTATE; r++) {
            double wx = lambda * x[r], size = fabs(lambda * x[r]);
            for (int c = 0; c < FB_NSTATE; c++) {
                wx -= dense[r * FB_NSTATE + c] * x[c];
                size += fabs(dense[r * FB_NSTATE + c] * x[c]);
            }
            if (!(fabs(wx - b[r]) <= 1e-10 * (size + 1.0)))
                fail_msg("case %d, lambda %g: row %d of W x is %.12g, b is %.12g", k, lambda, r, wx,
                         b[r]);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(jacobian_matches_central_differences),
        cmocka_unit_test(block_solve_inverts_the_full_matrix),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
