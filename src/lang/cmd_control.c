/* `control q1|q2|q3|defl pid [options] TARGET`, `control TARGET` (a new target for the running
 * law) and `control off`. Gains are typed per display unit (W/cm per deg or per mm). */
#include "cmd_control.h"
#include "fingerbench/base/angle.h"

#include "cmd_input.h"
#include "fingerbench/lang/input_forms.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const MEASURES[] = {"q1", "q2", "q3", "defl"};
static const char *const OPTIONS[] = {"kp", "ki", "kd", "rate", "delay", "noise", "seed", "pmax"};
enum { OPTION_COUNT = sizeof OPTIONS / sizeof OPTIONS[0] };

static int is_option(const char *w)
{
    for (int i = 0; i < OPTION_COUNT; i++)
        if (strcmp(w, OPTIONS[i]) == 0)
            return i;
    return -1;
}

static fb_dim measure_dim(fb_control_measure m)
{
    return m == FB_CONTROL_DEFL ? FB_DIM_LENGTH : FB_DIM_ANGLE;
}

/* SI per display unit of the measure: gains typed per deg or per mm. */
static double display_unit(fb_control_measure m)
{
    return m == FB_CONTROL_DEFL ? 1e-3 : FB_RAD_PER_DEG;
}

static double target_max(fb_control_measure m)
{
    return m == FB_CONTROL_DEFL ? 0.2 : M_PI;
}

static int is_option_word(const char *w)
{
    return is_option(w) >= 0;
}

/* A joint may be held below 0 (gravity alone holds q1 at -1.2 deg), down to its lower stop;
 * the fingertip's deflection is a distance. */
static double target_min(const fb_config *cfg, fb_control_measure m)
{
    if (m == FB_CONTROL_DEFL)
        return 0.0;
    return cfg->limits_on ? cfg->q_min_rad[m] : -M_PI;
}

/* A target is a schedule of the table in deg (or mm), from `min` to the measure's limit, a
 * constant after `target`; its steps end at an option. */
static fb_level_rule target_rule(fb_control_measure m, double min)
{
    return (fb_level_rule){measure_dim(m), min,          target_max(m),
                           "target",       "the target", is_option_word};
}

static bool is_target_form(const char *w)
{
    fb_level_rule any = target_rule(FB_CONTROL_Q1, 0.0);
    return input_is_form(&any, w);
}

/* "target, pwm, sine, ramp, steps": the words a target starts with, for messages. */
static void target_words(char *out, size_t len)
{
    int count = 0;
    const fb_schedule_class *kinds = schedule_kinds(&count);
    snprintf(out, len, "target");
    for (int k = 0; k < count; k++)
        if (kinds[k].word && is_target_form(kinds[k].word))
            snprintf(out + strlen(out), len - strlen(out), ", %s", kinds[k].word);
}

static int parse_target(fb_session *s, fb_call *c, int *i, fb_control_measure m, fb_schedule *out,
                        fb_error *err)
{
    fb_level_rule rule = target_rule(m, target_min(session_config(s), m));
    return input_parse_form(c, i, &rule, sim_time(s->sim), out, err);
}

static int parse_option(fb_call *c, int *i, fb_control_law *law, bool *gain_given, fb_error *err)
{
    int which = is_option(c->words->word[(*i)++]);
    double v = 0.0, unit = display_unit(law->measure);
    switch (which) {
    case 0:
    case 1:
    case 2:
        if (call_value(c, i, FB_DIM_NONE, &v, err))
            return -1;
        if (v < 0.0) {
            c->bad_word = *i - 1;
            return fb_fail(err,
                           "control: %s %g is below 0 (more power flexes more, so a negative "
                           "gain drives away from the target)",
                           OPTIONS[which], v);
        }
        *(which == 0 ? &law->kp : which == 1 ? &law->ki : &law->kd) = v / unit;
        gain_given[which] = true;
        return 0;
    case 3:
        return call_value_in(c, i, FB_DIM_FREQ, 0.1, 1e4, "the rate", &law->rate_hz, err);
    case 4:
        return call_value_in(c, i, FB_DIM_TIME, 0.0, 10.0, "the delay", &law->delay_s, err);
    case 5:
        return call_value_in(c, i, measure_dim(law->measure), 0.0, target_max(law->measure),
                             "the noise", &law->noise, err);
    case 6:
        if (call_value_in(c, i, FB_DIM_NONE, 0.0, 4294967295.0, "the seed", &v, err))
            return -1;
        law->seed = (unsigned long)v;
        return 0;
    default:
        return call_value_in(c, i, FB_DIM_POWER, 1e-3, FB_INPUT_MAX, "pmax", &law->pmax, err);
    }
}

