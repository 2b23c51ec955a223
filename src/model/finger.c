#include "fingerbench/model/finger.h"
#include "fingerbench/model/contact.h"

#include "fastmath.h"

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
    double reach = l[0] + l[1] + l[2];
    f->rest_tip[0] = reach * cos(f->phi0);
    f->rest_tip[1] = reach * sin(f->phi0);
    f->limits_on = cfg->limits_on;
    memcpy(f->q_min, cfg->q_min_rad, sizeof f->q_min);
    memcpy(f->q_max, cfg->q_max_rad, sizeof f->q_max);
    f->stop_stiffness = cfg->stop_stiffness;
    f->stop_damping = cfg->stop_damping;
    f->paper_variant = cfg->variant == FB_VARIANT_PAPER;
    f->offset = cfg->offset_m;
    memcpy(f->share, cfg->share, sizeof f->share);
    memcpy(f->objects, cfg->objects, sizeof f->objects);
    f->object_count = cfg->object_count;
    return 0;
}

/* The sines and cosines the equations need, from three sin/cos pairs and angle addition:
 * the right-hand side takes them once per evaluation instead of nine times. */
typedef struct trig {
    double c2, s2, c3, s3, c23, s23; /* of q2, q3, q2 + q3 */
    double cp[3], sp[3];             /* of the absolute angles phi0 + q1, + q2, + q3 */
} trig;

