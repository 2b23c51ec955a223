/* The writers' number formatter against printf: the same characters for random doubles of every
 * exponent (bit patterns drawn at random), for numbers near the decimals' halves, and for the
 * edges (nan, inf, -0, subnormals, 1e-300, the largest doubles); the trace's numbers against
 * the trace's rule spelled with printf. */
#include "helpers.h"

#include "fingerbench/base/numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t state = 0x9e3779b97f4a7c15ULL;

static uint64_t next_bits(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
}

static double any_double(void)
{
    uint64_t bits = next_bits();
    double v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

/* Numbers a writer meets: millimetres, pixels, unit normals, and ties like 0.125 or 2.5e-7. */
static double usual_double(int kind)
{
    double u = (double)(next_bits() >> 11) * 0x1p-53, sign = next_bits() & 1 ? -1.0 : 1.0;
    switch (kind % 4) {
    case 0:
        return sign * u * 1e3;
    case 1:
        return sign * u * pow(10.0, (double)(int)(next_bits() % 40) - 20.0);
    case 2: /* k / 2^j: decimal halves at many places */
        return sign * (double)(next_bits() % 100000) / (double)(1ULL << (next_bits() % 30));
    default: /* a few decimals, and its neighbours */
        return nextafter(sign * (double)(next_bits() % 10000000) / 1e6,
                         next_bits() & 1 ? INFINITY : -INFINITY);
    }
}

static const double EDGES[] = {0.0,
                               -0.0,
                               1e-300,
                               -1e-300,
                               4.9e-324,
                               -4.9e-324,
                               2.2e-308,
                               1e300,
                               -1e300,
                               1.7e308,
                               -1.7e308,
                               0.5,
                               1.5,
                               2.5,
                               -2.5,
                               0.125,
                               0.0625,
                               5e-7,
                               1e9,
                               -1e9,
                               999999999.9999999,
                               1e15,
                               4.5e15,
                               9.5,
                               0.05,
                               0.15,
                               1e22,
                               1e23,
                               9.9999995,
                               9.99999949999,
                               0.000999999,
                               123456789.123456789};

static void check_fixed_and_sci(double v)
{
    char want[400], got[NUMFMT_ROOM + 1];
    for (int d = 0; d <= 9; d++) {
        snprintf(want, sizeof want, "%.*f", d, v);
        *numfmt_fixed(got, v, d) = '\0';
        if (strcmp(want, got) != 0)
            fail_msg("%%.%df of %a: printf %s, ours %s", d, v, want, got);
        snprintf(want, sizeof want, "%.*e", d, v);
        *numfmt_sci(got, v, d) = '\0';
        if (strcmp(want, got) != 0)
            fail_msg("%%.%de of %a: printf %s, ours %s", d, v, want, got);
    }
}

/* The trace's rule with printf: v * 1e9 rounded half away (llround), nine decimals, trailing
 * zeros dropped; %.10g from 1e9 on. */
static void trace_by_printf(double v, char *out, size_t len)
{
    if (!(fabs(v) < 1e9)) {
        snprintf(out, len, "%.10g", v);
        return;
    }
    long long scaled = llround(v * 1e9), a = llabs(scaled);
    snprintf(out, len, "%s%lld.%09lld", scaled < 0 ? "-" : "", a / 1000000000LL, a % 1000000000LL);
    char *end = out + strlen(out);
    while (end[-1] == '0')
        *--end = '\0';
    if (end[-1] == '.')
        end[-1] = '\0';
}

static void check_trace(double v)
{
    char want[64], got[64];
    trace_by_printf(v, want, sizeof want);
    *numfmt_trace(got, v) = '\0';
    if (strcmp(want, got) != 0)
        fail_msg("trace number %a: printf's rule %s, ours %s", v, want, got);
}

static void edges_print_as_printf_does(void **state)
{
    (void)state;
    double special[] = {NAN, -NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++) {
        check_fixed_and_sci(special[i]);
        check_trace(special[i]);
    }
    for (size_t i = 0; i < sizeof EDGES / sizeof EDGES[0]; i++) {
        check_fixed_and_sci(EDGES[i]);
        check_trace(EDGES[i]);
    }
}

static void random_doubles_print_as_printf_does(void **state)
{
    (void)state;
    for (int i = 0; i < 100000; i++) {
        double v = i % 2 ? any_double() : usual_double(i / 2);
        check_fixed_and_sci(v);
        check_trace(v);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(edges_print_as_printf_does),
        cmocka_unit_test(random_doubles_print_as_printf_does),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
