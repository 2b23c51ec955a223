/* trace_file.h - reads a trace CSV back into samples: one this program wrote, or any with a t_s
 * column and some of its columns, by header or name (q1_deg or q1 ...); those it lacks stay 0. */
#ifndef FINGERBENCH_TRACE_FILE_H
#define FINGERBENCH_TRACE_FILE_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/error.h"
#include "fingerbench/model/sample.h"

#include <stdbool.h>

/* The largest value a trace's column may hold, in its unit: a file beyond it is no trace. */
#define FB_TRACE_MAX_VALUE 1e15

typedef struct fb_trace {
    fb_sample *samples; /* times rising */
    long count;
    unsigned long present; /* a bit per known column found in the header */
} fb_trace;

/* A file, like every file a scene reads, is at most FB_TEXT_MAX_BYTES; its rows are at most
 * this many (about 120 MB of samples; 5000 s at 100 Hz). */
enum { FB_TRACE_MAX_ROWS = 500000 };

/* The whole file, or -1 with "PATH:LINE: what": all csvread.h refuses, no t_s or no other
 * column of the trace, one named twice, times beyond the longest run, values beyond
 * FB_TRACE_MAX_VALUE, more than FB_TRACE_MAX_ROWS rows, `cancel` raised (checked at every row). */
int trace_file_read(const char *path, fb_cancel_flag *cancel, fb_trace *out, fb_error *err);
void trace_free(fb_trace *t);

/* Whether the file had this column ("q1_deg", "tip_x_mm"). */
bool trace_has(const fb_trace *t, const char *header);

#endif
