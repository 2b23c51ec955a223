/* The input commands, power and force: one parser for both, since they take the same forms
 * (constant, off, pwm, sine, ramp, steps, file) in their own unit and range. */
#include "cmd_input.h"

#include "fingerbench/lang/samples_file.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct input_kind {
    fb_input_mode mode;
    fb_dim dim;
    double max;
} input_kind;

static const input_kind POWER = {FB_INPUT_POWER, FB_DIM_POWER, 50.0};
static const input_kind FORCE = {FB_INPUT_FORCE, FB_DIM_FORCE, 50.0};

static int level(fb_call *c, int *i, const input_kind *k, double *v, fb_error *err)
{
    return call_value_in(c, i, k->dim, 0.0, k->max, "the level", v, err);
}

static int keyword(fb_call *c, int i, const char *word, fb_error *err)
{
    if (call_need(c, i, word, err))
        return -1;
    if (strcmp(c->words->word[i], word) == 0)
        return 0;
    c->bad_word = i;
    return fb_fail(err, "%s: expected '%s' here, got '%s'", c->words->word[0], word,
                   c->words->word[i]);
}

static int parse_pwm(fb_call *c, const input_kind *k, double now, fb_schedule *out, fb_error *err)
{
    int i = 2;
    double lvl = 0.0, period = 0.0, duty = 0.0;
    if (level(c, &i, k, &lvl, err) || keyword(c, i++, "period", err) ||
        call_value_in(c, &i, FB_DIM_TIME, 1e-3, 1e4, "the period", &period, err) ||
        keyword(c, i++, "duty", err) ||
        call_value_in(c, &i, FB_DIM_RATIO, 0.0, 1.0, "the duty", &duty, err) || call_end(c, i, err))
        return -1;
    *out = schedule_pwm(now, lvl, period, duty);
    return 0;
}

static int parse_sine(fb_call *c, const input_kind *k, double now, fb_schedule *out, fb_error *err)
{
    int i = 2;
    double offset = 0.0, amplitude = 0.0, freq = 0.0;
    if (level(c, &i, k, &offset, err) ||
        call_value_in(c, &i, k->dim, 0.0, k->max, "the amplitude", &amplitude, err) ||
        call_value_in(c, &i, FB_DIM_FREQ, 1e-4, 1e3, "the frequency", &freq, err) ||
        call_end(c, i, err))
        return -1;
    if (amplitude > offset) {
        c->bad_word = 3;
        return fb_fail(err, "%s sine: an amplitude above the offset would go below 0",
                       c->words->word[0]);
    }
    *out = schedule_sine(now, offset, amplitude, freq);
    return 0;
}

static int parse_ramp(fb_call *c, const input_kind *k, double now, fb_schedule *out, fb_error *err)
{
    int i = 2;
    double from = 0.0, to = 0.0, over = 0.0;
    if (level(c, &i, k, &from, err) || level(c, &i, k, &to, err) || keyword(c, i++, "over", err) ||
        call_value_in(c, &i, FB_DIM_TIME, 1e-6, 1e5, "the ramp time", &over, err) ||
        call_end(c, i, err))
        return -1;
    *out = schedule_ramp(now, from, to, over);
    return 0;
}

static int parse_steps(fb_call *c, const input_kind *k, fb_schedule *out, fb_error *err)
{
    enum { MAX_STEPS = FB_MAX_WORDS / 2 };
    double t[MAX_STEPS], v[MAX_STEPS];
    int n = 0, i = 2;
    if (call_need(c, i, "a time and a value", err))
        return -1;
    while (i < c->words->count && n < MAX_STEPS) {
        if (call_value_in(c, &i, FB_DIM_TIME, 0.0, 1e5, "the step time", &t[n], err) ||
            level(c, &i, k, &v[n], err))
            return -1;
        n++;
    }
    if (call_end(c, i, err))
        return -1;
    c->bad_word = 2;
    return schedule_steps(out, t, v, n, err);
}

static int parse_file(fb_session *s, fb_call *c, const input_kind *k, fb_schedule *out,
                      fb_error *err)
{
    if (call_need(c, 2, "a file of time, value rows", err) || call_end(c, 3, err))
        return -1;
    char path[PATH_MAX];
    session_resolve_path(s, c->words->word[2], path, sizeof path);
    c->bad_word = 2;
    if (samples_file_read(path, out, err))
        return -1;
    if (schedule_check_range(out, 0.0, k->max, err)) {
        schedule_free(out);
        fb_error_prefix(err, "%s: ", path);
        return -1;
    }
    /* The record names the file absolutely, so a saved scene finds it from anywhere. */
    char *absolute = realpath(path, NULL), quoted[FB_MAX_LINE - 32];
    if (absolute && lexer_quote(absolute, quoted, sizeof quoted) == 0)
        snprintf(c->canonical, sizeof c->canonical, "%s file %s", c->words->word[0], quoted);
    free(absolute);
    return 0;
}

static int parse_schedule(fb_session *s, fb_call *c, const input_kind *k, fb_schedule *out,
                          fb_error *err)
{
    double now = sim_time(s->sim);
    if (call_need(c, 1, "a value, off, pwm, sine, ramp, steps or file", err))
        return -1;
    const char *form = c->words->word[1];
    if (strcmp(form, "off") == 0) {
        *out = schedule_constant(0.0);
        return call_end(c, 2, err);
    }
    if (strcmp(form, "pwm") == 0)
        return parse_pwm(c, k, now, out, err);
    if (strcmp(form, "sine") == 0)
        return parse_sine(c, k, now, out, err);
    if (strcmp(form, "ramp") == 0)
        return parse_ramp(c, k, now, out, err);
    if (strcmp(form, "steps") == 0)
        return parse_steps(c, k, out, err);
    if (strcmp(form, "file") == 0)
        return parse_file(s, c, k, out, err);
    int i = 1;
    double v = 0.0;
    if (level(c, &i, k, &v, err) || call_end(c, i, err))
        return -1;
    *out = schedule_constant(v);
    return 0;
}

static int set_input(fb_session *s, fb_call *c, const input_kind *k, fb_error *err)
{
    fb_schedule schedule;
    if (parse_schedule(s, c, k, &schedule, err))
        return -1;
    snprintf(c->key, sizeof c->key, "input");
    int rc = sim_set_input(s->sim, k->mode, &schedule, err);
    schedule_free(&schedule);
    return rc;
}

int cmd_power(fb_session *s, fb_call *c, fb_error *err)
{
    return set_input(s, c, &POWER, err);
}

int cmd_force(fb_session *s, fb_call *c, fb_error *err)
{
    return set_input(s, c, &FORCE, err);
}
