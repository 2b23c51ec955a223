/* A samples file is read by the CSV reader with blanks as separators too, two fields a row. */
#include "fingerbench/lang/outputs/samples_file.h"

#include "fingerbench/base/csvread.h"
#include "fingerbench/model/schedule.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* The rows into t and v (room for one a line of the file); a first row that is not a number is
 * the header. Stops when `cancel` is raised. */
static int read_points(fb_csv_reader *r, fb_cancel_flag *cancel, double *t, double *v, int *n,
                       fb_error *err)
{
    int got = 0;
    r->width = 2;
    while ((got = csvread_row(r, err)) > 0) {
        if (cancel_raised(cancel))
            return fb_fail(err, "%s:%d: reading it was cancelled", r->path, r->line);
        if (*n == 0 && !r->named && !csvread_is_number(r->field[0])) {
            if (csvread_take_header(r, err))
                return -1;
            continue;
        }
        double prev = *n ? t[*n - 1] : -INFINITY;
        if (csvread_time(r, 0, FB_MAX_RUN_S, prev, &t[*n], err) ||
            csvread_number(r, 1, &v[*n], err))
            return -1;
        (*n)++;
    }
    return got;
}

int samples_file_read(const char *path, fb_cancel_flag *cancel, fb_schedule *out, fb_error *err)
{
    fb_csv_reader r;
    if (csvread_open(&r, path, FB_CSV_BLANKS, err))
        return -1;
    double *t = malloc(sizeof(double) * (size_t)(r.text.count + 1));
    double *v = malloc(sizeof(double) * (size_t)(r.text.count + 1));
    int n = 0;
    int rc =
        t && v ? read_points(&r, cancel, t, v, &n, err) : fb_fail(err, "%s: out of memory", path);
    if (rc == 0 && schedule_samples(out, t, v, n, err) != 0) {
        fb_error_prefix(err, "%s: ", path);
        rc = -1;
    }
    if (rc == 0)
        snprintf(out->path, sizeof out->path, "%s", path);
    free(t);
    free(v);
    csvread_close(&r);
    return rc;
}
