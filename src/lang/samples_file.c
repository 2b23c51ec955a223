#include "fingerbench/lang/samples_file.h"

#include "fingerbench/base/textfile.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { SAMPLE_LINE_MAX = 256 };

/* Reads one decimal number (no hex, nan or inf) and the separator after it. */
static int take_number(char **cursor, double *value)
{
    char *s = *cursor;
    while (*s == ' ' || *s == '\t')
        s++;
    if (!((*s >= '0' && *s <= '9') || *s == '-' || *s == '+' || *s == '.'))
        return -1;
    errno = 0;
    char *end = NULL;
    *value = strtod(s, &end);
    /* strtod would also take hex, inf and nan: the span it read must be decimal only. */
    if (end == s || errno == ERANGE || !isfinite(*value) ||
        (size_t)(end - s) != strspn(s, "0123456789.eE+-"))
        return -1;
    while (*end == ' ' || *end == '\t')
        end++;
    if (*end == ',')
        end++;
    *cursor = end;
    return 0;
}

static int parse_row(char *line, double *t, double *v)
{
    char *cursor = line;
    if (take_number(&cursor, t) || take_number(&cursor, v))
        return -1;
    while (*cursor == ' ' || *cursor == '\t')
        cursor++;
    return *cursor == '\0' || *cursor == '#' ? 0 : -1;
}

static int is_blank_or_comment(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return *s == '\0' || *s == '#';
}

int samples_file_read(const char *path, fb_cancel_flag *cancel, fb_schedule *out, fb_error *err)
{
    fb_text text;
    if (text_load(path, SAMPLE_LINE_MAX, &text, err))
        return -1;
    double *t = malloc(sizeof(double) * (size_t)(text.count + 1));
    double *v = malloc(sizeof(double) * (size_t)(text.count + 1));
    int n = 0, rc = 0, header_seen = 0;
    if (!t || !v)
        rc = fb_fail(err, "%s: out of memory", path);
    for (int i = 0; rc == 0 && i < text.count; i++) {
        if (cancel_raised(cancel)) {
            rc = fb_fail(err, "%s:%d: reading it was cancelled", path, i + 1);
            break;
        }
        if (is_blank_or_comment(text.lines[i]))
            continue;
        if (parse_row(text.lines[i], &t[n], &v[n]) == 0) {
            n++;
            continue;
        }
        if (n == 0 && !header_seen) {
            header_seen = 1;
            continue;
        }
        rc = fb_fail(err, "%s:%d: expected two numbers, time (s) and value", path, i + 1);
    }
    if (rc == 0 && schedule_samples(out, t, v, n, err) != 0) {
        fb_error_prefix(err, "%s: ", path);
        rc = -1;
    }
    if (rc == 0)
        snprintf(out->path, sizeof out->path, "%s", path);
    free(t);
    free(v);
    text_free(&text);
    return rc;
}
