/* keys.h - the workbench's keys in one table (codes, bar entry, what it does, and which words of
 * key_text.h are its label and help), read by the key handling and the key bar. */
#ifndef FINGERBENCH_TUI_KEYS_H
#define FINGERBENCH_TUI_KEYS_H

#include "key_text.h"
#include "loop.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* What a key does. Most are the UI's own (tui.c has one function for each); FB_ACT_SEND and
 * FB_ACT_KNOB send a command line to the loop, so that `save` records the key. */
typedef enum fb_key_action {
    FB_ACT_NONE,         /* read elsewhere (Ctrl-C is a signal): listed for its help only */
    FB_ACT_SEND,         /* sends the row's command */
    FB_ACT_KNOB,         /* sends the command the row's knob makes from the status */
    FB_ACT_QUIT,         /* asks first when live changes are not saved */
    FB_ACT_PAUSE,        /* pause / resume */
    FB_ACT_SPEED,        /* x2 (dir +1) or /2 (dir -1) */
    FB_ACT_PLOT_MODE,    /* the next plot */
    FB_ACT_ZOOM,         /* the plot's time axis in (+1) or out (-1) */
    FB_ACT_PIN,          /* pin the trace (+1), drop the newest pin (-1) */
    FB_ACT_REPLAY,       /* the loaded scene again from t = 0: the row's command, as typed */
    FB_ACT_COMMAND_LINE, /* opens the command line */
    FB_ACT_HELP,         /* this table's help, in the pager */
    FB_ACT_LAST_MESSAGE, /* the last message whole, in the pager */
    FB_ACT_REPAINT,      /* every cell drawn again */
    FB_ACT_CANCEL,       /* cancels the loop's work in progress */
    FB_ACT_RESIZE,       /* curses' KEY_RESIZE: lay the screen out again */
    FB_ACT_COUNT
} fb_key_action;

/* A knob makes the command for a step `dir` (+1 or -1) from the status, which it updates as
 * if the command had run, so that keys pressed faster than the loop answers still step from
 * one another. On a range end, the command is empty and `note` says why. */
typedef void fb_knob_fn(int dir, fb_status *st, char *cmd, size_t cmdlen, char *note,
                        size_t notelen);

/* A part of fb_status (offset and size) that a knob sets. */
typedef struct fb_status_part {
    size_t at, size;
} fb_status_part;

typedef struct fb_key {
    int codes[4];         /* what curses reads for this key (0 ends the list; none: a signal) */
    int down;             /* the one of codes that steps the other way (dir -1), or 0 */
    int over_pager;       /* the one of codes that still acts while the pager is open, or 0 */
    fb_key_text_id text;  /* its label and help; KT_NONE: not a user's key (resize) */
    const char *bar_wide; /* on the key bar ("m material"), or NULL */
    const char *bar_narrow;
    int bar_drop; /* when even narrow labels do not fit, dropped in this order (0: never) */
    fb_key_action action;
    const char *command;    /* FB_ACT_SEND, FB_ACT_REPLAY */
    fb_knob_fn *knob;       /* FB_ACT_KNOB */
    fb_status_part sets[3]; /* FB_ACT_KNOB: the status parts the knob changes */
} fb_key;

/* The table, in the order of its words in key_text.h, which is the bar's too. */
const fb_key *keys_table(int *count);

/* The row for a key curses read, or NULL. */
const fb_key *keys_find(int code);

/* +1, or -1 for the row's `down` key. */
int keys_direction(const fb_key *k, int code);

/* Whether the key acts while the pager is open (which takes every other key). */
bool keys_over_pager(const fb_key *k, int code);

/* The command line a FB_ACT_SEND or FB_ACT_KNOB key sends ("" when it sends none). */
void keys_command(const fb_key *k, int dir, fb_status *st, char *cmd, size_t cmdlen, char *note,
                  size_t notelen);

/* A status read from the loop while knob commands are still queued is older than what those
 * commands asked for: takes every knob's parts from `ours` into `fresh`. */
void keys_keep_knobs(fb_status *fresh, const fb_status *ours);

/* The next speed factor for a step dir, within 0.25x .. 64x. */
double keys_next_speed(int dir, double speed);

/* The key bar for a terminal this wide (shorter labels, then fewer keys, when narrower). */
const char *keys_bar(int width);

#endif
