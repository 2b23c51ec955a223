/* The muscle's heat: the room (ambient), the thermal limit (limit tmax), the model of its heat
 * (muscle tf|thermal) and how it is cooled (README, The model: Muscle). Each reads its words
 * into a plain struct first, then applies a new config whole or says why not. */
#include "cmd_heat.h"
#include "cmd_settings.h"

#include "fingerbench/lang/params.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int cmd_ambient(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "the room's temperature (25C, 298.15K)", err))
        return -1;
    return set_from_words(s, c, params_find("ambient"), 1, err);
}

int cmd_muscle(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "tf or thermal", err))
        return -1;
    return set_from_words(s, c, params_find("muscle"), 1, err);
}

typedef struct limit_args {
    bool on;
    double band_k; /* NAN: keep the band */
} limit_args;

/* tmax on [band B] | tmax off */
static int read_limit_args(fb_call *c, limit_args *a, fb_error *err)
{
    const fb_words *w = c->words;
    if (call_need(c, 1, "tmax", err) || call_need(c, 2, "on or off", err))
        return -1;
    c->bad_word = 1;
    if (strcmp(w->word[1], "tmax") != 0)
        return fb_fail(err, "limit: the one limit is tmax, not '%s'", w->word[1]);
    c->bad_word = 2;
    a->band_k = NAN;
    if (strcmp(w->word[2], "off") == 0) {
        a->on = false;
        return call_end(c, 3, err);
    }
    if (strcmp(w->word[2], "on") != 0)
        return fb_fail(err, "limit tmax: on or off, not '%s'", w->word[2]);
    a->on = true;
    if (w->count == 3)
        return 0;
    int i = 4;
    c->bad_word = 3;
    if (strcmp(w->word[3], "band") != 0)
        return fb_fail(err, "limit tmax on: band B or nothing, not '%s'", w->word[3]);
    if (call_value_in(c, &i, FB_DIM_TEMP, 1e-3, 100.0, "band", &a->band_k, err))
        return -1;
    return call_end(c, i, err);
}

int cmd_limit(fb_session *s, fb_call *c, fb_error *err)
{
    limit_args a;
    if (read_limit_args(c, &a, err))
        return -1;
    fb_config cfg = *session_config(s);
    cfg.heat.limit_on = a.on;
    if (!isnan(a.band_k))
        cfg.heat.band_k = a.band_k;
    return session_apply_config(s, &cfg, err);
}

/* The factors on lambda: still air is where TF1 was identified; in still water a thin fibre
 * loses heat about 25 times as fast (README, Muscle). */
static const double WATER_COOLING = 25.0;

typedef struct cooling_args {
    double factor;
} cooling_args;

/* natural | fan F | water */
static int read_cooling_args(fb_call *c, cooling_args *a, fb_error *err)
{
    const fb_words *w = c->words;
    if (call_need(c, 1, "natural, fan F or water", err))
        return -1;
    const char *how = w->word[1];
    c->bad_word = 1;
    if (strcmp(how, "natural") == 0 || strcmp(how, "water") == 0) {
        a->factor = how[0] == 'n' ? 1.0 : WATER_COOLING;
        return call_end(c, 2, err);
    }
    if (strcmp(how, "fan") != 0)
        return fb_fail(err, "cooling: natural, fan F or water, not '%s'", how);
    int i = 2;
    if (call_value_in(c, &i, FB_DIM_NONE, 1.0, 100.0, "the fan's factor on lambda", &a->factor,
                      err))
        return -1;
    return call_end(c, i, err);
}

int cmd_cooling(fb_session *s, fb_call *c, fb_error *err)
{
    cooling_args a;
    if (read_cooling_args(c, &a, err))
        return -1;
    fb_config cfg = *session_config(s);
    cfg.heat.cooling = a.factor;
    return session_apply_config(s, &cfg, err);
}
