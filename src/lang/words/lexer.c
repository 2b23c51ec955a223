#include "fingerbench/lang/words/lexer.h"

#include <ctype.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

static const char ESCAPED[] = "\"\\$`";

int lexer_split(const char *line, fb_words *out, int *bad_column, fb_error *err)
{
    size_t len = strlen(line);
    out->count = 0;
    *bad_column = 1;
    if (len > FB_MAX_LINE)
        return fb_fail(err, "the line is %zu bytes long; the most is %d", len, FB_MAX_LINE);
    char *dst = out->storage;
    size_t i = 0;
    while (i < len) {
        while (i < len && is_blank(line[i]))
            i++;
        if (i >= len || line[i] == '#')
            break;
        if (out->count == FB_MAX_WORDS) {
            *bad_column = (int)i + 1;
            return fb_fail(err, "more than %d words on one line", FB_MAX_WORDS);
        }
        out->column[out->count] = (int)i + 1;
        out->word[out->count++] = dst;
        if (line[i] == '"') {
            size_t start = i++;
            while (i < len && line[i] != '"') {
                /* A word never holds a line break, so a saved line stays one line. */
                if (line[i] == '\n') {
                    *bad_column = (int)i + 1;
                    return fb_fail(err, "a line break inside quotes");
                }
                /* As in a shell's double quotes: \" \\ \$ \` stand for the character. */
                if (line[i] == '\\' && i + 1 < len && strchr(ESCAPED, line[i + 1]))
                    i++;
                *dst++ = line[i++];
            }
            if (i >= len) {
                *bad_column = (int)start + 1;
                return fb_fail(err, "the quote opened here is not closed");
            }
            i++;
        } else {
            while (i < len && !is_blank(line[i]) && line[i] != '#')
                *dst++ = line[i++];
        }
        *dst++ = '\0';
    }
    return 0;
}

/* Characters a word may hold unquoted: none of them means anything to a shell either, so a
 * saved scene fed to one cannot run anything. */
static bool plain_char(unsigned char c)
{
    return isalnum(c) || c >= 0x80 || strchr("_.,+-=/:%@^!", c) != NULL;
}

static bool needs_quotes(const char *word)
{
    if (!word[0])
        return true;
    for (const unsigned char *p = (const unsigned char *)word; *p; p++)
        if (!plain_char(*p))
            return true;
    return false;
}

/* Appends the word, quoted if it must be; false when it does not fit or holds a line break
 * (which lexer_split never gives: reading the line back would end the word there). */
static bool put_word(const char *word, char *out, int outlen, int *used)
{
    bool quote = needs_quotes(word);
    int n = *used;
    if (quote && n < outlen)
        out[n++] = '"';
    if (strchr(word, '\n'))
        return false;
    for (const char *p = word; *p && n < outlen; p++) {
        if (quote && strchr(ESCAPED, *p)) {
            out[n++] = '\\';
            if (n == outlen)
                break;
        }
        out[n++] = *p;
    }
    if (quote && n < outlen)
        out[n++] = '"';
    if (n >= outlen)
        return false;
    out[n] = '\0';
    *used = n;
    return true;
}

int lexer_join(const fb_words *w, int from, char *out, int outlen)
{
    int used = 0;
    out[0] = '\0';
    for (int i = from; i < w->count; i++) {
        if (i > from && used + 1 < outlen)
            out[used++] = ' ';
        if (!put_word(w->word[i], out, outlen, &used)) {
            out[used < outlen ? used : outlen - 1] = '\0';
            return -1;
        }
    }
    return 0;
}

int lexer_quote(const char *word, char *out, int outlen)
{
    int used = 0;
    out[0] = '\0';
    return put_word(word, out, outlen, &used) ? 0 : -1;
}

void lexer_commands_to_lines(char *text)
{
    bool quoted = false;
    for (char *p = text; *p; p++) {
        if (quoted && *p == '\\' && p[1]) /* \" stays inside the quotes */
            p++;
        else if (*p == '"')
            quoted = !quoted;
        else if (*p == ';' && !quoted)
            *p = '\n';
    }
}
