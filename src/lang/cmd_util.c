#include "cmd_util.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/commands.h"

#include <math.h>
#include <string.h>

int call_need(fb_call *c, int i, const char *what, fb_error *err)
{
    if (i < c->words->count)
        return 0;
    c->bad_word = c->words->count - 1;
    return fb_fail(err, "%s: missing %s", c->words->word[0], what);
}

int call_end(fb_call *c, int i, fb_error *err)
{
    if (i >= c->words->count)
        return 0;
    c->bad_word = i;
    char shown[96];
    str_printable(c->words->word[i], shown, sizeof shown);
    return fb_fail(err, "%s: unexpected '%s' at the end", c->words->word[0], shown);
}

int call_label(fb_call *c, int i, size_t size, fb_error *err)
{
    const char *label = c->words->word[i];
    c->bad_word = i;
    if (strlen(label) >= size)
        return fb_fail(err, "%s: a label is at most %zu bytes", c->words->word[0], size - 1);
    if (!str_unprintable(label))
        return 0;
    char shown[96];
    str_printable(label, shown, sizeof shown);
    return fb_fail(err, "%s: the label '%s' holds a control character or invalid UTF-8",
                   c->words->word[0], shown);
}

int call_keyword(fb_call *c, int i, const char *word, fb_error *err)
{
    if (call_need(c, i, word, err))
        return -1;
    if (strcmp(c->words->word[i], word) == 0)
        return 0;
    c->bad_word = i;
    return fb_fail(err, "%s: expected '%s' here, got '%s'", c->words->word[0], word,
                   c->words->word[i]);
}

int call_value(fb_call *c, int *i, fb_dim dim, double *si, fb_error *err)
{
    const fb_words *w = c->words;
    if (call_need(c, *i, "a value", err))
        return -1;
    const char *unit = NULL;
    if (*i + 1 < w->count && unit_is_known(w->word[*i + 1]))
        unit = w->word[*i + 1];
    if (unit_parse(w->word[*i], unit, dim, si, err)) {
        c->bad_word = *i;
        return -1;
    }
    *i += unit ? 2 : 1;
    return 0;
}

static int out_of_range(double si, fb_dim dim, double lo, double hi, const char *what,
                        fb_error *err)
{
    char shown[48], lo_s[48], hi_s[48];
    unit_format(si, dim, shown, sizeof shown);
    unit_format(lo, dim, lo_s, sizeof lo_s);
    unit_format(hi, dim, hi_s, sizeof hi_s);
    return fb_fail(err, "%s %s is out of range (valid: %s .. %s)", what, shown, lo_s, hi_s);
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
    if (*si >= lo && *si <= hi)
        return 0;
    return out_of_range(*si, dim, lo, hi, what, err);
}

int call_number_in(fb_call *c, const char *label, fb_dim dim, double lo, double hi,
                   const char *what, double *si, fb_error *err)
{
    const fb_arg *arg = call_arg(c, label);
    if (!arg)
        return fb_fail(err, "%s: no %s given", c->words->word[0], label);
    return call_arg_in(c, arg, dim, lo, hi, what, si, err);
}

int call_number(fb_call *c, const char *label, fb_dim dim, double *si, fb_error *err)
{
    return call_number_in(c, label, dim, -INFINITY, INFINITY, "the value", si, err);
}

int call_value_in(fb_call *c, int *i, fb_dim dim, double lo, double hi, const char *what,
                  double *si, fb_error *err)
{
    int at = *i;
    if (call_value(c, i, dim, si, err))
        return -1;
    if (*si >= lo && *si <= hi)
        return 0;
    c->bad_word = at;
    return out_of_range(*si, dim, lo, hi, what, err);
}

int call_knob_value(fb_call *c, int *i, const fb_knob *k, const char *what, double *si,
                    fb_error *err)
{
    int at = *i;
    if (call_value(c, i, k->dim, si, err))
        return -1;
    if (knob_in_range(k, *si))
        return 0;
    c->bad_word = at;
    return out_of_range(*si, k->dim, k->min_si, k->max_si, what, err);
}

int call_grammar(fb_call *c, fb_error *err)
{
    return commands_check_words(c->words, &c->bad_word, err);
}

int call_list(fb_call *c, int i, const char *what, fb_error *err)
{
    const char *list = c->words->word[i];
    size_t len = strlen(list);
    if (len > 0 && !strstr(list, ",,") && list[0] != ',' && list[len - 1] != ',')
        return 0;
    c->bad_word = i;
    char shown[96];
    str_printable(list, shown, sizeof shown);
    return fb_fail(err, "%s: '%s' is not a list of %s (names joined by single commas)",
                   c->words->word[0], shown, what);
}
