/* cmd_output.h - exec functions of the reporting commands (expect, keep, summary, csv, echo,
 * help), for the command table. */
#ifndef FINGERBENCH_CMD_OUTPUT_H
#define FINGERBENCH_CMD_OUTPUT_H

#include "../interpreter/cmd_util.h"

int cmd_expect(fb_session *s, fb_call *c, fb_error *err);
int cmd_keep(fb_session *s, fb_call *c, fb_error *err);
int cmd_summary(fb_session *s, fb_call *c, fb_error *err);
int cmd_csv(fb_session *s, fb_call *c, fb_error *err);
/* theme, window, pin, unpin: the workbench carries them out itself; anywhere else they
 * change nothing and say so. */
int cmd_view_only(fb_session *s, fb_call *c, fb_error *err);
int cmd_pin(fb_session *s, fb_call *c, fb_error *err);
int cmd_window(fb_session *s, fb_call *c, fb_error *err);
int cmd_echo(fb_session *s, fb_call *c, fb_error *err);
int cmd_help(fb_session *s, fb_call *c, fb_error *err);
int cmd_info(fb_session *s, fb_call *c, fb_error *err);

#endif
