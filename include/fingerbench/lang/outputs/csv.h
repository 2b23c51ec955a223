/* csv.h - writes the sampled trace as CSV: one header line, the columns of README, The model:
 * Outputs first.
 * Write errors (a full disk) are kept and reported once, at close. */
#ifndef FINGERBENCH_CSV_H
#define FINGERBENCH_CSV_H

#include "fingerbench/base/error.h"
#include "fingerbench/lang/words/columns.h"
#include "fingerbench/model/sample.h"

#include <stdbool.h>

typedef struct fb_csv fb_csv;

/* "-" writes to standard output. A path must be a regular file, none, or /dev/null (another
 * device or a FIFO is refused at once); it exists only with `replace`, and is written whole at
 * csv_close, through a temporary file beside it (the umask's mode for a new file, the old one's
 * otherwise). */
fb_csv *csv_open(const char *path, bool replace, fb_error *err);
/* The same for a checked target (a scene's, confined: outfile.h). */
struct fb_outpath;
fb_csv *csv_open_target(const struct fb_outpath *t, bool replace, fb_error *err);
/* The same, with the columns on request named in `extra` after the others. */
fb_csv *csv_open_columns(const struct fb_outpath *t, bool replace, const fb_column_id *extra,
                         int extra_count, fb_error *err);
/* -1, writing nothing, when the row would take the file past its limit. */
int csv_write(fb_csv *csv, const fb_sample *s);
/* The most bytes the file may hold, header included (0: no limit). */
void csv_set_limit(fb_csv *csv, long long bytes);
int csv_close(fb_csv *csv, fb_error *err);

/* The columns of each row, fixed by the first row (the contact ones only if it had objects); 0
 * before it. */
int csv_columns(const fb_csv *csv);
/* Whether its rows have that column (false before the first row). */
bool csv_writes(const fb_csv *csv, fb_column_id id);

/* Bytes written so far, for the size budget. */
long long csv_bytes(const fb_csv *csv);

/* Formats one row of a trace's usual columns (no newline) into out; returns its length. */
int csv_format_row(const fb_sample *s, char *out, int outlen);

/* The same format for some columns (ids; NULL: the table's first `count`), so that any file of
 * samples the program writes reads back as a trace (trace_file.h): their CSV headers, and a row
 * of their values (9 decimals; room for 25 bytes a column). */
int csv_format_header(const fb_column_id *ids, int count, char *out, int outlen);
int csv_format_columns(const fb_sample *s, const fb_column_id *ids, int count, char *out,
                       int outlen);
/* A row of values already in the trace's units (a thinned figure's rows), the same way. */
int csv_format_values(const double *v, int count, char *out, int outlen);

#endif
