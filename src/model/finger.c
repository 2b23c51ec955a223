#include "fingerbench/finger.h"

#include "fingerbench/fastmath.h"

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

/* The sines and cosines the equations need, from three sin/cos pairs and angle addition:
 * the right-hand side takes them once per evaluation instead of nine times. */
typedef struct trig {
    double c2, s2, c3, s3, c23, s23; /* of q2, q3, q2 + q3 */
    double cp[3], sp[3];             /* of the absolute angles phi0 + q1, + q2, + q3 */
} trig;

static trig trig_of(const fb_finger *f, const double q[3])
{
    trig t;
    fast_sincos(q[1], &t.s2, &t.c2);
    fast_sincos(q[2], &t.s3, &t.c3);
    t.c23 = t.c2 * t.c3 - t.s2 * t.s3;
    t.s23 = t.s2 * t.c3 + t.c2 * t.s3;
    fast_sincos(f->phi0 + q[0], &t.sp[0], &t.cp[0]);
    t.cp[1] = t.cp[0] * t.c2 - t.sp[0] * t.s2;
    t.sp[1] = t.sp[0] * t.c2 + t.cp[0] * t.s2;
    t.cp[2] = t.cp[1] * t.c3 - t.sp[1] * t.s3;
    t.sp[2] = t.sp[1] * t.c3 + t.cp[1] * t.s3;
    return t;
}

static void inertia_from(const fb_finger *f, const trig *t, double d[3][3])
{
    double b2 = f->coef_c2 * t->c2, c3 = f->coef_c3 * t->c3, a23 = f->coef_c23 * t->c23;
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
static void coriolis_from(const fb_finger *f, const trig *t, const double qd[3], double h[3])
{
    if (f->paper_variant) {
        h[0] = h[1] = h[2] = 0.0;
        return;
    }
    double b2 = f->coef_c2 * t->s2, c3 = f->coef_c3 * t->s3, a23 = f->coef_c23 * t->s23;
    /* Entries of -dD/dq2 and -dD/dq3 (symmetric; only the non-zero ones). */
    double p11 = 2.0 * (b2 + a23), p12 = b2 + a23, p13 = a23;
    double r11 = 2.0 * (c3 + a23), r12 = 2.0 * c3 + a23, r13 = a23 + c3, r22 = 2.0 * c3, r23 = c3;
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
    double quad_q3 = -(r11 * w1 * w1 + r22 * w2 * w2 + 2.0 * r12 * w1 * w2 + 2.0 * r13 * w1 * w3 +
                       2.0 * r23 * w2 * w3);
    h[0] = ddot_qd[0];
    h[1] = ddot_qd[1] - 0.5 * quad_q2;
    h[2] = ddot_qd[2] - 0.5 * quad_q3;
}

static void gravity_from(const fb_finger *f, const trig *t, double g[3])
{
    double t3 = f->grav[2] * t->cp[2];
    double t2 = f->grav[1] * t->cp[1] + t3;
    g[0] = f->grav[0] * t->cp[0] + t2;
    g[1] = t2;
    g[2] = t3;
}

void finger_inertia_matrix(const fb_finger *f, const double q[3], double d[3][3])
{
    trig t = trig_of(f, q);
    inertia_from(f, &t, d);
}

void finger_coriolis(const fb_finger *f, const double q[3], const double qd[3], double h[3])
{
    trig t = trig_of(f, q);
    coriolis_from(f, &t, qd, h);
}

void finger_gravity(const fb_finger *f, const double q[3], double g[3])
{
    trig t = trig_of(f, q);
    gravity_from(f, &t, g);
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

/* D is symmetric positive definite; an unrolled LDL^T keeps the hot path free of calls, and
 * divides only three times (by the pivots), a division costing a dozen multiplications. */
static int solve_spd3(double d[3][3], const double rhs[3], double x[3])
{
    double d1 = d[0][0];
    if (!(d1 > 0.0))
        return -1;
    double inv1 = 1.0 / d1;
    double l21 = d[1][0] * inv1, l31 = d[2][0] * inv1;
    double d2 = d[1][1] - l21 * d[1][0];
    if (!(d2 > 0.0))
        return -1;
    double inv2 = 1.0 / d2;
    double l32 = (d[2][1] - l31 * d[1][0]) * inv2;
    double d3 = d[2][2] - l31 * d[2][0] - l32 * l32 * d2;
    if (!(d3 > 0.0))
        return -1;
    double z1 = rhs[0];
    double z2 = rhs[1] - l21 * z1;
    double z3 = rhs[2] - l31 * z1 - l32 * z2;
    x[2] = z3 / d3;
    x[1] = z2 * inv2 - l32 * x[2];
    x[0] = z1 * inv1 - l21 * x[1] - l31 * x[2];
    return 0;
}

int finger_acceleration(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                        const double qd[3], const double tau[3], double qdd[3])
{
    double d[3][3], h[3], g[3], stop[3], rhs[3];
    trig t = trig_of(f, q);
    inertia_from(f, &t, d);
    coriolis_from(f, &t, qd, h);
    gravity_from(f, &t, g);
    finger_stop_torque(f, stops, q, qd, stop);
    for (int i = 0; i < 3; i++)
        rhs[i] = tau[i] + stop[i] - h[i] - g[i] - f->stiffness[i] * q[i] - f->damping * qd[i];
    return solve_spd3(d, rhs, qdd);
}

double finger_energy(const fb_finger *f, const double q[3], const double qd[3])
{
    double d[3][3];
    trig t = trig_of(f, q);
    inertia_from(f, &t, d);
    double kinetic = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            kinetic += 0.5 * qd[i] * d[i][j] * qd[j];
    double potential = 0.0;
    fb_stop_state stops = finger_stop_state(f, q);
    for (int i = 0; i < 3; i++) {
        potential += f->grav[i] * t.sp[i] + 0.5 * f->stiffness[i] * q[i] * q[i];
        if (stops.side[i] != 0) {
            double over = q[i] - (stops.side[i] > 0 ? f->q_max[i] : f->q_min[i]);
            potential += 0.5 * f->stop_stiffness * over * over;
        }
    }
    return kinetic + potential;
}

void finger_positions(const fb_finger *f, const double q[3], double xy[4][2])
{
    trig t = trig_of(f, q);
    xy[0][0] = xy[0][1] = 0.0;
    for (int i = 0; i < 3; i++) {
        xy[i + 1][0] = xy[i][0] + f->length[i] * t.cp[i];
        xy[i + 1][1] = xy[i][1] + f->length[i] * t.sp[i];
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
