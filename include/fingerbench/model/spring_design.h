/* spring_design.h - finds the printable spiral whose geometry stiffness is a given k inside an
 * envelope, and checks a print for printability and strength (README, Printable springs). */
#ifndef FINGERBENCH_SPRING_DESIGN_H
#define FINGERBENCH_SPRING_DESIGN_H

#include "fingerbench/base/error.h"
#include "fingerbench/model/spring_mesh.h"

#include <stdbool.h>
#include <stddef.h>

/* The paper's layer height (Table 1), and its finger's longest link (Table 2), which we take as
 * the widest section a spring may fill: outer diameter and strip width. */
#define FB_SPRING_LAYER_M 0.25e-3
#define FB_SPRING_ENVELOPE_M 12e-3
/* The fewest turns a design has (below a quarter turn the strip is a spoke, not a spiral), and
 * the most (the `turns` parameter's bound). */
#define FB_SPRING_TURNS_MIN 0.25
#define FB_SPRING_TURNS_MAX 50.0
/* The fewest layers a designed strip is high. */
enum { FB_SPRING_LAYERS_MIN = 4 };

typedef struct fb_spring_request {
    double k_nm_per_rad; /* the stiffness to reach */
    double youngs_pa;
    double yield_pa;       /* NAN: unknown, the strength check fails */
    double thickness_m;    /* t, never changed by the designer */
    double upper_stop_rad; /* the largest flexion the joint reaches */
    double bore_m, ring_m, nozzle_m, layer_m;
    double diameter_max_m, width_max_m; /* the envelope */
    double diameter_m, width_m, turns;  /* given by the user, or 0: the designer's to choose */
    int segments_per_turn;
} fb_spring_request;

/* The request's defaults: the envelope of FB_SPRING_ENVELOPE_M, Table 1's layers, the rest 0. */
void spring_request_defaults(fb_spring_request *rq);

typedef enum fb_spring_check {
    FB_CHECK_GAP,       /* gap between turns at the upper stop >= 2 nozzle widths */
    FB_CHECK_THICKNESS, /* t >= one nozzle width */
    FB_CHECK_LAYERS,    /* h a whole number of layers, within a tenth of a layer */
    FB_CHECK_CREVICE,   /* the gaps at hub and ring >= one nozzle width */
    FB_CHECK_STRESS,    /* bending stress at the upper stop below the yield strength */
    FB_CHECK_COUNT
} fb_spring_check;

typedef struct fb_spring_checks {
    bool passed[FB_CHECK_COUNT];
    double value[FB_CHECK_COUNT], limit[FB_CHECK_COUNT]; /* SI, layers for FB_CHECK_LAYERS */
    double stiffness_nm_per_rad;                         /* the print's geometry k */
    double length_m;                                     /* its strip's, Eq. 2 */
    double yield_angle_rad;                              /* where the strip reaches yield */
    int failed;
} fb_spring_checks;

/* Runs every check on a print (the request gives material, stop, nozzle and layer). */
int spring_checks_run(const fb_spring_print *p, const fb_spring_request *rq, fb_spring_checks *out,
                      fb_error *err);

/* One check as a line: "gap between turns at the upper stop 0.93 mm >= 0.8 mm: ok". */
void spring_check_describe(const fb_spring_checks *c, fb_spring_check which, char *out, size_t len);

/* The failed checks' names, comma-separated ("" when all pass). */
void spring_checks_failed_names(const fb_spring_checks *c, char *out, size_t len);

/* Designs the print: whole layers of h from the widest down, and for each a root (GSL's Brent)
 * of L(s) - E h t^3 / (12 k) along one path through the free dimensions (outer radius, then
 * turns). The first design that passes every check wins, else the one that fails the fewest.
 * -1 when no spiral in the envelope has the stiffness: the message says what it reaches and the
 * thickness or width that would give k. */
int spring_design(const fb_spring_request *rq, fb_spring_print *out, fb_spring_checks *checks,
                  fb_error *err);

#endif
