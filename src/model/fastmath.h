/* fastmath.h - sine and cosine together for the right-hand side's hot path, within 1e-15 of
 * libm: a quarter of the default run's instructions went to glibc's general-purpose sincos. */
#ifndef FINGERBENCH_FASTMATH_H
#define FINGERBENCH_FASTMATH_H

#include <math.h>

/* pi/2 in three parts for Cody-Waite reduction (fdlibm's pio2_1, pio2_2, pio2_3) and the
 * minimax kernels of fdlibm's __kernel_sin / __kernel_cos on [-pi/4, pi/4]. Inline, so that
 * the right-hand side's three independent calls overlap in the pipeline. */
static inline void fast_sincos(double x, double *s, double *c)
{
    if (!(fabs(x) < 1e5)) { /* never a joint angle; libm handles the rest */
        *s = sin(x);
        *c = cos(x);
        return;
    }
    /* Round to nearest by adding and taking away 1.5 * 2^52: nearbyint() is a library call
     * that saves and restores the floating-point environment, slower than the kernels. */
    const double shifter = 6755399441055744.0;
    double k = (x * 6.36619772367581382433e-01 + shifter) - shifter;
    double r = ((x - k * 1.57079632673412561417e+00) - k * 6.07710050630396597660e-11) -
               k * 2.02226624871116645580e-21;
    double z = r * r, z2 = z * z;
    double sp = (-1.66666666666666324348e-01 + z * 8.33333333332248946124e-03) +
                z2 * ((-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06) +
                      z2 * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10));
    double cp = (4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                z2 * ((2.48015872894767294178e-05 + z * -2.75573143513906633035e-07) +
                      z2 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
    double sr = r + r * z * sp;
    double hz = 0.5 * z, w = 1.0 - hz;
    double cr = w + (((1.0 - w) - hz) + z2 * cp);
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

#endif
