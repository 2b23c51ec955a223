/* DESIGN
 * Each link is a segment from its joint to the next (the last to the fingertip); against an
 * object it touches at the segment's point closest to the centre. The penetration is C1 in
 * the angles even where that point reaches a segment's end, and its gradient is the contact
 * point's Jacobian transpose times the normal (the point minimises the distance, so its own
 * motion along the link drops out): so the torques are exactly that Jacobian transpose times
 * the force, and with no damping they are the gradient of K delta^2 / 2. The torques' partials
 * are analytic too (arm_partials), for the stiff objects' sake: the Rosenbrock stepper's
 * order rests on its Jacobian. */
#include "fingerbench/model/contact.h"

#include <math.h>
#include <string.h>

int contact_check_object(const fb_object *o, fb_error *err)
{
    double reach = FB_OBJECT_MAX_REACH_M;
    if (!(o->radius > 0.0 && o->radius <= reach))
        return fb_fail(err, "object: the radius must be above 0 and at most %g mm", reach * 1e3);
    if (!(fabs(o->x) <= reach && fabs(o->y) <= reach))
        return fb_fail(err, "object: the centre must lie within %g mm of the base joint",
                       reach * 1e3);
    if (!(o->stiffness >= 0.0 && o->stiffness <= FB_OBJECT_MAX_STIFFNESS))
        return fb_fail(err, "object: the stiffness must be 0 .. %g N/m", FB_OBJECT_MAX_STIFFNESS);
    if (!(o->damping >= 0.0 && o->damping <= FB_OBJECT_MAX_DAMPING))
        return fb_fail(err, "object: the damping must be 0 .. %g N s/m", FB_OBJECT_MAX_DAMPING);
    if (!(o->pad >= 0.0 && o->pad <= FB_OBJECT_MAX_PAD_M))
        return fb_fail(err, "object: the pad must be 0 .. %g mm", FB_OBJECT_MAX_PAD_M * 1e3);
    return 0;
}

void contact_nearest(const double a[2], const double b[2], const double c[2], double p[2])
{
    double u[2] = {b[0] - a[0], b[1] - a[1]};
    double len = sqrt(u[0] * u[0] + u[1] * u[1]);
    u[0] /= len;
    u[1] /= len;
    double s = (c[0] - a[0]) * u[0] + (c[1] - a[1]) * u[1];
    s = s < 0.0 ? 0.0 : (s > len ? len : s);
    p[0] = a[0] + s * u[0];
    p[1] = a[1] + s * u[1];
}

/* Link `link` (from xy[link] to xy[link + 1]) against o. */
static void point_on(double xy[4][2], const fb_object *o, int link, const double qd[3],
                     fb_contact_point *out)
{
    const double *a = xy[link], *b = xy[link + 1], c[2] = {o->x, o->y};
    contact_nearest(a, b, c, out->p);
    double e[2] = {out->p[0] - o->x, out->p[1] - o->y};
    double d = sqrt(e[0] * e[0] + e[1] * e[1]);
    /* A centre on the link itself: any normal is as good; the link's own left one. */
    double len = sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
    out->n[0] = d > 0.0 ? e[0] / d : -(b[1] - a[1]) / len;
    out->n[1] = d > 0.0 ? e[1] / d : (b[0] - a[0]) / len;
    out->delta = o->radius + o->pad - d;
    out->delta_rate = 0.0;
    for (int j = 0; j < 3; j++) {
        double rx = out->p[0] - xy[j][0], ry = out->p[1] - xy[j][1];
        out->arm[j] = j <= link ? rx * out->n[1] - ry * out->n[0] : 0.0;
        out->delta_rate -= out->arm[j] * qd[j];
    }
}

void contact_point(const fb_finger *f, const fb_object *o, int link, const double q[3],
                   const double qd[3], fb_contact_point *out)
{
    double xy[4][2];
    finger_positions(f, q, xy);
    point_on(xy, o, link, qd, out);
}

