/* spring_mesh.h - the printable spiral spring as a closed triangle mesh: the Archimedean strip of
 * the geometry convention joined to a bored hub and an outer mounting ring, extruded to width h. */
#ifndef FINGERBENCH_SPRING_MESH_H
#define FINGERBENCH_SPRING_MESH_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/spring.h"

/* What a print needs beyond the spiral: the strip's thickness and the mounting parts. */
typedef struct fb_spring_print {
    fb_spiral spiral;       /* r0, rout, turns, width h (the extrusion height) */
    double thickness_m;     /* t, measured normal to the strip's centre line */
    double bore_diameter_m; /* hole through the hub, whose outer radius is r0 */
    double ring_width_m;    /* radial width of the ring outside rout */
    int segments_per_turn;  /* angular resolution of every curve */
} fb_spring_print;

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
