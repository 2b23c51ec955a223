/* trace_file.h - reads a trace CSV back into samples: one this program wrote, or any with a t_s
 * column and some of its column names (q1_deg, defl_mm ...); the columns it lacks stay 0. */
#ifndef FINGERBENCH_TRACE_FILE_H
#define FINGERBENCH_TRACE_FILE_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/error.h"
#include "fingerbench/model/sample.h"

#include <stdbool.h>

typedef struct fb_trace {
    fb_sample *samples; /* times rising */
    long count;
    unsigned long present; /* a bit per known column found in the header */
} fb_trace;

/* A file, like every file a scene reads, is at most FB_TEXT_MAX_BYTES; its rows are at most
 * this many (about 120 MB of samples; 5000 s at 100 Hz). */
enum { FB_TRACE_MAX_ROWS = 500000 };

/* The whole file, or -1 with "PATH:LINE: what" (not a regular file, too large, no t_s, a bad
 * number, `cancel` raised: checked at every row). */
int trace_file_read(const char *path, fb_cancel_flag *cancel, fb_trace *out, fb_error *err);
void trace_free(fb_trace *t);

/* Whether the file had this column ("q1_deg", "tip_x_mm"). */
bool trace_has(const fb_trace *t, const char *header);

#endif
