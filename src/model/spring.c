#include "fingerbench/model/spring.h"
#include "fingerbench/base/angle.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <math.h>

/* Table 3 gives "L = 20 x pi" but its numbers divide by 20 mm (README, The model: the paper's
 * slips). */
static const double PAPER_TABLE3_LENGTH_M = 20e-3;

double spiral_pitch(const fb_spiral *spiral)
{
    return (spiral->outer_radius_m - spiral->inner_radius_m) / spiral->turns;
}

static double spiral_growth(const fb_spiral *spiral)
{
    return spiral_pitch(spiral) / (2.0 * M_PI);
}

static double spiral_arc_integrand(double theta, void *data)
{
    const fb_spiral *spiral = data;
    double b = spiral_growth(spiral);
    double r = spiral->inner_radius_m + b * theta;
    return sqrt(b * b + r * r);
}

static int spiral_check(const fb_spiral *spiral, fb_error *err)
{
    if (!(spiral->inner_radius_m > 0.0) || !(spiral->outer_radius_m > spiral->inner_radius_m) ||
        !(spiral->turns > 0.0) || !isfinite(spiral->outer_radius_m) || !isfinite(spiral->turns))
        return fb_fail(err, "spiral needs 0 < r0 < r_out and turns > 0");
    return 0;
}

int spiral_length_quadrature(const fb_spiral *spiral, double *length_m, fb_error *err)
{
    if (spiral_check(spiral, err))
        return -1;
    fb_gsl_errors_returned();
    enum { WORKSPACE_INTERVALS = 64 };
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(WORKSPACE_INTERVALS);
    if (!ws)
        return fb_fail(err, "out of memory for the quadrature workspace");
    gsl_function f = {spiral_arc_integrand, (void *)spiral};
    double abserr = 0.0;
    int status = gsl_integration_qag(&f, 0.0, 2.0 * M_PI * spiral->turns, 0.0, 1e-13,
                                     WORKSPACE_INTERVALS, GSL_INTEG_GAUSS61, ws, length_m, &abserr);
    gsl_integration_workspace_free(ws);
    if (status != GSL_SUCCESS)
        return fb_fail(err, "spiral length quadrature failed: %s", gsl_strerror(status));
    return 0;
}

static double arc_primitive(double u, double b)
{
    return 0.5 * u * sqrt(u * u + b * b) + 0.5 * b * b * asinh(u / b);
}

double spiral_length_closed_form(const fb_spiral *spiral)
{
    double b = spiral_growth(spiral);
    return (arc_primitive(spiral->outer_radius_m, b) - arc_primitive(spiral->inner_radius_m, b)) /
           b;
}

double spring_stiffness_strip(double youngs_pa, double width_m, double thickness_m, double length_m)
{
    return youngs_pa * width_m * thickness_m * thickness_m * thickness_m / (12.0 * length_m);
}

double spring_stiffness_paper(double youngs_pa, double thickness_m)
{
    double k_per_deg =
        spring_stiffness_strip(youngs_pa, thickness_m, thickness_m, PAPER_TABLE3_LENGTH_M);
    return k_per_deg * FB_DEG_PER_RAD;
}

int spring_stiffness_geometry(double youngs_pa, double thickness_m, const fb_spiral *spiral,
                              double *k_nm_per_rad, fb_error *err)
{
    double length_m = 0.0;
    if (spiral_length_quadrature(spiral, &length_m, err))
        return -1;
    *k_nm_per_rad = spring_stiffness_strip(youngs_pa, spiral->width_m, thickness_m, length_m);
    return 0;
}

const char *spring_source_name(fb_stiffness_source source)
{
    switch (source) {
    case FB_STIFFNESS_PAPER:
        return "paper";
    case FB_STIFFNESS_GEOMETRY:
        return "geometry";
    case FB_STIFFNESS_FIXED:
        return "fixed";
    }
    return "?";
}

const char *spring_source_description(fb_stiffness_source source)
{
    switch (source) {
    case FB_STIFFNESS_PAPER:
        return "E t^4/(12 x 20 mm) read as N m/deg (paper Table 3)";
    case FB_STIFFNESS_GEOMETRY:
        return "E h t^3/(12 L), L of the spiral (Eq. 2, 5), N m/rad";
    case FB_STIFFNESS_FIXED:
        return "value set directly";
    }
    return "?";
}
