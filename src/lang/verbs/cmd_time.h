/* cmd_time.h - exec functions of run, at and reset, for the command table.
 * `run` and `at` keep model time within a sane bound (FB_MAX_RUN_S). */
#ifndef FINGERBENCH_CMD_TIME_H
#define FINGERBENCH_CMD_TIME_H

#include "../interpreter/cmd_util.h"

int cmd_run(fb_session *s, fb_call *c, fb_error *err);
int cmd_at(fb_session *s, fb_call *c, fb_error *err);
int cmd_reset(fb_session *s, fb_call *c, fb_error *err);

#endif
