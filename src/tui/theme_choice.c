#include "theme_choice.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const NAMES[THEME_COUNT] = {"dark", "light", "mono"};

int theme_by_name(const char *name)
{
    for (int i = 0; name && i < THEME_COUNT; i++)
        if (strcmp(name, NAMES[i]) == 0)
            return i;
    return -1;
}

const char *theme_name(fb_theme_name name)
{
    return name >= 0 && name < THEME_COUNT ? NAMES[name] : "dark";
}

void theme_names(char *out, size_t len)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < THEME_COUNT && used < len; i++)
        used += (size_t)snprintf(out + used, len - used, "%s%s", i ? ", " : "", NAMES[i]);
}

fb_theme_name theme_default(const char *colorfgbg, bool no_color)
{
    if (no_color)
        return THEME_MONO;
    const char *bg = colorfgbg ? strrchr(colorfgbg, ';') : NULL;
    if (!bg || !bg[1])
        return THEME_DARK;
    char *end;
    long n = strtol(bg + 1, &end, 10);
    if (*end != '\0' || end == bg + 1)
        return THEME_DARK;
    return n == 7 || (n >= 9 && n <= 15) ? THEME_LIGHT : THEME_DARK;
}

bool theme_unicode_ok(const char *codeset, const char *term, bool ascii)
{
    if (ascii || !codeset || strcmp(codeset, "UTF-8") != 0)
        return false;
    if (!term)
        return true;
    static const char *const PLAIN[] = {"linux", "vt", "cons", "dumb"};
    for (size_t i = 0; i < sizeof PLAIN / sizeof PLAIN[0]; i++)
        if (strncmp(term, PLAIN[i], strlen(PLAIN[i])) == 0)
            return false;
    return true;
}
