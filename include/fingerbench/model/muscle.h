/* muscle.h - the TCP muscle: power -> temperature rise (TF1) -> force (TF2), paper Eq. 6a/6b.
 * The coefficients are data; their series connection is a 3-state linear state-space block. */
#ifndef FINGERBENCH_MUSCLE_H
#define FINGERBENCH_MUSCLE_H

#include "fingerbench/base/error.h"

#include <stdbool.h>

/* TF1 = (n1 s + n0) / (s^2 + d1 s + d0),  TF2 = (n1 s + n0) / (s + d0). */
typedef struct fb_muscle_coeffs {
    double tf1_n1, tf1_n0, tf1_d1, tf1_d0;
    double tf2_n1, tf2_n0, tf2_d0;
} fb_muscle_coeffs;

/* x' = A x + B P,  T = c_temp . x,  F = c_force . x (no direct feedthrough). */
typedef struct fb_muscle_ss {
    double a[3][3];
    double b[3];
    double c_temp[3];
    double c_force[3];
} fb_muscle_ss;

/* The muscle the paper identified (Eq. 6a, 6b). */
fb_muscle_coeffs muscle_coeffs_paper(void);

/* Refuses non-finite coefficients and a TF1 or TF2 without a pole at all. */
int muscle_check(const fb_muscle_coeffs *c, fb_error *err);

/* The controllable canonical realisation of TF1 then TF2 (README, The model: Muscle). */
void muscle_realise(const fb_muscle_coeffs *c, fb_muscle_ss *ss);

/* dx/dt for power P [W/cm]. */
void muscle_derivative(const fb_muscle_ss *ss, const double x[3], double power, double dx[3]);

double muscle_temperature(const fb_muscle_ss *ss, const double x[3]);
double muscle_force(const fb_muscle_ss *ss, const double x[3]);

/* Steady-state gains: K per W/cm, N per K, N per W/cm. */
double muscle_dc_gain_tf1(const fb_muscle_coeffs *c);
double muscle_dc_gain_tf2(const fb_muscle_coeffs *c);
double muscle_dc_gain_chain(const fb_muscle_coeffs *c);

/* The chain's three poles (TF1's two by GSL's polynomial solver, then TF2's), as re/im. */
int muscle_poles(const fb_muscle_coeffs *c, double re[3], double im[3], fb_error *err);

/* Zeros of TF1 and TF2 (-n0/n1); NAN where n1 is 0 and there is none. */
double muscle_zero_tf1(const fb_muscle_coeffs *c);
double muscle_zero_tf2(const fb_muscle_coeffs *c);

/* The muscle alone, at rest at times[0], driven by power held from each sample to the next (a
 * stepped input, as a logged PWM), or interpolated linearly between them (times strictly
 * increasing): temperature rise and force at each sample time. */
int muscle_response(const fb_muscle_coeffs *c, const double *times, const double *power, int n,
                    bool linear, double *temp, double *force, fb_error *err);

#endif
