/* thermal.h - the muscle's heat: ambient and the limit tmax, the temperature it would still reach
 * with no more power (the predictive cut-off), and the lumped thermal model instead of TF1. */
#ifndef FINGERBENCH_THERMAL_H
#define FINGERBENCH_THERMAL_H

#include "fingerbench/model/muscle.h"

#include <stdbool.h>

/* tf: the paper's TF1 (default); thermal: C dT/dt = P - lambda T, T the rise above ambient. */
typedef enum fb_muscle_model { FB_MUSCLE_TF, FB_MUSCLE_THERMAL } fb_muscle_model;

typedef struct fb_thermal {
    double ambient_c; /* the room, deg C */
    double tmax_c;    /* what the muscle may reach, deg C */
    bool limit_on;    /* cut the power so that the muscle never passes tmax */
    double band_k;    /* the power comes back tmax - band, K */
    fb_muscle_model model;
    double heat_capacity; /* C, J/(K cm) */
    double lambda;        /* heat loss per kelvin of rise in still air, W/(K cm) */
    double cooling;       /* the factor on lambda: 1 still air, more with a fan or in water */
} fb_thermal;

extern const char *const thermal_model_names[]; /* "tf", "thermal", NULL */

/* tmax 180 C, no limit, band 5 K, 25 C room; C and lambda from the paper's TF1 (README). */
void thermal_defaults(fb_thermal *th, const fb_muscle_coeffs *tf);

/* lambda = 1 / TF1's steady gain; C = lambda / (TF1's slowest pole's magnitude). -1 if TF1 has
 * no real slow pole or no positive gain. */
int thermal_derive(const fb_muscle_coeffs *tf, double *heat_capacity, double *lambda);

/* The loss the model uses, lambda x cooling. */
double thermal_loss(const fb_thermal *th);

/* The muscle the sim realises: the paper's TF1 and TF2, or the lumped model's first order
 * (1/C) / (s + lambda/C) in TF1's place, written as (1/C) s / (s^2 + lambda/C s), with TF2. */
fb_muscle_coeffs thermal_muscle(const fb_thermal *th, const fb_muscle_coeffs *tf);

/* The largest temperature rise the muscle reaches from state x with no power from now on (its
 * free response, in closed form from the realisation's TF1 part); at least the rise now. */
double thermal_free_peak(const fb_muscle_ss *ss, const double x[3]);

/* The limit as a rise above ambient: where the power is cut, and where it comes back. */
double thermal_cut_rise(const fb_thermal *th);
double thermal_restore_rise(const fb_thermal *th);

/* The event function of the protection in state x: the free peak less tmax, which crosses zero
 * upward where the power is to be cut; while cut, the free peak less tmax - band, which crosses
 * zero downward where the temperature has fallen band below tmax and the power comes back. */
double thermal_limit_value(const fb_thermal *th, const fb_muscle_ss *ss, const double x[3],
                           bool cut);

/* Whether the power is cut in state x, given whether it was (the band's hysteresis). */
bool thermal_limit_cut(const fb_thermal *th, const fb_muscle_ss *ss, const double x[3], bool cut);

#endif
