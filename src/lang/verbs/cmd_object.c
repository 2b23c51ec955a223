/* The objects the finger closes on: reading the words (one function, into a plain struct),
 * then the action, which adds the object to the configuration or removes them all. */
#include "cmd_object.h"

#include "fingerbench/lang/outputs/csv.h"
#include "fingerbench/model/contact.h"

#include <stdio.h>
#include <string.h>

typedef struct fb_object_args {
    bool off;
    fb_object object; /* SI */
} fb_object_args;

/* The defaults a circle takes: 200 N/m, 0.05 N s/m, no pad. */
static const fb_object OBJECT_DEFAULTS = {.stiffness = 200.0, .damping = 0.05, .pad = 0.0};

/* The last of a repeated optional slot (`stiffness 1e3 stiffness 2e3` is 2e3), within
 * [lo, hi]; *si keeps its default when the line has none. */
static int read_option(fb_call *c, const char *label, fb_dim dim, double hi, const char *what,
                       double *si, fb_error *err)
{
    int n = args_count(&c->args, label);
    return n ? call_arg_in(c, args_at(&c->args, label, n - 1), dim, 0.0, hi, what, si, err) : 0;
}

/* The grammar has taken the words; here their values and ranges (R > 0, K, C, P >= 0). */
static int object_args_read(fb_call *c, fb_object_args *a, fb_error *err)
{
    memset(a, 0, sizeof *a);
    if (args_has(&c->args, "off")) {
        a->off = true;
        return 0;
    }
    fb_object *o = &a->object;
    *o = OBJECT_DEFAULTS;
    const double reach = FB_OBJECT_MAX_REACH_M;
    if (call_number_in(c, "R", FB_DIM_LENGTH, 0.0, reach, "the radius", &o->radius, err) ||
        call_number_in(c, "X", FB_DIM_LENGTH, -reach, reach, "the centre's x", &o->x, err) ||
        call_number_in(c, "Y", FB_DIM_LENGTH, -reach, reach, "the centre's y", &o->y, err) ||
        read_option(c, "K", FB_DIM_LIN_STIFFNESS, FB_OBJECT_MAX_STIFFNESS, "the stiffness",
                    &o->stiffness, err) ||
        read_option(c, "C", FB_DIM_LIN_DAMPING, FB_OBJECT_MAX_DAMPING, "the damping", &o->damping,
                    err) ||
        read_option(c, "P", FB_DIM_LENGTH, FB_OBJECT_MAX_PAD_M, "the pad", &o->pad, err))
        return -1;
    if (o->radius > 0.0)
        return 0;
    call_arg(c, "R");
    return fb_fail(err, "object: the radius must be above 0");
}

static void warn_if_overlapping(fb_session *s, const fb_config *cfg, int index)
{
    fb_finger finger;
    if (finger_build(cfg, &finger, NULL) == 0 &&
        contact_overlaps_straight(&finger, &cfg->objects[index]))
        session_print_result(s,
                             "object %d: warning: it overlaps the straight finger (q = 0), so it "
                             "pushes the finger at once",
                             index + 1);
}

int cmd_object(fb_session *s, fb_call *c, fb_error *err)
{
    fb_object_args a;
    if (object_args_read(c, &a, err))
        return -1;
    fb_config cfg = *session_config(s);
    if (a.off) {
        snprintf(c->key, sizeof c->key, "object off");
        cfg.object_count = 0;
        return session_apply_config(s, &cfg, err);
    }
    if (cfg.object_count == FB_OBJECTS_MAX)
        return fb_fail(err, "object: at most %d objects (`object off` removes them)",
                       FB_OBJECTS_MAX);
    int index = cfg.object_count++;
    cfg.objects[index] = a.object;
    /* Each object is a line of its own in the record: the next one adds, it does not replace. */
    snprintf(c->key, sizeof c->key, "object %d", index + 1);
    if (session_apply_config(s, &cfg, err))
        return -1;
    warn_if_overlapping(s, &cfg, index);
    if (s->csv && csv_columns(s->csv) && !csv_writes(s->csv, FB_COL_CONTACT))
        session_print_result(s,
                             "object %d: warning: the trace being written began without "
                             "objects and has no contact columns; a new `csv` has them",
                             index + 1);
    return 0;
}
