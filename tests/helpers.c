#include "helpers.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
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

static const fb_source TYPED = {"command line", 0, NULL, false, NULL};

void run(fb_session *s, const char *line)
{
    fb_error err = {{0}, 0};
    if (session_execute(s, line, &TYPED, &err))
        fail_msg("'%s': %s", line, err.msg);
}

void run_lines(fb_session *s, const char *lines)
{
    char copy[512];
    snprintf(copy, sizeof copy, "%s", lines);
    for (char *save = NULL, *line = strtok_r(copy, ";", &save); line;
         line = strtok_r(NULL, ";", &save))
        run(s, line);
}

fb_session *new_sweep_session(output *out, int k, int n, int threads)
{
    fb_session *s = new_session(out);
    char line[48];
    if (k >= 0)
        session_set_shard(s, k, n);
    snprintf(line, sizeof line, "set threads %d", threads);
    run(s, line);
    return s;
}

char *file_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        fail_msg("cannot read %s", path);
    static char data[1 << 16];
    size_t n = fread(data, 1, sizeof data - 1, f);
    data[n] = '\0';
    fclose(f);
    return strdup(data);
}

void remove_tree(const char *dir)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fail_msg("cannot remove %s", dir);
}

void assert_refused(fb_session *s, const fb_source *where, const char *line, const char *want)
{
    fb_error err = {{0}, 0};
    if (session_execute(s, line, where ? where : &TYPED, &err) == 0)
        fail_msg("'%s' was accepted", line);
    if (!strstr(err.msg, want))
        fail_msg("'%s' said \"%s\", not \"%s\"", line, err.msg, want);
}
