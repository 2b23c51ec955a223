/* DESIGN
 * A design is a spiral whose strip's inner edge at r0 stands a nozzle-wide gap off a hub that
 * keeps a nozzle-wide wall round its bore, and whose outer edge at rout stands a gap inside the
 * ring; so the radii follow from the outer edge's radius c and the turns n (the strip's
 * half-width depends a little on the pitch, hence the fixed point in spiral_between). Its
 * length L grows along one path s in [0, 2]: first c from the smallest that still holds a
 * quarter turn to the envelope's, then n from a quarter turn to as many as fit. For each strip
 * width h the stiffness is met by L = E h t^3 / (12 k), found on that path by Brent. */
#include "fingerbench/model/spring_design.h"
#include "fingerbench/base/angle.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

void spring_request_defaults(fb_spring_request *rq)
{
    memset(rq, 0, sizeof *rq);
    rq->yield_pa = NAN;
    rq->layer_m = FB_SPRING_LAYER_M;
    rq->diameter_max_m = FB_SPRING_ENVELOPE_M;
    rq->width_max_m = FB_SPRING_ENVELOPE_M;
    rq->segments_per_turn = FB_SPRING_SEGMENTS_PER_TURN;
}

/* ---- checks ---- */

static const char *const CHECK_NAMES[FB_CHECK_COUNT] = {
    "gap between turns at the upper stop", "strip thickness t", "strip width h",
    "gap where the strip meets hub and ring", "bending stress at the upper stop"};

static double gap_at_stop(const fb_spring_print *p, double stop_rad)
{
    const fb_spiral *s = &p->spiral;
    double turns = s->turns + stop_rad / (2.0 * M_PI);
    if (turns <= 1.0)
        return INFINITY; /* no turn faces another */
    return (s->outer_radius_m - s->inner_radius_m) / turns -
           2.0 * spring_print_half_width(p, s->inner_radius_m);
}

static void check_set(fb_spring_checks *c, fb_spring_check which, double value, double limit,
                      bool passed)
{
    c->value[which] = value;
    c->limit[which] = limit;
    c->passed[which] = passed;
    c->failed += !passed;
}

int spring_checks_run(const fb_spring_print *p, const fb_spring_request *rq, fb_spring_checks *out,
                      fb_error *err)
{
    memset(out, 0, sizeof *out);
    if (spring_print_check(p, err) || spiral_length_quadrature(&p->spiral, &out->length_m, err))
        return -1;
    const double slack = 1.0 - 1e-9, t = p->thickness_m, h = p->spiral.width_m;
    out->stiffness_nm_per_rad = spring_stiffness_strip(rq->youngs_pa, h, t, out->length_m);
    double gap = gap_at_stop(p, rq->upper_stop_rad);
    check_set(out, FB_CHECK_GAP, gap, 2.0 * p->nozzle_m, gap >= 2.0 * p->nozzle_m * slack);
    check_set(out, FB_CHECK_THICKNESS, t, p->nozzle_m, t >= p->nozzle_m * slack);
    double layers = h / rq->layer_m;
    check_set(out, FB_CHECK_LAYERS, layers, round(layers),
              round(layers) >= 1.0 && fabs(layers - round(layers)) <= 0.1);
    fb_spring_outline o;
    spring_print_outline(p, &o);
    double crevice = fmin(o.hub_gap_m, o.ring_gap_m);
    check_set(out, FB_CHECK_CREVICE, crevice, p->nozzle_m, crevice >= p->nozzle_m * slack);
    double k = out->stiffness_nm_per_rad;
    double stress = 6.0 * k * rq->upper_stop_rad / (h * t * t);
    check_set(out, FB_CHECK_STRESS, stress, rq->yield_pa, stress < rq->yield_pa);
    out->yield_angle_rad = rq->yield_pa * h * t * t / (6.0 * k);
    return 0;
}

