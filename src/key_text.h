/* key_text.h - the workbench's keys in words (a label and one line of help each), without
 * curses: both front ends answer `help keys` from it, and main prints `--keys` (the README's
 * table). */
#ifndef FINGERBENCH_KEY_TEXT_H
#define FINGERBENCH_KEY_TEXT_H

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/interpreter/session.h"

#include <stddef.h>
#include <stdio.h>

/* The knobs' steps and the speed's bounds: macros, so the key notes print the numbers used. */
#define THICKNESS_STEP_MM 0.05
#define INPUT_STEP 0.1 /* W/cm of power, N of force */
#define TARGET_STEP_DEG 1
#define TARGET_STEP_MM 0.5
#define SPEED_MIN 0.25
#define SPEED_MAX 64
/* s: within it a second Ctrl-C quits, as does the second q that unsaved changes asked for */
#define CONFIRM_S 4
/* clang-format off */
#define THICKNESS_NOTE "spring thickness of all joints +/- " FB_STRINGIFY(THICKNESS_STEP_MM) " mm"
#define INPUT_NOTE "power +/- " FB_STRINGIFY(INPUT_STEP) " W/cm (force " FB_STRINGIFY(INPUT_STEP) \
    " N; control on: target " FB_STRINGIFY(TARGET_STEP_DEG) " deg, " \
    FB_STRINGIFY(TARGET_STEP_MM) " mm)"
#define PIN_NOTE "pin the trace (up to " FB_STRINGIFY(FB_PINS_MAX) "; :pin LABEL) / drop the newest pin"
#define CTRL_C_NOTE "pause (or cancel the work in progress); again within " \
    FB_STRINGIFY(CONFIRM_S) " s quits"
#define SPEED_NOTE "speed x2 / /2 (" FB_STRINGIFY(SPEED_MIN) "x .. " FB_STRINGIFY(SPEED_MAX) \
    "x real time)"
/* clang-format on */

/* Which key's words: tui/keys.c names one in each row of its table, in this order. */
typedef enum fb_key_text_id {
    KT_NONE, /* not a user's key (resize): no words */
    KT_QUIT,
    KT_PAUSE,
    KT_MATERIAL,
    KT_THICKNESS,
    KT_INPUT,
    KT_SPEED,
    KT_PLOT,
    KT_ZOOM,
    KT_PIN,
    KT_RERUN,
    KT_REPLAY,
    KT_COMMAND,
    KT_HELP,
    KT_LAST_MESSAGE,
    KT_REPAINT,
    KT_CANCEL,
    KT_CTRL_C,
    KT_COUNT
} fb_key_text_id;

typedef struct fb_key_text {
    const char *label; /* "q, F10", "+ / -" */
    const char *note;  /* one line of help */
} fb_key_text;

/* The words of a key, or NULL for KT_NONE. */
const fb_key_text *key_text(fb_key_text_id id);

/* The help: one line a key, then the pager's keys; lines joined by '\n', no newline at the
 * end. Returns the length it needed (as snprintf). */
int keys_help_text(char *out, size_t len);

/* The keys as a Markdown table, the README's "Workbench keys". */
void keys_print_markdown(FILE *out);

#endif
