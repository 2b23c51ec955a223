#include "fingerbench/lexer.h"

#include <stdio.h>
#include <string.h>

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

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
            while (i < len && line[i] != '"')
                *dst++ = line[i++];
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

void lexer_join(const fb_words *w, int from, char *out, int outlen)
{
    int used = 0;
    out[0] = '\0';
    for (int i = from; i < w->count && used < outlen; i++) {
        const char *fmt = strpbrk(w->word[i], " \t#") ? "%s\"%s\"" : "%s%s";
        used += snprintf(out + used, (size_t)(outlen - used), fmt, i > from ? " " : "", w->word[i]);
    }
}
