#include "theme.h"

#include <curses.h>
#include <string.h>

/* Without colour each series keeps a glyph of its own, as the legend shows. */
static const char ASCII_GLYPHS[INK_COUNT + 1] = " 123.#o@:+.#!";

void theme_init(fb_theme *t, bool color, bool unicode)
{
    memset(t, 0, sizeof *t);
    t->unicode = unicode;
    t->color = color && has_colors();
    static const short FG[INK_COUNT] = {
        [INK_SERIES1] = COLOR_GREEN,  [INK_SERIES2] = COLOR_YELLOW, [INK_SERIES3] = COLOR_CYAN,
        [INK_GHOST] = COLOR_WHITE,    [INK_LINK] = COLOR_WHITE,     [INK_JOINT] = COLOR_YELLOW,
        [INK_STOP] = COLOR_RED,       [INK_TENDON] = COLOR_MAGENTA, [INK_TRAIL_NEW] = COLOR_CYAN,
        [INK_TRAIL_OLD] = COLOR_BLUE, [INK_BASE] = COLOR_WHITE,     [INK_ERROR] = COLOR_RED,
    };
    if (t->color) {
        start_color();
        use_default_colors();
        for (int i = 1; i < INK_COUNT; i++) {
            init_pair((short)i, FG[i], -1);
            t->pair[i] = (short)i;
        }
    }
    t->attr[INK_GHOST] = A_DIM;
    t->attr[INK_TRAIL_OLD] = A_DIM;
    t->attr[INK_LINK] = A_BOLD;
    t->attr[INK_STOP] = A_BOLD;
    t->attr[INK_ERROR] = A_BOLD;
    t->inks.ascii = ASCII_GLYPHS;
    t->inks.pairs = t->color ? t->pair : NULL;
    t->inks.attrs = t->attr;
}

int theme_attr(const fb_theme *t, int ink)
{
    return t->attr[ink] | (t->color ? (int)COLOR_PAIR(t->pair[ink]) : 0);
}
