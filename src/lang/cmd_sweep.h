/* cmd_sweep.h - the exec function of `sweep NAME FROM TO step S [x NAME2 ..] [material a,b]
 * [run T] [columns ..] [csv PATH]`, for the command table. */
#ifndef FINGERBENCH_CMD_SWEEP_H
#define FINGERBENCH_CMD_SWEEP_H

#include "cmd_util.h"

int cmd_sweep(fb_session *s, fb_call *c, fb_error *err);

#endif
