/* The input commands, power and force: one parser for both, since they take the same forms
 * (constant, off, pwm, sine, ramp, steps, file) in their own unit and range. */
#include "cmd_input.h"

#include "fingerbench/lang/input_forms.h"
#include "fingerbench/lang/samples_file.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct input_kind {
    fb_input_mode mode;
    fb_level_rule levels;
} input_kind;

static const input_kind POWER = {FB_INPUT_POWER,
                                 {FB_DIM_POWER, 0.0, FB_INPUT_MAX, NULL, NULL, NULL}};
static const input_kind FORCE = {FB_INPUT_FORCE,
                                 {FB_DIM_FORCE, 0.0, FB_INPUT_MAX, NULL, NULL, NULL}};

/* A parameter at words[*i], after its keyword if it has one, in its unit and range. */
static int read_param(fb_call *c, int *i, const fb_schedule_param *p, const fb_level_rule *k,
                      double *v, fb_error *err)
{
    if (p->keyword && call_keyword(c, (*i)++, p->keyword, err))
        return -1;
    fb_dim dim = input_param_dim(p, k->dim);
    if (p->role == FB_ROLE_LEVEL)
        return call_value_in(c, i, dim, k->min, k->max, k->name ? k->name : p->what, v, err);
    return call_value_in(c, i, dim, p->lo, p->hi, p->what, v, err);
}

static bool ends_pairs(const fb_call *c, int i, const fb_level_rule *k)
{
    return i >= c->words->count || (k->ends && k->ends(c->words->word[i]));
}

/* A fixed list of numbers, or repeated pairs up to the end of the line (or a word that ends
 * them), from words[*i] on. */
static int parse_numbers(fb_call *c, int *at, const fb_schedule_class *kind, const fb_level_rule *k,
                         double now, fb_schedule *out, fb_error *err)
{
    double p[FB_MAX_WORDS];
    int n = 0, first = *at, i = *at;
    bool pairs = kind->shape == FB_SHAPE_PAIRS;
    if (pairs && ends_pairs(c, i, k))
        return call_need(c, c->words->count, "a time and a value", err);
    do {
        for (int j = 0; j < kind->param_count; j++)
            if (read_param(c, &i, &kind->params[j], k, &p[n * kind->param_count + j], err))
                return -1;
        n++;
    } while (pairs && !ends_pairs(c, i, k));
    *at = i;
    c->bad_word = first - 1;
    if (kind->make(out, now, p, n, err))
        return -1;
    double lo = 0.0, hi = 0.0;
    kind->extremes(out, &lo, &hi);
    if (lo < k->min) {
        double scale = unit_display_scale(k->dim);
        schedule_free(out);
        return fb_fail(err, "%s %s: it would go below %g (down to %g %s)", c->words->word[0],
                       c->words->word[first - 1], k->min / scale, lo / scale, unit_display(k->dim));
    }
    return 0;
}

static int parse_file(fb_session *s, fb_call *c, const fb_level_rule *k, fb_schedule *out,
                      fb_error *err)
{
    if (call_need(c, 2, "a file of time, value rows", err) || call_end(c, 3, err))
        return -1;
    char path[PATH_MAX];
    session_resolve_path(c, c->words->word[2], path, sizeof path);
    c->bad_word = 2;
    if (samples_file_read(path, s->cancel, out, err))
        return -1;
    session_note_read(s, path);
    if (schedule_check_range(out, k->min, k->max, err)) {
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

bool input_is_form(const fb_level_rule *r, const char *word)
{
    if (r->constant && strcmp(word, r->constant) == 0)
        return true;
    const fb_schedule_class *kind = input_form_find(word);
    return kind && kind->word && kind->shape != FB_SHAPE_FILE;
}

int input_parse_form(fb_call *c, int *i, const fb_level_rule *r, double now, fb_schedule *out,
                     fb_error *err)
{
    const fb_schedule_class *kind = input_form_find(c->words->word[*i]);
    bool constant = r->constant ? strcmp(c->words->word[*i], r->constant) == 0 : !kind;
    if (constant) {
        *i += r->constant ? 1 : 0;
        return parse_numbers(c, i, schedule_class_of(FB_SCHEDULE_CONSTANT), r, 0.0, out, err);
    }
    if (!kind || !kind->word || kind->shape == FB_SHAPE_FILE) {
        c->bad_word = *i;
        return fb_fail(err, "%s: '%s' is not a form of target here", c->words->word[0],
                       c->words->word[*i]);
    }
    *i += 1;
    return parse_numbers(c, i, kind, r, now, out, err);
}

/* words[1] names a form of the schedule table ("off" the constant 0), or is the constant. */
static int parse_schedule(fb_session *s, fb_call *c, const input_kind *k, fb_schedule *out,
                          fb_error *err)
{
    if (c->words->count < 2) { /* the forms' text only when it is shown: it costs 30 us */
        char forms[FB_MAX_LINE];
        input_forms_usage(forms, sizeof forms);
        return call_need(c, 1, forms, err);
    }
    const char *form = c->words->word[1];
    if (strcmp(form, "off") == 0) {
        *out = schedule_constant(0.0);
        return call_end(c, 2, err);
    }
    const fb_schedule_class *kind = input_form_find(form);
    if (kind && kind->shape == FB_SHAPE_FILE)
        return parse_file(s, c, &k->levels, out, err);
    int i = 1;
    if (input_parse_form(c, &i, &k->levels, sim_time(s->sim), out, err))
        return -1;
    if (call_end(c, i, err)) {
        schedule_free(out);
        return -1;
    }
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

void input_help(fb_session *s, const char *command)
{
    const input_kind *k = strcmp(command, "force") == 0 ? &FORCE : &POWER;
    char line[256];
    for (int i = 0; input_forms_help_line(i, k->levels.dim, k->levels.max, line, sizeof line) == 0;
         i++)
        session_printf(s, "  %s", line);
}
