/* cmd_fit.h - the exec function of `fit NAME[,NAME..] to FILE.csv [columns ..] [weights ..]
 * [from T0] [to T1] [apply]` and `fit muscle to FILE.csv`: least squares on measured traces. */
#ifndef FINGERBENCH_CMD_FIT_H
#define FINGERBENCH_CMD_FIT_H

#include "../interpreter/cmd_util.h"

int cmd_fit(fb_session *s, fb_call *c, fb_error *err);

#endif
