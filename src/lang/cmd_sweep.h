/* cmd_sweep.h - the exec function of `sweep NAME FROM TO step S [x NAME2 ..] [material a,b]
 * [run T] [columns ..] [csv PATH]`, for the command table. */
#ifndef FINGERBENCH_CMD_SWEEP_H
#define FINGERBENCH_CMD_SWEEP_H

#include "cmd_util.h"

int cmd_sweep(fb_session *s, fb_call *c, fb_error *err);

/* With a spread set (and a session that may write: not a rerun, probe or fuzzer), runs its
 * cases of drawn parts over the run's `duration` from t = 0, for `summary` and `expect p95 ..`;
 * nothing otherwise. */
int sweep_spread_run(fb_session *s, fb_call *c, double duration, fb_error *err);

#endif
