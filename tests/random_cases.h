/* random_cases.h - the property test's random but valid parameter sets, shared with the
 * accuracy benchmark so that both look at the same cases. Header-only. */
#ifndef FINGERBENCH_RANDOM_CASES_H
#define FINGERBENCH_RANDOM_CASES_H

#include "fingerbench/model/config.h"

#include <math.h>

/* A small deterministic generator, so a failure can be replayed from its case number. */
static inline double uniform(unsigned long long *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*state >> 11) / 9007199254740992.0;
}

static inline double log_between(unsigned long long *rng, double lo, double hi)
{
    return exp(log(lo) + uniform(rng) * (log(hi) - log(lo)));
}

static inline void random_config(fb_config *cfg, unsigned long long *rng, int k)
{
    config_defaults(cfg);
    config_apply_preset(cfg, k % 3 == 0 ? FB_PRESET_PHYSICAL : FB_PRESET_PAPER);
    cfg->stepper = k % 2 ? FB_STEPPER_RKF45 : (k % 4 == 0 ? FB_STEPPER_MSBDF : FB_STEPPER_RODAS4);
    for (int i = 0; i < 3; i++) {
        cfg->thickness_m[i] = log_between(rng, 0.1e-3, 2e-3);
        cfg->mass_kg[i] = log_between(rng, 1e-4, 5e-3);
        cfg->length_m[i] = log_between(rng, 5e-3, 40e-3);
        if (!cfg->inertia_from_links)
            cfg->inertia_kgm2[i] = log_between(rng, 1e-8, 1e-5);
    }
    cfg->damping = log_between(rng, 1e-5, 1e-2);
    cfg->phi0_rad = (uniform(rng) - 0.5) * 2.0 * M_PI;
    cfg->variant = uniform(rng) < 0.5 ? FB_VARIANT_FULL : FB_VARIANT_PAPER;
    cfg->limits_on = uniform(rng) < 0.5;
}

#endif
