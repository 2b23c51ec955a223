/* dynamics.h - the nine-state right-hand side under a frozen regime, its analytic Jacobian in
 * blocks, and the solve with W = I/(gamma h) - J that a Rosenbrock step needs, in those blocks. */
#ifndef FINGERBENCH_DYNAMICS_H
#define FINGERBENCH_DYNAMICS_H

#include "fingerbench/model/contact.h"
#include "fingerbench/model/finger.h"
#include "fingerbench/model/muscle.h"
#include "fingerbench/model/schedule.h"

#include <stdbool.h>

/* y = (x1, x2, x3, q1, q2, q3, qd1, qd2, qd3): muscle, angles, velocities. */
enum { FB_NSTATE = 9 };

/* What keeps the right-hand side smooth between events: tendon taut or slack, stop sides,
 * which links press on objects. */
typedef struct fb_regime {
    int pulling;
    fb_stop_state stops;
    fb_contact_sides contacts;
    int cut; /* the thermal limit holds the power at 0 */
} fb_regime;

typedef struct fb_dynamics {
    fb_finger finger;
    fb_muscle_ss muscle;
    bool force_input; /* the tendon force is the scheduled input, not the muscle's */
    fb_piece piece;   /* the input's present smooth piece */
    fb_regime regime;
} fb_dynamics;

/* J = [A 0 0; 0 0 I; Jx Jq Jw]: A is the muscle's constant matrix, Jx = by_force c_force^T
 * when the muscle pulls the tendon (zero otherwise), and df/dt comes from the input's rate. */
typedef struct fb_jacobian {
    fb_accel_partials acc;
    bool muscle_pulls;
    double dfdt[FB_NSTATE];
} fb_jacobian;

/* W = lambda I - J, factored by blocks: (lambda I - A) for the muscle, and for the velocities
 * S = lambda I - Jw - Jq / lambda, once the angles are eliminated. */
typedef struct fb_wmatrix {
    double lambda;
    double muscle_inv[3][3];
    double s_inv[3][3];
    double jq[3][3];
    double by_force[3], c_force[3];
    bool muscle_pulls;
} fb_wmatrix;

/* The tendon force before max(F, 0): the muscle's, or the scheduled one. */
double dynamics_input_force(const fb_dynamics *d, const fb_piece *piece, double t, const double *y);

/* The power the muscle gets: the piece's, or 0 under force input or the thermal limit's cut. */
double dynamics_power(const fb_dynamics *d, double t);

/* dy/dt; -1 if the inertia matrix is not positive definite. */
int dynamics_rhs(const fb_dynamics *d, double t, const double y[], double dydt[]);

int dynamics_jacobian(const fb_dynamics *d, double t, const double y[], fb_jacobian *j);

/* The full matrix, row-major dfdy[i * 9 + k] = df_i / dy_k, for steppers that want it. */
void dynamics_jacobian_dense(const fb_dynamics *d, const fb_jacobian *j, double dfdy[]);

/* -1 if W is singular (never for lambda > 0 and a physical finger, but checked). */
int dynamics_factor(const fb_dynamics *d, const fb_jacobian *j, double lambda, fb_wmatrix *w);

/* b <- W^-1 b. */
void dynamics_solve(const fb_wmatrix *w, double b[]);

#endif
