/* cmdline.h - the command line at the bottom: GNU readline in callback mode, drawn by us into a
 * curses window, with history appended to a file line by line and completion from the command and
 * parameter tables.
 */
#ifndef FINGERBENCH_TUI_CMDLINE_H
#define FINGERBENCH_TUI_CMDLINE_H

#include "keyseq.h"

#include <stdbool.h>

/* Receives each finished line (never NULL; may be empty). */
typedef void (*fb_line_fn)(void *user, const char *line);

/* Sets readline up for curses; reads the history file if there is one. */
void cmdline_init(const char *history_path, fb_line_fn on_line, void *user);

/* Trims the history file to its last 1000 lines; leaves readline's handler removed. */
void cmdline_finish(void);

/* A history write that failed since the last call, or "". */
const char *cmdline_take_problem(void);

void cmdline_set_window(void *window);
void cmdline_begin(void);
void cmdline_cancel(void);
bool cmdline_active(void);

/* Gives readline one key press (named keys are turned into the sequences it expects, Alt+key
 * into ESC and the key; F1, PgDn and unknown sequences are dropped). Returns false if the key
 * ended command mode. */
bool cmdline_feed(fb_keypress press);

void cmdline_redraw(void);

/* Material names for completion, comma-separated (user-defined ones appear at run time). */
void cmdline_set_materials(const char *names);

/* Completion candidates readline wanted to list, or "" (cleared when read). */
const char *cmdline_take_listing(void);

#endif
