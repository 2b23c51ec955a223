/* Commands that move model time or schedule against it: run, at, reset. */
#include "cmd_time.h"
#include "../studies/cmd_sweep.h"

#include "fingerbench/lang/interpreter/commands.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int cmd_run(fb_session *s, fb_call *c, fb_error *err)
{
    double now = sim_time(s->sim), value = 0.0;
    bool absolute = args_number(&c->args, "TIME", &value);
    if (!absolute)
        args_number(&c->args, "DURATION", &value);
    call_arg(c, absolute ? "TIME" : "DURATION");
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
    } else if (session_run_to(s, target, err)) {
        return -1;
    }
    return sweep_spread_run(s, c, target, err);
}

int cmd_at(fb_session *s, fb_call *c, fb_error *err)
{
    double now = sim_time(s->sim), t = 0.0;
    if (args_number(&c->args, "+DURATION", &t))
        t += now;
    else
        args_number(&c->args, "TIME", &t);
    c->bad_word = 1;
    t = session_quantize_time(t);
    if (t < 0.0 || t > FB_MAX_RUN_S)
        return fb_fail(err, "at: %g s is outside 0 .. %g s", t, FB_MAX_RUN_S);
    if (t < now - 1e-9)
        return fb_fail(err, "at %g s is in the past: the model is at %g s", t, now);
    const fb_arg *command = call_arg(c, "COMMAND");
    int i = command->at;
    const fb_command *cmd = commands_find(command->word);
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
    (void)c, (void)err;
    session_reset_run(s);
    return 0;
}
