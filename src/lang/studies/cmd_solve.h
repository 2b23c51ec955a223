/* cmd_solve.h - the exec function of `solve NAME for WHAT = VALUE in LO HI [run D] [tol T]
 * [apply]`: the parameter value that makes a rerun of the scene meet a target. */
#ifndef FINGERBENCH_CMD_SOLVE_H
#define FINGERBENCH_CMD_SOLVE_H

#include "../interpreter/cmd_util.h"

int cmd_solve(fb_session *s, fb_call *c, fb_error *err);

#endif
