#include "fingerbench/finger.h"

#include <math.h>
#include <string.h>

int finger_build(const fb_config *cfg, fb_finger *f, fb_error *err)
{
    if (config_check(cfg, err))
        return -1;
    memset(f, 0, sizeof *f);
    const double *m = cfg->mass_kg, *l = cfg->length_m;
    double lc[3], inertia[3];
    for (int i = 0; i < 3; i++) {
        lc[i] = config_com(cfg, i);
        inertia[i] = config_inertia(cfg, i);
        if (config_joint_stiffness(cfg, i, &f->stiffness[i], err))
            return -1;
    }
    double i123 = inertia[0] + inertia[1] + inertia[2], i23 = inertia[1] + inertia[2];
    double d33 = m[2] * lc[2] * lc[2] + inertia[2];
    double d22 = m[1] * lc[1] * lc[1] + m[2] * (l[1] * l[1] + lc[2] * lc[2]) + i23;
    f->d_base[0][0] = m[0] * lc[0] * lc[0] + m[1] * (l[0] * l[0] + lc[1] * lc[1]) +
                      m[2] * (l[0] * l[0] + l[1] * l[1] + lc[2] * lc[2]) + i123;
    f->d_base[0][1] = d22;
    f->d_base[0][2] = d33;
    f->d_base[1][1] = d22;
    f->d_base[1][2] = d33;
    f->d_base[2][2] = d33;
    f->coef_c2 = (m[1] * lc[1] + m[2] * l[1]) * l[0];
    f->coef_c3 = m[2] * l[1] * lc[2];
    f->coef_c23 = m[2] * l[0] * lc[2];
    double g = cfg->gravity_on ? cfg->gravity : 0.0;
    f->grav[0] = g * (m[0] * lc[0] + (m[1] + m[2]) * l[0]);
    f->grav[1] = g * (m[1] * lc[1] + m[2] * l[1]);
    f->grav[2] = g * m[2] * lc[2];
    f->damping = cfg->damping;
    memcpy(f->length, l, sizeof f->length);
    f->phi0 = cfg->phi0_rad;
    f->limits_on = cfg->limits_on;
    memcpy(f->q_min, cfg->q_min_rad, sizeof f->q_min);
    memcpy(f->q_max, cfg->q_max_rad, sizeof f->q_max);
    f->stop_stiffness = cfg->stop_stiffness;
    f->stop_damping = cfg->stop_damping;
    f->paper_variant = cfg->variant == FB_VARIANT_PAPER;
    f->offset = cfg->offset_m;
    memcpy(f->share, cfg->share, sizeof f->share);
    return 0;
}

void finger_inertia_matrix(const fb_finger *f, const double q[3], double d[3][3])
{
    double b2 = f->coef_c2 * cos(q[1]);
    double c3 = f->coef_c3 * cos(q[2]);
    double a23 = f->coef_c23 * cos(q[1] + q[2]);
    d[0][0] = f->d_base[0][0] + 2.0 * (b2 + c3 + a23);
    d[1][1] = f->d_base[1][1] + 2.0 * c3;
    d[2][2] = f->d_base[2][2];
    if (f->paper_variant) {
        d[0][1] = d[0][2] = d[1][2] = 0.0;
    } else {
        d[0][1] = f->d_base[0][1] + b2 + 2.0 * c3 + a23;
        d[0][2] = f->d_base[0][2] + a23 + c3;
        d[1][2] = f->d_base[1][2] + c3;
    }
    d[1][0] = d[0][1];
    d[2][0] = d[0][2];
    d[2][1] = d[1][2];
}

/* h = Ddot qd - 1/2 d/dq (qd^T D qd): the same as summing the Christoffel symbols, with
 * D's dependence on q2 and q3 only (dD/dq1 = 0). */
void finger_coriolis(const fb_finger *f, const double q[3], const double qd[3], double h[3])
{
    if (f->paper_variant) {
        h[0] = h[1] = h[2] = 0.0;
        return;
    }
    double b2 = f->coef_c2 * sin(q[1]);
    double c3 = f->coef_c3 * sin(q[2]);
    double a23 = f->coef_c23 * sin(q[1] + q[2]);
    /* Entries of -dD/dq2 and -dD/dq3 (symmetric; only the non-zero ones). */
    double p11 = 2.0 * (b2 + a23), p12 = b2 + a23, p13 = a23;
    double r11 = 2.0 * (c3 + a23), r12 = 2.0 * c3 + a23, r13 = a23 + c3, r22 = 2.0 * c3,
           r23 = c3;
    double w1 = qd[0], w2 = qd[1], w3 = qd[2];
    /* Ddot = w2 dD/dq2 + w3 dD/dq3, so Ddot qd row by row: */
    double dd11 = -(w2 * p11 + w3 * r11), dd12 = -(w2 * p12 + w3 * r12),
           dd13 = -(w2 * p13 + w3 * r13), dd22 = -w3 * r22, dd23 = -w3 * r23;
    double ddot_qd[3] = {
        dd11 * w1 + dd12 * w2 + dd13 * w3,
        dd12 * w1 + dd22 * w2 + dd23 * w3,
        dd13 * w1 + dd23 * w2,
    };
    double quad_q2 = -(p11 * w1 * w1 + 2.0 * p12 * w1 * w2 + 2.0 * p13 * w1 * w3);
    double quad_q3 = -(r11 * w1 * w1 + r22 * w2 * w2 + 2.0 * r12 * w1 * w2 +
                       2.0 * r13 * w1 * w3 + 2.0 * r23 * w2 * w3);
    h[0] = ddot_qd[0];
    h[1] = ddot_qd[1] - 0.5 * quad_q2;
    h[2] = ddot_qd[2] - 0.5 * quad_q3;
}

