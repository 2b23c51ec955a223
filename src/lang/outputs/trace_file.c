/* The header names the columns, each by its CSV header or its name (q1_deg or q1); each one of
 * the column table fills its field of fb_sample, in the units the trace is written in (deg, mm,
 * as fb_sample keeps them). Other columns are carried along unread. */
#include "fingerbench/lang/outputs/trace_file.h"

#include "fingerbench/base/csvread.h"
#include "fingerbench/lang/words/columns.h"
#include "fingerbench/model/schedule.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* which[i]: the column of field i, or -1; a column named twice ("q1" and "q1_deg") is refused. */
static int read_header(fb_csv_reader *r, int *which, fb_trace *t, fb_error *err)
{
    if (csvread_header(r, err))
        return -1;
    for (int i = 0; i < r->width; i++) {
        which[i] = column_find_file(r->name[i]);
        for (int j = 0; which[i] >= 0 && j < i; j++)
            if (which[j] == which[i])
                return csvread_fail(r, err, "%s and %s are the same column", r->name[j],
                                    r->name[i]);
        if (which[i] >= 0)
            t->present |= 1UL << which[i];
    }
    if (!(t->present & 1UL))
        return csvread_fail(r, err, "no t_s column (is it a trace this program wrote?)");
    if (t->present == 1UL)
        return csvread_fail(r, err, "no column of a trace besides t_s (q1_deg, force_N ...)");
    return 0;
}

static int grow(fb_trace *t, long *cap)
{
    if (t->count < *cap)
        return 0;
    long grown_cap = *cap ? *cap * 2 : 4096;
    fb_sample *grown = realloc(t->samples, sizeof *grown * (size_t)grown_cap);
    if (!grown)
        return -1;
    t->samples = grown;
    *cap = grown_cap;
    return 0;
}

static int add_row(const fb_csv_reader *r, const int *which, fb_trace *t, fb_error *err)
{
    fb_sample *s = &t->samples[t->count];
    double prev = t->count ? t->samples[t->count - 1].t : -INFINITY;
    memset(s, 0, sizeof *s);
    s->objects = (t->present >> FB_COL_CONTACT) & 1UL; /* a trace of a finger with objects */
    for (int i = 0; i < r->width; i++) {
        double v = 0.0;
        if (which[i] == FB_COL_T && csvread_time(r, i, FB_MAX_RUN_S, prev, &v, err))
            return -1;
        if (which[i] > FB_COL_T && csvread_number(r, i, &v, err))
            return -1;
        if (!(fabs(v) <= FB_TRACE_MAX_VALUE))
            return csvread_fail(r, err, "%s: %g is beyond +-%g, no value a trace holds", r->name[i],
                                v, FB_TRACE_MAX_VALUE);
        if (which[i] >= 0)
            column_store(column_of((fb_column_id)which[i]), s, v);
    }
    t->count++;
    return 0;
}

static int read_rows(fb_csv_reader *r, fb_cancel_flag *cancel, fb_trace *t, fb_error *err)
{
    int which[FB_CSV_MAX_FIELDS], got = 0;
    long cap = 0;
    if (read_header(r, which, t, err))
        return -1;
    while ((got = csvread_row(r, err)) > 0) {
        if (cancel_raised(cancel))
            return fb_fail(err, "%s:%d: reading it was cancelled", r->path, r->line);
        if (t->count == FB_TRACE_MAX_ROWS)
            return fb_fail(err, "%s:%d: more than %d rows", r->path, r->line, FB_TRACE_MAX_ROWS);
        if (grow(t, &cap))
            return fb_fail(err, "%s: out of memory", r->path);
        if (add_row(r, which, t, err))
            return -1;
    }
    return got;
}

int trace_file_read(const char *path, fb_cancel_flag *cancel, fb_trace *out, fb_error *err)
{
    memset(out, 0, sizeof *out);
    fb_csv_reader r;
    if (csvread_open(&r, path, FB_CSV_COMMAS, err))
        return -1;
    int rc = read_rows(&r, cancel, out, err);
    csvread_close(&r);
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
