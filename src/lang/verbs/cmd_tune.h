/* cmd_tune.h - the exec function of `tune control [for itae|ise|overshoot] [run D] [apply]`:
 * the running law's gains searched by Nelder-Mead on reruns of the scene. */
#ifndef FINGERBENCH_CMD_TUNE_H
#define FINGERBENCH_CMD_TUNE_H

#include "../interpreter/cmd_util.h"

int cmd_tune(fb_session *s, fb_call *c, fb_error *err);

#endif
