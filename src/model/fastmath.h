/* fastmath.h - sine and cosine together for the right-hand side's hot path, within 1e-15 of
 * libm: a quarter of the default run's instructions went to glibc's general-purpose sincos. */
#ifndef FINGERBENCH_FASTMATH_H
#define FINGERBENCH_FASTMATH_H

#include <math.h>

/* Two angles in the two lanes of an SSE2 register (GCC and clang vector extension): each lane
 * does the very operations of one angle alone, so a lane's result does not depend on its
 * neighbour, and the finger's three angles cost two kernels instead of three. */
typedef double fm_pair __attribute__((vector_size(2 * sizeof(double))));

static inline void fm_unfold(double x, double k, double sr, double cr, double *s, double *c)
{
    if (!(fabs(x) < 1e5)) { /* never a joint angle; libm handles the rest */
        *s = sin(x);
        *c = cos(x);
        return;
    }
    switch ((long)k & 3) {
    case 0:
        *s = sr;
        *c = cr;
        return;
    case 1:
        *s = cr;
        *c = -sr;
        return;
    case 2:
        *s = -sr;
        *c = -cr;
        return;
    default:
        *s = -cr;
        *c = sr;
        return;
    }
}

/* pi/2 in three parts for Cody-Waite reduction (fdlibm's pio2_1, pio2_2, pio2_3) and the
 * minimax kernels of fdlibm's __kernel_sin / __kernel_cos on [-pi/4, pi/4]. */
static inline void fast_sincos2(double x0, double x1, double s[2], double c[2])
{
    const fm_pair x = {x0, x1};
    /* Round to nearest by adding and taking away 1.5 * 2^52: nearbyint() is a library call
     * that saves and restores the floating-point environment, slower than the kernels. */
    const fm_pair shifter = {6755399441055744.0, 6755399441055744.0};
    fm_pair k = (x * 6.36619772367581382433e-01 + shifter) - shifter;
    fm_pair r = ((x - k * 1.57079632673412561417e+00) - k * 6.07710050630396597660e-11) -
                k * 2.02226624871116645580e-21;
    fm_pair z = r * r, z2 = z * z;
    fm_pair sp = (-1.66666666666666324348e-01 + z * 8.33333333332248946124e-03) +
                 z2 * ((-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06) +
                       z2 * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10));
    fm_pair cp = (4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                 z2 * ((2.48015872894767294178e-05 + z * -2.75573143513906633035e-07) +
                       z2 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
    fm_pair sr = r + r * z * sp;
    fm_pair hz = 0.5 * z, w = 1.0 - hz;
    fm_pair cr = w + (((1.0 - w) - hz) + z2 * cp);
    fm_unfold(x0, k[0], sr[0], cr[0], &s[0], &c[0]);
    fm_unfold(x1, k[1], sr[1], cr[1], &s[1], &c[1]);
}

static inline void fast_sincos(double x, double *s, double *c)
{
    double s2[2], c2[2];
    fast_sincos2(x, x, s2, c2);
    *s = s2[0];
    *c = c2[0];
}

#endif
