/* textfile.h - reads a text file into lines, safely: regular files only, bounded size and line
 * length, no NUL bytes; a UTF-8 BOM and CRLF line ends are accepted. */
#ifndef FINGERBENCH_TEXTFILE_H
#define FINGERBENCH_TEXTFILE_H

#include "fingerbench/base/error.h"

/* Every file a scene reads is bounded so: its lines' index takes at most 32 MB. */
enum { FB_TEXT_MAX_BYTES = 64 * 1024 * 1024, FB_TEXT_MAX_LINES = 4 * 1024 * 1024 };

typedef struct fb_text {
    char *data; /* the whole file, with each line end replaced by '\0' */
    char **lines;
    int count;
} fb_text;

/* Loads `path`; errors say which file and what is wrong with it (and at which line). */
int text_load(const char *path, int max_line, fb_text *out, fb_error *err);

/* Reads all of a stream (a pipe, a terminal) into one string, bounded as a file is; errors
 * name it by `name`. */
int text_read_stream(int fd, const char *name, char **out, fb_error *err);

/* Splits an in-memory string the same way (for the embedded default scene and -c); its
 * messages start "LINE: ", for the caller to put the name before. */
int text_from_string(const char *s, int max_line, fb_text *out, fb_error *err);

void text_free(fb_text *t);

#endif
