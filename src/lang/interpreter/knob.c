/* A knob is looked up in the parameter table, so a what-if command turns exactly what `set`
 * sets, with the same ranges. */
#include "fingerbench/lang/interpreter/knob.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/interpreter/grammar.h"

#include <stdio.h>
#include <string.h>

bool knob_is_held(const fb_knob *k)
{
    return k->kind == FB_KNOB_PARAM;
}

/* The knob name closest to a misspelt one: the inputs (power, force), the model's number
 * parameters. */
static const char *knob_closest(const char *name)
{
    enum { MOST = 128 };
    int n = 0, commands = 0, count = 0;
    const fb_command *command = commands_table(&commands);
    const char *names[MOST];
    for (int i = 0; i < commands && count < MOST; i++)
        if (command[i].flags & FB_CMD_INPUT)
            names[count++] = command[i].name;
    const fb_param *table = params_table(&n);
    for (int i = 0; i < n && count < MOST; i++)
        if (params_is_model_number(&table[i]))
            names[count++] = table[i].name;
    return str_closest(name, names, count, sizeof names[0]);
}

int knob_find(const char *name, fb_knob *out, fb_error *err)
{
    const fb_command *input = commands_find(name);
    if (input && (input->flags & FB_CMD_INPUT)) { /* its levels in the dimension it is named */
        fb_dim dim = grammar_type_dim(input->name);
        *out = (fb_knob){dim == FB_DIM_POWER ? FB_KNOB_POWER : FB_KNOB_FORCE,
                         NULL,
                         input->name,
                         dim,
                         0.0,
                         FB_INPUT_MAX};
        return 0;
    }
    const fb_param *p = params_find(name);
    if (!p || p->kind != FB_PARAM_NUMBER) {
        const char *close = p ? NULL : knob_closest(name);
        if (close)
            return fb_fail(err, "'%s' is not a number parameter (did you mean '%s'?)", name, close);
        return fb_fail(err, "'%s' is not a number parameter, power or force (`help set`)", name);
    }
    if (p->run_setting)
        return fb_fail(err,
                       "'%s' is a setting of how runs are computed, not of the model: only the "
                       "model's parameters, power and force are varied",
                       p->name);
    *out = (fb_knob){FB_KNOB_PARAM, p, p->name, p->dim, p->min_si, p->max_si};
    return 0;
}

bool knob_in_range(const fb_knob *k, double si)
{
    return si >= k->min_si && si <= k->max_si;
}

int knob_line(const fb_knob *k, double si, char *out, size_t len)
{
    char number[32];
    format_exact(si, number, sizeof number);
    size_t used = strlen(out);
    int n = k->kind == FB_KNOB_PARAM ? snprintf(out + used, len - used, "set %s %s%s\n", k->name,
                                                number, unit_si_word(k->dim))
                                     : snprintf(out + used, len - used, "%s %s%s\n", k->name,
                                                number, k->kind == FB_KNOB_POWER ? "W/cm" : "N");
    return n < 0 || (size_t)n >= len - used ? -1 : 0;
}
