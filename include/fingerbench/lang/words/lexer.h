/* lexer.h - splits one command line into words, remembering each word's column for errors.
 * '#' starts a comment; "double quotes" keep spaces in a word (for paths), \" inside them a quote.
 */
#ifndef FINGERBENCH_LEXER_H
#define FINGERBENCH_LEXER_H

#include "fingerbench/base/error.h"

enum { FB_MAX_WORDS = 64, FB_MAX_LINE = 4096 };

typedef struct fb_words {
    int count;
    char *word[FB_MAX_WORDS];
    int column[FB_MAX_WORDS]; /* 1-based byte column of the word in the line */
    char storage[FB_MAX_LINE + FB_MAX_WORDS];
} fb_words;

/* Splits `line`; -1 on an unterminated quote, a line break inside quotes, too many words or an
 * over-long line, with the column of the fault in *bad_column. */
int lexer_split(const char *line, fb_words *out, int *bad_column, fb_error *err);

/* Joins words from..count-1 with single spaces into the canonical line that splits back into
 * the same words: a word with anything but letters, digits and _.,+-=/:%@^! is quoted, with
 * \" \\ \$ \` escaped, so no text can leave its quotes or its line (nor run in a shell).
 * -1 if it does not fit or a word holds a line break (out then holds a cut, unusable line). */
int lexer_join(const fb_words *w, int from, char *out, int outlen);

/* The same for one word. */
int lexer_quote(const char *word, char *out, int outlen);

/* Several commands on one line, separated by ';' outside quotes (-c and the workbench's `:`
 * line), made into lines in place, so that every front end reads them the same way. */
void lexer_commands_to_lines(char *text);

#endif
