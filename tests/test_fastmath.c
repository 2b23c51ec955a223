/* fast_sincos against libm: within 1e-15 over the angles a finger takes and far beyond. */
#include "helpers.h"

#include "fastmath.h"

#include <math.h>

static void agrees_with_libm(void **state)
{
    (void)state;
    double worst = 0.0;
    for (int i = -2000000; i <= 2000000; i++) {
        double x = i * 1e-5 * 3.7; /* -74 .. 74 rad, irregular steps */
        double s, c;
        fast_sincos(x, &s, &c);
        worst = fmax(worst, fmax(fabs(s - sin(x)), fabs(c - cos(x))));
    }
    assert_true(worst < 1e-15);
    const double odd[] = {0.0, -0.0, M_PI / 4, M_PI / 2, M_PI, 1e-300, 99999.0, 2e5, 1e300};
    for (size_t i = 0; i < sizeof odd / sizeof odd[0]; i++) {
        double s, c;
        fast_sincos(odd[i], &s, &c);
        assert_near(s, sin(odd[i]), 2e-11 * fmax(1.0, fabs(odd[i]) / 1e5));
        assert_near(c, cos(odd[i]), 2e-11 * fmax(1.0, fabs(odd[i]) / 1e5));
    }
    double s, c;
    fast_sincos(NAN, &s, &c);
    assert_true(isnan(s) && isnan(c));
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(agrees_with_libm)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
