/* spring.h - the 3D-printed Archimedean spiral spring joint: its length and its stiffness.
 * Stiffness always comes back in N m/rad; the convention that produced it is named for display. */
#ifndef FINGERBENCH_SPRING_H
#define FINGERBENCH_SPRING_H

#include "fingerbench/base/error.h"

/* Where a joint's stiffness comes from (README, The model: Springs). */
typedef enum fb_stiffness_source {
    FB_STIFFNESS_PAPER,    /* E t^4 / (12 * 20 mm), read as N m/deg, as Table 3 does */
    FB_STIFFNESS_GEOMETRY, /* E h t^3 / (12 L), L from the spiral's own geometry, N m/rad */
    FB_STIFFNESS_FIXED     /* a value the user typed, or a named preset such as Table 2's */
} fb_stiffness_source;

/* The spiral r(theta) = r0 + b theta, b = pitch / (2 pi), over `turns` turns. */
typedef struct fb_spiral {
    double inner_radius_m; /* r0 */
    double outer_radius_m; /* r0 + pitch * turns */
    double turns;          /* n */
    double width_m;        /* h, the strip's height out of the spiral's plane */
} fb_spiral;

/* The radial gap per turn. */
double spiral_pitch(const fb_spiral *spiral);

/* Eq. 2 by GSL adaptive quadrature. */
int spiral_length_quadrature(const fb_spiral *spiral, double *length_m, fb_error *err);

/* Eq. 2 in closed form, (1/b) [u/2 sqrt(u^2+b^2) + b^2/2 asinh(u/b)] from r0 to r_out. */
double spiral_length_closed_form(const fb_spiral *spiral);

/* The strip's Castigliano stiffness E h t^3 / (12 L), in N m/rad. */
double spring_stiffness_strip(double youngs_pa, double width_m, double thickness_m,
                              double length_m);

/* The paper's Table 3 convention: E t^4 / (12 * 20 mm) taken as N m/deg, returned in N m/rad. */
double spring_stiffness_paper(double youngs_pa, double thickness_m);

/* The geometry convention: the strip stiffness with L from the spiral, in N m/rad. */
int spring_stiffness_geometry(double youngs_pa, double thickness_m, const fb_spiral *spiral,
                              double *k_nm_per_rad, fb_error *err);

/* A short name and a one-line description of a stiffness source, for the screen. */
const char *spring_source_name(fb_stiffness_source source);
const char *spring_source_description(fb_stiffness_source source);

#endif
