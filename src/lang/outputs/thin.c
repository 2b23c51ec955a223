/* A column's kept rows are at most 2 + 2 * values, handed over in x order without repeats, so
 * a figure of a run of any length takes a bounded number of points. */
#include "fingerbench/lang/outputs/thin.h"

#include <math.h>
#include <string.h>

void thin_init(fb_thin *t, double x0, double x1, int values, fb_thin_fn keep, void *user)
{
    memset(t, 0, sizeof *t);
    t->x0 = x0;
    t->x1 = x1 > x0 ? x1 : x0 + 1.0;
    t->values = values < THIN_MAX_VALUES ? values : THIN_MAX_VALUES;
    t->column = -1;
    t->keep = keep;
    t->user = user;
}

static long column_of(const fb_thin *t, double x)
{
    double c = floor((x - t->x0) / (t->x1 - t->x0) * THIN_COLUMNS);
    return c < 0.0 ? 0 : c > THIN_COLUMNS ? THIN_COLUMNS : (long)c;
}

void thin_flush(fb_thin *t)
{
    if (t->column < 0)
        return;
    const double *rows[2 + 2 * THIN_MAX_VALUES];
    int n = 0;
    rows[n++] = t->first;
    for (int v = 0; v < t->values; v++) {
        rows[n++] = t->lo[v];
        rows[n++] = t->hi[v];
    }
    rows[n++] = t->last;
    for (int i = 1; i < n; i++) /* insertion sort by x: n is at most 10 */
        for (int j = i; j > 0 && rows[j][0] < rows[j - 1][0]; j--) {
            const double *r = rows[j];
            rows[j] = rows[j - 1];
            rows[j - 1] = r;
        }
    for (int i = 0; i < n; i++)
        if (i == 0 || rows[i][0] != rows[i - 1][0])
            t->keep(rows[i], t->user);
    t->column = -1;
}

void thin_push(fb_thin *t, const double *row)
{
    size_t size = sizeof(double) * (size_t)(1 + t->values);
    long column = column_of(t, row[0]);
    if (column != t->column) {
        thin_flush(t);
        t->column = column;
        memcpy(t->first, row, size);
        for (int v = 0; v < t->values; v++) {
            memcpy(t->lo[v], row, size);
            memcpy(t->hi[v], row, size);
        }
    }
    memcpy(t->last, row, size);
    for (int v = 0; v < t->values; v++) {
        double y = row[1 + v];
        if (y < t->lo[v][1 + v] || isnan(t->lo[v][1 + v]))
            memcpy(t->lo[v], row, size);
        if (y > t->hi[v][1 + v] || isnan(t->hi[v][1 + v]))
            memcpy(t->hi[v], row, size);
    }
}
