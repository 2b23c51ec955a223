/* cmd_control.h - the exec function of `control`, closed-loop control of the muscle power, for
 * the command table. */
#ifndef FINGERBENCH_CMD_CONTROL_H
#define FINGERBENCH_CMD_CONTROL_H

#include "cmd_util.h"

int cmd_control(fb_session *s, fb_call *c, fb_error *err);

#endif
