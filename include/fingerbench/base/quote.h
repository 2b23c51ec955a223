/* quote.h - text a scene controls, written into files that are programs (gnuplot scripts,
 * OpenSCAD sources): each language's own quoting, and a refusal for what it cannot quote. */
#ifndef FINGERBENCH_QUOTE_H
#define FINGERBENCH_QUOTE_H

#include "fingerbench/base/error.h"

#include <stddef.h>

/* `text` as a gnuplot single-quoted string, each ' doubled: gnuplot reads it back as `text`
 * and expands nothing in it. A control character (a newline would end the command), a
 * backquote or '@' (command and macro substitution, which older gnuplots do inside quotes too)
 * or invalid UTF-8 is refused (-1 and a message naming it), as is a result over outlen. */
int quote_gnuplot(const char *text, char *out, size_t outlen, fb_error *err);

/* A file name for a gnuplot script, quoted as above: a relative one is written as ./NAME, so
 * that it never starts with '<' or '|', which gnuplot takes for a command to run. */
int quote_gnuplot_file(const char *name, char *out, size_t outlen, fb_error *err);

/* 0 when `name`, a script's name without its folder, can be given as it is to `gnuplot NAME`:
 * not starting with '<' (gnuplot runs the rest as a command), '|', '-' (an option) or a blank;
 * else -1 and a message. */
int quote_check_gnuplot_script(const char *name, fb_error *err);

/* 0 when `text` can stand inside a line comment (OpenSCAD's //, the name on STL's `solid`
 * line) without ending it: valid UTF-8 and no control character; else -1 and a message. */
int quote_check_comment(const char *text, fb_error *err);

#endif
