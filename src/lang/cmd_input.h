/* cmd_input.h - exec functions of the input commands, power (W/cm, through the muscle) and
 * force (N, straight onto the tendon), for the command table. */
#ifndef FINGERBENCH_CMD_INPUT_H
#define FINGERBENCH_CMD_INPUT_H

#include "cmd_util.h"

int cmd_power(fb_session *s, fb_call *c, fb_error *err);
int cmd_force(fb_session *s, fb_call *c, fb_error *err);

/* `help power` / `help force`: the levels' unit and range, then each form of the schedule table. */
void input_help(fb_session *s, const char *command);

#endif
