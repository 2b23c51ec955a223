/* csvread.h - reads a CSV file row by row and refuses, with PATH:LINE, what it cannot trust:
 * empty fields, rows shorter or longer than the first, control bytes, repeated header names,
 * numbers that are not plain finite decimals, times that do not rise. It knows no columns. */
#ifndef FINGERBENCH_CSVREAD_H
#define FINGERBENCH_CSVREAD_H

#include "fingerbench/base/error.h"
#include "fingerbench/base/textfile.h"

#include <limits.h>
#include <stddef.h>

enum { FB_CSV_MAX_FIELDS = 256, FB_CSV_MAX_LINE = 1 << 16 };

typedef enum fb_csv_flags {
    FB_CSV_COMMAS = 0, /* fields end at a comma; '#' at a line's start makes it a comment */
    FB_CSV_BLANKS = 1  /* spaces and tabs separate too, and '#' starts a comment anywhere */
} fb_csv_flags;

typedef struct fb_csv_reader {
    fb_text text; /* the whole file, as textfile.h reads it (size, NUL, BOM, CRLF) */
    char path[PATH_MAX];
    int flags;
    int next;  /* the line of text to read next, from 0 */
    int line;  /* the current row's line number, from 1 */
    int width; /* how many fields every row has: the first row's, unless set before it */
    int count; /* fields in the current row */
    char *field[FB_CSV_MAX_FIELDS];
    char *name[FB_CSV_MAX_FIELDS]; /* the header's fields, once one is taken */
    int named;                     /* how many names */
} fb_csv_reader;

/* Loads the file whole; its errors are textfile.h's. */
int csvread_open(fb_csv_reader *r, const char *path, int flags, fb_error *err);
void csvread_close(fb_csv_reader *r);

/* The next row that is not blank or a comment, split into r->field: 1, or 0 at the end of the
 * file, or -1 (a row of the wrong width, an empty field, a control byte or invalid UTF-8, a
 * quote other than around a whole field; quotes around one are dropped). */
int csvread_row(fb_csv_reader *r, fb_error *err);

/* The row just read is the header: its names must differ. csvread_header reads it first, and
 * says so if the file has no rows at all. */
int csvread_take_header(fb_csv_reader *r, fb_error *err);
int csvread_header(fb_csv_reader *r, fb_error *err);

/* Field i as a number: plain decimal ("-1.5", "2e-3"; not "0x10", "inf", "nan", "1,5") and
 * finite. */
int csvread_number(const fb_csv_reader *r, int i, double *out, fb_error *err);
int csvread_is_number(const char *text);

/* Field i as a time in s: a number within +-max, after `prev` (-INFINITY for the first row). */
int csvread_time(const fb_csv_reader *r, int i, double max, double prev, double *out,
                 fb_error *err);

/* "PATH:LINE: " and the message, for the caller's own checks of the current row. */
int csvread_fail(const fb_csv_reader *r, fb_error *err, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* "field 3 (q1_deg)", or "field 3" before a header: how messages name field i. */
void csvread_field_name(const fb_csv_reader *r, int i, char *out, size_t len);

#endif
