/* cmd_settings.h - exec functions of the settings commands (set, get, material, thickness,
 * stiffness, model, preset, initial), for the command table. */
#ifndef FINGERBENCH_CMD_SETTINGS_H
#define FINGERBENCH_CMD_SETTINGS_H

#include "../interpreter/cmd_util.h"

int cmd_set(fb_session *s, fb_call *c, fb_error *err);
int cmd_get(fb_session *s, fb_call *c, fb_error *err);
int cmd_material(fb_session *s, fb_call *c, fb_error *err);
int cmd_thickness(fb_session *s, fb_call *c, fb_error *err);
int cmd_stiffness(fb_session *s, fb_call *c, fb_error *err);
int cmd_model(fb_session *s, fb_call *c, fb_error *err);
int cmd_preset(fb_session *s, fb_call *c, fb_error *err);
int cmd_initial(fb_session *s, fb_call *c, fb_error *err);

/* Sets parameter p to the value slot `label` (a word, or a number with its unit), applying the
 * result. */
int set_from(fb_session *s, fb_call *c, const fb_param *p, const char *label, fb_error *err);

#endif
