/* cmd_input.h - exec functions of the input commands, power (W/cm, through the muscle) and
 * force (N, straight onto the tendon), for the command table. */
#ifndef FINGERBENCH_CMD_INPUT_H
#define FINGERBENCH_CMD_INPUT_H

#include "../interpreter/cmd_util.h"

/* How a schedule's levels are read: power and force take 0 .. 50 in their unit as a bare
 * number; a control target takes deg or mm after `target` (down to where the joint can go). */
typedef struct fb_level_rule {
    fb_dim dim;
    double min, max;      /* SI: levels run min .. max */
    const char *constant; /* the word before a constant ("target"); NULL: a bare number */
    const char *name;     /* what every level is called in errors ("the target"), or NULL */
} fb_level_rule;

/* The form the call's grammar matched (input_forms.h): its word's and parameters' slots, or r's
 * constant. */
int input_parse_form(fb_call *c, const fb_level_rule *r, double now, fb_schedule *out,
                     fb_error *err);

int cmd_power(fb_session *s, fb_call *c, fb_error *err);
int cmd_force(fb_session *s, fb_call *c, fb_error *err);

/* `help power` / `help force`: the levels' unit and range, then each form of the schedule table. */
void input_help(fb_session *s, const fb_command *command);

#endif
