/* Shard files: "# fingerbench sweep shard K of N: cases A to B of T; sweep ID", then the sweep's
 * CSV header and rows, each prefixed with its case index. The merge reads them (csvread.h) one
 * shard at a time, in shard order, and checks every index, so memory stays that of the largest
 * shard whatever the sweep's size. */
#include "fingerbench/lang/outputs/shard.h"

#include "fingerbench/base/csvread.h"
#include "fingerbench/lang/outputs/outfile.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { MAX_SHARDS = 100000 };

void shard_range(long total, int k, int n, long *first, long *end)
{
    *first = (long)((long long)total * k / n);
    *end = (long)((long long)total * (k + 1) / n);
}

int shard_parse(const char *text, int *k, int *n, fb_error *err)
{
    char tail;
    if (sscanf(text, "%d/%d%c", k, n, &tail) != 2 || *n < 1 || *n > MAX_SHARDS || *k < 0 ||
        *k >= *n)
        return fb_fail(err, "--shard '%s': expected K/N with 0 <= K < N <= %d (e.g. 3/100)", text,
                       MAX_SHARDS);
    return 0;
}

void shard_format_header(char *out, size_t len, int k, int n, long first, long end, long total,
                         uint64_t sweep_id)
{
    snprintf(out, len,
             "# fingerbench sweep shard %d of %d: cases %ld to %ld of %ld; sweep %016" PRIx64, k, n,
             first, end, total, sweep_id);
}

typedef struct shard_file {
    const char *path;
    int k, n;
    long first, end, total;
    uint64_t id;
} shard_file;

/* What the CSV reader refused (its message says "PATH:LINE: what"), said as the merge's. */
static int merge_read(int rc, fb_error *err)
{
    if (rc < 0)
        fb_error_prefix(err, "--merge ");
    return rc;
}

/* Its first line, "# fingerbench sweep shard ...", says which shard it is. */
static int read_shard_header(const char *path, shard_file *f, fb_error *err)
{
    fb_csv_reader r;
    if (merge_read(csvread_open(&r, path, FB_CSV_COMMAS, err), err))
        return -1;
    int ok = r.text.count > 0 &&
             sscanf(r.text.lines[0],
                    "# fingerbench sweep shard %d of %d: cases %ld to %ld of %ld; sweep %" SCNx64,
                    &f->k, &f->n, &f->first, &f->end, &f->total, &f->id) == 6;
    csvread_close(&r);
    f->path = path;
    long first = 0, end = 0;
    if (ok && f->n > 0 && f->k >= 0 && f->k < f->n)
        shard_range(f->total, f->k, f->n, &first, &end);
    if (!ok || f->n <= 0 || first != f->first || end != f->end)
        return fb_fail(err, "--merge %s: not a shard of a sweep (run with --shard K/N)", path);
    return 0;
}

/* Every shard once, all of one sweep; order[k] gets shard k. */
static int check_set(shard_file *files, int count, shard_file **order, fb_error *err)
{
    const shard_file *a = &files[0];
    for (int i = 0; i < count; i++) {
        const shard_file *f = &files[i];
        if (f->n != a->n || f->total != a->total || f->id != a->id)
            return fb_fail(err, "--merge: %s and %s are shards of different sweeps", a->path,
                           f->path);
        if (order[f->k])
            return fb_fail(err, "--merge: shard %d of %d is given twice (%s and %s)", f->k, f->n,
                           order[f->k]->path, f->path);
        order[f->k] = &files[i];
    }
    for (int k = 0; k < a->n; k++)
        if (!order[k])
            return fb_fail(err, "--merge: shard %d of %d is missing", k, a->n);
    return 0;
}

/* Fields from..count of the row, joined by commas again, and a line end. */
static int put_fields(const fb_csv_reader *r, int from, FILE *out)
{
    for (int i = from; i < r->count; i++)
        if (fputs(r->field[i], out) < 0 || fputc(i + 1 < r->count ? ',' : '\n', out) < 0)
            return -1;
    return 0;
}

/* The header after `case`, as the first shard had it (*header NULL: this is the first). */
static int check_header(const fb_csv_reader *r, char **header, FILE *out, fb_error *err)
{
    char *joined = NULL;
    size_t len = 0;
    FILE *text = open_memstream(&joined, &len);
    if (!text || put_fields(r, 0, text) < 0 || fclose(text) != 0) {
        free(joined);
        return fb_fail(err, "--merge: out of memory");
    }
    int rc = 0;
    if (strncmp(joined, "case,", 5) != 0)
        rc = merge_read(csvread_fail(r, err, "no `case` column first: not a shard's header"), err);
    else if (*header && strcmp(*header, joined) != 0)
        rc = fb_fail(err, "--merge %s: its columns differ from the other shards'", r->path);
    else if (!*header && fputs(joined + 5, out) < 0)
        rc = fb_fail(err, "--merge: %s", strerror(errno));
    if (rc == 0 && !*header) {
        *header = joined;
        return 0;
    }
    free(joined);
    return rc;
}