static int parse_law(fb_session *s, fb_call *c, fb_control_law *law, fb_schedule *target,
                     fb_error *err)
{
    bool gain_given[3] = {false, false, false}, have_target = false;
    int i = 3;
    while (i < c->words->count) {
        const char *w = c->words->word[i];
        int at = i;
        if (is_option(w) >= 0) {
            if (parse_option(c, &i, law, gain_given, err))
                return -1;
        } else if (is_target_form(w) && !have_target) {
            if (parse_target(s, c, &i, law->measure, target, err))
                return -1;
            have_target = true;
        } else {
            char forms[128];
            target_words(forms, sizeof forms);
            c->bad_word = at;
            return fb_fail(err,
                           "control: '%s' is not kp, ki, kd, rate, delay, noise, seed, pmax "
                           "or a target (%s)",
                           w, forms);
        }
    }
    if (!have_target) {
        char forms[128];
        target_words(forms, sizeof forms);
        c->bad_word = c->words->count - 1;
        return fb_fail(err, "control: missing the target (%s)", forms);
    }
    fb_control_law derived = *law;
    if (control_derive_gains(session_config(s), law->measure, &derived, err)) {
        schedule_free(target);
        return -1;
    }
    law->derived_gains = !gain_given[0] && !gain_given[1] && !gain_given[2];
    if (!gain_given[0])
        law->kp = derived.kp;
    if (!gain_given[1])
        law->ki = derived.ki;
    if (!gain_given[2])
        law->kd = derived.kd;
    return 0;
}

static void describe(fb_session *s)
{
    const fb_controller *ctl = sim_control(s->sim);
    const fb_control_law *l = &ctl->law;
    double unit = display_unit(l->measure);
    const char *per = l->measure == FB_CONTROL_DEFL ? "mm" : "deg";
    char delay[32] = "";
    if (l->delay_s > 0.0)
        snprintf(delay, sizeof delay, ", delay %g s", l->delay_s);
    /* one line: more would open the workbench's output overlay over the plot */
    session_printf(s, "control %s: kp %.4g ki %.4g kd %.4g (%s, W/cm per %s), %g Hz%s, 0..%g W/cm",
                   MEASURES[l->measure], l->kp * unit, l->ki * unit, l->kd * unit,
                   l->derived_gains ? "derived" : "set", per, l->rate_hz, delay, l->pmax);
}

/* `control kp 1 ki 0.1`: options of the running law change, its target and state stay. */
static int new_options(fb_session *s, fb_call *c, fb_error *err)
{
    const fb_controller *ctl = sim_control(s->sim);
    if (!ctl->on)
        return fb_fail(err, "control: no law is running (`control q1 pid target 20deg`)");
    fb_control_law law = ctl->law;
    bool gain_given[3] = {false, false, false};
    for (int i = 1; i < c->words->count;) {
        if (is_option(c->words->word[i]) < 0) {
            c->bad_word = i;
            return fb_fail(err, "control: '%s' is not kp, ki, kd, rate, delay, noise, seed or pmax",
                           c->words->word[i]);
        }
        if (parse_option(c, &i, &law, gain_given, err))
            return -1;
    }
    if (gain_given[0] || gain_given[1] || gain_given[2])
        law.derived_gains = false;
    return sim_set_control(s->sim, &law, &ctl->target, err);
}

static int new_target(fb_session *s, fb_call *c, fb_error *err)
{
    const fb_controller *ctl = sim_control(s->sim);
    if (!ctl->on)
        return fb_fail(err, "control: no law is running (`control q1 pid target 20deg`)");
    fb_control_law law = ctl->law;
    fb_schedule target;
    int i = 1;
    if (parse_target(s, c, &i, law.measure, &target, err))
        return -1;
    int rc = call_end(c, i, err) ? -1 : sim_set_control(s->sim, &law, &target, err);
    schedule_free(&target);
    return rc;
}

int cmd_control(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "q1, q2, q3, defl, a target or off", err))
        return -1;
    snprintf(c->key, sizeof c->key, "control");
    const char *what = c->words->word[1];
    c->bad_word = 1;
    if (strcmp(what, "off") == 0) {
        if (call_end(c, 2, err))
            return -1;
        sim_control_off(s->sim);
        return 0;
    }
    /* A change of the running law must not replace the line that started it in the record
     * (the record keeps only the last line of a key at one moment). */
    if (is_target_form(what)) {
        snprintf(c->key, sizeof c->key, "control target");
        return new_target(s, c, err);
    }
    if (is_option(what) >= 0) {
        lexer_join(c->words, 0, c->key, sizeof c->key);
        return new_options(s, c, err);
    }
    fb_control_law law;
    control_law_defaults(&law);
    int m = 0;
    while (m < 4 && strcmp(what, MEASURES[m]) != 0)
        m++;
    if (m == 4)
        return fb_fail(err, "control: '%s' is not q1, q2, q3, defl, a target or off", what);
    law.measure = (fb_control_measure)m;
    if (call_keyword(c, 2, "pid", err))
        return -1;
    fb_schedule target = schedule_constant(0.0);
    if (parse_law(s, c, &law, &target, err))
        return -1;
    int rc = sim_set_control(s->sim, &law, &target, err);
    schedule_free(&target);
    if (!rc && !s->in_at)
        describe(s);
    return rc;
}
