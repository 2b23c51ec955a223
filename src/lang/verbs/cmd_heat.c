/* The muscle's heat: the room (ambient), the thermal limit (limit tmax), the model of its heat
 * (muscle tf|thermal) and how it is cooled (README, The model: Muscle). Each builds a new config
 * and applies it whole, or says why not. */
#include "cmd_heat.h"
#include "cmd_settings.h"

#include "fingerbench/lang/words/params.h"

#include <math.h>

int cmd_ambient(fb_session *s, fb_call *c, fb_error *err)
{
    return set_from(s, c, params_find("ambient"), "T", err);
}

int cmd_muscle(fb_session *s, fb_call *c, fb_error *err)
{
    return set_from(s, c, params_find("muscle"), "musclemodel", err);
}

int cmd_limit(fb_session *s, fb_call *c, fb_error *err)
{
    fb_config cfg = *session_config(s);
    cfg.heat.limit_on = args_has(&c->args, "on");
    if (args_has(&c->args, "B") &&
        call_number_in(c, "B", FB_DIM_TEMP, 1e-3, 100.0, "the band", &cfg.heat.band_k, err))
        return -1;
    return session_apply_config(s, &cfg, err);
}

/* The factors on lambda: still air is where TF1 was identified; in still water a thin fibre
 * loses heat about 25 times as fast (README, Muscle). */
static const double WATER_COOLING = 25.0;

int cmd_cooling(fb_session *s, fb_call *c, fb_error *err)
{
    fb_config cfg = *session_config(s);
    if (args_has(&c->args, "fan")) {
        if (call_number_in(c, "F", FB_DIM_NONE, 1.0, 100.0, "the fan's factor on lambda",
                           &cfg.heat.cooling, err))
            return -1;
    } else {
        cfg.heat.cooling = args_has(&c->args, "water") ? WATER_COOLING : 1.0;
    }
    return session_apply_config(s, &cfg, err);
}
