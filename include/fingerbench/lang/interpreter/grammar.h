/* grammar.h - what words a command takes, read from the grammar its table entry carries: the
 * usage line people see, the words that may come next (completion), the word a misspelt one meant.
 *
 * A grammar is the usage line with a type on each placeholder:
 *   thickness:  "[JOINT:joint] VALUE:length"        usage "thickness [JOINT] VALUE"
 *   stiffness:  "[JOINT:joint] :source|VALUE:stiffness"
 * - a word without ':' is itself (a keyword); `LABEL:TYPE` is a slot shown as LABEL, or, for a
 *   list type (source, preset, variant) without a label, as the list's words joined by '|';
 * - `a|b` (no spaces) is one word of several; ` | ` (spaced) separates whole alternatives, up to
 *   the enclosing brackets; `[..]` is optional, `(..)` a group;
 * - `KEY=LABEL:TYPE` (a number's type) is one word "KEY=value", its key in any case, its value
 *   read as TYPE says; the slot's label is KEY: `define NAME:word E=VALUE:modulus`. Such slots
 *   side by side, optional ones ([yield=VALUE:modulus]) among them, come in any order;
 * - `..` repeats the optional items just before it, or else the items since the last keyword.
 * Types: number length angle angvel time temp (a rise, K) celsius freq power force ratio
 * stiffness contactstiffness contactdamping modulus density (a number, a unit may follow as its
 * own word), joint, param (a name), value (of the parameter named just before), knob (what a
 * rerun varies: a model's number parameter, power or force), modelparams (model number
 * parameters joined by commas), material, materials, path, word, what (one word or two: peak
 * q1), cmdname, command (a whole command follows), text (the rest of the line), and the lists
 * source, preset, variant (model/config.h), musclemodel (model/thermal.h), plotmode
 * (plot_modes.h), columns (columns.h). */
#ifndef FINGERBENCH_GRAMMAR_H
#define FINGERBENCH_GRAMMAR_H

#include "fingerbench/base/error.h"
#include "fingerbench/lang/words/args.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/words/units.h"

#include <stdbool.h>
#include <stddef.h>

enum { FB_MAX_CANDIDATES = 256, FB_CANDIDATE_STORE = 4096, FB_GRAMMAR_LEN = 1024 };

/* What a grammar's walk needs of the layers above it, given by the caller (commands_book()):
 * the commands (for a `command` slot and a `cmdname`) and the values one may measure (`what`). */
typedef struct fb_grammar_book {
    /* Whether `name` is a command; its whole grammar into out (if out is not NULL). */
    bool (*grammar_of)(const char *name, char *out, size_t len);
    const char *(*command_at)(int i);            /* the i-th command's name; NULL past the last */
    void (*what_words)(char *out, size_t len);   /* what WHAT may start with: "q1, .., peak, .." */
    bool (*what_takes_column)(const char *word); /* a summary (peak): a column follows */
} fb_grammar_book;

typedef struct fb_candidates {
    int count;
    const char *word[FB_MAX_CANDIDATES]; /* each once, in the grammar's order */
    bool paths;                          /* a file name may come here */
    char store[FB_CANDIDATE_STORE];
} fb_candidates;

/* The words that may come as word n of a line whose words 0..n-1 are w's (the command first).
 * Material names are taken from `materials` ("abs, nylon, .."), which may be NULL. */
void grammar_candidates(const fb_grammar_book *book, const fb_words *w, int n,
                        const char *materials, fb_candidates *out);

/* If word n of w is not one the grammar takes there but words it offers are close to it (edit
 * distance <= 2), the closest into out, quoted and joined ("'q1', 'q2' or 'q3'"); else false. */
bool grammar_suggest(const fb_grammar_book *book, const fb_words *w, int n, const char *materials,
                     char *out, size_t len);

/* Reads the words of w (the command's name first) as its grammar into out (args.h): of the
 * readings that take every word (a number takes a unit word after it if it can), the one that
 * takes the most words as keywords ("material list" is the list, not a material "list"), the
 * first such; its slots checked as their types say (a number's unit has its dimension, a joint
 * is 1..3) and numbers of a dimension made SI. A knob, material or `number` is the command's
 * to check. If no reading takes the line, -1 with out->count < 0, *bad the first word none
 * takes (w->count when the line stops short) and a message saying so; if a slot's word is not
 * of its type, -1 with *bad that word and the message. */
int grammar_parse(const fb_grammar_book *book, const fb_words *w, fb_args *out, int *bad,
                  fb_error *err);

/* The usage line: the command's name (if any) and its grammar as people read it. */
void grammar_usage(const char *name, const char *grammar, char *out, size_t len);

/* The dimension of a number type ("power": FB_DIM_POWER); FB_DIM_NONE for any other name. */
fb_dim grammar_type_dim(const char *type);

/* Checks that a grammar reads: brackets balance, types are known, keywords are lower case. */
int grammar_check(const char *grammar, fb_error *err);

#endif
