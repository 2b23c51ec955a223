/* `design spring [JOINT] [for k = VALUE] [outer D] [width W] [turns N] [thickness T] [nozzle N]
 * [apply] [force]` (without a k, the joint's simulated one): the grammar's slots are read into one
 * plain struct, apart from the action. */
#include "cmd_design.h"

#include "fingerbench/base/angle.h"
#include "fingerbench/lang/words/params.h"
#include "fingerbench/lang/outputs/spring_export.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct fb_design_args {
    int joint;                                             /* 0..2 */
    double k_nm_per_rad;                                   /* 0: the joint's simulated k */
    double outer_m, width_m, turns, thickness_m, nozzle_m; /* 0: not given */
    bool apply, force;
} fb_design_args;

/* The grammar has read the line; the values are checked against their ranges here. */
static int design_args(fb_call *c, fb_design_args *a, fb_error *err)
{
    memset(a, 0, sizeof *a);
    double joint = 1.0;
    args_number(&c->args, "JOINT", &joint);
    a->joint = (int)joint - 1;
    const fb_param *k = params_find("k1");
    if (args_word(&c->args, "VALUE") &&
        call_number_in(c, "VALUE", FB_DIM_STIFFNESS, k->min_si, k->max_si, "the stiffness",
                       &a->k_nm_per_rad, err))
        return -1;
    /* each within the range of the parameter `apply` sets with it (the outer diameter: twice
     * rout's) */
    static const char *const LABELS[] = {"D", "W", "N", "T", "WIDTH"};
    static const char *const PARAMS[] = {"rout", "width", "turns", "t1", "nozzle"};
    double *slot[] = {&a->outer_m, &a->width_m, &a->turns, &a->thickness_m, &a->nozzle_m};
    for (int i = 0; i < 5; i++) {
        if (args_count(&c->args, LABELS[i]) > 1) {
            call_arg(c, LABELS[i]);
            return fb_fail(err, "design spring: an option is given twice");
        }
        const fb_param *p = params_find(PARAMS[i]);
        double scale = i == 0 ? 2.0 : 1.0;
        if (args_word(&c->args, LABELS[i]) &&
            call_number_in(c, LABELS[i], p->dim, scale * p->min_si, scale * p->max_si,
                           i == 0 ? "the outer diameter" : p->name, slot[i], err))
            return -1;
    }
    a->apply = args_has(&c->args, "apply");
    a->force = args_has(&c->args, "force");
    return 0;
}

static void show_design(fb_session *s, const fb_design_args *a, const fb_spring_print *p,
                        const fb_spring_checks *checks, const fb_spring_label *label,
                        double upper_stop)
{
    const fb_spiral *sp = &p->spiral;
    session_printf(s,
                   "design spring %d: r0 %.4g mm, rout %.4g mm, pitch %.4g mm, %.4g turns, "
                   "h %.4g mm, t %.3g mm, L %.4g mm, outer diameter %.4g mm",
                   a->joint + 1, sp->inner_radius_m * 1e3, sp->outer_radius_m * 1e3,
                   spiral_pitch(sp) * 1e3, sp->turns, sp->width_m * 1e3, p->thickness_m * 1e3,
                   checks->length_m * 1e3, spring_print_diameter(p) * 1e3);
    char line[400];
    spring_describe_stiffness(p, label, line, sizeof line);
    session_printf(s, "  %s", line);
    for (int i = 0; i < FB_CHECK_COUNT; i++) {
        spring_check_describe(checks, (fb_spring_check)i, line, sizeof line);
        session_printf(s, "  %s", line);
    }
    session_printf(s, "  the strip yields at %.3g deg (the joint's upper stop: %.3g deg)",
                   checks->yield_angle_rad * FB_DEG_PER_RAD, upper_stop * FB_DEG_PER_RAD);
}

/* `apply`: the joint's stiffness becomes the geometry convention of this spiral, recorded as
 * the line that sets it, so a saved scene replays it. */
static int apply_design(fb_session *s, const fb_call *c, const fb_design_args *a,
                        const fb_spring_print *p, fb_error *err)
{
    const fb_spiral *sp = &p->spiral;
    char line[400];
    if (a->nozzle_m > 0.0) {
        snprintf(line, sizeof line, "set nozzle %.9gmm", a->nozzle_m * 1e3);
        if (session_execute(s, line, c->where, err))
            return -1;
    }
    snprintf(line, sizeof line,
             "stiffness %d geometry r0 %.9gmm rout %.9gmm turns %.9g width %.9gmm "
             "thickness %.9gmm",
             a->joint + 1, sp->inner_radius_m * 1e3, sp->outer_radius_m * 1e3, sp->turns,
             sp->width_m * 1e3, p->thickness_m * 1e3);
    if (session_execute(s, line, c->where, err))
        return -1;
    session_printf(s, "  applied: %s", line);
    return 0;
}

int cmd_design(fb_session *s, fb_call *c, fb_error *err)
{
    fb_design_args a;
    if (design_args(c, &a, err))
        return -1;
    const fb_config *cfg = session_config(s);
    fb_spring_request rq;
    if (spring_request_for_joint(cfg, a.joint, &rq, err))
        return -1;
    if (a.k_nm_per_rad > 0.0)
        rq.k_nm_per_rad = a.k_nm_per_rad;
    rq.diameter_m = a.outer_m;
    rq.width_m = a.width_m;
    rq.turns = a.turns;
    if (a.thickness_m > 0.0)
        rq.thickness_m = a.thickness_m;
    if (a.nozzle_m > 0.0)
        rq.nozzle_m = a.nozzle_m;
    fb_spring_print p;
    fb_spring_checks checks;
    if (spring_design(&rq, &p, &checks, err)) {
        fb_error_prefix(err, "design spring: ");
        return -1;
    }
    fb_spring_label label = {cfg->material.name, rq.youngs_pa, rq.k_nm_per_rad,
                             a.k_nm_per_rad > 0.0 ? "asked" : spring_convention_of(cfg, a.joint),
                             &checks};
    show_design(s, &a, &p, &checks, &label, rq.upper_stop_rad);
    if (!a.apply)
        return 0;
    char failed[200];
    spring_checks_failed_names(&checks, failed, sizeof failed);
    if (failed[0] && !a.force)
        return fb_fail(err,
                       "design spring: not applied: the design fails %s (add `force` to "
                       "apply it anyway)",
                       failed);
    return apply_design(s, c, &a, &p, err);
}