int contact_overlaps_straight(const fb_finger *f, const fb_object *o)
{
    static const double zero[3] = {0.0, 0.0, 0.0};
    for (int link = 0; link < 3; link++) {
        fb_contact_point c;
        contact_point(f, o, link, zero, zero, &c);
        if (c.delta > 0.0)
            return 1;
    }
    return 0;
}

/* K delta + C delta': the force law before it is clipped at 0. */
static double push(const fb_object *o, const fb_contact_point *c)
{
    return o->stiffness * c->delta + o->damping * c->delta_rate;
}

static int side_of(const fb_object *o, const fb_contact_point *c)
{
    if (!(c->delta > 0.0))
        return 0;
    return push(o, c) > 0.0 ? 1 : -1;
}

fb_contact_sides contact_sides(const fb_finger *f, const double q[3], const double qd[3])
{
    fb_contact_sides s;
    memset(&s, 0, sizeof s);
    if (f->object_count == 0)
        return s;
    double xy[4][2];
    finger_positions(f, q, xy);
    for (int k = 0; k < f->object_count; k++)
        for (int link = 0; link < 3; link++) {
            fb_contact_point c;
            point_on(xy, &f->objects[k], link, qd, &c);
            s.side[3 * k + link] = (signed char)side_of(&f->objects[k], &c);
        }
    return s;
}

void contact_add_torques(const fb_finger *f, const fb_contact_sides *sides, const double q[3],
                         const double qd[3], double tau[3])
{
    double xy[4][2];
    int positioned = 0;
    for (int pair = 0; pair < 3 * f->object_count; pair++) {
        if (sides->side[pair] != 1)
            continue;
        if (!positioned++)
            finger_positions(f, q, xy);
        fb_contact_point c;
        const fb_object *o = &f->objects[pair / 3];
        point_on(xy, o, pair % 3, qd, &c);
        double force = push(o, &c);
        for (int j = 0; j < 3; j++)
            tau[j] += force * c.arm[j];
    }
}

/* z of a x b. */
static double cross2(const double a[2], const double b[2])
{
    return a[0] * b[1] - a[1] * b[0];
}

/* The motion of a point at `at` per unit of q_k when it turns with joint k: z x (at - r_k). */
static void turned(double xy[4][2], const double at[2], int k, double out[2])
{
    out[0] = -(at[1] - xy[k][1]);
    out[1] = at[0] - xy[k][0];
}

/* g[m][k] = d arm_m / d q_k for link `link` against o, c its contact point. Inside the segment
 * n is the link's normal (sign sigma) and arm_m = sigma (centre - r_m) . u, u along the link;
 * at an end the point is that material end E, and arm_m = z of (E - r_m) x n with n turning
 * as E moves. */
static void arm_partials(double xy[4][2], const fb_object *o, int link, const fb_contact_point *c,
                         double g[3][3])
{
    const double *a = xy[link], *b = xy[link + 1], centre[2] = {o->x, o->y};
    double len = hypot(b[0] - a[0], b[1] - a[1]);
    double u[2] = {(b[0] - a[0]) / len, (b[1] - a[1]) / len}, w[2] = {-u[1], u[0]};
    double s = (centre[0] - a[0]) * u[0] + (centre[1] - a[1]) * u[1];
    double d = hypot(c->p[0] - centre[0], c->p[1] - centre[1]);
    double sigma = c->n[0] * w[0] + c->n[1] * w[1] > 0.0 ? 1.0 : -1.0;
    int inside = s > 0.0 && s < len;
    memset(g, 0, sizeof(double[3][3]));
    for (int k = 0; k <= link; k++) {
        double moved[2], dn[2] = {0.0, 0.0};
        turned(xy, c->p, k, moved);
        double along = c->n[0] * moved[0] + c->n[1] * moved[1];
        if (d > 0.0)
            for (int i = 0; i < 2; i++)
                dn[i] = (moved[i] - c->n[i] * along) / d;
        for (int m = 0; m <= link; m++) {
            double dr[2] = {0.0, 0.0}, from[2] = {c->p[0] - xy[m][0], c->p[1] - xy[m][1]};
            if (k < m)
                turned(xy, xy[m], k, dr);
            if (inside) {
                double to_centre[2] = {centre[0] - xy[m][0], centre[1] - xy[m][1]};
                g[m][k] = sigma * (-(dr[0] * u[0] + dr[1] * u[1]) + to_centre[0] * w[0] +
                                   to_centre[1] * w[1]);
            } else {
                double rel[2] = {moved[0] - dr[0], moved[1] - dr[1]};
                g[m][k] = cross2(rel, c->n) + cross2(from, dn);
            }
        }
    }
}

