/* `control q1|q2|q3|defl pid [options] TARGET`, `control TARGET` (a new target for the running
 * law) and `control off`. Gains are typed per display unit (W/cm per deg or per mm). */
#include "cmd_control.h"
#include "fingerbench/base/angle.h"

#include "cmd_input.h"
#include "fingerbench/lang/interpreter/input_forms.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char MEASURES[] = "q1|q2|q3|defl";
static const char *const MEASURE_NAMES[] = {"q1", "q2", "q3", "defl"};

typedef enum option_id { KP, KI, KD, RATE, DELAY, NOISE, SEED, PMAX } option_id;

/* The options of a law, in the grammar's order: its word, its slot's label and type. */
static const struct option {
    const char *word, *label, *type;
} OPTIONS[] = {
    [KP] = {"kp", "KP", "number"},        [KI] = {"ki", "KI", "number"},
    [KD] = {"kd", "KD", "number"},        [RATE] = {"rate", "RATE", "freq"},
    [DELAY] = {"delay", "DELAY", "time"}, [NOISE] = {"noise", "NOISE", "number"},
    [SEED] = {"seed", "SEED", "number"},  [PMAX] = {"pmax", "PMAX", "power"},
};
enum { OPTION_COUNT = sizeof OPTIONS / sizeof OPTIONS[0] };

void control_options_grammar(bool one_at_least, char *out, size_t len)
{
    size_t used = (size_t)snprintf(out, len, "%s", one_at_least ? "(" : "");
    for (int i = 0; i < OPTION_COUNT && used < len; i++)
        used +=
            (size_t)snprintf(out + used, len - used, one_at_least ? "%s%s %s:%s" : "%s[%s %s:%s]",
                             i == 0         ? ""
                             : one_at_least ? " | "
                                            : " ",
                             OPTIONS[i].word, OPTIONS[i].label, OPTIONS[i].type);
    if (used < len)
        snprintf(out + used, len - used, "%s ..", one_at_least ? ")" : "");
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

/* A joint may be held below 0 (gravity alone holds q1 at -1.2 deg), down to its lower stop;
 * the fingertip's deflection is a distance. */
static double target_min(const fb_config *cfg, fb_control_measure m)
{
    if (m == FB_CONTROL_DEFL)
        return 0.0;
    return cfg->limits_on ? cfg->q_min_rad[m] : -M_PI;
}

/* A target is a schedule of the table in deg (or mm), from `min` to the measure's limit, a
 * constant after `target`. */
static int parse_target(fb_session *s, fb_call *c, fb_control_measure m, fb_schedule *out,
                        fb_error *err)
{
    fb_level_rule rule = {measure_dim(m), target_min(session_config(s), m), target_max(m), "target",
                          "the target"};
    return input_parse_form(c, &rule, sim_time(s->sim), out, err);
}

/* One option's slot (the last given of it) into the law. */
static int read_option(fb_call *c, const fb_arg *arg, option_id which, fb_control_law *law,
                       fb_error *err)
{
    double v = 0.0, unit = display_unit(law->measure);
    c->bad_word = arg->at;
    switch (which) {
    case KP:
    case KI:
    case KD:
        if (arg_value(arg, FB_DIM_NONE, &v, err))
            return -1;
        if (v < 0.0)
            return fb_fail(err,
                           "control: %s %g is below 0 (more power flexes more, so a negative "
                           "gain drives away from the target)",
                           OPTIONS[which].word, v);
        *(which == KP ? &law->kp : which == KI ? &law->ki : &law->kd) = v / unit;
        return 0;
    case RATE:
        return call_arg_in(c, arg, FB_DIM_FREQ, 0.1, 1e4, "the rate", &law->rate_hz, err);
    case DELAY:
        return call_arg_in(c, arg, FB_DIM_TIME, 0.0, 10.0, "the delay", &law->delay_s, err);
    case NOISE:
        return call_arg_in(c, arg, measure_dim(law->measure), 0.0, target_max(law->measure),
                           "the noise", &law->noise, err);
    case SEED:
        if (call_arg_in(c, arg, FB_DIM_NONE, 0.0, 4294967295.0, "the seed", &v, err))
            return -1;
        law->seed = (unsigned long)v;
        return 0;
    default:
        return call_arg_in(c, arg, FB_DIM_POWER, 1e-3, FB_INPUT_MAX, "pmax", &law->pmax, err);
    }
}

/* The options the line gives, in its order; *gains says whether it set a gain. */
static int read_options(fb_call *c, fb_control_law *law, bool *gains, fb_error *err)
{
    *gains = false;
    for (int k = 0; k < c->args.count; k++)
        for (int i = 0; i < OPTION_COUNT; i++)
            if (strcmp(c->args.arg[k].label, OPTIONS[i].label) == 0) {
                if (read_option(c, &c->args.arg[k], (option_id)i, law, err))
                    return -1;
                *gains = *gains || i <= KD;
            }
    return 0;
}

static int parse_law(fb_session *s, fb_call *c, fb_control_law *law, fb_schedule *target,
                     fb_error *err)
{
    bool gains = false;
    if (read_options(c, law, &gains, err) || parse_target(s, c, law->measure, target, err))
        return -1;
    fb_control_law derived = *law;
    if (control_derive_gains(session_config(s), law->measure, &derived, err)) {
        schedule_free(target);
        return -1;
    }
    law->derived_gains = !gains;
    if (!args_has(&c->args, OPTIONS[KP].label))
        law->kp = derived.kp;
    if (!args_has(&c->args, OPTIONS[KI].label))
        law->ki = derived.ki;
    if (!args_has(&c->args, OPTIONS[KD].label))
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
                   MEASURE_NAMES[l->measure], l->kp * unit, l->ki * unit, l->kd * unit,
                   l->derived_gains ? "derived" : "set", per, l->rate_hz, delay, l->pmax);
}