static void absolute_angles(const fb_finger *f, const double q[3], double phi[3])
{
    phi[0] = f->phi0 + q[0];
    phi[1] = phi[0] + q[1];
    phi[2] = phi[1] + q[2];
}

void finger_gravity(const fb_finger *f, const double q[3], double g[3])
{
    double phi[3];
    absolute_angles(f, q, phi);
    double t3 = f->grav[2] * cos(phi[2]);
    double t2 = f->grav[1] * cos(phi[1]) + t3;
    g[0] = f->grav[0] * cos(phi[0]) + t2;
    g[1] = t2;
    g[2] = t3;
}

void finger_stop_torque(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                        const double qd[3], double out[3])
{
    for (int i = 0; i < 3; i++) {
        out[i] = 0.0;
        if (stops->side[i] == 0)
            continue;
        double edge = stops->side[i] > 0 ? f->q_max[i] : f->q_min[i];
        out[i] = -f->stop_stiffness * (q[i] - edge) - f->stop_damping * qd[i];
    }
}

fb_stop_state finger_stop_state(const fb_finger *f, const double q[3])
{
    fb_stop_state s = {{0, 0, 0}};
    if (!f->limits_on)
        return s;
    for (int i = 0; i < 3; i++)
        s.side[i] = q[i] > f->q_max[i] ? 1 : (q[i] < f->q_min[i] ? -1 : 0);
    return s;
}

/* D is symmetric positive definite; an unrolled LDL^T keeps the hot path free of calls. */
static int solve_spd3(double d[3][3], const double rhs[3], double x[3])
{
    double d1 = d[0][0];
    if (!(d1 > 0.0))
        return -1;
    double l21 = d[1][0] / d1, l31 = d[2][0] / d1;
    double d2 = d[1][1] - l21 * d[1][0];
    if (!(d2 > 0.0))
        return -1;
    double l32 = (d[2][1] - l31 * d[1][0]) / d2;
    double d3 = d[2][2] - l31 * d[2][0] - l32 * l32 * d2;
    if (!(d3 > 0.0))
        return -1;
    double z1 = rhs[0];
    double z2 = rhs[1] - l21 * z1;
    double z3 = rhs[2] - l31 * z1 - l32 * z2;
    x[2] = z3 / d3;
    x[1] = z2 / d2 - l32 * x[2];
    x[0] = z1 / d1 - l21 * x[1] - l31 * x[2];
    return 0;
}

int finger_acceleration(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                        const double qd[3], const double tau[3], double qdd[3])
{
    double d[3][3], h[3], g[3], stop[3], rhs[3];
    finger_inertia_matrix(f, q, d);
    finger_coriolis(f, q, qd, h);
    finger_gravity(f, q, g);
    finger_stop_torque(f, stops, q, qd, stop);
    for (int i = 0; i < 3; i++)
        rhs[i] = tau[i] + stop[i] - h[i] - g[i] - f->stiffness[i] * q[i] - f->damping * qd[i];
    return solve_spd3(d, rhs, qdd);
}

double finger_energy(const fb_finger *f, const double q[3], const double qd[3])
{
    double d[3][3], phi[3];
    finger_inertia_matrix(f, q, d);
    double kinetic = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            kinetic += 0.5 * qd[i] * d[i][j] * qd[j];
    absolute_angles(f, q, phi);
    double potential = 0.0;
    fb_stop_state stops = finger_stop_state(f, q);
    for (int i = 0; i < 3; i++) {
        potential += f->grav[i] * sin(phi[i]) + 0.5 * f->stiffness[i] * q[i] * q[i];
        if (stops.side[i] != 0) {
            double over = q[i] - (stops.side[i] > 0 ? f->q_max[i] : f->q_min[i]);
            potential += 0.5 * f->stop_stiffness * over * over;
        }
    }
    return kinetic + potential;
}

void finger_positions(const fb_finger *f, const double q[3], double xy[4][2])
{
    double phi[3];
    absolute_angles(f, q, phi);
    xy[0][0] = xy[0][1] = 0.0;
    for (int i = 0; i < 3; i++) {
        xy[i + 1][0] = xy[i][0] + f->length[i] * cos(phi[i]);
        xy[i + 1][1] = xy[i][1] + f->length[i] * sin(phi[i]);
    }
}

double finger_tip_deflection(const fb_finger *f, const double tip[2])
{
    double reach = f->length[0] + f->length[1] + f->length[2];
    return hypot(tip[0] - reach * cos(f->phi0), tip[1] - reach * sin(f->phi0));
}

void finger_tendon_torques(const fb_finger *f, double tendon_force, double tau[3])
{
    double torque = tendon_force * f->offset;
    for (int i = 0; i < 3; i++)
        tau[i] = f->share[i] * torque;
}
