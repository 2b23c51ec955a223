/* Turning the record back into a scene, and writing it atomically. */
#include "session_internal.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/outputs/outfile.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

typedef struct buffer {
    char *data;
    size_t len, cap;
    int failed;
} buffer;

static void append(buffer *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void append(buffer *b, const char *fmt, ...)
{
    if (b->failed)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(b->data + b->len, b->cap - b->len, fmt, ap);
        va_end(ap);
        if (n < 0) {
            b->failed = 1;
            return;
        }
        if ((size_t)n < b->cap - b->len) {
            b->len += (size_t)n;
            return;
        }
        size_t cap = (b->cap + (size_t)n) * 2;
        char *grown = realloc(b->data, cap);
        if (!grown) {
            b->failed = 1;
            return;
        }
        b->data = grown;
        b->cap = cap;
    }
}

/* Times are kept to the nanosecond (session_quantize_time), so nine decimals are exact; they
 * are written as a person would: "20", "12.34", never "2e+01". */
static void append_time(buffer *b, const char *prefix, double t, const char *suffix)
{
    char num[48];
    snprintf(num, sizeof num, "%.9f", t);
    char *end = num + strlen(num) - 1;
    while (*end == '0')
        *end-- = '\0';
    if (*end == '.')
        *end = '\0';
    append(b, "%s%ss%s", prefix, num, suffix);
}

static void append_at(buffer *b, double t, const char *text)
{
    append_time(b, "at ", t, " ");
    append(b, "%s\n", text);
}

static void render_head(buffer *b, const fb_session *s)
{
    append_time(b, "# fingerbench scene, saved at model time ", sim_time(s->sim), "\n");
    for (int i = 0; i < s->settings.count; i++)
        append(b, "%s\n", s->settings.lines[i].text);
}

static void render_tail(buffer *b, const fb_session *s, double run_to)
{
    for (int i = 0; i < s->timeline.count; i++)
        if (s->timeline.lines[i].text)
            append_at(b, s->timeline.lines[i].t, s->timeline.lines[i].text);
    for (int i = 0; i < s->agenda.count; i++)
        append_at(b, s->agenda.items[i].t, s->agenda.items[i].text);
    if (run_to > 0.0) {
        append_time(b, "run to ", run_to, "\n");
    } else {
        double last_stop = 0.0;
        for (int i = 0; i < s->timeline.count; i++)
            if (!s->timeline.lines[i].text) {
                last_stop = s->timeline.lines[i].t;
                append_time(b, "run to ", last_stop, "\n");
            }
        if (sim_time(s->sim) > last_stop)
            append_time(b, "run to ", sim_time(s->sim), "\n");
    }
}

static char *finished(buffer *b)
{
    if (!b->failed)
        return b->data;
    free(b->data);
    return NULL;
}

static buffer new_buffer(void)
{
    buffer b = {malloc(4096), 0, 4096, 0};
    if (b.data)
        b.data[0] = '\0';
    else
        b.failed = 1;
    return b;
}

char *session_render_scene(const fb_session *s, const char *overrides, double run_to)
{
    buffer b = new_buffer();
    render_head(&b, s);
    if (overrides && *overrides)
        append(&b, "%s", overrides);
    render_tail(&b, s, run_to);
    return finished(&b);
}

int session_render_scene_split(const fb_session *s, double run_to, char **head, char **tail)
{
    buffer h = new_buffer(), t = new_buffer();
    render_head(&h, s);
    render_tail(&t, s, run_to);
    *head = finished(&h);
    *tail = finished(&t);
    if (*head && *tail)
        return 0;
    free(*head);
    free(*tail);
    *head = *tail = NULL;
    return -1;
}

static int write_fully(int fd, const char *data, size_t len)
{
    while (len > 0) {
        ssize_t n = write(fd, data, len);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return -1;
        data += n;
        len -= (size_t)n;
    }
    return 0;
}

/* Temporary file in the target's folder, fsync, rename: the old file or the new one, whole. */
int session_write_atomically(const char *verb, const fb_outpath *t, const char *text,
                             const char *exists_hint, fb_error *err)
{
    return session_write_bytes_atomically(verb, t, text, strlen(text), exists_hint, err);
}

int session_write_bytes_atomically(const char *verb, const fb_outpath *t, const char *data,
                                   size_t len, const char *exists_hint, fb_error *err)
{
    fb_outfile f;
    int fd = outfile_create(verb, t, exists_hint, &f, err);
    if (fd < 0)
        return -1;
    int failed = write_fully(fd, data, len) || outfile_sync(fd) != 0;
    int e = errno;
    if (close(fd) != 0 && !failed) {
        failed = 1;
        e = errno;
    }
    if (!failed && outfile_commit(&f) != 0) {
        failed = 1;
        e = errno;
    }
    if (failed) {
        outfile_discard(&f);
        return fb_fail(err, "%s %s: %s; nothing was changed", verb, t->path, strerror(e));
    }
    return 0;
}

char *session_scene_text(const fb_session *s)
{
    return session_render_scene(s, NULL, 0.0);
}

int session_autosave(fb_session *s, const char *path, fb_error *err)
{
    fb_outpath t;
    outpath_plain(&t, path);
    char *text = session_render_scene(s, NULL, 0.0);
    if (!text)
        return fb_fail(err, "autosave %s: out of memory", path);
    int rc = session_write_atomically("save", &t, text, NULL, err);
    free(text);
    return rc;
}

int session_save_to(fb_session *s, const fb_outpath *t, bool overwrite, fb_error *err)
{
    char hint[PATH_MAX + 64];
    snprintf(hint, sizeof hint, "use `save! %s` to replace it", t->path);
    char *text = session_render_scene(s, NULL, 0.0);
    if (!text)
        return fb_fail(err, "save %s: out of memory", t->path);
    int rc = session_write_atomically("save", t, text, overwrite ? NULL : hint, err);
    free(text);
    if (rc == 0)
        s->unsaved = false;
    return rc;
}

int session_save(fb_session *s, const char *path, bool overwrite, fb_error *err)
{
    fb_outpath t;
    outpath_plain(&t, path);
    return session_save_to(s, &t, overwrite, err);
}
