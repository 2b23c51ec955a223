/* args.h - what a command's grammar (grammar.h) matched on a line, for the command's exec: its
 * keywords and typed slots by label, numbers already in SI with their unit checked.
 *
 * Labels are the grammar's: "FROM" for FROM:number, "FILE.csv" for FILE.csv:path, the type's name
 * for an unlabelled list slot (":source" is "source"), a keyword's own text ("apply", "to").
 * Within one reading a label names one slot; slots repeated by `..` are read with args_count and
 * args_at, in the order of the line. */
#ifndef FINGERBENCH_ARGS_H
#define FINGERBENCH_ARGS_H

#include "fingerbench/base/error.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/words/units.h"

#include <stdbool.h>

enum { FB_ARG_LABEL_LEN = 24 };

typedef enum fb_arg_kind {
    FB_ARG_KEYWORD, /* a word of the grammar itself */
    FB_ARG_NUMBER,  /* a number, in SI if its slot has a dimension (has_si) */
    FB_ARG_WORD,    /* a name, a word of a list, a path, a value of a parameter */
    FB_ARG_REST     /* a command or text to the end of the line */
} fb_arg_kind;

typedef struct fb_arg {
    char label[FB_ARG_LABEL_LEN];
    fb_arg_kind kind;
    const char *word; /* as typed (the leading '+' a "+LABEL" slot asks for taken off) */
    const char *next; /* the unit word after a number, the column after `peak`; else NULL */
    int at;           /* the index of its first word in the line: the column of an error */
    int words;        /* how many words it took */
    bool has_si;      /* si holds the number in SI: a slot with a dimension, a joint */
    double si;
} fb_arg;

typedef struct fb_args {
    const fb_words *line;
    int count;
    fb_arg arg[FB_MAX_WORDS];
} fb_args;

/* Whether the reading took a keyword or a slot of this label. */
bool args_has(const fb_args *a, const char *label);
/* How many times (a repeat takes it several times); the i-th, in the line's order, or NULL. */
int args_count(const fb_args *a, const char *label);
const fb_arg *args_at(const fb_args *a, const char *label, int i);
/* The word of the (first) slot of this label, or NULL when the reading took none. */
const char *args_word(const fb_args *a, const char *label);
/* The SI value of a slot with a dimension, or a joint (1..3); false when absent. */
bool args_number(const fb_args *a, const char *label, double *si);
/* Which of the keywords joined by '|' ("q1|q2|q3|defl") the reading took, or NULL. */
const char *args_which(const fb_args *a, const char *choices);
/* The index of the word the slot starts at (for an error's column), or -1 when absent. */
int args_where(const fb_args *a, const char *label);

/* A number slot's value in SI: the slot's own if it has a dimension, else read now in `dim`
 * (a plain `number` slot whose unit the command knows: a sweep's FROM in its knob's). */
int arg_value(const fb_arg *arg, fb_dim dim, double *si, fb_error *err);

#endif
