/* DESIGN
 * The Jacobian is built from its blocks rather than by differences: the muscle block is the
 * constant matrix of its realisation, dq/dt = qdot is the identity, and the mechanical block is
 * D^-1 times the partials of the generalised forces (finger_acceleration_partials), so one
 * factorisation of D serves qddot and every column. The same blocks make W = lambda I - J
 * cheap to solve: the muscle rows stand alone, and eliminating the angles through
 * k_q = (b_q + k_w) / lambda leaves one 3x3 system for the velocities. */
#include "fingerbench/model/dynamics.h"

#include <math.h>
#include <string.h>

double dynamics_input_force(const fb_dynamics *d, const fb_piece *piece, double t, const double *y)
{
    if (d->force_input)
        return piece_value(piece, t);
    return muscle_force(&d->muscle, y);
}

static double tendon_force(const fb_dynamics *d, double t, const double *y)
{
    return d->regime.pulling ? dynamics_input_force(d, &d->piece, t, y) : 0.0;
}

double dynamics_power(const fb_dynamics *d, double t)
{
    return d->force_input || d->regime.cut ? 0.0 : piece_value(&d->piece, t);
}

int dynamics_rhs(const fb_dynamics *d, double t, const double y[], double dydt[])
{
    muscle_derivative(&d->muscle, y, dynamics_power(d, t), dydt);
    double tau[3];
    finger_tendon_torques(&d->finger, tendon_force(d, t, y), tau);
    if (d->finger.object_count)
        contact_add_torques(&d->finger, &d->regime.contacts, y + 3, y + 6, tau);
    dydt[3] = y[6];
    dydt[4] = y[7];
    dydt[5] = y[8];
    return finger_acceleration(&d->finger, &d->regime.stops, y + 3, y + 6, tau, dydt + 6);
}

int dynamics_jacobian(const fb_dynamics *d, double t, const double y[], fb_jacobian *j)
{
    double tau[3];
    finger_tendon_torques(&d->finger, tendon_force(d, t, y), tau);
    fb_torque_partials contact, *outside = NULL;
    if (d->finger.object_count) {
        memset(&contact, 0, sizeof contact);
        contact_add_torques(&d->finger, &d->regime.contacts, y + 3, y + 6, tau);
        contact_add_partials(&d->finger, &d->regime.contacts, y + 3, y + 6, contact.by_q,
                             contact.by_qd);
        outside = &contact;
    }
    if (finger_acceleration_partials(&d->finger, &d->regime.stops, y + 3, y + 6, tau, outside,
                                     &j->acc))
        return -1;
    j->muscle_pulls = d->regime.pulling && !d->force_input;
    memset(j->dfdt, 0, sizeof j->dfdt);
    double rate = piece_rate(&d->piece, t);
    if (!d->force_input)
        j->dfdt[1] = d->regime.cut ? 0.0 : rate; /* the power enters x2' directly */
    else if (d->regime.pulling)
        for (int i = 0; i < 3; i++)
            j->dfdt[6 + i] = j->acc.by_force[i] * rate;
    return 0;
}

void dynamics_jacobian_dense(const fb_dynamics *d, const fb_jacobian *j, double dfdy[])
{
    memset(dfdy, 0, sizeof(double) * FB_NSTATE * FB_NSTATE);
    for (int i = 0; i < 3; i++) {
        for (int k = 0; k < 3; k++) {
            dfdy[i * FB_NSTATE + k] = d->muscle.a[i][k];
            dfdy[(6 + i) * FB_NSTATE + 3 + k] = j->acc.by_q[i][k];
            dfdy[(6 + i) * FB_NSTATE + 6 + k] = j->acc.by_qd[i][k];
            if (j->muscle_pulls)
                dfdy[(6 + i) * FB_NSTATE + k] = j->acc.by_force[i] * d->muscle.c_force[k];
        }
        dfdy[(3 + i) * FB_NSTATE + 6 + i] = 1.0;
    }
}

/* The inverse by cofactors: both 3x3 blocks are dominated by lambda I at the step sizes a
 * Rosenbrock method takes, so they are well conditioned and this is the cheapest solve. */
static int invert3(double m[3][3], double inv[3][3])
{
    double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    if (!(fabs(det) > 0.0) || !isfinite(det))
        return -1;
    double r = 1.0 / det;
    inv[0][0] = c00 * r;
    inv[1][0] = c01 * r;
    inv[2][0] = c02 * r;
    inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * r;
    inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * r;
    inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * r;
    inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * r;
    inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * r;
    inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * r;
    return 0;
}

int dynamics_factor(const fb_dynamics *d, const fb_jacobian *j, double lambda, fb_wmatrix *w)
{
    double muscle[3][3], s[3][3];
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) {
            double eye = i == k ? lambda : 0.0;
            muscle[i][k] = eye - d->muscle.a[i][k];
            s[i][k] = eye - j->acc.by_qd[i][k] - j->acc.by_q[i][k] / lambda;
        }
    if (invert3(muscle, w->muscle_inv) || invert3(s, w->s_inv))
        return -1;
    w->lambda = lambda;
    memcpy(w->jq, j->acc.by_q, sizeof w->jq);
    memcpy(w->by_force, j->acc.by_force, sizeof w->by_force);
    memcpy(w->c_force, d->muscle.c_force, sizeof w->c_force);
    w->muscle_pulls = j->muscle_pulls;
    return 0;
}

/* m is a 3x3 matrix by rows. */
static void mat3_vec(const double *m, const double v[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2];
}

/* Rows 0-2: (lambda I - A) k_x = b_x. Rows 3-5: lambda k_q - k_w = b_q. Rows 6-8:
 * -Jx k_x - Jq k_q + (lambda I - Jw) k_w = b_w; with k_q put in, S k_w = b_w + Jx k_x +
 * Jq b_q / lambda. */
void dynamics_solve(const fb_wmatrix *w, double b[])
{
    double kx[3], kw[3], jqb[3], rhs[3];
    mat3_vec(&w->muscle_inv[0][0], b, kx);
    mat3_vec(&w->jq[0][0], b + 3, jqb);
    double force = w->muscle_pulls
                       ? w->c_force[0] * kx[0] + w->c_force[1] * kx[1] + w->c_force[2] * kx[2]
                       : 0.0;
    for (int i = 0; i < 3; i++)
        rhs[i] = b[6 + i] + w->by_force[i] * force + jqb[i] / w->lambda;
    mat3_vec(&w->s_inv[0][0], rhs, kw);
    for (int i = 0; i < 3; i++) {
        b[i] = kx[i];
        b[3 + i] = (b[3 + i] + kw[i]) / w->lambda;
        b[6 + i] = kw[i];
    }
}
