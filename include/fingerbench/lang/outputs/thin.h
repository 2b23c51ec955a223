/* thin.h - thins rows of numbers against x to what a figure can show: per column of its width,
 * the first and last row and the rows of each value's lowest and highest, so every peak stays. */
#ifndef FINGERBENCH_THIN_H
#define FINGERBENCH_THIN_H

enum { THIN_MAX_VALUES = 4, THIN_COLUMNS = 1400 }; /* twice a figure's plot width in pixels */

/* A kept row: x and `count` values, in the order pushed. */
typedef void (*fb_thin_fn)(const double *row, void *user);

typedef struct fb_thin {
    double x0, x1;
    int values;
    long column; /* the column being gathered; -1 before the first row */
    double first[1 + THIN_MAX_VALUES], last[1 + THIN_MAX_VALUES];
    double lo[THIN_MAX_VALUES][1 + THIN_MAX_VALUES], hi[THIN_MAX_VALUES][1 + THIN_MAX_VALUES];
    fb_thin_fn keep;
    void *user;
} fb_thin;

/* Rows of `values` numbers (at most THIN_MAX_VALUES) whose x lies in x0 .. x1. */
void thin_init(fb_thin *t, double x0, double x1, int values, fb_thin_fn keep, void *user);
/* row[0] is x, rising; row[1..values] the values. */
void thin_push(fb_thin *t, const double *row);
/* Hands over the last column's rows. */
void thin_flush(fb_thin *t);

#endif
