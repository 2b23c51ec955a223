/* cmd_sweep.h - the exec function of `sweep NAME FROM TO step S [material a,b] [run T]`,
 * for the command table. */
#ifndef FINGERBENCH_CMD_SWEEP_H
#define FINGERBENCH_CMD_SWEEP_H

#include "session_internal.h"

int cmd_sweep(fb_session *s, fb_call *c, fb_error *err);

#endif
