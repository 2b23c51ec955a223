/* theme.h - the inks every pane draws with (series, pinned traces, finger parts): per theme
 * (dark, light, mono) their colour pairs and attributes, their glyphs, and legend samples. */
#ifndef FINGERBENCH_TUI_THEME_H
#define FINGERBENCH_TUI_THEME_H

#include "canvas.h"
#include "theme_choice.h"

#include <stdbool.h>

enum fb_ink {
    INK_NONE,
    INK_SERIES1,
    INK_SERIES2,
    INK_SERIES3,
    INK_PIN1,
    INK_PIN2,
    INK_PIN3,
    INK_PIN4,
    INK_LINK,
    INK_JOINT,
    INK_STOP,
    INK_TENDON,
    INK_TRAIL_NEW,
    INK_TRAIL_OLD,
    INK_BASE,
    INK_ERROR,
    INK_TARGET,  /* the control target on the plot */
    INK_OBJECT,  /* an object the finger closes on */
    INK_CONTACT, /* where a link presses on one */
    INK_COUNT
};

enum { THEME_SAMPLE_LEN = 16 };

typedef struct fb_theme {
    fb_theme_name name;
    bool can_color; /* the terminal has colour (and it was started) */
    bool color;     /* colour pairs are in use: the terminal has them, the theme wants them */
    bool unicode;   /* box drawing and marks are allowed */
    bool braille;   /* the canvases draw braille (Unicode and colour both) */
    short pair[INK_COUNT];
    int attr[INK_COUNT];
    wchar_t marks[INK_COUNT];
    char sample[INK_COUNT][THEME_SAMPLE_LEN]; /* how the ink looks, for legends */
    fb_inks inks;
} fb_theme;

/* Once, after initscr: starts colour if the terminal has it, then sets the theme. */
void theme_init(fb_theme *t, fb_theme_name name, bool unicode);

/* Switches to another theme (colour pairs are redefined). */
void theme_set(fb_theme *t, fb_theme_name name);

/* The curses attributes (pair and attribute) of an ink, for text. */
int theme_attr(const fb_theme *t, int ink);

/* The ink as the canvases draw it (a braille line, a mark, an ASCII glyph), and its width. */
const char *theme_sample(const fb_theme *t, int ink);
int theme_sample_width(const fb_theme *t, int ink);

#endif
