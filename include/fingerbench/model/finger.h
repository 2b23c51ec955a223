/* finger.h - the planar 3-link finger: inertia matrix, Coriolis, gravity, springs, stops,
 * kinematics. Built once from a config into constants, so the right-hand side does no setup per
 * call. */
#ifndef FINGERBENCH_FINGER_H
#define FINGERBENCH_FINGER_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/config.h"

#include <stdbool.h>

/* D(q) = base + b cos q2 terms + c cos q3 terms + a cos(q2+q3) terms (README, The model:
 * Finger). */
typedef struct fb_finger {
    double d_base[3][3];
    double coef_c2, coef_c3, coef_c23; /* b = (m2 lc2 + m3 l2) l1, c = m3 l2 lc3, a = m3 l1 lc3 */
    double grav[3];                    /* g (m1 lc1 + (m2+m3) l1), g (m2 lc2 + m3 l2), g m3 lc3 */
    double stiffness[3];               /* N m/rad */
    double damping;
    double length[3];
    double phi0;
    double rest_tip[2]; /* the fingertip of the straight finger, q = 0 */
    bool limits_on;
    double q_min[3], q_max[3];
    double stop_stiffness, stop_damping;
    bool paper_variant;
    double offset;
    double share[3];
    fb_object objects[FB_OBJECTS_MAX]; /* what the links may press on (contact.h) */
    int object_count;
} fb_finger;

/* Which side of its range each joint is on: -1 below, 0 inside, +1 above. */
typedef struct fb_stop_state {
    int side[3];
} fb_stop_state;

int finger_build(const fb_config *cfg, fb_finger *f, fb_error *err);

/* D(q); the paper variant keeps only the (angle-dependent) diagonal. */
void finger_inertia_matrix(const fb_finger *f, const double q[3], double d[3][3]);

/* C(q, qdot) qdot from the Christoffel symbols of D; zero in the paper variant. */
void finger_coriolis(const fb_finger *f, const double q[3], const double qd[3], double h[3]);

/* G(q), the gradient of the gravity potential. */
void finger_gravity(const fb_finger *f, const double q[3], double g[3]);

/* The one-sided stop torques for the given sides (zero where a side is 0). */
void finger_stop_torque(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                        const double qd[3], double out[3]);

/* Which side of its range each joint is on now (all 0 when limits are off). */
fb_stop_state finger_stop_state(const fb_finger *f, const double q[3]);

/* qddot from D qddot = tau + tau_stop - C qdot - G - K q - c qdot; -1 if D is not positive. */
int finger_acceleration(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                        const double qd[3], const double tau[3], double qdd[3]);

/* qddot and its partial derivatives under fixed stop sides: [i][k] = d qdd_i / d q_k (and / d
 * qdot_k), and d qdd / d F_t, D^-1 times the joint torques per newton of tendon force. */
typedef struct fb_accel_partials {
    double qdd[3];
    double by_q[3][3];
    double by_qd[3][3];
    double by_force[3];
} fb_accel_partials;

/* Partials of torques from outside the finger (an object's push): [j][k] = d tau_j / d q_k and
 * d tau_j / d qd_k. */
typedef struct fb_torque_partials {
    double by_q[3][3];
    double by_qd[3][3];
} fb_torque_partials;

/* tau includes any outside torques; `outside` holds their partials, or is NULL for none. */
int finger_acceleration_partials(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                                 const double qd[3], const double tau[3],
                                 const fb_torque_partials *outside, fb_accel_partials *out);

/* 1/2 qd^T D qd + P_g + 1/2 sum K q^2 (+ stop springs where a joint is past a stop, + the
 * objects' K delta^2 / 2 where a link presses on one). */
double finger_energy(const fb_finger *f, const double q[3], const double qd[3]);

/* Base, PIP, DIP and fingertip positions, m, base at the origin. */
void finger_positions(const fb_finger *f, const double q[3], double xy[4][2]);

/* The fingertip's distance from where it is when straight (q = 0), m. */
double finger_tip_deflection(const fb_finger *f, const double tip[2]);

/* The joint torques alpha, beta, gamma times F_t e. */
void finger_tendon_torques(const fb_finger *f, double tendon_force, double tau[3]);

#endif