/* tau_j = F arm_j, F = K delta + C delta', delta' = -arm . qd and d delta / dq = -arm: so
 * d tau_j/dq_k = arm_j dF/dq_k + F g[j][k], dF/dq_k = -K arm_k - C sum_m qd_m g[m][k], and
 * d tau_j/dqd_k = -C arm_j arm_k. */
void contact_add_partials(const fb_finger *f, const fb_contact_sides *sides, const double q[3],
                          const double qd[3], double by_q[3][3], double by_qd[3][3])
{
    double xy[4][2];
    finger_positions(f, q, xy);
    for (int pair = 0; pair < 3 * f->object_count; pair++) {
        if (sides->side[pair] != 1)
            continue;
        const fb_object *o = &f->objects[pair / 3];
        fb_contact_point c;
        double g[3][3];
        point_on(xy, o, pair % 3, qd, &c);
        arm_partials(xy, o, pair % 3, &c, g);
        double force = push(o, &c);
        for (int k = 0; k < 3; k++) {
            double by_qk = -o->stiffness * c.arm[k];
            for (int m = 0; m < 3; m++)
                by_qk -= o->damping * qd[m] * g[m][k];
            for (int j = 0; j < 3; j++) {
                by_q[j][k] += c.arm[j] * by_qk + force * g[j][k];
                by_qd[j][k] -= o->damping * c.arm[j] * c.arm[k];
            }
        }
    }
}

void contact_forces(const fb_finger *f, const double q[3], const double qd[3], double link_n[3],
                    double *total_n)
{
    link_n[0] = link_n[1] = link_n[2] = *total_n = 0.0;
    if (f->object_count == 0)
        return;
    double xy[4][2];
    finger_positions(f, q, xy);
    for (int pair = 0; pair < 3 * f->object_count; pair++) {
        fb_contact_point c;
        const fb_object *o = &f->objects[pair / 3];
        point_on(xy, o, pair % 3, qd, &c);
        if (side_of(o, &c) == 1)
            link_n[pair % 3] += push(o, &c);
    }
    *total_n = link_n[0] + link_n[1] + link_n[2];
}

double contact_energy(const fb_finger *f, const double q[3])
{
    static const double still[3] = {0.0, 0.0, 0.0};
    double energy = 0.0;
    for (int pair = 0; pair < 3 * f->object_count; pair++) {
        fb_contact_point c;
        contact_point(f, &f->objects[pair / 3], pair % 3, q, still, &c);
        if (c.delta > 0.0)
            energy += 0.5 * f->objects[pair / 3].stiffness * c.delta * c.delta;
    }
    return energy;
}

int contact_changed_events(const fb_contact_sides *a, const fb_contact_sides *b, int *events)
{
    int n = 0;
    for (int pair = 0; pair < FB_CONTACT_PAIRS; pair++) {
        int from = a->side[pair], to = b->side[pair];
        if (from != to)
            events[n++] = 2 * pair + (from != 0 && to != 0);
    }
    return n;
}

double contact_event_value(const fb_finger *f, int event, const double q[3], const double qd[3])
{
    int pair = event / 2;
    fb_contact_point c;
    const fb_object *o = &f->objects[pair / 3];
    contact_point(f, o, pair % 3, q, qd, &c);
    return event % 2 ? push(o, &c) : c.delta;
}

void contact_adopt_side(fb_contact_sides *sides, const fb_contact_sides *target, int event)
{
    sides->side[event / 2] = target->side[event / 2];
}
