/* spring_export.h - the printable spring of a joint: the spiral whose geometry stiffness is the
 * joint's simulated one, written as an STL mesh (binary, or ASCII) or an OpenSCAD program, each
 * headed by its parameters, its stiffness beside the simulated one, and its checks. */
#ifndef FINGERBENCH_SPRING_EXPORT_H
#define FINGERBENCH_SPRING_EXPORT_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/config.h"
#include "fingerbench/model/spring_design.h"
#include "fingerbench/model/spring_mesh.h"

#include <stdbool.h>
#include <stdio.h>

typedef enum fb_spring_format {
    FB_SPRING_STL,
    FB_SPRING_STL_ASCII,
    FB_SPRING_SCAD
} fb_spring_format;

/* The print of joint `joint` (0..2) as its geometry convention has it: its own spiral and
 * thickness, the session's bore, ring and nozzle. */
void spring_print_from_config(const fb_config *cfg, int joint, fb_spring_print *out);

/* A design request for joint `joint`: its thickness, the material, its upper stop, the
 * session's bore, ring and nozzle, the default envelope; k is the joint's simulated one. */
int spring_request_for_joint(const fb_config *cfg, int joint, fb_spring_request *rq, fb_error *err);

/* The print `export spring` writes: the joint's own spiral when the geometry convention sets its
 * stiffness, else the design of its simulated k (-1 when the envelope cannot reach it). */
int spring_print_for_joint(const fb_config *cfg, int joint, fb_spring_print *out,
                           fb_spring_checks *checks, fb_error *err);

/* What set a joint's stiffness, for the screen and the headers: "paper", "geometry",
 * "Table 2 measured", "set". */
const char *spring_convention_of(const fb_config *cfg, int joint);

/* Joint `joint`'s own spiral as a line ("r0 2.73 mm, rout 4.39 mm, ..., L 13.7 mm"), for `get`
 * and `info` where the geometry convention sets its stiffness. */
void spring_describe_geometry(const fb_config *cfg, int joint, char *out, size_t len);

/* What the header says beside the geometry. */
typedef struct fb_spring_label {
    const char *material;
    double youngs_pa;
    double simulated_nm_per_rad; /* the joint's k in the simulation */
    const char *convention;      /* spring_convention_of */
    const fb_spring_checks *checks;
} fb_spring_label;

/* One line: the print's k in N m/deg (the panel's unit) and N m/rad, and how far it is from the
 * simulated k and what the lead-ins add. */
void spring_describe_stiffness(const fb_spring_print *p, const fb_spring_label *label, char *out,
                               size_t len);

/* From the file name's ending (.stl or .scad, any case) and whether ASCII STL is asked for; -1
 * with a message otherwise. */
int spring_format_of(const char *path, bool ascii, fb_spring_format *out, fb_error *err);

/* Writes the whole file to `out` (binary STL has NUL bytes: its length is what `out` took). */
int spring_write(FILE *out, fb_spring_format format, const fb_spring_print *p,
                 const fb_spring_label *label, fb_error *err);

#endif