/* A row of case `expected` (before `end`) goes out without its index. */
static int copy_row(const fb_csv_reader *r, long expected, long end, FILE *out, fb_error *err)
{
    char index[32];
    snprintf(index, sizeof index, "%ld", expected);
    if (expected >= end)
        return merge_read(csvread_fail(r, err, "a row after the shard's last case, %ld", end - 1),
                          err);
    if (strcmp(r->field[0], index) != 0)
        return merge_read(csvread_fail(r, err, "expected case %ld here", expected), err);
    return put_fields(r, 1, out) < 0 ? fb_fail(err, "--merge: %s", strerror(errno)) : 0;
}

/* Copies one shard's rows, checking each case index, and its header against the first's. */
static int copy_rows(const shard_file *f, FILE *out, char **header, fb_error *err)
{
    fb_csv_reader r;
    if (merge_read(csvread_open(&r, f->path, FB_CSV_COMMAS, err), err))
        return -1;
    int rc = merge_read(csvread_header(&r, err), err) || check_header(&r, header, out, err);
    int got = 0;
    long expected = f->first;
    while (rc == 0 && (got = merge_read(csvread_row(&r, err), err)) > 0)
        rc = copy_row(&r, expected++, f->end, out, err);
    csvread_close(&r);
    if (rc == 0 && got < 0)
        rc = -1;
    if (rc == 0 && expected != f->end)
        rc = fb_fail(err,
                     "--merge %s: its rows end before case %ld, the shard's end is case %ld: "
                     "it is incomplete",
                     f->path, expected, f->end);
    return rc ? -1 : 0;
}

/* Line n (1-based) of the file, without its newline; false if it has none or it is too long. */
static bool nth_line(const char *path, int n, char *out, int len)
{
    FILE *in = fopen(path, "re");
    bool ok = in != NULL;
    for (int i = 0; ok && i < n; i++)
        ok = fgets(out, len, in) != NULL && strchr(out, '\n');
    if (in)
        fclose(in);
    if (ok)
        out[strcspn(out, "\n")] = '\0';
    return ok;
}

/* OUT is new, the null sink, or this sweep's CSV (merged before): never one of the shards,
 * nor another file that happens to have the name. */
static int check_out(const char *out_path, const shard_file *files, int count, fb_error *err)
{
    struct stat out, in;
    if (outfile_is_null_sink(out_path) || stat(out_path, &out) != 0)
        return 0;
    for (int i = 0; i < count; i++)
        if (stat(files[i].path, &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            return fb_fail(err, "--merge %s: that is the shard %s; nothing was written", out_path,
                           files[i].path);
    char want[8192], have[8192];
    if (!S_ISREG(out.st_mode) || !nth_line(files[0].path, 2, want, sizeof want) ||
        !nth_line(out_path, 1, have, sizeof have) || strncmp(want, "case,", 5) != 0 ||
        strcmp(want + 5, have) != 0)
        return fb_fail(err,
                       "--merge %s: the file exists and is not this sweep's CSV; nothing was "
                       "replaced",
                       out_path);
    return 0;
}

static int write_merged(const char *out_path, shard_file **order, int n, fb_error *err)
{
    fb_outpath target;
    fb_outfile file;
    outpath_plain(&target, out_path);
    int fd = outfile_create("--merge", &target, NULL, &file, err);
    FILE *out = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!out) {
        if (fd >= 0) {
            close(fd);
            outfile_discard(&file);
            fb_fail(err, "--merge %s: %s", out_path, strerror(errno));
        }
        return -1;
    }
    char *header = NULL;
    int rc = 0;
    for (int k = 0; k < n && rc == 0; k++)
        rc = copy_rows(order[k], out, &header, err);
    free(header);
    if ((fflush(out) != 0 || outfile_sync(fileno(out)) != 0) && rc == 0)
        rc = fb_fail(err, "--merge %s: %s", out_path, strerror(errno));
    if (fclose(out) != 0 && rc == 0)
        rc = fb_fail(err, "--merge %s: %s", out_path, strerror(errno));
    if (rc == 0 && outfile_commit(&file) != 0)
        rc = fb_fail(err, "--merge %s: %s", out_path, strerror(errno));
    if (rc)
        outfile_discard(&file);
    return rc;
}

int shard_merge(const char *out_path, const char *const *paths, int count, fb_error *err)
{
    if (count < 1)
        return fb_fail(err, "--merge OUT SHARD...: no shard files given");
    shard_file *files = calloc((size_t)count, sizeof *files);
    shard_file **order = NULL;
    int rc = files ? 0 : fb_fail(err, "--merge: out of memory");
    for (int i = 0; i < count && rc == 0; i++)
        rc = read_shard_header(paths[i], &files[i], err);
    if (rc == 0 && !(order = calloc((size_t)files[0].n, sizeof *order)))
        rc = fb_fail(err, "--merge: out of memory");
    if (rc == 0)
        rc = check_set(files, count, order, err);
    if (rc == 0)
        rc = check_out(out_path, files, count, err);
    if (rc == 0)
        rc = write_merged(out_path, order, files[0].n, err);
    free(order);
    free(files);
    return rc;
}
