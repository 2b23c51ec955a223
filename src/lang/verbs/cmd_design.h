/* cmd_design.h - exec function of `design spring`: the printable spiral of a stiffness, its
 * checks, and `apply`, which makes it the joint's geometry. */
#ifndef FINGERBENCH_CMD_DESIGN_H
#define FINGERBENCH_CMD_DESIGN_H

#include "../interpreter/cmd_util.h"

int cmd_design(fb_session *s, fb_call *c, fb_error *err);

#endif
