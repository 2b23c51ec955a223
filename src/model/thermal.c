/* The muscle's heat (README, The model: Muscle, "Temperature and its limit"). */
#include "fingerbench/model/thermal.h"

#include <math.h>

const char *const thermal_model_names[] = {"tf", "thermal", NULL};

int thermal_derive(const fb_muscle_coeffs *tf, double *heat_capacity, double *lambda)
{
    double disc = tf->tf1_d1 * tf->tf1_d1 - 4.0 * tf->tf1_d0;
    double gain = tf->tf1_n0 / tf->tf1_d0;
    if (!(disc >= 0.0) || !(gain > 0.0) || !(tf->tf1_d0 > 0.0))
        return -1;
    double slow = (tf->tf1_d1 - sqrt(disc)) / 2.0; /* the smaller magnitude of the two poles */
    *lambda = 1.0 / gain;
    *heat_capacity = *lambda / slow;
    return 0;
}

void thermal_defaults(fb_thermal *th, const fb_muscle_coeffs *tf)
{
    *th = (fb_thermal){.ambient_c = 25.0,
                       .tmax_c = 180.0,
                       .limit_on = false,
                       .band_k = 5.0,
                       .model = FB_MUSCLE_TF,
                       .heat_capacity = NAN,
                       .lambda = NAN,
                       .cooling = 1.0};
    thermal_derive(tf, &th->heat_capacity, &th->lambda);
}

double thermal_loss(const fb_thermal *th)
{
    return th->lambda * th->cooling;
}

fb_muscle_coeffs thermal_muscle(const fb_thermal *th, const fb_muscle_coeffs *tf)
{
    fb_muscle_coeffs m = *tf;
    if (th->model != FB_MUSCLE_THERMAL)
        return m;
    /* x2 is then C T exactly (x2' = P - lambda/C x2) and x1 its integral, which T never sees. */
    m.tf1_n1 = 1.0 / th->heat_capacity;
    m.tf1_n0 = 0.0;
    m.tf1_d1 = thermal_loss(th) / th->heat_capacity;
    m.tf1_d0 = 0.0;
    return m;
}

/* The free response T(t) = alpha e^(p1 t) + beta e^(p2 t) of two real distinct poles: its peak
 * at the one time where T' = 0, if that is ahead. */
static double peak_real(double p1, double p2, double n0, double n1, double a, double b)
{
    double A = (b - p2 * a) / (p1 - p2), B = (p1 * a - b) / (p1 - p2);
    double alpha = A * (n0 + n1 * p1), beta = B * (n0 + n1 * p2);
    double t0 = alpha + beta;
    if (alpha == 0.0 || p1 == 0.0)
        return t0;
    double r = -beta * p2 / (alpha * p1);
    if (!(r > 0.0))
        return t0;
    double t = log(r) / (p1 - p2);
    if (!(t > 0.0))
        return t0;
    return fmax(t0, alpha * exp(p1 * t) + beta * exp(p2 * t));
}

/* A double pole p: T(t) = (u + v t) e^(p t). */
static double peak_double(double p, double n0, double n1, double a, double b)
{
    double c = b - p * a, u = n0 * a + n1 * b, v = c * (n0 + n1 * p);
    if (v == 0.0 || p == 0.0)
        return u;
    double t = -(v + p * u) / (p * v);
    return t > 0.0 ? fmax(u, (u + v * t) * exp(p * t)) : u;
}

/* Poles sigma +- i omega: T(t) = e^(sigma t) (U cos wt + V sin wt); its maxima after t = 0 fall
 * by e^(2 pi sigma / omega) each, so the first of the two roots of T' in (0, 2 pi/omega] that is
 * a maximum is the peak. */
static double peak_complex(double sigma, double omega, double n0, double n1, double a, double b)
{
    double k = (b - sigma * a) / omega;
    double U = n0 * a + n1 * b, V = n0 * k + n1 * (sigma * k - omega * a);
    double peak = U;
    double t = atan2(-(sigma * U + omega * V), sigma * V - omega * U) / omega;
    for (int i = 0; i < 3; i++, t += M_PI / omega)
        if (t > 0.0)
            peak = fmax(peak, exp(sigma * t) * (U * cos(omega * t) + V * sin(omega * t)));
    return peak;
}

double thermal_free_peak(const fb_muscle_ss *ss, const double x[3])
{
    /* TF1's part: x1'' + d1 x1' + d0 x1 = 0 with x1 = x[0], x1' = x[1]. */
    double d0 = -ss->a[1][0], d1 = -ss->a[1][1];
    double n0 = ss->c_temp[0], n1 = ss->c_temp[1];
    double disc = d1 * d1 - 4.0 * d0;
    double peak;
    if (disc > 0.0) {
        double root = sqrt(disc);
        /* the root of smaller magnitude without cancellation: d0 / (larger root) */
        double big = -(d1 + copysign(root, d1)) / 2.0;
        double small = big != 0.0 ? d0 / big : 0.0;
        peak = peak_real(small, big, n0, n1, x[0], x[1]);
    } else if (disc == 0.0) {
        peak = peak_double(-d1 / 2.0, n0, n1, x[0], x[1]);
    } else {
        peak = peak_complex(-d1 / 2.0, sqrt(-disc) / 2.0, n0, n1, x[0], x[1]);
    }
    return fmax(peak, n0 * x[0] + n1 * x[1]);
}

double thermal_cut_rise(const fb_thermal *th)
{
    return th->tmax_c - th->ambient_c;
}

double thermal_restore_rise(const fb_thermal *th)
{
    return th->tmax_c - th->ambient_c - th->band_k;
}

/* While cut the free peak stays at tmax until the muscle has passed it, and is the falling
 * temperature after: it reaches tmax - band where the temperature has fallen that far. */
double thermal_limit_value(const fb_thermal *th, const fb_muscle_ss *ss, const double x[3],
                           bool cut)
{
    return thermal_free_peak(ss, x) - (cut ? thermal_restore_rise(th) : thermal_cut_rise(th));
}

bool thermal_limit_cut(const fb_thermal *th, const fb_muscle_ss *ss, const double x[3], bool cut)
{
    if (!th->limit_on)
        return false;
    double g = thermal_limit_value(th, ss, x, cut);
    return cut ? g > 0.0 : g >= 0.0;
}
