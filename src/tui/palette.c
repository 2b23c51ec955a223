#include "palette.h"

#include "theme.h"

#include <stdlib.h>

enum { DARK_BG = THEME_DARK, LIGHT_BG = THEME_LIGHT };

/* Yellow is left out on a light background; the foreground stands for black there, white on
 * dark, and in the mono theme nothing has a colour. */
static const signed char INKS[2][INK_COUNT] = {
    [DARK_BG] = {[INK_NONE] = -1,
                 [INK_SERIES1] = OKABE_ORANGE,
                 [INK_SERIES2] = OKABE_SKY_BLUE,
                 [INK_SERIES3] = OKABE_GREEN,
                 [INK_PIN1] = OKABE_YELLOW,
                 [INK_PIN2] = OKABE_PURPLE,
                 [INK_PIN3] = OKABE_VERMILLION,
                 [INK_PIN4] = -1,
                 [INK_LINK] = -1,
                 [INK_JOINT] = OKABE_YELLOW,
                 [INK_STOP] = OKABE_VERMILLION,
                 [INK_TENDON] = OKABE_PURPLE,
                 [INK_TRAIL_NEW] = OKABE_SKY_BLUE,
                 [INK_TRAIL_OLD] = OKABE_BLUE,
                 [INK_BASE] = -1,
                 [INK_ERROR] = OKABE_VERMILLION,
                 [INK_TARGET] = -1,
                 [INK_OBJECT] = OKABE_GREEN,
                 [INK_CONTACT] = OKABE_ORANGE},
    /* The series and pins as an exported figure has them (chart_ink_color). */
    [LIGHT_BG] = {[INK_NONE] = -1,
                  [INK_SERIES1] = OKABE_BLUE,
                  [INK_SERIES2] = OKABE_VERMILLION,
                  [INK_SERIES3] = OKABE_GREEN,
                  [INK_PIN1] = OKABE_ORANGE,
                  [INK_PIN2] = OKABE_PURPLE,
                  [INK_PIN3] = OKABE_SKY_BLUE,
                  [INK_PIN4] = -1,
                  [INK_LINK] = -1,
                  [INK_JOINT] = OKABE_BLUE,
                  [INK_STOP] = OKABE_VERMILLION,
                  [INK_TENDON] = OKABE_PURPLE,
                  [INK_TRAIL_NEW] = OKABE_GREEN,
                  [INK_TRAIL_OLD] = OKABE_SKY_BLUE,
                  [INK_BASE] = -1,
                  [INK_ERROR] = OKABE_VERMILLION,
                  [INK_TARGET] = -1,
                  [INK_OBJECT] = OKABE_GREEN,
                  [INK_CONTACT] = OKABE_ORANGE},
};

int palette_ink_colour(fb_theme_name theme, int ink)
{
    if (theme == THEME_MONO || ink < 0 || ink >= INK_COUNT)
        return PALETTE_FOREGROUND;
    return INKS[theme == THEME_LIGHT ? LIGHT_BG : DARK_BG][ink];
}

/* The 8 colours' numbers (curses' COLOR_*, which are these on every terminal). */
enum { RED = 1, GREEN = 2, YELLOW = 3, BLUE = 4, MAGENTA = 5, CYAN = 6 };

/* By hue; on white, orange goes to red and sky blue to blue rather than yellow and cyan. */
static const signed char NEAREST_8[2][OKABE_COUNT] = {
    [DARK_BG] = {[OKABE_BLACK] = -1,
                 [OKABE_ORANGE] = YELLOW,
                 [OKABE_SKY_BLUE] = CYAN,
                 [OKABE_GREEN] = GREEN,
                 [OKABE_YELLOW] = YELLOW,
                 [OKABE_BLUE] = BLUE,
                 [OKABE_VERMILLION] = RED,
                 [OKABE_PURPLE] = MAGENTA},
    [LIGHT_BG] = {[OKABE_BLACK] = -1,
                  [OKABE_ORANGE] = RED,
                  [OKABE_SKY_BLUE] = BLUE,
                  [OKABE_GREEN] = GREEN,
                  [OKABE_YELLOW] = RED,
                  [OKABE_BLUE] = BLUE,
                  [OKABE_VERMILLION] = RED,
                  [OKABE_PURPLE] = MAGENTA},
};

/* xterm's 6x6x6 cube, colours 16..231: the levels of each channel. */
static const int LEVEL[6] = {0, 95, 135, 175, 215, 255};

/* Brightness as the eye has it, in the channels' units (0..255). */
static double luma(int r, int g, int b)
{
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/* The cube's colour nearest to (r, g, b); on a light background only one no lighter than it
 * (a few units allowed), so that orange does not turn yellow nor purple pink on white. */
static short nearest_in_cube(int r, int g, int b, bool light)
{
    long best = -1;
    short pick = 16;
    for (int i = 0; i < 216; i++) {
        int cr = LEVEL[i / 36], cg = LEVEL[i / 6 % 6], cb = LEVEL[i % 6];
        if (light && luma(cr, cg, cb) > luma(r, g, b) + 5.0)
            continue;
        long d = (long)(cr - r) * (cr - r) + (long)(cg - g) * (cg - g) + (long)(cb - b) * (cb - b);
        if (best < 0 || d < best) {
            best = d;
            pick = (short)(16 + i);
        }
    }
    return pick;
}

short palette_terminal_colour(int colour, int colours, bool light)
{
    if (colour < 0 || colour >= OKABE_COUNT)
        return PALETTE_FOREGROUND;
    if (colours < 256)
        return NEAREST_8[light ? LIGHT_BG : DARK_BG][colour];
    long rgb = strtol(okabe_ito_hex((fb_okabe_ito)colour) + 1, NULL, 16);
    return nearest_in_cube((int)(rgb >> 16), (int)(rgb >> 8) & 0xFF, (int)rgb & 0xFF, light);
}
