#include "fingerbench/lang/outputs/csv.h"

#include "fingerbench/base/numfmt.h"

#include "fingerbench/lang/words/columns.h"
#include "fingerbench/lang/outputs/outfile.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { BUFFER_BYTES = 64 * 1024 };

struct fb_csv {
    FILE *out;
    char buffer[BUFFER_BYTES]; /* stdio's own is a page: a write() every 20 rows */
    int own;
    int write_errno;
    long long bytes, limit; /* limit: 0 for none */
    long rows;
    char path[PATH_MAX + 32];            /* the file named, written at close */
    fb_outfile file;                     /* where the rows go until then */
    fb_column_id extra[FB_COLUMN_COUNT]; /* the columns on request asked for */
    int extra_count;
    fb_column_id ids[FB_COLUMN_COUNT]; /* the columns it writes (columns_of_trace) */
    int count;                         /* fixed by the first row; 0 before it */
};

/* The rows go to a temporary file beside the target until csv_close. */
static int open_beside(fb_csv *csv, const fb_outpath *t, bool replace, fb_error *err)
{
    int fd = outfile_create("csv", t, replace ? NULL : "`csv!` replaces it", &csv->file, err);
    if (fd < 0)
        return -1;
    if (!(csv->out = fdopen(fd, "w"))) {
        int e = errno;
        close(fd);
        outfile_discard(&csv->file);
        return fb_fail(err, "csv %s: %s", t->path, strerror(e));
    }
    csv->own = 1;
    return 0;
}

/* The headers of its columns. The header waits for the first row (NULL: there was none),
 * which says whether the trace has the objects' columns. */
static void write_header(fb_csv *csv, const fb_sample *first)
{
    char header[2048];
    csv->count = columns_of_trace(first, csv->extra, csv->extra_count, csv->ids);
    int n = csv_format_header(csv->ids, csv->count, header, (int)sizeof header);
    if (fprintf(csv->out, "%.*s\n", n, header) < 0)
        csv->write_errno = errno;
    else
        csv->bytes += n + 1;
}

fb_csv *csv_open_target(const fb_outpath *t, bool replace, fb_error *err)
{
    return csv_open_columns(t, replace, NULL, 0, err);
}

fb_csv *csv_open_columns(const fb_outpath *t, bool replace, const fb_column_id *extra,
                         int extra_count, fb_error *err)
{
    fb_csv *csv = calloc(1, sizeof *csv);
    if (!csv) {
        fb_fail(err, "out of memory");
        return NULL;
    }
    snprintf(csv->path, sizeof csv->path, "%s", t->path);
    if (strcmp(t->path, "-") == 0) {
        csv->out = stdout;
    } else if (open_beside(csv, t, replace, err)) {
        free(csv);
        return NULL;
    }
    csv->extra_count = extra_count < FB_COLUMN_COUNT ? extra_count : FB_COLUMN_COUNT;
    if (csv->extra_count > 0)
        memcpy(csv->extra, extra, (size_t)csv->extra_count * sizeof *extra);
    if (csv->own)
        setvbuf(csv->out, csv->buffer, _IOFBF, sizeof csv->buffer);
    return csv;
}

fb_csv *csv_open(const char *path, bool replace, fb_error *err)
{
    fb_outpath t;
    outpath_plain(&t, path);
    return csv_open_target(&t, replace, err);
}

/* Column k of the list, or of the table when there is none. */
static const fb_column *listed(const fb_column_id *ids, int k)
{
    return column_of(ids ? ids[k] : (fb_column_id)k);
}

int csv_format_header(const fb_column_id *ids, int count, char *out, int outlen)
{
    int used = 0;
    out[0] = '\0';
    for (int k = 0; k < count && used < outlen; k++)
        used += snprintf(out + used, (size_t)(outlen - used), "%s%s", k ? "," : "",
                         listed(ids, k)->header);
    return used < outlen ? used : outlen - 1;
}

int csv_format_values(const double *v, int count, char *out, int outlen)
{
    if (outlen < count * 25)
        return snprintf(out, (size_t)outlen, "row buffer too small");
    char *p = out;
    for (int k = 0; k < count; k++) {
        p = numfmt_trace(p, v[k]);
        *p++ = k + 1 < count ? ',' : '\0';
    }
    return (int)(p - out - 1);
}

int csv_format_columns(const fb_sample *s, const fb_column_id *ids, int count, char *out,
                       int outlen)
{
    double v[FB_COLUMN_COUNT];
    if (count > FB_COLUMN_COUNT)
        return snprintf(out, (size_t)outlen, "more columns than the table has");
    for (int k = 0; k < count; k++)
        v[k] = column_value(listed(ids, k), s);
    return csv_format_values(v, count, out, outlen);
}

int csv_format_row(const fb_sample *s, char *out, int outlen)
{
    fb_column_id ids[FB_COLUMN_COUNT];
    return csv_format_columns(s, ids, columns_of_trace(s, NULL, 0, ids), out, outlen);
}

int csv_write(fb_csv *csv, const fb_sample *s)
{
    if (!csv->count)
        write_header(csv, s);
    char row[1024 + 25 * FB_COLUMN_COUNT];
    int n = csv_format_columns(s, csv->ids, csv->count, row, (int)sizeof row - 1);
    row[n++] = '\n';
    if (csv->limit > 0 && csv->bytes + n > csv->limit)
        return -1;
    if (csv->write_errno == 0 && fwrite(row, 1, (size_t)n, csv->out) != (size_t)n)
        csv->write_errno = errno ? errno : EIO;
    csv->bytes += n;
    csv->rows++;
    return 0;
}

void csv_set_limit(fb_csv *csv, long long bytes)
{
    csv->limit = bytes;
}

int csv_columns(const fb_csv *csv)
{
    return csv->count;
}

bool csv_writes(const fb_csv *csv, fb_column_id id)
{
    for (int k = 0; k < csv->count; k++)
        if (csv->ids[k] == id)
            return true;
    return false;
}

long long csv_bytes(const fb_csv *csv)
{
    return csv->bytes;
}

int csv_close(fb_csv *csv, fb_error *err)
{
    if (!csv)
        return 0;
    if (!csv->count)
        write_header(csv, NULL);
    int e = csv->write_errno;
    if (fflush(csv->out) != 0 && e == 0)
        e = errno;
    if (csv->own && fclose(csv->out) != 0 && e == 0)
        e = errno;
    /* Whole rows only reach the file, and all at once: another run's trace never mixes in. */
    /* A trace of no run (refused, or failed before a step: at most the row of where it began)
     * leaves a file it would replace alone. */
    if (csv->own && e == 0 && csv->rows <= 1 && csv->file.replaces)
        outfile_discard(&csv->file);
    if (csv->own && e == 0 && outfile_commit(&csv->file) != 0)
        e = errno;
    if (csv->own && e)
        outfile_discard(&csv->file);
    char path[sizeof csv->path];
    snprintf(path, sizeof path, "%s", csv->path);
    bool own = csv->own;
    free(csv);
    if (e && own)
        return fb_fail(err, "csv %s: %s: nothing was written (a file there is kept)", path,
                       strerror(e));
    if (e)
        return fb_fail(err, "csv %s: %s: the trace is incomplete", path, strerror(e));
    return 0;
}
