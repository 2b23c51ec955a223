#include "fingerbench/base/numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const char PAIRS[] = "0001020304050607080910111213141516171819202122232425262728293031323334"
                            "3536373839404142434445464748495051525354555657585960616263646566676869"
                            "707172737475767778798081828384858687888990919293949596979899";

static const double POW10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* Exactly `width` digits of v (zero-padded), two at a time from the table, in 32 bits. */
static char *put_digits(char *p, uint32_t v, int width)
{
    char *end = p + width, *q = end;
    while (q - p >= 2) {
        q -= 2;
        memcpy(q, PAIRS + 2 * (v % 100), 2);
        v /= 100;
    }
    if (q > p)
        *--q = (char)('0' + v % 10);
    return end;
}

/* Eight digits without a loop: the trace's and the wide numbers' common case. */
static char *put_eight(char *p, uint32_t v)
{
    uint32_t hi = v / 10000, lo = v % 10000;
    memcpy(p, PAIRS + 2 * (hi / 100), 2);
    memcpy(p + 2, PAIRS + 2 * (hi % 100), 2);
    memcpy(p + 4, PAIRS + 2 * (lo / 100), 2);
    memcpy(p + 6, PAIRS + 2 * (lo % 100), 2);
    return p + 8;
}

static int digit_count(uint64_t v)
{
    int n = 1;
    while (v >= 10) {
        v /= 10;
        n++;
    }
    return n;
}

/* Wider numbers in pieces of eight digits, each in 32 bits. */
static char *put_wide(char *p, uint64_t v, int width)
{
    if (width <= 8)
        return put_digits(p, (uint32_t)v, width);
    p = put_wide(p, v / 100000000u, width - 8);
    return put_eight(p, (uint32_t)(v % 100000000u));
}

static char *put_uint(char *p, uint64_t v)
{
    return put_wide(p, v, digit_count(v));
}

/* The integer nearest to a * s (s a power of ten, exact), ties to even as printf rounds the
 * exact product: the double product x can sit on a half only where it was rounded there, and
 * then the product's rounding error (from fma, on that rare path alone) says which way. */
static double nearest_scaled(double a, double s)
{
    double x = a * s, n = nearbyint(x), t = x - n;
    if (fabs(t) != 0.5)
        return n;
    double e = fma(a, s, -x);
    if (t > 0.0 && e > 0.0)
        return n + 1.0;
    if (t < 0.0 && e < 0.0)
        return n - 1.0;
    return n;
}

/* Below this a scaled number and its rounding are exact in a double. */
static const double EXACT_BELOW = 4503599627370496.0; /* 2^52 */

char *numfmt_fixed(char *p, double v, int decimals)
{
    double a = fabs(v), s = POW10[decimals];
    if (!(a * s < EXACT_BELOW))
        return p + snprintf(p, NUMFMT_ROOM, "%.*f", decimals, v);
    uint64_t n = (uint64_t)nearest_scaled(a, s), unit = (uint64_t)s;
    if (signbit(v))
        *p++ = '-';
    p = put_uint(p, n / unit);
    if (decimals == 0)
        return p;
    *p++ = '.';
    return put_wide(p, n % unit, decimals);
}

char *numfmt_sci(char *p, double v, int digits)
{
    double a = fabs(v);
    if (!isfinite(a)) /* before log10: an infinite exponent is no int */
        return p + snprintf(p, NUMFMT_ROOM, "%.*e", digits, v);
    int exp10 = a > 0.0 ? (int)floor(log10(a)) : 0;
    int k = digits - exp10; /* a * 10^k has digits + 1 digits before the point */
    if (k < 0 || k > 22)
        return p + snprintf(p, NUMFMT_ROOM, "%.*e", digits, v);
    double n = nearest_scaled(a, POW10[k]);
    if (n >= POW10[digits + 1] && k > 0) { /* log10 said one too few, or it rounded up */
        exp10++;
        k--;
        n = nearest_scaled(a, POW10[k]);
    } else if (a > 0.0 && n < POW10[digits] && k < 22) { /* one too many */
        exp10--;
        k++;
        n = nearest_scaled(a, POW10[k]);
    }
    if (n >= POW10[digits + 1] || (a > 0.0 && n < POW10[digits]))
        return p + snprintf(p, NUMFMT_ROOM, "%.*e", digits, v);
    uint64_t m = (uint64_t)n, unit = (uint64_t)POW10[digits];
    if (signbit(v))
        *p++ = '-';
    *p++ = (char)('0' + m / unit);
    if (digits > 0) {
        *p++ = '.';
        p = put_wide(p, m % unit, digits);
    }
    *p++ = 'e';
    *p++ = exp10 < 0 ? '-' : '+';
    int e = exp10 < 0 ? -exp10 : exp10;
    return put_digits(p, (uint32_t)e, e < 100 ? 2 : 3);
}

/* llround of the rounded product, as the trace always took it: half away from zero (|x| < 1e18;
 * the conversion truncates, and x - whole is exact). */
static int64_t round_away(double x)
{
    int64_t n = (int64_t)x;
    if (fabs(x - (double)n) >= 0.5)
        n += x < 0.0 ? -1 : 1;
    return n;
}

char *numfmt_trace(char *p, double v)
{
    if (!(fabs(v) < 1e9))
        return p + snprintf(p, 26, "%.10g", v);
    int64_t scaled = round_away(v * 1e9);
    if (scaled == 0) {
        *p++ = '0';
        return p;
    }
    if (scaled < 0) {
        *p++ = '-';
        scaled = -scaled;
    }
    uint32_t whole = (uint32_t)(scaled / 1000000000), frac = (uint32_t)(scaled % 1000000000);
    p = put_digits(p, whole, digit_count(whole));
    if (frac == 0)
        return p;
    *p++ = '.';
    *p++ = (char)('0' + frac / 100000000);
    char *end = put_eight(p, frac % 100000000);
    while (end[-1] == '0')
        end--;
    return end;
}
