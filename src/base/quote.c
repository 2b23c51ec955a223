#include "fingerbench/base/quote.h"

#include "fingerbench/base/strutil.h"

#include <stdio.h>
#include <string.h>

#define UNPRINTABLE "a control character or invalid UTF-8"

/* -1 and "'TEXT' WHY", the text shown escaped: it is what could not be written. */
static int refuse(fb_error *err, const char *text, const char *why)
{
    char shown[160];
    str_printable(text, shown, sizeof shown);
    return fb_fail(err, "'%s' %s", shown, why);
}

/* Why `text` cannot be quoted for gnuplot, or NULL when it can. */
static const char *gnuplot_fault(const char *text)
{
    if (str_unprintable(text))
        return UNPRINTABLE;
    if (strchr(text, '`'))
        return "a backquote (gnuplot runs the command inside)";
    if (strchr(text, '@'))
        return "an '@' (gnuplot expands a macro there)";
    return NULL;
}

static int put_quoted(const char *prefix, const char *text, char *out, size_t outlen)
{
    size_t n = 0;
    out[n++] = '\'';
    for (const char *p = prefix; *p && n < outlen; p++)
        out[n++] = *p;
    for (const char *p = text; *p && n + 1 < outlen; p++) {
        if (*p == '\'')
            out[n++] = '\'';
        out[n++] = *p;
    }
    if (n + 2 > outlen)
        return -1;
    out[n++] = '\'';
    out[n] = '\0';
    return 0;
}

static int quote_for_gnuplot(const char *prefix, const char *text, char *out, size_t outlen,
                             fb_error *err)
{
    const char *fault = gnuplot_fault(text);
    if (fault) {
        char why[120];
        snprintf(why, sizeof why, "cannot go into a gnuplot script: it holds %s", fault);
        return refuse(err, text, why);
    }
    if (outlen < 3 || put_quoted(prefix, text, out, outlen))
        return refuse(err, text, "is too long for the gnuplot script");
    return 0;
}

int quote_gnuplot(const char *text, char *out, size_t outlen, fb_error *err)
{
    return quote_for_gnuplot("", text, out, outlen, err);
}

int quote_gnuplot_file(const char *name, char *out, size_t outlen, fb_error *err)
{
    return quote_for_gnuplot(name[0] == '/' ? "" : "./", name, out, outlen, err);
}

int quote_check_gnuplot_script(const char *name, fb_error *err)
{
    if (!strchr("<|- \t", name[0]))
        return 0;
    return refuse(err, name,
                  "cannot be a gnuplot script's name: `gnuplot NAME` would take its first "
                  "character for a command, a pipe or an option");
}

int quote_check_comment(const char *text, fb_error *err)
{
    if (!str_unprintable(text))
        return 0;
    return refuse(err, text, "cannot go into a comment: it holds " UNPRINTABLE);
}