static inline __attribute__((always_inline)) trig trig_of(const fb_finger *f, const double q[3])
{
    trig t;
    double s[2], c[2];
    fast_sincos2(q[1], q[2], s, c);
    t.s2 = s[0];
    t.c2 = c[0];
    t.s3 = s[1];
    t.c3 = c[1];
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

/* The parts of D that vary, as the sine factors of its derivatives: with sb = b sin q2,
 * sa = a sin(q2 + q3) and sc = c sin q3, p = -dD/dq2 and r = -dD/dq3 (dD/dq1 = 0). Both are
 * symmetric and sparse: p is zero outside its first row and column, r at [2][2]. */
typedef struct dd_terms {
    double p00, p01, p02;
    double r00, r01, r02, r11, r12;
} dd_terms;

static dd_terms dd_terms_of(double sb, double sa, double sc)
{
    return (dd_terms){.p00 = 2.0 * (sb + sa),
                      .p01 = sb + sa,
                      .p02 = sa,
                      .r00 = 2.0 * (sc + sa),
                      .r01 = 2.0 * sc + sa,
                      .r02 = sa + sc,
                      .r11 = 2.0 * sc,
                      .r12 = sc};
}

static dd_terms dd_sines(const fb_finger *f, const trig *t)
{
    return dd_terms_of(f->coef_c2 * t->s2, f->coef_c23 * t->s23, f->coef_c3 * t->s3);
}

static void p_times(const dd_terms *m, const double v[3], double out[3])
{
    out[0] = m->p00 * v[0] + m->p01 * v[1] + m->p02 * v[2];
    out[1] = m->p01 * v[0];
    out[2] = m->p02 * v[0];
}

static void r_times(const dd_terms *m, const double v[3], double out[3])
{
    out[0] = m->r00 * v[0] + m->r01 * v[1] + m->r02 * v[2];
    out[1] = m->r01 * v[0] + m->r11 * v[1] + m->r12 * v[2];
    out[2] = m->r02 * v[0] + m->r12 * v[1];
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* h = Ddot qd - 1/2 d/dq (qd^T D qd), the same as summing the Christoffel symbols:
 * h = -(w2 p + w3 r) w + 1/2 (0, w'pw, w'rw). It is linear in (sb, sa, sc), so the cosine
 * factors in place of the sines give dh/dq2 and dh/dq3. */
static void coriolis_with(const dd_terms *m, const double w[3], double h[3])
{
    double pw[3], rw[3];
    p_times(m, w, pw);
    r_times(m, w, rw);
    for (int i = 0; i < 3; i++)
        h[i] = -(w[1] * pw[i] + w[2] * rw[i]);
    h[1] += 0.5 * dot3(w, pw);
    h[2] += 0.5 * dot3(w, rw);
}

/* dh/dw of the above, entry [i][k] = dh_i / dw_k. */
static void coriolis_by_w(const dd_terms *m, const double w[3], double out[3][3])
{
    const double p[3][3] = {{m->p00, m->p01, m->p02}, {m->p01, 0, 0}, {m->p02, 0, 0}};
    const double r[3][3] = {
        {m->r00, m->r01, m->r02}, {m->r01, m->r11, m->r12}, {m->r02, m->r12, 0}};
    double pw[3], rw[3];
    p_times(m, w, pw);
    r_times(m, w, rw);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            out[i][k] = -(w[1] * p[i][k] + w[2] * r[i][k]);
    for (int i = 0; i < 3; i++) {
        out[i][1] -= pw[i];
        out[i][2] -= rw[i];
        out[1][i] += pw[i];
        out[2][i] += rw[i];
    }
}

static void coriolis_from(const fb_finger *f, const trig *t, const double qd[3], double h[3])
{
    if (f->paper_variant) {
        h[0] = h[1] = h[2] = 0.0;
        return;
    }
    dd_terms m = dd_sines(f, t);
    coriolis_with(&m, qd, h);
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
typedef struct ldl3 {
    double inv[3];
    double l21, l31, l32;
} ldl3;

static int ldl3_factor(double d[3][3], ldl3 *f)
{
    double d1 = d[0][0];
    if (!(d1 > 0.0))
        return -1;
    f->inv[0] = 1.0 / d1;
    f->l21 = d[1][0] * f->inv[0];
    f->l31 = d[2][0] * f->inv[0];
    double d2 = d[1][1] - f->l21 * d[1][0];
    if (!(d2 > 0.0))
        return -1;
    f->inv[1] = 1.0 / d2;
    f->l32 = (d[2][1] - f->l31 * d[1][0]) * f->inv[1];
    double d3 = d[2][2] - f->l31 * d[2][0] - f->l32 * f->l32 * d2;
    if (!(d3 > 0.0))
        return -1;
    f->inv[2] = 1.0 / d3;
    return 0;
}

static void ldl3_solve(const ldl3 *f, const double rhs[3], double x[3])
{
    double z1 = rhs[0];
    double z2 = rhs[1] - f->l21 * z1;
    double z3 = rhs[2] - f->l31 * z1 - f->l32 * z2;
    x[2] = z3 * f->inv[2];
    x[1] = z2 * f->inv[1] - f->l32 * x[2];
    x[0] = z1 * f->inv[0] - f->l21 * x[1] - f->l31 * x[2];
}

/* The generalised forces on the right of D qdd = ... for the given torques. */
static void net_torque(const fb_finger *f, const trig *t, const fb_stop_state *stops,
                       const double q[3], const double qd[3], const double tau[3], double out[3])
{
    double h[3], g[3], stop[3];
    coriolis_from(f, t, qd, h);
    gravity_from(f, t, g);
    finger_stop_torque(f, stops, q, qd, stop);
    for (int i = 0; i < 3; i++)
        out[i] = tau[i] + stop[i] - h[i] - g[i] - f->stiffness[i] * q[i] - f->damping * qd[i];
}

/* qdd, leaving the angles' sines and cosines and D's factors for the partials. */
static int accelerate(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                      const double qd[3], const double tau[3], trig *t, ldl3 *fac, double qdd[3])
{
    double d[3][3], rhs[3];
    *t = trig_of(f, q);
    inertia_from(f, t, d);
    if (ldl3_factor(d, fac))
        return -1;
    net_torque(f, t, stops, q, qd, tau, rhs);
    ldl3_solve(fac, rhs, qdd);
    return 0;
}

int finger_acceleration(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                        const double qd[3], const double tau[3], double qdd[3])
{
    trig t;
    ldl3 fac;
    return accelerate(f, stops, q, qd, tau, &t, &fac, qdd);
}

/* d(net torque)/dq and /dqd, less the Coriolis part: gravity, springs, damping and stops.
 * dG_j/dq_k = -sum over links i >= max(j, k) of g_i sin(phi_i). */
static void conservative_partials(const fb_finger *f, const trig *t, const fb_stop_state *stops,
                                  double by_q[3][3], double by_qd[3][3])
{
    double tail[3];
    tail[2] = f->grav[2] * t->sp[2];
    tail[1] = f->grav[1] * t->sp[1] + tail[2];
    tail[0] = f->grav[0] * t->sp[0] + tail[1];
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++) {
            by_q[j][k] = tail[j > k ? j : k];
            by_qd[j][k] = 0.0;
        }
    for (int i = 0; i < 3; i++) {
        by_q[i][i] -= f->stiffness[i];
        by_qd[i][i] -= f->damping;
        if (stops->side[i] != 0) {
            by_q[i][i] -= f->stop_stiffness;
            by_qd[i][i] -= f->stop_damping;
        }
    }
}

/* Adds the Coriolis terms' partials and D's own: d(D^-1 r)/dq_k = D^-1 (dr/dq_k - dD/dq_k qdd). */
static void inertial_partials(const fb_finger *f, const trig *t, const double qd[3],
                              const double qdd[3], double by_q[3][3], double by_qd[3][3])
{
    dd_terms m = dd_sines(f, t);
    if (f->paper_variant) {
        /* Only the diagonal of D is kept, and no Coriolis terms. */
        m.p01 = m.p02 = m.r01 = m.r02 = m.r12 = 0.0;
    } else {
        dd_terms by_q2 = dd_terms_of(f->coef_c2 * t->c2, f->coef_c23 * t->c23, 0.0);
        dd_terms by_q3 = dd_terms_of(0.0, f->coef_c23 * t->c23, f->coef_c3 * t->c3);
        double h2[3], h3[3], hw[3][3];
        coriolis_with(&by_q2, qd, h2);
        coriolis_with(&by_q3, qd, h3);
        coriolis_by_w(&m, qd, hw);
        for (int i = 0; i < 3; i++) {
            by_q[i][1] -= h2[i];
            by_q[i][2] -= h3[i];
            for (int k = 0; k < 3; k++)
                by_qd[i][k] -= hw[i][k];
        }
    }
    double pa[3], ra[3]; /* -dD/dq2 qdd and -dD/dq3 qdd */
    p_times(&m, qdd, pa);
    r_times(&m, qdd, ra);
    for (int i = 0; i < 3; i++) {
        by_q[i][1] += pa[i];
        by_q[i][2] += ra[i];
    }
}

static void solve_columns(const ldl3 *fac, double m[3][3])
{
    for (int k = 0; k < 3; k++) {
        double col[3] = {m[0][k], m[1][k], m[2][k]}, x[3];
        ldl3_solve(fac, col, x);
        for (int i = 0; i < 3; i++)
            m[i][k] = x[i];
    }
}

static void add_outside(const fb_torque_partials *outside, double by_q[3][3], double by_qd[3][3])
{
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++) {
            by_q[j][k] += outside->by_q[j][k];
            by_qd[j][k] += outside->by_qd[j][k];
        }
}

int finger_acceleration_partials(const fb_finger *f, const fb_stop_state *stops, const double q[3],
                                 const double qd[3], const double tau[3],
                                 const fb_torque_partials *outside, fb_accel_partials *out)
{
    trig t;
    ldl3 fac;
    if (accelerate(f, stops, q, qd, tau, &t, &fac, out->qdd))
        return -1;
    conservative_partials(f, &t, stops, out->by_q, out->by_qd);
    if (outside)
        add_outside(outside, out->by_q, out->by_qd);
    inertial_partials(f, &t, qd, out->qdd, out->by_q, out->by_qd);
    solve_columns(&fac, out->by_q);
    solve_columns(&fac, out->by_qd);
    double per_newton[3];
    finger_tendon_torques(f, 1.0, per_newton);
    ldl3_solve(&fac, per_newton, out->by_force);
    return 0;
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
    return kinetic + potential + contact_energy(f, q);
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
    double dx = tip[0] - f->rest_tip[0], dy = tip[1] - f->rest_tip[1];
    return sqrt(dx * dx + dy * dy); /* lengths of a finger: no overflow for hypot to guard */
}

void finger_tendon_torques(const fb_finger *f, double tendon_force, double tau[3])
{
    double torque = tendon_force * f->offset;
    for (int i = 0; i < 3; i++)
        tau[i] = f->share[i] * torque;
}