void spring_check_describe(const fb_spring_checks *c, fb_spring_check which, char *out, size_t len)
{
    const char *verdict = c->passed[which] ? "ok" : "FAILS";
    double v = c->value[which], lim = c->limit[which];
    switch (which) {
    case FB_CHECK_GAP:
        if (isinf(v))
            snprintf(out, len, "%s: no turns face each other: %s", CHECK_NAMES[which], verdict);
        else
            snprintf(out, len, "%s %.3g mm (needs %.3g mm, 2 nozzle widths): %s",
                     CHECK_NAMES[which], v * 1e3, lim * 1e3, verdict);
        return;
    case FB_CHECK_THICKNESS:
    case FB_CHECK_CREVICE:
        snprintf(out, len, "%s %.3g mm (needs %.3g mm, the nozzle): %s", CHECK_NAMES[which],
                 v * 1e3, lim * 1e3, verdict);
        return;
    case FB_CHECK_LAYERS:
        snprintf(out, len, "%s %.4g layers of %.3g mm (needs a whole number within 0.1): %s",
                 CHECK_NAMES[which], v, FB_SPRING_LAYER_M * 1e3, verdict);
        return;
    case FB_CHECK_STRESS:
        if (isnan(lim))
            snprintf(out, len,
                     "%s %.3g MPa: the material has no yield strength (material "
                     "define ... yield=..): %s",
                     CHECK_NAMES[which], v * 1e-6, verdict);
        else
            snprintf(out, len, "%s %.3g MPa (needs below the yield strength, %.3g MPa): %s",
                     CHECK_NAMES[which], v * 1e-6, lim * 1e-6, verdict);
        return;
    case FB_CHECK_COUNT:
        break;
    }
    snprintf(out, len, "?");
}

void spring_checks_failed_names(const fb_spring_checks *c, char *out, size_t len)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < FB_CHECK_COUNT && used < len; i++)
        if (!c->passed[i])
            used +=
                (size_t)snprintf(out + used, len - used, "%s%s", used ? ", " : "", CHECK_NAMES[i]);
}

/* ---- the design path ---- */

typedef struct design_path {
    const fb_spring_request *rq;
    double inner_edge, c_lo, c_hi, n_lo, n_hi;
    double s_lo, s_hi;
    double width, target_length; /* for the root finder */
    int failed;
} design_path;

/* The spiral of n turns whose strip's edges are at path->inner_edge and c. */
static void spiral_between(const design_path *dp, double n, double c, double width,
                           fb_spring_print *p)
{
    const fb_spring_request *rq = dp->rq;
    memset(p, 0, sizeof *p);
    p->thickness_m = rq->thickness_m;
    p->bore_diameter_m = rq->bore_m;
    p->ring_width_m = rq->ring_m;
    p->nozzle_m = rq->nozzle_m;
    p->segments_per_turn = rq->segments_per_turn;
    fb_spiral *s = &p->spiral;
    s->turns = n;
    s->width_m = width;
    s->inner_radius_m = dp->inner_edge + 0.5 * rq->thickness_m;
    s->outer_radius_m = c - 0.5 * rq->thickness_m;
    enum { FIXED_POINT_STEPS = 40 };
    for (int i = 0; i < FIXED_POINT_STEPS && s->outer_radius_m > s->inner_radius_m; i++) {
        double r0 = dp->inner_edge + spring_print_half_width(p, s->inner_radius_m);
        double rout = c - spring_print_half_width(p, s->outer_radius_m);
        s->inner_radius_m = r0;
        s->outer_radius_m = rout;
    }
}

static void path_point(const design_path *dp, double s, double *n, double *c)
{
    if (s <= 1.0) {
        *n = dp->n_lo;
        *c = dp->c_lo + s * (dp->c_hi - dp->c_lo);
    } else {
        *n = dp->n_lo + (s - 1.0) * (dp->n_hi - dp->n_lo);
        *c = dp->c_hi;
    }
}

static void path_print(const design_path *dp, double s, double width, fb_spring_print *p)
{
    double n = 0.0, c = 0.0;
    path_point(dp, s, &n, &c);
    spiral_between(dp, n, c, width, p);
}

static bool valid(const design_path *dp, double n, double c)
{
    fb_spring_print p;
    spiral_between(dp, n, c, dp->rq->layer_m, &p);
    return spring_print_check(&p, NULL) == 0;
}

/* The boundary of a monotone predicate between a (true) and b (false). */
static double bisect_valid(const design_path *dp, double a, double b, bool on_turns)
{
    enum { STEPS = 60 };
    for (int i = 0; i < STEPS; i++) {
        double mid = 0.5 * (a + b);
        bool ok = on_turns ? valid(dp, mid, dp->c_hi) : valid(dp, dp->n_lo, mid);
        *(ok ? &a : &b) = mid;
    }
    return a;
}

