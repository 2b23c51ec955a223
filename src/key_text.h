/* key_text.h - the workbench's keys in words (a label and one line of help each), without
 * curses: both front ends answer `help keys` from it, and main prints `--keys` (the README's
 * table). */
#ifndef FINGERBENCH_KEY_TEXT_H
#define FINGERBENCH_KEY_TEXT_H

#include <stddef.h>
#include <stdio.h>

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
