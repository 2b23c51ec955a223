/* palette.h - the themes' colours: each ink's Okabe-Ito colour on a dark or a light background,
 * and the nearest colour a terminal of 256 or of 8 colours has for it. No curses here. */
#ifndef FINGERBENCH_TUI_PALETTE_H
#define FINGERBENCH_TUI_PALETTE_H

#include "fingerbench/lang/outputs/chart.h"
#include "theme_choice.h"

#include <stdbool.h>

/* The terminal's own foreground (black on a light background, white on a dark one). */
enum { PALETTE_FOREGROUND = -1 };

/* An ink's (theme.h) colour in a theme: an fb_okabe_ito, or PALETTE_FOREGROUND. */
int palette_ink_colour(fb_theme_name theme, int ink);

/* The terminal's colour number for an Okabe-Ito colour: the nearest of xterm's 256 where the
 * terminal has them, else the nearest of the 8 (on a light background never yellow nor cyan,
 * which wash out there). PALETTE_FOREGROUND stays itself. */
short palette_terminal_colour(int colour, int colours, bool light);

#endif
