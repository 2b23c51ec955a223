#include "fingerbench/base/strutil.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int str_edit_distance(const char *a, const char *b)
{
    enum { MAXLEN = 32 };
    size_t la = strlen(a), lb = strlen(b);
    if (la >= MAXLEN || lb >= MAXLEN)
        return MAXLEN;
    int row[MAXLEN + 1];
    for (size_t j = 0; j <= lb; j++)
        row[j] = (int)j;
    for (size_t i = 1; i <= la; i++) {
        int diag = row[0];
        row[0] = (int)i;
        for (size_t j = 1; j <= lb; j++) {
            int up = row[j];
            int cost = (a[i - 1] | 32) == (b[j - 1] | 32) ? 0 : 1;
            int best = diag + cost;
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

/* Characters of `name` that `word` lacks: among names as far from the word, the one made of its
 * own characters is the likelier meaning (`=` meant `==`, not `<`). */
static int foreign_chars(const char *word, const char *name)
{
    int n = 0;
    for (const char *c = name; *c; c++)
        n += strchr(word, *c) == NULL;
    return n;
}

int str_closest_all(const char *word, const void *names, int count, size_t stride,
                    const char **best, int max)
{
    enum { FARTHEST = 2 };
    int found = 0, best_d = FARTHEST, best_f = 0;
    for (int i = 0; i < count; i++) {
        const char *name = *(const char *const *)((const char *)names + (size_t)i * stride);
        int d = str_edit_distance(word, name), f = foreign_chars(word, name);
        bool unrelated = f == (int)strlen(name); /* "zz" is 2 from "t", but nothing like it */
        if (d > FARTHEST || unrelated || (found && (d > best_d || (d == best_d && f > best_f))))
            continue;
        if (d < best_d || f < best_f)
            found = 0;
        best_d = d;
        best_f = f;
        if (found < max)
            best[found] = name;
        found++;
    }
    return found;
}

const char *str_closest(const char *word, const void *names, int count, size_t stride)
{
    const char *best = NULL;
    return str_closest_all(word, names, count, stride, &best, 1) ? best : NULL;
}

void str_join_words(const void *list, size_t stride, const char *last, char *out, size_t outlen)
{
    const char *const *word = list;
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; *word && used + 1 < outlen; i++) {
        const char *const *next = (const void *)((const char *)word + stride);
        used += (size_t)snprintf(out + used, outlen - used, "%s%s", i ? (*next ? ", " : last) : "",
                                 *word);
        word = next;
    }
}

void format_exact(double v, char *out, size_t outlen)
{
    char text[40] = "";
    for (int precision = 1; precision <= 17; precision++) {
        snprintf(text, sizeof text, "%.*g", precision, v);
        if (strtod(text, NULL) == v)
            break;
    }
    snprintf(out, outlen, "%s", text);
}

/* Whether v reads well in fixed-point; elsewhere scientific notation. */
static bool reads_fixed(double v)
{
    double mag = fabs(v);
    return mag == 0.0 || (mag >= 1e-3 && mag < 1e6);
}

/* The decimal place of x's leading digit. */
static int leading_place(double x)
{
    return (int)floor(log10(fabs(x)));
}

/* v rounded at the decimal place 10^place, fixed-point or scientific as `fixed` says. */
static void format_at_place(double v, int place, bool fixed, char *out, size_t outlen)
{
    int e = v == 0.0 ? place : leading_place(v);
    if (fixed)
        snprintf(out, outlen, "%.*f", place < 0 ? -place : 0, v);
    else
        snprintf(out, outlen, "%.*e", e > place ? e - place : 0, v);
}

/* "VALUE SEP ERROR END": the value at `place`, the error to its own `error_digits`
 * significant digits, fixed-point where both read well so (a tiny error stays short). */
static void format_pair(double v, double error, int place, int error_digits, const char *sep,
                        const char *end, char *out, size_t outlen)
{
    bool fixed = reads_fixed(v);
    char value[48], shown[48];
    format_at_place(v, place, fixed, value, sizeof value);
    format_at_place(error, leading_place(error) - error_digits + 1, fixed && reads_fixed(error),
                    shown, sizeof shown);
    snprintf(out, outlen, "%s%s%s%s", value, sep, shown, end);
}

void format_estimate(double v, double se, char *out, size_t outlen)
{
    if (!(se > 0.0) || !isfinite(se) || !isfinite(v)) {
        snprintf(out, outlen, "%.10g +- %g", v, se);
        return;
    }
    format_pair(v, se, leading_place(se) - 1, 2, " +- ", "", out, outlen);
}

void format_to_tolerance(double v, double tol, char *out, size_t outlen)
{
    if (!(tol > 0.0) || !isfinite(tol) || !isfinite(v) || v == 0.0) {
        snprintf(out, outlen, "%.4g", v);
        return;
    }
    int place = leading_place(tol), four_digits = leading_place(v) - 3;
    /* Rounded up, but not past a tolerance that is already one digit (1e-4 / 1e-4 may be
     * 1.0000000000000002). */
    double shown = ceil(tol / pow(10.0, place) * (1.0 - 1e-12)) * pow(10.0, place);
    format_pair(v, shown, four_digits < place ? four_digits : place, 1, " (+- ", ")", out, outlen);
}

/* Length of the valid UTF-8 sequence at s, or 0: the shortest form of a code point up to
 * U+10FFFF that is not a surrogate, as XML readers (xmllint) demand. */
static int utf8_length(const unsigned char *s, unsigned long *code)
{
    static const unsigned long least[5] = {0, 0, 0x80, 0x800, 0x10000};
    int n = s[0] < 0x80         ? 1
            : (s[0] >> 5) == 6  ? 2
            : (s[0] >> 4) == 14 ? 3
            : (s[0] >> 3) == 30 ? 4
                                : 0;
    unsigned long cp = n == 1 ? s[0] : s[0] & (0x7Fu >> n);
    for (int i = 1; i < n; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        cp = cp << 6 | (s[i] & 0x3Fu);
    }
    if (n == 0 || cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    *code = cp;
    return n;
}

/* C0 and C1 controls, DEL, and the two code points XML forbids. */
static int is_control(unsigned long cp)
{
    return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0xFFFE || cp == 0xFFFF;
}

const char *str_unprintable(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    while (*p) {
        unsigned long cp = 0;
        int n = utf8_length(p, &cp);
        if (n == 0 || is_control(cp))
            return (const char *)p;
        p += n;
    }
    return NULL;
}

void str_printable(const char *s, char *out, size_t outlen)
{
    size_t used = 0;
    const unsigned char *p = (const unsigned char *)s;
    while (*p && used + 5 < outlen) {
        unsigned long cp = 0;
        int n = utf8_length(p, &cp);
        if (n == 0 || is_control(cp)) {
            used += (size_t)snprintf(out + used, outlen - used, "\\x%02X", *p);
            p++;
            continue;
        }
        if (used + (size_t)n >= outlen)
            break;
        memcpy(out + used, p, (size_t)n);
        used += (size_t)n;
        p += n;
    }
    out[used] = '\0';
}
