/* Commands that move model time or schedule against it: run, at, reset. */
#include "cmd_time.h"

#include "fingerbench/lang/commands.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int cmd_run(fb_session *s, fb_call *c, fb_error *err)
{
    int i = 1;
    double now = sim_time(s->sim), value = 0.0;
    int absolute = c->words->count > 1 && strcmp(c->words->word[1], "to") == 0;
    if (absolute)
        i = 2;
    int value_at = i;
    if (call_value(c, &i, FB_DIM_TIME, &value, err) || call_end(c, i, err))
        return -1;
    c->bad_word = value_at;
    double target = session_quantize_time(absolute ? value : now + value);
    if (!absolute && value < 0.0)
        return fb_fail(err, "run: a duration must be >= 0 s, got %g s", value);
    if (absolute && target < now)
        return fb_fail(err, "run to %g s: the model is already at %g s", target, now);
    if (session_check_run(s, target, err))
        return -1;
    if (s->defer_runs) {
        s->run_requested = true;
        s->run_target = target;
        return 0;
    }
    return session_run_to(s, target, err);
}

int cmd_at(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a time (20s, or +5s from now)", err))
        return -1;
    char *word = c->words->word[1];
    int relative = word[0] == '+';
    double now = sim_time(s->sim), t = 0.0;
    fb_words shifted = *c->words;
    if (relative)
        shifted.word[1] = word + 1;
    fb_call timed = *c;
    timed.words = &shifted;
    int i = 1;
    if (call_value(&timed, &i, FB_DIM_TIME, &t, err)) {
        c->bad_word = timed.bad_word;
        return -1;
    }
    c->bad_word = 1;
    if (relative)
        t += now;
    t = session_quantize_time(t);
    if (t < 0.0 || t > FB_MAX_RUN_S)
        return fb_fail(err, "at: %g s is outside 0 .. %g s", t, FB_MAX_RUN_S);
    if (t < now - 1e-9)
        return fb_fail(err, "at %g s is in the past: the model is at %g s", t, now);
    if (call_need(c, i, "a command to run then", err))
        return -1;
    const fb_command *cmd = commands_find(c->words->word[i]);
    c->bad_word = i;
    if (!cmd)
        return fb_fail(err, "at: unknown command '%s'", c->words->word[i]);
    if (cmd->flags & FB_CMD_NOT_IN_AT)
        return fb_fail(err, "at: '%s' cannot be scheduled", cmd->name);
    /* Kept as the canonical line, checked in full now: a scene saved from it holds only
     * commands, each in quotes that nothing can leave. */
    char text[FB_MAX_LINE - 64];
    if (lexer_join(c->words, i, text, sizeof text))
        return fb_fail(err, "at: the command is too long to be saved once quoted");
    if (session_check_scheduled(s, c, i, err))
        return -1;
    return session_schedule_at(s, t, text, c, err);
}

int cmd_reset(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_end(c, 1, err))
        return -1;
    session_reset_run(s);
    return 0;
}
