/* The header names the columns; each one of the column table fills its field of fb_sample, in
 * the units the trace is written in (deg, mm, as fb_sample keeps them). */
#include "fingerbench/lang/trace_file.h"

#include "fingerbench/base/textfile.h"
#include "fingerbench/lang/columns.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { MAX_FIELDS = 64 };

/* which[i]: the field of column i, or -1. */
static int read_header(char *line, int *which, unsigned long *present)
{
    line[strcspn(line, "\r\n")] = '\0';
    int n = 0;
    for (char *save = NULL, *name = strtok_r(line, ",", &save); name && n < MAX_FIELDS;
         name = strtok_r(NULL, ",", &save)) {
        which[n] = column_find_header(name);
        if (which[n] >= 0)
            *present |= 1UL << which[n];
        n++;
    }
    return n;
}

static int add_row(fb_trace *t, long *cap, char *line, const int *which, int n)
{
    if (t->count == *cap) {
        long grown_cap = *cap ? *cap * 2 : 4096;
        fb_sample *grown = realloc(t->samples, sizeof *grown * (size_t)grown_cap);
        if (!grown)
            return -1;
        t->samples = grown;
        *cap = grown_cap;
    }
    int count = 0;
    const fb_column *cols = columns_table(&count);
    fb_sample *s = &t->samples[t->count];
    memset(s, 0, sizeof *s);
    char *p = line;
    for (int i = 0; i < n && p; i++) {
        char *end = NULL;
        errno = 0;
        double v = strtod(p, &end);
        if (which[i] >= 0) {
            if (end == p || errno != 0 || !isfinite(v))
                return 1;
            column_store(&cols[which[i]], s, v);
        }
        p = strchr(p, ',');
        p = p ? p + 1 : NULL;
    }
    if (t->count > 0 && !(s->t > t->samples[t->count - 1].t))
        return 2;
    t->count++;
    return 0;
}

static int read_rows(FILE *in, const char *path, fb_cancel_flag *cancel, fb_trace *t, fb_error *err)
{
    char *line = NULL;
    size_t len = 0;
    int which[MAX_FIELDS], n = 0, rc = 0;
    long lineno = 0, cap = 0;
    while (rc == 0 && getline(&line, &len, in) >= 0) {
        lineno++;
        if (line[0] == '#' || line[strspn(line, " \t\r\n")] == '\0')
            continue;
        if (n == 0) {
            n = read_header(line, which, &t->present);
            if (!(t->present & 1UL))
                rc = fb_fail(err, "%s:%ld: no t_s column (is it a trace this program wrote?)", path,
                             lineno);
            continue;
        }
        if (cancel_raised(cancel)) {
            rc = fb_fail(err, "%s:%ld: reading it was cancelled", path, lineno);
            break;
        }
        if (t->count == FB_TRACE_MAX_ROWS) {
            rc = fb_fail(err, "%s:%ld: more than %d rows", path, lineno, FB_TRACE_MAX_ROWS);
            break;
        }
        int bad = add_row(t, &cap, line, which, n);
        if (bad < 0)
            rc = fb_fail(err, "%s: out of memory", path);
        else if (bad)
            rc = fb_fail(err, "%s:%ld: %s", path, lineno,
                         bad == 1 ? "not a number where one belongs" : "times must rise");
    }
    free(line);
    return rc;
}

/* Opened without blocking, as a FIFO would hang the open, and checked before a byte is read. */
static FILE *open_trace(const char *path, fb_error *err)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        fb_fail(err, "%s: %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    FILE *in = NULL;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
        fb_fail(err, "%s: not a regular file", path);
    else if (st.st_size > FB_TEXT_MAX_BYTES)
        fb_fail(err, "%s: larger than %d MB", path, FB_TEXT_MAX_BYTES >> 20);
    else if (!(in = fdopen(fd, "r")))
        fb_fail(err, "%s: %s", path, strerror(errno));
    if (!in)
        close(fd);
    return in;
}

int trace_file_read(const char *path, fb_cancel_flag *cancel, fb_trace *out, fb_error *err)
{
    memset(out, 0, sizeof *out);
    FILE *in = open_trace(path, err);
    if (!in)
        return -1;
    int rc = read_rows(in, path, cancel, out, err);
    fclose(in);
    if (rc == 0 && out->count < 2)
        rc = fb_fail(err, "%s: fewer than two rows of data", path);
    if (rc)
        trace_free(out);
    return rc;
}

void trace_free(fb_trace *t)
{
    free(t->samples);
    memset(t, 0, sizeof *t);
}

bool trace_has(const fb_trace *t, const char *header)
{
    int k = column_find_header(header);
    return k >= 0 && (t->present & (1UL << k));
}