/* `control kp 1 ki 0.1`: options of the running law change, its target and state stay. */
static int new_options(fb_session *s, fb_call *c, fb_error *err)
{
    const fb_controller *ctl = sim_control(s->sim);
    if (!ctl->on)
        return fb_fail(err, "control: no law is running (`control q1 pid target 20deg`)");
    fb_control_law law = ctl->law;
    bool gains = false;
    if (read_options(c, &law, &gains, err))
        return -1;
    if (gains)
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
    if (parse_target(s, c, law.measure, &target, err))
        return -1;
    int rc = sim_set_control(s->sim, &law, &target, err);
    schedule_free(&target);
    return rc;
}

bool control_starts_law(const char *line)
{
    fb_words *w = malloc(sizeof *w);
    fb_args *a = malloc(sizeof *a);
    int bad = 0;
    fb_error err;
    const fb_command *cmd = NULL;
    bool law = w && a && lexer_split(line, w, &bad, NULL) == 0 && w->count > 0 &&
               (cmd = commands_find(w->word[0])) && cmd->exec == cmd_control &&
               commands_parse(w, a, &bad, &err) == 0 && args_which(a, MEASURES);
    free(w);
    free(a);
    return law;
}

static bool is_option_word(const char *word)
{
    for (int i = 0; i < OPTION_COUNT; i++)
        if (strcmp(word, OPTIONS[i].word) == 0)
            return true;
    return false;
}

int cmd_control(fb_session *s, fb_call *c, fb_error *err)
{
    snprintf(c->key, sizeof c->key, "control");
    c->bad_word = 1;
    if (args_has(&c->args, "off")) {
        sim_control_off(s->sim);
        return 0;
    }
    const char *measure = args_which(&c->args, MEASURES);
    /* A change of the running law must not replace the line that started it in the record
     * (the record keeps only the last line of a key at one moment). */
    if (!measure && is_option_word(c->args.arg[0].word)) {
        lexer_join(c->words, 0, c->key, sizeof c->key);
        return new_options(s, c, err);
    }
    if (!measure) {
        snprintf(c->key, sizeof c->key, "control target");
        return new_target(s, c, err);
    }
    fb_control_law law;
    control_law_defaults(&law);
    int m = 0;
    while (strcmp(measure, MEASURE_NAMES[m]) != 0)
        m++;
    law.measure = (fb_control_measure)m;
    fb_schedule target = schedule_constant(0.0);
    if (parse_law(s, c, &law, &target, err))
        return -1;
    int rc = sim_set_control(s->sim, &law, &target, err);
    schedule_free(&target);
    if (!rc && !s->in_at)
        describe(s);
    return rc;
}