static double path_length(double s, void *data)
{
    design_path *dp = data;
    fb_spring_print p;
    path_print(dp, s, dp->width, &p);
    double length = NAN;
    if (spiral_length_quadrature(&p.spiral, &length, NULL))
        dp->failed = 1;
    return length - dp->target_length;
}

static int path_make(const fb_spring_request *rq, design_path *dp, fb_error *err)
{
    memset(dp, 0, sizeof *dp);
    dp->rq = rq;
    double diameter = rq->diameter_m > 0.0 ? rq->diameter_m : rq->diameter_max_m;
    dp->inner_edge = 0.5 * rq->bore_m + 2.0 * rq->nozzle_m;
    dp->c_hi = 0.5 * diameter - rq->ring_m - rq->nozzle_m;
    dp->n_lo = rq->turns > 0.0 ? rq->turns : FB_SPRING_TURNS_MIN;
    if (!valid(dp, dp->n_lo, dp->c_hi))
        return fb_fail(err,
                       "no spiral of %.4g turns and t = %.3g mm fits an outer diameter of %.4g mm "
                       "with a %.3g mm bore, a %.3g mm ring and %.3g mm gaps",
                       dp->n_lo, rq->thickness_m * 1e3, diameter * 1e3, rq->bore_m * 1e3,
                       rq->ring_m * 1e3, rq->nozzle_m * 1e3);
    dp->c_lo =
        rq->diameter_m > 0.0 ? dp->c_hi : bisect_valid(dp, dp->c_hi, dp->inner_edge, false) + 1e-9;
    dp->n_hi = rq->turns > 0.0 ? dp->n_lo : bisect_valid(dp, dp->n_lo, FB_SPRING_TURNS_MAX, true);
    dp->s_lo = dp->c_lo < dp->c_hi ? 0.0 : 1.0;
    dp->s_hi = dp->n_hi > dp->n_lo ? 2.0 : 1.0;
    return 0;
}

static int path_root(design_path *dp, double *s_out)
{
    gsl_function f = {path_length, dp};
    gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!solver || gsl_root_fsolver_set(solver, &f, dp->s_lo, dp->s_hi) != GSL_SUCCESS) {
        gsl_root_fsolver_free(solver);
        return -1;
    }
    int status = GSL_CONTINUE;
    enum { MAX_ITERATIONS = 200 };
    for (int i = 0; i < MAX_ITERATIONS && status == GSL_CONTINUE && !dp->failed; i++) {
        if (gsl_root_fsolver_iterate(solver) != GSL_SUCCESS)
            break;
        status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver),
                                        gsl_root_fsolver_x_upper(solver), 1e-13, 0.0);
    }
    *s_out = gsl_root_fsolver_root(solver);
    gsl_root_fsolver_free(solver);
    return status == GSL_SUCCESS && !dp->failed ? 0 : -1;
}

/* The strip lengths needed for widths h, against what the path holds: E h t^3 / (12 k L). */
static double needed_length(const fb_spring_request *rq, double width)
{
    double t = rq->thickness_m;
    return rq->youngs_pa * width * t * t * t / (12.0 * rq->k_nm_per_rad);
}

/* The path's shortest (stiff) or longest strip at thickness t: the radii move with t. */
static int path_end_length(const fb_spring_request *rq, double t, bool stiff, double *length)
{
    fb_spring_request at = *rq;
    at.thickness_m = t;
    design_path dp;
    if (path_make(&at, &dp, NULL))
        return -1;
    *length = path_length(stiff ? dp.s_lo : dp.s_hi, &dp);
    return isfinite(*length) ? 0 : -1;
}

/* The thickness whose path end meets k at width h, by a few fixed-point steps (L changes
 * little with t). */
static double thickness_needed(const fb_spring_request *rq, double width, double length, bool stiff)
{
    double e = rq->youngs_pa, k = rq->k_nm_per_rad;
    double t = cbrt(12.0 * k * length / (e * width));
    enum { STEPS = 8 };
    for (int i = 0; i < STEPS && path_end_length(rq, t, stiff, &length) == 0; i++)
        t = cbrt(12.0 * k * length / (e * width));
    return t;
}

