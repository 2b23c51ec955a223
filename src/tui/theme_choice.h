/* theme_choice.h - which theme and which glyphs a terminal gets: the theme's name, its default
 * from COLORFGBG and NO_COLOR, and whether Unicode (braille, box drawing) will render. */
#ifndef FINGERBENCH_TUI_THEME_CHOICE_H
#define FINGERBENCH_TUI_THEME_CHOICE_H

#include <stdbool.h>
#include <stddef.h>

typedef enum fb_theme_name { THEME_DARK, THEME_LIGHT, THEME_MONO, THEME_COUNT } fb_theme_name;

/* "dark", "light", "mono"; -1 for anything else. */
int theme_by_name(const char *name);
const char *theme_name(fb_theme_name name);

/* Room for the names of every theme joined by theme_names. */
enum { THEME_NAMES_LEN = 64 };

/* The names, in order, joined by ", " ("dark, light, mono"): the one list that --help, the
 * errors and `theme` print. */
void theme_names(char *out, size_t len);

/* Mono when colour is refused (NO_COLOR, --no-color); else light when COLORFGBG ("fg;bg" or
 * "fg;default;bg") names a light background (7 or 9..15), else dark. */
fb_theme_name theme_default(const char *colorfgbg, bool no_color);

/* Unicode drawing needs a UTF-8 locale and a terminal whose font has braille: not the Linux
 * console, not a vt100-family terminal; --ascii refuses it outright. */
bool theme_unicode_ok(const char *codeset, const char *term, bool ascii);

#endif
