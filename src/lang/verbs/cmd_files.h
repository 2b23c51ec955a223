/* cmd_files.h - exec functions of include, save and export, for the command table, and the
 * `help scenes` list. Includes are found by name (scene_path.h); saves are atomic. */
#ifndef FINGERBENCH_CMD_FILES_H
#define FINGERBENCH_CMD_FILES_H

#include "../interpreter/cmd_util.h"

int cmd_include(fb_session *s, fb_call *c, fb_error *err);
int cmd_load(fb_session *s, fb_call *c, fb_error *err);
int cmd_restore(fb_session *s, fb_call *c, fb_error *err);
int cmd_replay(fb_session *s, fb_call *c, fb_error *err);
int cmd_save(fb_session *s, fb_call *c, fb_error *err);
int cmd_export(fb_session *s, fb_call *c, fb_error *err);
int cmd_ghost(fb_session *s, fb_call *c, fb_error *err);

/* `help scenes`: the folders scenes are found in, and the scenes in the user's and the
 * installed one. */
int cmd_help_scenes(fb_session *s, fb_error *err);

#endif
