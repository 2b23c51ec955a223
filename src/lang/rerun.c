/* A rerun is the scene `save` would write, with the changes placed after the settings log,
 * replayed in a fresh session: the same path as any scene, so a rerun equals a direct run. */
#include "fingerbench/rerun.h"

#include "fingerbench/strutil.h"
#include "session_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double DEFAULT_RUN_S = 45.0;

int knob_find(const char *name, fb_knob *out, fb_error *err)
{
    if (strcmp(name, "power") == 0 || strcmp(name, "force") == 0) {
        bool power = name[0] == 'p';
        *out = (fb_knob){power ? FB_KNOB_POWER : FB_KNOB_FORCE, NULL, power ? "power" : "force",
                         power ? FB_DIM_POWER : FB_DIM_FORCE,   0.0,  50.0};
        return 0;
    }
    const fb_param *p = params_find(name);
    if (!p || p->kind != FB_PARAM_NUMBER) {
        const char *close = p ? NULL : params_closest(name);
        if (close)
            return fb_fail(err, "'%s' is not a number parameter (did you mean '%s'?)", name, close);
        return fb_fail(err, "'%s' is not a number parameter, power or force (`help set`)", name);
    }
    *out = (fb_knob){FB_KNOB_PARAM, p, p->name, p->dim, p->min_si, p->max_si};
    return 0;
}

int knob_line(const fb_knob *k, double si, char *out, size_t len)
{
    char number[32];
    format_exact(si, number, sizeof number);
    size_t used = strlen(out);
    int n = k->kind == FB_KNOB_PARAM ? snprintf(out + used, len - used, "set %s %s%s\n", k->name,
                                                number, unit_si_word(k->dim))
                                     : snprintf(out + used, len - used, "%s %s%s\n", k->name,
                                                number, k->kind == FB_KNOB_POWER ? "W/cm" : "N");
    return n < 0 || (size_t)n >= len - used ? -1 : 0;
}

double session_rerun_duration(const fb_session *s)
{
    double t = sim_time(s->sim);
    return t > 0.0 ? t : DEFAULT_RUN_S;
}

fb_session *session_rerun(const fb_session *s, const fb_rerun *how, fb_error *err)
{
    double duration = how->duration > 0.0 ? how->duration : session_rerun_duration(s);
    char *scene = session_render_scene(s, how->overrides, duration);
    if (!scene) {
        fb_fail(err, "out of memory for the scene");
        return NULL;
    }
    fb_session *child = session_create(err);
    if (child) {
        session_set_cancel(child, s->cancel); /* a cancel of the caller stops its reruns */
        session_set_time_budget(child, s->time_budget);
        session_set_no_writes(child, true); /* a rerun is a measurement: its `at csv` is not */
    }
    if (child && how->observer)
        session_set_sample_observer(child, how->observer, how->observer_user);
    if (child && session_run_text(child, scene, "rerun", err)) {
        session_destroy(child);
        child = NULL;
    }
    free(scene);
    return child;
}
