#include "cmd_util.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/interpreter/commands.h"

#include <math.h>
#include <string.h>

int call_label(fb_call *c, const char *slot, size_t size, fb_error *err)
{
    const char *label = call_arg(c, slot)->word;
    if (strlen(label) >= size)
        return fb_fail(err, "%s: a label is at most %zu bytes", c->command->name, size - 1);
    if (!str_unprintable(label))
        return 0;
    char shown[96];
    str_printable(label, shown, sizeof shown);
    return fb_fail(err, "%s: the label '%s' holds a control character or invalid UTF-8",
                   c->command->name, shown);
}

const fb_arg *call_arg(fb_call *c, const char *label)
{
    const fb_arg *arg = args_at(&c->args, label, 0);
    if (arg)
        c->bad_word = arg->at;
    return arg;
}

int call_arg_in(fb_call *c, const fb_arg *arg, fb_dim dim, double lo, double hi, const char *what,
                double *si, fb_error *err)
{
    c->bad_word = arg->at;
    if (arg_value(arg, dim, si, err))
        return -1;
    return unit_check_range(*si, dim, lo, hi, what, err);
}

int call_number_in(fb_call *c, const char *label, fb_dim dim, double lo, double hi,
                   const char *what, double *si, fb_error *err)
{
    const fb_arg *arg = call_arg(c, label);
    if (!arg)
        return fb_fail(err, "%s: no %s given", c->command->name, label);
    return call_arg_in(c, arg, dim, lo, hi, what, si, err);
}

int call_number(fb_call *c, const char *label, fb_dim dim, double *si, fb_error *err)
{
    return call_number_in(c, label, dim, -INFINITY, INFINITY, "the value", si, err);
}

int call_knob(fb_call *c, const char *label, fb_knob *k, fb_error *err)
{
    if (knob_find(call_arg(c, label)->word, k, err) == 0)
        return 0;
    fb_error_prefix(err, "%s: ", c->command->name);
    return -1;
}

int call_knob_value(fb_call *c, const fb_arg *arg, const fb_knob *k, const char *what, double *si,
                    fb_error *err)
{
    return call_arg_in(c, arg, k->dim, k->min_si, k->max_si, what, si, err);
}

int call_list(fb_call *c, const fb_arg *arg, const char *what, fb_error *err)
{
    const char *list = arg->word;
    c->bad_word = arg->at;
    size_t len = strlen(list);
    if (len > 0 && !strstr(list, ",,") && list[0] != ',' && list[len - 1] != ',')
        return 0;
    char shown[96];
    str_printable(list, shown, sizeof shown);
    return fb_fail(err, "%s: '%s' is not a list of %s (names joined by single commas)",
                   c->command->name, shown, what);
}
