/* A figure's thinning (lang/outputs/thin.h): a run of any length keeps a bounded number of rows, in x
 * order, and every column's extremes, so a one-sample spike among millions is still drawn. */
#include "helpers.h"

#include "fingerbench/lang/outputs/thin.h"

#include <math.h>

typedef struct kept {
    long count;
    double last_x, lo, hi, spike_x;
    int ordered;
} kept;

static void keep(const double *row, void *user)
{
    kept *k = user;
    k->ordered &= k->count == 0 || row[0] > k->last_x;
    k->last_x = row[0];
    k->lo = fmin(k->lo, row[2]);
    k->hi = fmax(k->hi, row[1]);
    if (row[1] > 100.0)
        k->spike_x = row[0];
    k->count++;
}

static void a_million_rows_keep_their_peaks_in_a_few_thousand(void **state)
{
    (void)state;
    kept k = {0, 0.0, INFINITY, -INFINITY, NAN, 1};
    fb_thin t;
    thin_init(&t, 0.0, 1e4, 2, keep, &k);
    for (long i = 0; i <= 1000000; i++) {
        double x = (double)i * 1e-2;
        double row[3] = {x, sin(x), cos(x)};
        if (i == 123457)
            row[1] = 1000.0; /* one sample's spike */
        if (i == 765433)
            row[2] = -1000.0; /* and one trough, in the other value */
        thin_push(&t, row);
    }
    thin_flush(&t);
    assert_true(k.ordered);
    assert_true(k.count <= (THIN_COLUMNS + 1) * (2 + 2 * 2));
    assert_true(k.count > THIN_COLUMNS);
    assert_near(k.hi, 1000.0, 0.0);
    assert_near(k.spike_x, 1234.57, 1e-9);
    assert_near(k.lo, -1000.0, 0.0);
    assert_near(k.last_x, 1e4, 0.0); /* the last row is kept */
}

static void a_short_run_keeps_every_row(void **state)
{
    (void)state;
    kept k = {0, 0.0, INFINITY, -INFINITY, NAN, 1};
    fb_thin t;
    thin_init(&t, 0.0, 1.0, 2, keep, &k);
    for (int i = 0; i <= 100; i++) {
        double row[3] = {i * 0.01, i, -i};
        thin_push(&t, row);
    }
    thin_flush(&t);
    assert_int_equal(k.count, 101);
    assert_true(k.ordered);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_million_rows_keep_their_peaks_in_a_few_thousand),
        cmocka_unit_test(a_short_run_keeps_every_row),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
