/* cmd_heat.h - exec functions of the muscle's heat commands (ambient, limit, muscle, cooling),
 * for the command table. */
#ifndef FINGERBENCH_CMD_HEAT_H
#define FINGERBENCH_CMD_HEAT_H

#include "../interpreter/cmd_util.h"

int cmd_ambient(fb_session *s, fb_call *c, fb_error *err);
int cmd_limit(fb_session *s, fb_call *c, fb_error *err);
int cmd_muscle(fb_session *s, fb_call *c, fb_error *err);
int cmd_cooling(fb_session *s, fb_call *c, fb_error *err);

#endif
