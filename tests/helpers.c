#include "helpers.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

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

static void capture(void *user, fb_output_kind kind, const char *line)
{
    output *o = user;
    (void)kind;
    size_t used = strlen(o->text);
    snprintf(o->text + used, sizeof o->text - used, "%s\n", line);
    o->lines++;
}

fb_session *new_session(output *out)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    if (!s)
        fail_msg("%s", err.msg);
    memset(out, 0, sizeof *out);
    session_set_output(s, capture, out);
    return s;
}

void run(fb_session *s, const char *line)
{
    const fb_source typed = {"command line", 0, NULL, false, NULL};
    fb_error err = {{0}, 0};
    if (session_execute(s, line, &typed, &err))
        fail_msg("'%s': %s", line, err.msg);
}
