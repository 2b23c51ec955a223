/* contact.h - the links against fixed circular objects: closest points, penetration, the
 * frictionless spring-damper force, its joint torques (the contact point's Jacobian transpose)
 * and the sides that the integrator freezes between contact events. */
#ifndef FINGERBENCH_CONTACT_H
#define FINGERBENCH_CONTACT_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/finger.h"

/* One (object, link) pair per entry: pair = object * 3 + link. */
enum { FB_CONTACT_PAIRS = FB_OBJECTS_MAX * 3 };

/* The ranges `object` takes (macros, so help text can print them), SI. */
#define FB_OBJECT_MAX_REACH_M 1.0 /* |X|, |Y| and R */
#define FB_OBJECT_MAX_STIFFNESS 1e5
#define FB_OBJECT_MAX_DAMPING 100.0
#define FB_OBJECT_MAX_PAD_M 0.05

/* Each pair's side: 0 apart (delta <= 0), 1 pressing (delta > 0 and K delta + C delta' > 0),
 * -1 touching without force (the damper would pull: the force is clipped to 0). */
typedef struct fb_contact_sides {
    signed char side[FB_CONTACT_PAIRS];
} fb_contact_sides;

/* One link against one object at an instant. */
typedef struct fb_contact_point {
    double p[2];       /* the point of the link closest to the centre, m */
    double n[2];       /* unit vector from the centre to p */
    double delta;      /* R + P - |p - c|, m */
    double delta_rate; /* d delta / dt of the link's material point at p, m/s */
    double arm[3];     /* joint torque per newton along n: z of (p - r_j) x n, 0 beyond the link */
} fb_contact_point;

/* The point of the segment from a to b closest to c, into p (any one unit for all). */
void contact_nearest(const double a[2], const double b[2], const double c[2], double p[2]);

/* Refuses an object out of range (R > 0, K, C, P >= 0, all finite and bounded). */
int contact_check_object(const fb_object *o, fb_error *err);

/* Whether the object overlaps the straight finger (q = 0): it pushes at once. */
int contact_overlaps_straight(const fb_finger *f, const fb_object *o);

/* Link `link` against object o at angles q, speeds qd. */
void contact_point(const fb_finger *f, const fb_object *o, int link, const double q[3],
                   const double qd[3], fb_contact_point *out);

/* The sides the state implies (all 0 without objects). */
fb_contact_sides contact_sides(const fb_finger *f, const double q[3], const double qd[3]);

/* Adds the contact torques under frozen sides (pressing pairs push with K delta + C delta',
 * unclipped) to tau. */
void contact_add_torques(const fb_finger *f, const fb_contact_sides *sides, const double q[3],
                         const double qd[3], double tau[3]);

/* The partials of those torques, added in: [j][k] = d tau_j / d q_k and / d qd_k. */
void contact_add_partials(const fb_finger *f, const fb_contact_sides *sides, const double q[3],
                          const double qd[3], double by_q[3][3], double by_qd[3][3]);

/* The force each link feels, max(0, K delta + C delta') where delta > 0, summed over objects:
 * per link (N) and the total; what the trace shows. */
void contact_forces(const fb_finger *f, const double q[3], const double qd[3], double link_n[3],
                    double *total_n);

/* K delta^2 / 2 over the pairs in contact: the objects' share of the energy (exact for C = 0). */
double contact_energy(const fb_finger *f, const double q[3]);

/* Pairs whose side differs; an event number per pair: 2 pair for delta crossing 0, 2 pair + 1
 * for K delta + C delta' crossing 0 (pressing to touching). Returns how many, at most
 * FB_CONTACT_PAIRS. */
int contact_changed_events(const fb_contact_sides *a, const fb_contact_sides *b, int *events);

/* The event's function at (q, qd): its zero is the crossing. */
double contact_event_value(const fb_finger *f, int event, const double q[3], const double qd[3]);

/* Takes up the side of the event's pair from `target`. */
void contact_adopt_side(fb_contact_sides *sides, const fb_contact_sides *target, int event);

#endif
