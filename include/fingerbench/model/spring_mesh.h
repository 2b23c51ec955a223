/* spring_mesh.h - the printable spiral spring as a closed triangle mesh: the Archimedean strip of
 * the geometry convention joined by radial lead-ins to a bored hub and an outer mounting ring,
 * extruded to width h. */
#ifndef FINGERBENCH_SPRING_MESH_H
#define FINGERBENCH_SPRING_MESH_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/spring.h"

/* The angular resolution of an exported spring's curves. */
enum { FB_SPRING_SEGMENTS_PER_TURN = 180 };

/* What a print needs beyond the spiral: the strip's thickness and the mounting parts. */
typedef struct fb_spring_print {
    fb_spiral spiral;       /* r0, rout, turns, width h (the extrusion height) */
    double thickness_m;     /* t, measured normal to the strip's centre line */
    double bore_diameter_m; /* hole through the hub, whose outer radius is r0 */
    double ring_width_m;    /* radial width of the ring */
    double nozzle_m;        /* the gap left between the strip and the hub and the ring */
    int segments_per_turn;  /* angular resolution of every curve */
} fb_spring_print;

/* Where the strip meets the hub and the ring. The strip's ends are its spiral's, at r0 and rout;
 * a solid sector (the lead-in) carries each end radially to the hub or the ring, which stand a
 * gap away from the strip's edges, so no crevice narrower than that gap forms along the strip
 * and the free strip is exactly the spiral of length L. */
typedef struct fb_spring_outline {
    double hub_radius_m;   /* the hub's outer circle */
    double ring_radius_m;  /* the ring's inner circle; the part's outer radius is this + ring */
    double hub_gap_m;      /* between the strip's inner edge at r0 and the hub */
    double ring_gap_m;     /* between the strip's outer edge at rout and the ring */
    int hub_lead_segments; /* the lead-ins' angular spans, in segments of the curves */
    int ring_lead_segments;
} fb_spring_outline;

/* The lead-ins span LEAD_IN_THICKNESSES strip thicknesses along the strip, so that they bend
 * (LEAD_IN_THICKNESSES)^3 times less than the strip does over that length. */
enum { FB_LEAD_IN_THICKNESSES = 6 };

void spring_print_outline(const fb_spring_print *p, fb_spring_outline *out);

/* The outer diameter of the printed part: ring included. */
double spring_print_diameter(const fb_spring_print *p);

/* The lead-ins' own bending, as a fraction of the strip's compliance: what the print adds to
 * the geometry convention's k. */
double spring_print_lead_in_compliance(const fb_spring_print *p, double length_m);

/* An indexed mesh in metres; triangles wind counter-clockwise seen from outside. */
typedef struct fb_mesh {
    double (*vertex)[3];
    int (*triangle)[3];
    int vertex_count, triangle_count;
} fb_mesh;

/* Half the strip's radial extent at centre-line radius r: the radial offset t/2 sqrt(1 +
 * (b/r)^2), b = pitch / (2 pi), gives the thickness t normal to the curve and an area of L t. */
double spring_print_half_width(const fb_spring_print *p, double r);

/* Refuses a spring that cannot be printed: touching turns, a bore wider than the hub, ... */
int spring_print_check(const fb_spring_print *p, fb_error *err);

/* Builds the closed, manifold mesh (every edge in exactly two triangles, outward normals). */
int spring_mesh_build(const fb_spring_print *p, fb_mesh *out, fb_error *err);

void mesh_free(fb_mesh *m);

/* The outward normal of triangle i, unit length. */
void mesh_triangle_normal(const fb_mesh *m, int i, double n[3]);

#endif
