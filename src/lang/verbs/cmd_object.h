/* cmd_object.h - `object circle R at X Y [stiffness K] [damping C] [pad P]` and `object off`:
 * the fixed objects the finger closes on, for the command table. */
#ifndef FINGERBENCH_CMD_OBJECT_H
#define FINGERBENCH_CMD_OBJECT_H

#include "../interpreter/cmd_util.h"

int cmd_object(fb_session *s, fb_call *c, fb_error *err);

#endif
