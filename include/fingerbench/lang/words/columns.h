/* columns.h - the one table of sample columns: each column's name (as expect, sweep, fit and the
 * plots name it), CSV header, unit, dimension and where it lives in an fb_sample. */
#ifndef FINGERBENCH_COLUMNS_H
#define FINGERBENCH_COLUMNS_H

#include "fingerbench/lang/words/units.h"
#include "fingerbench/model/sample.h"

#include <stdbool.h>
#include <stddef.h>

/* The columns in the order of the CSV trace (README, The model: Outputs): the table's index. */
typedef enum fb_column_id {
    FB_COL_T,
    FB_COL_POWER,
    FB_COL_TEMP,
    FB_COL_FORCE,
    FB_COL_TENDON,
    FB_COL_TAU1,
    FB_COL_TAU2,
    FB_COL_TAU3,
    FB_COL_Q1,
    FB_COL_Q2,
    FB_COL_Q3,
    FB_COL_W1,
    FB_COL_W2,
    FB_COL_W3,
    FB_COL_TIP_X,
    FB_COL_TIP_Y,
    FB_COL_DEFL,
    FB_COL_PIP_X,
    FB_COL_PIP_Y,
    FB_COL_DIP_X,
    FB_COL_DIP_Y,
    FB_COL_STOP1,
    FB_COL_STOP2,
    FB_COL_STOP3,
    FB_COL_CONTACT, /* the objects' columns: in a trace only when objects are set */
    FB_COL_CONTACT1,
    FB_COL_CONTACT2,
    FB_COL_CONTACT3,
    FB_COL_TEMP_C,
    FB_COLUMN_COUNT
} fb_column_id;

typedef enum fb_column_type { FB_COLUMN_DOUBLE, FB_COLUMN_INT } fb_column_type;

/* Which traces have a column: every one; those of a finger with objects (a trace without is
 * what it was before objects existed); those that ask for it (csv FILE with C,..), so the
 * traces of earlier versions keep their bytes. */
typedef enum fb_column_when {
    FB_COLUMN_ALWAYS,
    FB_COLUMN_WITH_OBJECTS,
    FB_COLUMN_ON_REQUEST
} fb_column_when;

typedef struct fb_column {
    const char *name;   /* "q1", "x", "stop1" */
    const char *header; /* in the CSV trace: "q1_deg", "tip_x_mm", "stop1" */
    const char *unit;   /* the unit fb_sample keeps it in, unit_display(dim): "deg", "" */
    fb_dim dim;
    fb_column_type type;
    size_t offset;       /* of the double (or int) in fb_sample */
    fb_column_when when; /* whether a trace has it */
} fb_column;

/* Indexed by fb_column_id. */
const fb_column *columns_table(int *count);
const fb_column *column_of(fb_column_id id);

/* The column of that name, or of that CSV header; -1 if none. */
int column_find(const char *name);
int column_find_header(const char *header);
/* The column a file's header names by either ("q1_deg" or "q1"); -1 if none. */
int column_find_file(const char *name);

/* A column's value in a sample, in the column's unit (deg, mm ...), and in SI. Inline: the CSV
 * writer reads every column of every sample. */
static inline double column_value(const fb_column *c, const fb_sample *s)
{
    const char *at = (const char *)s + c->offset;
    return c->type == FB_COLUMN_INT ? (double)*(const int *)at : *(const double *)at;
}
double column_value_si(const fb_column *c, const fb_sample *s);
/* Stores v (in the column's unit) into the sample; an int column takes it rounded. */
void column_store(const fb_column *c, fb_sample *s, double v);

/* The columns of a trace whose first sample is `first` (NULL: a finger without objects): those
 * it always has, in the table's order, then those of `extra` (ids; a column twice is written
 * once). The count, at most FB_COLUMN_COUNT, into ids. */
int columns_of_trace(const fb_sample *first, const fb_column_id *extra, int extra_count,
                     fb_column_id *ids);

/* "t, power, temp, ..., stop3": the names, for messages and help. */
void columns_list(char *out, size_t outlen);

#endif
