#include "theme.h"

#include <curses.h>
#include <stdio.h>
#include <string.h>

/* Without braille each ink keeps a glyph of its own, as the legends show. */
static const char ASCII_GLYPHS[INK_COUNT + 1] = " 123abcd#OX:+.H!T";

/* -1 is the terminal's own foreground: links and base then show on any background. */
static const short PALETTE[2][INK_COUNT] = {
    [THEME_DARK] = {[INK_SERIES1] = COLOR_GREEN, [INK_SERIES2] = COLOR_YELLOW,
                    [INK_SERIES3] = COLOR_CYAN, [INK_PIN1] = -1, [INK_PIN2] = COLOR_BLUE,
                    [INK_PIN3] = COLOR_MAGENTA, [INK_PIN4] = COLOR_RED, [INK_LINK] = -1,
                    [INK_JOINT] = COLOR_YELLOW, [INK_STOP] = COLOR_RED,
                    [INK_TENDON] = COLOR_MAGENTA, [INK_TRAIL_NEW] = COLOR_CYAN,
                    [INK_TRAIL_OLD] = COLOR_BLUE, [INK_BASE] = -1, [INK_ERROR] = COLOR_RED,
                    [INK_TARGET] = -1},
    /* On white, yellow and cyan are hard to see and white is invisible. */
    [THEME_LIGHT] = {[INK_SERIES1] = COLOR_BLUE, [INK_SERIES2] = COLOR_RED,
                     [INK_SERIES3] = COLOR_GREEN, [INK_PIN1] = -1, [INK_PIN2] = COLOR_MAGENTA,
                     [INK_PIN3] = COLOR_CYAN, [INK_PIN4] = COLOR_YELLOW, [INK_LINK] = -1,
                     [INK_JOINT] = COLOR_BLUE, [INK_STOP] = COLOR_RED,
                     [INK_TENDON] = COLOR_MAGENTA, [INK_TRAIL_NEW] = COLOR_GREEN,
                     [INK_TRAIL_OLD] = COLOR_CYAN, [INK_BASE] = -1, [INK_ERROR] = COLOR_RED,
                     [INK_TARGET] = -1},
};

static void set_attrs(fb_theme *t)
{
    memset(t->attr, 0, sizeof t->attr);
    t->attr[INK_PIN1] = A_DIM;
    t->attr[INK_PIN4] = A_DIM;
    t->attr[INK_TRAIL_OLD] = A_DIM;
    t->attr[INK_LINK] = A_BOLD;
    t->attr[INK_STOP] = A_BOLD;
    t->attr[INK_ERROR] = A_BOLD;
    t->attr[INK_TARGET] = A_BOLD;
}

static void set_samples(fb_theme *t)
{
    for (int i = 0; i < INK_COUNT; i++)
        snprintf(t->sample[i], THEME_SAMPLE_LEN, "%c", ASCII_GLYPHS[i]);
    memset(t->marks, 0, sizeof t->marks);
    if (!t->braille)
        return;
    t->marks[INK_JOINT] = L'\u25cf';
    t->marks[INK_STOP] = L'\u25a0';
    static const char *const BRAILLE[INK_COUNT] = {
        [INK_SERIES1] = "\u2812\u2812", [INK_SERIES2] = "\u2812\u2812",
        [INK_SERIES3] = "\u2812\u2812", [INK_PIN1] = "\u2812\u2812",
        [INK_PIN2] = "\u2812\u2812",    [INK_PIN3] = "\u2812\u2812",
        [INK_PIN4] = "\u2812\u2812",    [INK_LINK] = "\u2836\u2836",
        [INK_JOINT] = "\u25cf",         [INK_STOP] = "\u25a0",
        [INK_TENDON] = "\u2802\u2802",  [INK_TRAIL_NEW] = "\u2801",
        [INK_TRAIL_OLD] = "\u2801",     [INK_BASE] = "\u2847",
        [INK_TARGET] = "\u2812\u2812",
    };
    for (int i = 0; i < INK_COUNT; i++)
        if (BRAILLE[i])
            snprintf(t->sample[i], THEME_SAMPLE_LEN, "%s", BRAILLE[i]);
}

void theme_set(fb_theme *t, fb_theme_name name)
{
    t->name = name;
    t->color = t->can_color && name != THEME_MONO;
    t->braille = t->unicode && t->color;
    if (t->color)
        for (int i = 1; i < INK_COUNT; i++) {
            init_pair((short)i, PALETTE[name][i], -1);
            t->pair[i] = (short)i;
        }
    set_attrs(t);
    set_samples(t);
    t->inks.ascii = ASCII_GLYPHS;
    t->inks.pairs = t->color ? t->pair : NULL;
    t->inks.attrs = t->attr;
    t->inks.marks = t->braille ? t->marks : NULL;
}

void theme_init(fb_theme *t, fb_theme_name name, bool unicode)
{
    memset(t, 0, sizeof *t);
    t->unicode = unicode;
    if (has_colors() && start_color() == OK) {
        use_default_colors();
        t->can_color = true;
    }
    theme_set(t, name);
}

int theme_attr(const fb_theme *t, int ink)
{
    return t->attr[ink] | (t->color ? (int)COLOR_PAIR(t->pair[ink]) : 0);
}

const char *theme_sample(const fb_theme *t, int ink)
{
    return t->sample[ink];
}

int theme_sample_width(const fb_theme *t, int ink)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)t->sample[ink]; *p; p++)
        n += (*p & 0xC0) != 0x80;
    return n;
}
