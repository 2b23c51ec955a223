/* input_forms.h - the command language's forms of an input schedule (power, force), read from
 * the model's table of schedule kinds: the grammar (what completion offers), usage, help lines. */
#ifndef FINGERBENCH_INPUT_FORMS_H
#define FINGERBENCH_INPUT_FORMS_H

#include "fingerbench/lang/words/units.h"
#include "fingerbench/model/schedule.h"

#include <stddef.h>

/* The kind a form word names ("off" is the constant), or NULL. */
const fb_schedule_class *input_form_find(const char *word);

/* One kind's usage: "pwm L period T duty D", "steps T V ..", "file PATH", "VALUE". */
void input_form_usage(const fb_schedule_class *k, char *out, size_t outlen);

/* All forms, as a command's usage shows them: "VALUE | off | pwm L period T duty D | .. |
 * file PATH". */
void input_forms_usage(char *out, size_t outlen);

/* All forms as a grammar (grammar.h), levels typed `level_type` ("power", "force"):
 * "VALUE:power | off | pwm L:power period T:time duty D:ratio | .. | file PATH:path". */
void input_forms_grammar(const char *level_type, char *out, size_t outlen);

/* The forms a control target takes, a constant after the word `constant`, no file:
 * "target V:number | pwm L:number period T:time duty D:ratio | .. | steps T:time V:number ..". */
void input_target_grammar(const char *constant, const char *level_type, char *out, size_t outlen);

/* The dimension a parameter is typed in: the input's own for levels, else time, Hz, ratio. */
fb_dim input_param_dim(const fb_schedule_param *p, fb_dim level_dim);

/* Help line i (0 first; returns -1 past the last), one a kind: the bare value with the levels'
 * unit and range, then each form's usage, each symbol's unit and what the form does. */
int input_forms_help_line(int i, fb_dim level_dim, double level_max, char *out, size_t outlen);

#endif
