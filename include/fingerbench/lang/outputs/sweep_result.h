/* sweep_result.h - a sweep's rows as numbers (its parameters, material and columns, SI), kept by
 * the session after a sweep for `plot sweep`, and drawn as a chart: a line per material or value
 * of the second parameter, the column against the first parameter. */
#ifndef FINGERBENCH_SWEEP_RESULT_H
#define FINGERBENCH_SWEEP_RESULT_H

#include "fingerbench/base/error.h"
#include "fingerbench/lang/outputs/chart.h"
#include "fingerbench/lang/words/units.h"
#include "fingerbench/model/materials.h"

enum { SWEEP_KEPT_ROWS = 20000, SWEEP_MAX_COLUMNS = 32, SWEEP_MAX_MATERIALS = 16 };

typedef struct fb_sweep_result {
    int axis_count; /* 1, or 2 for a grid */
    char axis_name[2][32];
    fb_dim axis_dim[2];
    int material_count; /* of the `material a,b` list, or 1: the material it ran with */
    char materials[SWEEP_MAX_MATERIALS][FB_MATERIAL_NAME_LEN];
    int column_count;
    char column_name[SWEEP_MAX_COLUMNS][48]; /* "peak_q1" */
    fb_dim column_dim[SWEEP_MAX_COLUMNS];
    long total;      /* cases in the sweep */
    long count, cap; /* rows kept: the first SWEEP_KEPT_ROWS */
    double *row;     /* per row: the two parameters, the material's index, then the columns */
    long serial;     /* the session's count of sweeps kept: tells a new result from the last */
} fb_sweep_result;

void sweep_result_free(fb_sweep_result *r);
/* A copy, or NULL when out of memory. */
fb_sweep_result *sweep_result_copy(const fb_sweep_result *r);

/* Appends a case's row (beyond SWEEP_KEPT_ROWS it is not kept); -1 when out of memory. */
int sweep_result_add(fb_sweep_result *r, const double param[2], int material, const double *cells);

/* The column named "peak_q1" (or "peak_q1_deg", as the table heads it), or -1. */
int sweep_result_column(const fb_sweep_result *r, const char *name);

/* "thickness_mm" .. : the columns' names for messages. */
void sweep_result_list_columns(const fb_sweep_result *r, char *out, size_t len);

/* The chart of a column (display units): at most CHART_INKS lines, each named in the legend. */
int sweep_result_chart(const fb_sweep_result *r, int column, fb_chart *out, fb_error *err);

#endif
