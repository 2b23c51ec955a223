/* An input schedule's forms in the command language, written from the model's kind table, so
 * that a new kind shows up in usage, help and completion without an edit here. */
#include "fingerbench/lang/interpreter/input_forms.h"

#include "fingerbench/lang/interpreter/grammar.h"

#include <stdio.h>
#include <string.h>

static const char OFF[] = "off";

const fb_schedule_class *input_form_find(const char *word)
{
    if (strcmp(word, OFF) == 0)
        return schedule_class_of(FB_SCHEDULE_CONSTANT);
    int count = 0;
    const fb_schedule_class *kinds = schedule_kinds(&count);
    for (int k = 0; k < count; k++)
        if (kinds[k].word && strcmp(kinds[k].word, word) == 0)
            return &kinds[k];
    return NULL;
}

/* Appends with snprintf's truncation, keeping `out` terminated. */
static void append(char *out, size_t outlen, const char *text)
{
    size_t used = strlen(out);
    if (used + 1 < outlen)
        snprintf(out + used, outlen - used, "%s", text);
}

static const char *const ROLE_TYPE[] = {
    [FB_ROLE_TIME] = "time", [FB_ROLE_FREQ] = "freq", [FB_ROLE_RATIO] = "ratio"};

/* One kind in the grammar of grammar.h: "pwm L:power period T:time duty D:ratio". */
static void form_grammar(const fb_schedule_class *k, const char *level_type, char *out,
                         size_t outlen)
{
    append(out, outlen, k->word ? k->word : "");
    if (k->shape == FB_SHAPE_FILE)
        append(out, outlen, " PATH:path [linear]");
    for (int i = 0; i < k->param_count; i++) {
        const fb_schedule_param *p = &k->params[i];
        if (k->word || i)
            append(out, outlen, " ");
        if (p->keyword) {
            append(out, outlen, p->keyword);
            append(out, outlen, " ");
        }
        append(out, outlen, p->symbol);
        append(out, outlen, ":");
        append(out, outlen, p->role == FB_ROLE_LEVEL ? level_type : ROLE_TYPE[p->role]);
    }
    if (k->shape == FB_SHAPE_PAIRS)
        append(out, outlen, " ..");
}

void input_form_usage(const fb_schedule_class *k, char *out, size_t outlen)
{
    char grammar[256] = "";
    form_grammar(k, "number", grammar, sizeof grammar);
    grammar_usage("", grammar, out, outlen);
}

void input_forms_usage(char *out, size_t outlen)
{
    char grammar[FB_GRAMMAR_LEN];
    input_forms_grammar("number", grammar, sizeof grammar);
    grammar_usage("", grammar, out, outlen);
}

void input_forms_grammar(const char *level_type, char *out, size_t outlen)
{
    int count = 0;
    const fb_schedule_class *kinds = schedule_kinds(&count);
    *out = '\0';
    for (int k = 0; k < count; k++) {
        if (*out)
            append(out, outlen, " | ");
        form_grammar(&kinds[k], level_type, out, outlen);
        if (!kinds[k].word) {
            append(out, outlen, " | ");
            append(out, outlen, OFF);
        }
    }
}

void input_target_grammar(const char *constant, const char *level_type, char *out, size_t outlen)
{
    int count = 0;
    const fb_schedule_class *kinds = schedule_kinds(&count);
    snprintf(out, outlen, "%s ", constant);
    for (int k = 0; k < count; k++) {
        if (kinds[k].shape == FB_SHAPE_FILE)
            continue;
        if (kinds[k].word)
            append(out, outlen, " | ");
        form_grammar(&kinds[k], level_type, out, outlen);
    }
}

static const fb_dim ROLE_DIM[] = {[FB_ROLE_LEVEL] = FB_DIM_NONE,
                                  [FB_ROLE_TIME] = FB_DIM_TIME,
                                  [FB_ROLE_FREQ] = FB_DIM_FREQ,
                                  [FB_ROLE_RATIO] = FB_DIM_RATIO};

fb_dim input_param_dim(const fb_schedule_param *p, fb_dim level_dim)
{
    return p->role == FB_ROLE_LEVEL ? level_dim : ROLE_DIM[p->role];
}

/* "L W/cm, T s, D 0 .. 1 (or %): L for D of each period T, then 0" */
static void kind_help(const fb_schedule_class *k, fb_dim level_dim, char *out, size_t outlen)
{
    char usage[96], part[64];
    input_form_usage(k, usage, sizeof usage);
    snprintf(out, outlen, "%-24s ", usage);
    for (int i = 0; i < k->param_count; i++) {
        const fb_schedule_param *p = &k->params[i];
        const char *unit = unit_display(input_param_dim(p, level_dim));
        if (*unit)
            snprintf(part, sizeof part, "%s%s %s", i ? ", " : "", p->symbol, unit);
        else
            snprintf(part, sizeof part, "%s%s %g .. %g (or %%)", i ? ", " : "", p->symbol, p->lo,
                     p->hi);
        append(out, outlen, part);
    }
    append(out, outlen, k->param_count ? ": " : "");
    append(out, outlen, k->help);
}

int input_forms_help_line(int i, fb_dim level_dim, double level_max, char *out, size_t outlen)
{
    int count = 0;
    const fb_schedule_class *kinds = schedule_kinds(&count);
    if (i < 0 || i >= count)
        return -1;
    if (kinds[i].word)
        kind_help(&kinds[i], level_dim, out, outlen);
    else /* the bare value, with the range every level keeps to */
        snprintf(out, outlen, "VALUE  %s, 0 .. %g (%s = 0)", unit_display(level_dim),
                 level_max / unit_display_scale(level_dim), OFF);
    return 0;
}
