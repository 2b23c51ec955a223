/* cmd_util.h - what a command's exec function gets (fb_call: the slots its grammar matched, in
 * args.h) and the helpers it reads them with: a value within a range, a list, a label, a knob,
 * each putting an error's column at its slot. */
#ifndef FINGERBENCH_CMD_UTIL_H
#define FINGERBENCH_CMD_UTIL_H

#include "fingerbench/lang/words/args.h"
#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/interpreter/knob.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/words/units.h"
#include "session_internal.h"

/* What a command's exec function gets: what its grammar matched, the words, and room to say
 * what to record. */
typedef struct fb_call {
    const fb_command *command;
    fb_args args; /* the line read as the command's grammar (args.h) */
    const fb_words *words;
    const fb_source *where;
    const char *dir;             /* the folder relative paths on this line start from */
    const char *write_root;      /* what the line may write: see fb_source */
    int bad_word;                /* index of the word at fault, for the column in errors */
    char canonical[FB_MAX_LINE]; /* the line to record, if not the words as typed */
    char key[FB_KEY_LEN];        /* overrides the default record key */
    bool no_record;              /* this use of a recorded command changed nothing */
} fb_call;

/* The slot of this label that the grammar matched (c->args), or NULL; an error about what
 * follows is then put at its word. */
const fb_arg *call_arg(fb_call *c, const char *label);

/* A number slot's value in SI (`dim` for a plain `number` slot, the slot's own if typed), which
 * must lie within [lo, hi], named `what` in the message. call_number_in looks it up by label. */
int call_arg_in(fb_call *c, const fb_arg *arg, fb_dim dim, double lo, double hi, const char *what,
                double *si, fb_error *err);
int call_number_in(fb_call *c, const char *label, fb_dim dim, double lo, double hi,
                   const char *what, double *si, fb_error *err);
/* The same without a range. */
int call_number(fb_call *c, const char *label, fb_dim dim, double *si, fb_error *err);

/* The slot's word must be names joined by commas, none empty (`columns ,,,` names nothing);
 * `what` says what they name ("columns"). */
int call_list(fb_call *c, const fb_arg *arg, const char *what, fb_error *err);

/* The slot's word as a label shown in legends and figures (a pin's, a ghost's): valid UTF-8
 * without control characters, shorter than `size` bytes. */
int call_label(fb_call *c, const char *slot, size_t size, fb_error *err);

/* The knob (rerun.h) a slot names; else why it is none, prefixed with the command's name. */
int call_knob(fb_call *c, const char *label, fb_knob *k, fb_error *err);

/* A value of a knob in a plain `number` slot, in its unit, within its range. */
int call_knob_value(fb_call *c, const fb_arg *arg, const fb_knob *k, const char *what, double *si,
                    fb_error *err);

#endif
