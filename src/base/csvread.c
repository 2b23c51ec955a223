/* Rows are split in place in the loaded text: a field is a pointer into it, valid until
 * csvread_close. Blanks around a field are not part of it. */
#include "fingerbench/base/csvread.h"

#include "fingerbench/base/strutil.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int csvread_open(fb_csv_reader *r, const char *path, int flags, fb_error *err)
{
    memset(r, 0, sizeof *r);
    snprintf(r->path, sizeof r->path, "%s", path);
    r->flags = flags;
    return text_load(path, FB_CSV_MAX_LINE, &r->text, err);
}

void csvread_close(fb_csv_reader *r)
{
    text_free(&r->text);
    r->count = r->named = 0;
}

int csvread_fail(const fb_csv_reader *r, fb_error *err, const char *fmt, ...)
{
    char what[FB_ERROR_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return fb_fail(err, "%s:%d: %s", r->path, r->line, what);
}

void csvread_field_name(const fb_csv_reader *r, int i, char *out, size_t len)
{
    char name[96];
    if (i >= r->named) {
        snprintf(out, len, "field %d", i + 1);
        return;
    }
    str_printable(r->name[i], name, sizeof name);
    snprintf(out, len, "field %d (%s)", i + 1, name);
}

static bool is_blank(char c)
{
    return c == ' ' || c == '\t';
}

/* A field's own text: blanks around it and the quotes around all of it dropped. */
static int clean_field(fb_csv_reader *r, char *start, char *end, fb_error *err)
{
    int i = r->count;
    while (end > start && is_blank(end[-1]))
        end--;
    *end = '\0';
    size_t n = (size_t)(end - start);
    if (n >= 2 && start[0] == '"' && start[n - 1] == '"') {
        start[n - 1] = '\0';
        start++;
    }
    const char *bad = str_unprintable(start);
    if (!start[0])
        return csvread_fail(r, err, "field %d is empty", i + 1);
    if (bad)
        return csvread_fail(r, err,
                            "field %d holds the byte 0x%02X (a control byte or invalid "
                            "UTF-8)",
                            i + 1, (unsigned char)*bad);
    if (strchr(start, '"'))
        return csvread_fail(r, err, "field %d holds a quote: quoted commas and quotes are not read",
                            i + 1);
    r->field[r->count++] = start;
    return 0;
}

/* Splits the line at its separators into r->field. */
static int split(fb_csv_reader *r, char *line, fb_error *err)
{
    bool blanks = r->flags & FB_CSV_BLANKS;
    const char *ends = blanks ? ", \t#" : ",";
    r->count = 0;
    for (char *p = line;;) {
        p += strspn(p, " \t");
        char *start = p;
        p += strcspn(p, ends);
        char *end = p;
        if (blanks)
            p += strspn(p, " \t");
        char sep = *p;
        if (r->count == FB_CSV_MAX_FIELDS)
            return csvread_fail(r, err, "more than %d fields", FB_CSV_MAX_FIELDS);
        if (clean_field(r, start, end, err))
            return -1;
        if (sep == '\0' || sep == '#')
            return 0;
        p += sep == ',';
    }
}

static bool is_comment_or_blank(const char *line)
{
    line += strspn(line, " \t");
    return *line == '\0' || *line == '#';
}

int csvread_row(fb_csv_reader *r, fb_error *err)
{
    while (r->next < r->text.count && is_comment_or_blank(r->text.lines[r->next]))
        r->next++;
    if (r->next == r->text.count)
        return 0;
    r->line = r->next + 1;
    if (split(r, r->text.lines[r->next++], err))
        return -1;
    if (r->width == 0)
        r->width = r->count;
    if (r->count != r->width)
        return csvread_fail(r, err, "%d field%s where %s %d", r->count, r->count == 1 ? "" : "s",
                            r->named ? "the header has" : "each row has", r->width);
    return 1;
}

int csvread_take_header(fb_csv_reader *r, fb_error *err)
{
    for (int i = 0; i < r->count; i++)
        for (int j = 0; j < i; j++)
            if (strcmp(r->field[i], r->field[j]) == 0) {
                char name[96];
                str_printable(r->field[i], name, sizeof name);
                return csvread_fail(r, err, "fields %d and %d are both named '%s'", j + 1, i + 1,
                                    name);
            }
    memcpy(r->name, r->field, sizeof r->name[0] * (size_t)r->count);
    r->named = r->count;
    return 0;
}

int csvread_header(fb_csv_reader *r, fb_error *err)
{
    int got = csvread_row(r, err);
    if (got == 0)
        return fb_fail(err, "%s: no header line: the file has no rows", r->path);
    return got < 0 ? -1 : csvread_take_header(r, err);
}

/* The digits of a decimal: sign, digits with at most one point, and an exponent. */
int csvread_is_number(const char *s)
{
    const char *digits = "0123456789";
    s += *s == '+' || *s == '-';
    size_t whole = strspn(s, digits);
    s += whole;
    size_t frac = 0;
    if (*s == '.') {
        frac = strspn(++s, digits);
        s += frac;
    }
    if (whole + frac == 0)
        return 0;
    if (*s == 'e' || *s == 'E') {
        s++;
        s += *s == '+' || *s == '-';
        size_t exponent = strspn(s, digits);
        if (exponent == 0)
            return 0;
        s += exponent;
    }
    return *s == '\0';
}

int csvread_number(const fb_csv_reader *r, int i, double *out, fb_error *err)
{
    const char *s = r->field[i];
    char name[128], text[64];
    if (csvread_is_number(s)) {
        *out = strtod(s, NULL);
        if (isfinite(*out))
            return 0;
    }
    csvread_field_name(r, i, name, sizeof name);
    str_printable(s, text, sizeof text);
    return csvread_is_number(s)
               ? csvread_fail(r, err, "%s: %s is beyond the largest number", name, text)
               : csvread_fail(r, err, "%s: '%s' is not a plain decimal number", name, text);
}

int csvread_time(const fb_csv_reader *r, int i, double max, double prev, double *out, fb_error *err)
{
    if (csvread_number(r, i, out, err))
        return -1;
    char name[128];
    csvread_field_name(r, i, name, sizeof name);
    if (!(fabs(*out) <= max))
        return csvread_fail(r, err, "%s: time %g s is beyond +-%g s, the longest run", name, *out,
                            max);
    if (!(*out > prev))
        return csvread_fail(r, err, "%s: time %g s is not after the previous %g s", name, *out,
                            prev);
    return 0;
}
