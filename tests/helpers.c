#include "helpers.h"

#include <math.h>
#include <stdio.h>

void assert_near_at(double actual, double expected, double tol, const char *what, const char *file,
                    int line)
{
    if (!(fabs(actual - expected) <= tol)) {
        print_error("%s = %.12g, expected %.12g within %g\n", what, actual, expected, tol);
        _fail(file, line);
    }
}

fb_sim *run_constant(const fb_config *cfg, fb_input_mode mode, double level, double t_end)
{
    fb_error err = {{0}, 0};
    fb_sim *sim = sim_create(cfg, &err);
    if (!sim)
        fail_msg("sim_create: %s", err.msg);
    fb_schedule input = schedule_constant(level);
    if (sim_set_input(sim, mode, &input, &err) || sim_advance_to(sim, t_end, &err))
        fail_msg("run: %s", err.msg);
    return sim;
}
