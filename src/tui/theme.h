/* theme.h - the inks every pane draws with (series, ghost, finger parts), and their colour
 * pairs and attributes when the terminal has colour, glyphs when it has not. */
#ifndef FINGERBENCH_TUI_THEME_H
#define FINGERBENCH_TUI_THEME_H

#include "canvas.h"

#include <stdbool.h>

enum fb_ink {
    INK_NONE,
    INK_SERIES1,
    INK_SERIES2,
    INK_SERIES3,
    INK_GHOST,
    INK_LINK,
    INK_JOINT,
    INK_STOP,
    INK_TENDON,
    INK_TRAIL_NEW,
    INK_TRAIL_OLD,
    INK_BASE,
    INK_ERROR,
    INK_COUNT
};

typedef struct fb_theme {
    bool color;   /* colour pairs are in use */
    bool unicode; /* braille and box drawing are allowed */
    short pair[INK_COUNT];
    int attr[INK_COUNT];
    fb_inks inks;
} fb_theme;

/* Sets up colour pairs (after initscr) when `color` is asked for and the terminal has it. */
void theme_init(fb_theme *t, bool color, bool unicode);

/* The curses attributes (pair and attribute) of an ink, for text. */
int theme_attr(const fb_theme *t, int ink);

#endif
