/* The objects the finger closes on: reading the words (one function, into a plain struct),
 * then the action, which adds the object to the configuration or removes them all. */
#include "cmd_object.h"

#include "fingerbench/lang/csv.h"
#include "fingerbench/model/contact.h"

#include <stdio.h>
#include <string.h>

typedef struct fb_object_args {
    bool off;
    fb_object object; /* SI */
} fb_object_args;

/* The defaults a circle takes: 200 N/m, 0.05 N s/m, no pad. */
static const fb_object OBJECT_DEFAULTS = {.stiffness = 200.0, .damping = 0.05, .pad = 0.0};

/* The optional `stiffness K`, `damping C` and `pad P` from words[i] on, in any order. */
static int read_options(fb_call *c, int i, fb_object *o, fb_error *err)
{
    while (i < c->words->count) {
        const char *word = c->words->word[i];
        double *at = strcmp(word, "stiffness") == 0 ? &o->stiffness
                     : strcmp(word, "damping") == 0 ? &o->damping
                     : strcmp(word, "pad") == 0     ? &o->pad
                                                    : NULL;
        fb_dim dim = at == &o->stiffness ? FB_DIM_LIN_STIFFNESS
                     : at == &o->damping ? FB_DIM_LIN_DAMPING
                                         : FB_DIM_LENGTH;
        if (!at)
            return call_end(c, i, err);
        i++;
        if (call_value(c, &i, dim, at, err))
            return -1;
    }
    return 0;
}

static int object_args_read(fb_call *c, fb_object_args *a, fb_error *err)
{
    memset(a, 0, sizeof *a);
    if (call_need(c, 1, "circle R at X Y, or off", err))
        return -1;
    if (strcmp(c->words->word[1], "off") == 0) {
        a->off = true;
        return call_end(c, 2, err);
    }
    int i = 2;
    a->object = OBJECT_DEFAULTS;
    if (call_keyword(c, 1, "circle", err) ||
        call_value(c, &i, FB_DIM_LENGTH, &a->object.radius, err) ||
        call_keyword(c, i++, "at", err) || call_value(c, &i, FB_DIM_LENGTH, &a->object.x, err) ||
        call_value(c, &i, FB_DIM_LENGTH, &a->object.y, err))
        return -1;
    return read_options(c, i, &a->object, err);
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
    if (contact_check_object(&a.object, err))
        return -1;
    int index = cfg.object_count++;
    cfg.objects[index] = a.object;
    /* Each object is a line of its own in the record: the next one adds, it does not replace. */
    snprintf(c->key, sizeof c->key, "object %d", index + 1);
    if (session_apply_config(s, &cfg, err))
        return -1;
    warn_if_overlapping(s, &cfg, index);
    if (s->csv && csv_columns(s->csv) && csv_columns(s->csv) < FB_COLUMN_COUNT)
        session_print_result(s,
                             "object %d: warning: the trace being written began without "
                             "objects and has no contact columns; a new `csv` has them",
                             index + 1);
    return 0;
}