static int unreachable(const fb_spring_request *rq, design_path *dp, double h_lo, double h_hi,
                       fb_error *err)
{
    dp->target_length = 0.0;
    double l_lo = path_length(dp->s_lo, dp), l_hi = path_length(dp->s_hi, dp);
    double t = rq->thickness_m, e = rq->youngs_pa, k = rq->k_nm_per_rad;
    double k_hi = spring_stiffness_strip(e, h_hi, t, l_lo);
    double k_lo = spring_stiffness_strip(e, h_lo, t, l_hi);
    bool stiff = k > k_hi;
    double h = stiff ? h_hi : h_lo, l = stiff ? l_lo : l_hi;
    double t_needed = thickness_needed(rq, h, l, stiff);
    double h_needed = 12.0 * k * l / (e * t * t * t);
    return fb_fail(err,
                   "no spiral in the envelope (outer diameter %.4g mm, width %.4g..%.4g mm, t = "
                   "%.3g mm) has k = %.4g N m/deg: it reaches %.4g..%.4g N m/deg; t = %.3g mm at "
                   "width %.4g mm would give it, or width %.4g mm at t = %.3g mm",
                   2.0 * (dp->c_hi + rq->nozzle_m + rq->ring_m) * 1e3, h_lo * 1e3, h_hi * 1e3,
                   t * 1e3, k * FB_RAD_PER_DEG, k_lo * FB_RAD_PER_DEG, k_hi * FB_RAD_PER_DEG,
                   t_needed * 1e3, h * 1e3, h_needed * 1e3, t * 1e3);
}

/* The design of width h, if the path holds one: its checks decide how good it is. */
static int design_for_width(design_path *dp, double width, fb_spring_print *p, fb_spring_checks *c)
{
    dp->width = width;
    dp->target_length = needed_length(dp->rq, width);
    dp->failed = 0;
    double s = dp->s_lo;
    if (dp->s_hi > dp->s_lo) {
        if (path_length(dp->s_lo, dp) > 0.0 || path_length(dp->s_hi, dp) < 0.0 || path_root(dp, &s))
            return -1;
    } else if (fabs(path_length(s, dp)) > 1e-6 * dp->target_length) {
        return -1;
    }
    path_print(dp, s, width, p);
    return spring_checks_run(p, dp->rq, c, NULL);
}

int spring_design(const fb_spring_request *rq, fb_spring_print *out, fb_spring_checks *checks,
                  fb_error *err)
{
    if (!(rq->k_nm_per_rad > 0.0) || !isfinite(rq->k_nm_per_rad) || !(rq->thickness_m > 0.0))
        return fb_fail(err, "a spring design needs a stiffness and a thickness above 0");
    fb_gsl_errors_returned();
    design_path dp;
    if (path_make(rq, &dp, err))
        return -1;
    int top = (int)floor(rq->width_max_m / rq->layer_m + 1e-9), bottom = FB_SPRING_LAYERS_MIN;
    double h_hi = rq->width_m > 0.0 ? rq->width_m : top * rq->layer_m;
    double h_lo = rq->width_m > 0.0 ? rq->width_m : bottom * rq->layer_m;
    if (dp.s_hi == dp.s_lo && rq->width_m <= 0.0) {
        /* turns and diameter given: the width alone meets k, whatever the layers say */
        dp.target_length = 0.0;
        h_hi = h_lo = 12.0 * rq->k_nm_per_rad * path_length(dp.s_lo, &dp) /
                      (rq->youngs_pa * pow(rq->thickness_m, 3));
        top = bottom = 0;
    }
    int best = -1;
    for (int layers = rq->width_m > 0.0 ? 0 : top; layers >= (rq->width_m > 0.0 ? 0 : bottom);
         layers--) {
        double width = layers > 0 ? layers * rq->layer_m : h_hi;
        fb_spring_print p;
        fb_spring_checks c;
        if (design_for_width(&dp, width, &p, &c) || (best >= 0 && c.failed >= best))
            continue;
        *out = p;
        *checks = c;
        best = c.failed;
        if (best == 0)
            break;
    }
    if (best < 0)
        return unreachable(rq, &dp, h_lo, h_hi, err);
    return 0;
}
