/* The input commands, power and force: one parser for both, since they take the same forms
 * (constant, off, pwm, sine, ramp, steps, file) in their own unit and range. */
#include "cmd_input.h"

#include "fingerbench/lang/interpreter/input_forms.h"
#include "fingerbench/lang/outputs/samples_file.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct input_kind {
    fb_input_mode mode;
    fb_level_rule levels;
} input_kind;

static const input_kind POWER = {FB_INPUT_POWER, {FB_DIM_POWER, 0.0, FB_INPUT_MAX, NULL, NULL}};
static const input_kind FORCE = {FB_INPUT_FORCE, {FB_DIM_FORCE, 0.0, FB_INPUT_MAX, NULL, NULL}};

/* Round n of a parameter's slot, in its unit and range. */
static int read_param(fb_call *c, const fb_schedule_param *p, int n, const fb_level_rule *k,
                      double *v, fb_error *err)
{
    const fb_arg *arg = args_at(&c->args, p->symbol, n);
    fb_dim dim = input_param_dim(p, k->dim);
    if (p->role == FB_ROLE_LEVEL)
        return call_arg_in(c, arg, dim, k->min, k->max, k->name ? k->name : p->what, v, err);
    return call_arg_in(c, arg, dim, p->lo, p->hi, p->what, v, err);
}

/* The form's numbers: one of each parameter, or (steps) as many rounds as the line gives. */
static int parse_numbers(fb_call *c, const fb_arg *form, const fb_schedule_class *kind,
                         const fb_level_rule *k, double now, fb_schedule *out, fb_error *err)
{
    double p[FB_MAX_WORDS];
    int rounds = args_count(&c->args, kind->params[0].symbol);
    for (int n = 0; n < rounds; n++)
        for (int j = 0; j < kind->param_count; j++)
            if (read_param(c, &kind->params[j], n, k, &p[n * kind->param_count + j], err))
                return -1;
    c->bad_word = form ? form->at : 0;
    if (kind->make(out, now, p, rounds, err))
        return -1;
    double lo = 0.0, hi = 0.0;
    kind->extremes(out, &lo, &hi);
    if (lo < k->min) {
        double scale = unit_display_scale(k->dim);
        schedule_free(out);
        return fb_fail(err, "%s %s: it would go below %g (down to %g %s)", c->command->name,
                       form ? form->word : "", k->min / scale, lo / scale, unit_display(k->dim));
    }
    return 0;
}

static int parse_file(fb_session *s, fb_call *c, const fb_level_rule *k, fb_schedule *out,
                      fb_error *err)
{
    char path[PATH_MAX];
    session_resolve_path(c, call_arg(c, "PATH")->word, path, sizeof path);
    if (samples_file_read(path, s->cancel, out, err))
        return -1;
    out->linear = args_has(&c->args, "linear");
    session_note_read(s, path);
    if (schedule_check_range(out, k->min, k->max, err)) {
        schedule_free(out);
        fb_error_prefix(err, "%s: ", path);
        return -1;
    }
    /* The record names the file absolutely, so a saved scene finds it from anywhere. */
    char *absolute = realpath(path, NULL), quoted[FB_MAX_LINE - 32];
    if (absolute && lexer_quote(absolute, quoted, sizeof quoted) == 0)
        snprintf(c->canonical, sizeof c->canonical, "%s file %s%s", c->command->name, quoted,
                 out->linear ? " linear" : "");
    free(absolute);
    return 0;
}

/* The keyword the form starts with (`pwm`, `target`, `off`), or NULL for a bare constant. */
static const fb_arg *form_word(const fb_call *c, const fb_level_rule *r)
{
    for (int k = 0; k < c->args.count; k++) {
        const fb_arg *arg = &c->args.arg[k];
        if (arg->kind == FB_ARG_KEYWORD &&
            ((r->constant && strcmp(arg->word, r->constant) == 0) || input_form_find(arg->word)))
            return arg;
    }
    return NULL;
}

int input_parse_form(fb_call *c, const fb_level_rule *r, double now, fb_schedule *out,
                     fb_error *err)
{
    const fb_arg *form = form_word(c, r);
    const fb_schedule_class *kind = form ? input_form_find(form->word) : NULL;
    if (!kind || !kind->word) /* the constant: `target V`, or a bare number */
        return parse_numbers(c, form, schedule_class_of(FB_SCHEDULE_CONSTANT), r, 0.0, out, err);
    return parse_numbers(c, form, kind, r, now, out, err);
}

/* The form the line names ("off" is the constant 0). */
static int parse_schedule(fb_session *s, fb_call *c, const input_kind *k, fb_schedule *out,
                          fb_error *err)
{
    if (args_has(&c->args, "off")) {
        *out = schedule_constant(0.0);
        return 0;
    }
    if (args_has(&c->args, "PATH"))
        return parse_file(s, c, &k->levels, out, err);
    return input_parse_form(c, &k->levels, sim_time(s->sim), out, err);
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

void input_help(fb_session *s, const fb_command *command)
{
    const input_kind *k = command->exec == cmd_force ? &FORCE : &POWER;
    char line[256];
    for (int i = 0; input_forms_help_line(i, k->levels.dim, k->levels.max, line, sizeof line) == 0;
         i++)
        session_printf(s, "  %s", line);
}
