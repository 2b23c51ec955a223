/* spring_export.h - writes a joint's printable spring as an STL mesh (binary, or ASCII) or as an
 * OpenSCAD program, each headed by its parameters and the stiffness the model predicts for them. */
#ifndef FINGERBENCH_SPRING_EXPORT_H
#define FINGERBENCH_SPRING_EXPORT_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/config.h"
#include "fingerbench/model/spring_mesh.h"

#include <stdbool.h>
#include <stdio.h>

enum { FB_SPRING_SEGMENTS_PER_TURN = 180 };

typedef enum fb_spring_format {
    FB_SPRING_STL,
    FB_SPRING_STL_ASCII,
    FB_SPRING_SCAD
} fb_spring_format;

/* The print of joint `joint` (0..2): the session's spiral with that joint's thickness. */
void spring_print_from_config(const fb_config *cfg, int joint, fb_spring_print *out);

/* From the file name's ending (.stl or .scad, any case) and whether ASCII STL is asked for; -1
 * with a message otherwise. */
int spring_format_of(const char *path, bool ascii, fb_spring_format *out, fb_error *err);

/* Writes the whole file to `out` (binary STL has NUL bytes: its length is what `out` took).
 * `stiffness` is in N m/rad (geometry convention). */
int spring_write(FILE *out, fb_spring_format format, const fb_spring_print *p, const char *material,
                 double youngs_pa, double *stiffness, fb_error *err);

#endif
