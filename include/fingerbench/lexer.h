/* lexer.h - splits one command line into words, remembering each word's column for errors.
 * '#' starts a comment; "double quotes" keep spaces in a word (for paths). */
#ifndef FINGERBENCH_LEXER_H
#define FINGERBENCH_LEXER_H

#include "fingerbench/error.h"

enum { FB_MAX_WORDS = 64, FB_MAX_LINE = 4096 };

typedef struct fb_words {
    int count;
    char *word[FB_MAX_WORDS];
    int column[FB_MAX_WORDS]; /* 1-based byte column of the word in the line */
    char storage[FB_MAX_LINE + FB_MAX_WORDS];
} fb_words;

/* Splits `line`; -1 on an unterminated quote, too many words or an over-long line, with the
 * column of the fault in *bad_column. */
int lexer_split(const char *line, fb_words *out, int *bad_column, fb_error *err);

/* Joins words from..count-1 with single spaces, quoting words that hold spaces. */
void lexer_join(const fb_words *w, int from, char *out, int outlen);

#endif
