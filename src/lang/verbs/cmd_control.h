/* cmd_control.h - the exec function of `control`, closed-loop control of the muscle power, for
 * the command table. */
#ifndef FINGERBENCH_CMD_CONTROL_H
#define FINGERBENCH_CMD_CONTROL_H

#include "../interpreter/cmd_util.h"

int cmd_control(fb_session *s, fb_call *c, fb_error *err);

/* Whether a line is a `control` that starts a law (control q2 pid ..), read as its grammar. */
bool control_starts_law(const char *line);

/* The law's options as a grammar (grammar.h), from the one table of them, any number of them
 * ("[kp KP:number] [ki KI:number] .. [pmax PMAX:power] ..") or one at least
 * ("(kp KP:number | .. | pmax PMAX:power) .."). */
void control_options_grammar(bool one_at_least, char *out, size_t len);

#endif
