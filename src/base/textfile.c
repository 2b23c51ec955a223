#include "fingerbench/base/textfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void text_free(fb_text *t)
{
    free(t->data);
    free(t->lines);
    t->data = NULL;
    t->lines = NULL;
    t->count = 0;
}

/* Takes ownership of data[0..len), splits it into lines in place. */
static int split_lines(char *data, size_t len, int max_line, fb_text *out, fb_error *err)
{
    out->data = data;
    out->lines = NULL;
    out->count = 0;
    size_t start = 0;
    if (len >= 3 && memcmp(data, "\xEF\xBB\xBF", 3) == 0)
        start = 3;
    int lines = 1;
    for (size_t i = start; i < len; i++) {
        if (data[i] == '\0') {
            text_free(out);
            return fb_fail(err, "%d: line %d holds a NUL byte: this is not a text file", lines,
                           lines);
        }
        lines += data[i] == '\n';
        if (lines > FB_TEXT_MAX_LINES + 1) {
            text_free(out);
            return fb_fail(err, "%d: more than %d lines", lines - 1, FB_TEXT_MAX_LINES);
        }
    }
    out->lines = malloc(sizeof(char *) * (size_t)lines);
    if (!out->lines) {
        text_free(out);
        return fb_fail(err, " out of memory for %d lines", lines);
    }
    char *line = data + start;
    for (size_t i = start; i <= len; i++) {
        if (i < len && data[i] != '\n')
            continue;
        data[i] = '\0';
        size_t n = (size_t)(data + i - line);
        if (n > 0 && line[n - 1] == '\r')
            line[--n] = '\0';
        if ((long)n > max_line) {
            int at = out->count + 1;
            text_free(out);
            return fb_fail(err, "%d: line %d is %zu bytes long; the most is %d", at, at, n,
                           max_line);
        }
        out->lines[out->count++] = line;
        line = data + i + 1;
    }
    if (out->count > 0 && out->lines[out->count - 1][0] == '\0')
        out->count--; /* the empty piece after a final newline is not a line */
    return 0;
}

static int read_all(int fd, const char *path, char **data, size_t *len, fb_error *err)
{
    size_t cap = 4096, used = 0;
    char *buf = malloc(cap + 1);
    if (!buf)
        return fb_fail(err, "%s: out of memory", path);
    for (;;) {
        if (used == cap) {
            if (cap >= FB_TEXT_MAX_BYTES) {
                free(buf);
                return fb_fail(err, "%s: larger than %d MB", path, FB_TEXT_MAX_BYTES >> 20);
            }
            cap *= 2;
            char *grown = realloc(buf, cap + 1);
            if (!grown) {
                free(buf);
                return fb_fail(err, "%s: out of memory", path);
            }
            buf = grown;
        }
        ssize_t n = read(fd, buf + used, cap - used);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            int e = errno;
            free(buf);
            return fb_fail(err, "%s: %s", path, strerror(e));
        }
        if (n == 0)
            break;
        used += (size_t)n;
    }
    buf[used] = '\0';
    *data = buf;
    *len = used;
    return 0;
}

int text_load(const char *path, int max_line, fb_text *out, fb_error *err)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        return fb_fail(err, "%s: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return fb_fail(err, "%s: not a regular file", path);
    }
    if (st.st_size > FB_TEXT_MAX_BYTES) {
        close(fd);
        return fb_fail(err, "%s: larger than %d MB", path, FB_TEXT_MAX_BYTES >> 20);
    }
    char *data = NULL;
    size_t len = 0;
    int rc = read_all(fd, path, &data, &len, err);
    close(fd);
    if (rc)
        return -1;
    if (split_lines(data, len, max_line, out, err)) { /* its message starts "LINE: " */
        fb_error_prefix(err, "%s:", path);
        return -1;
    }
    return 0;
}

int text_read_stream(int fd, const char *name, char **out, fb_error *err)
{
    size_t len = 0;
    return read_all(fd, name, out, &len, err);
}

int text_from_string(const char *s, int max_line, fb_text *out, fb_error *err)
{
    size_t len = strlen(s);
    char *copy = malloc(len + 1);
    if (!copy)
        return fb_fail(err, "out of memory");
    memcpy(copy, s, len + 1);
    return split_lines(copy, len, max_line, out, err);
}
