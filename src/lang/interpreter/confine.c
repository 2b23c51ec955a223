/* Where a line may write. A scene file is mailed data: its lines may write only inside the
 * scene's folder or an --allow-write folder, by a relative path with no hidden name, `..` or
 * symbolic link below that folder (checked here, and again as it is opened: outfile.c), never
 * in the current folder because it was started there. Typed lines and -c are the user's own. */
#include "cmd_util.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/outputs/outfile.h"
#include "fingerbench/lang/words/scene_path.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int session_allow_write(fb_session *s, const char *dir, fb_error *err)
{
    if (s->writes.allowed_count == FB_ALLOW_MAX)
        return fb_fail(err, "--allow-write: at most %d folders", FB_ALLOW_MAX);
    struct stat st;
    char *real = realpath(dir, NULL);
    if (!real || stat(real, &st) != 0 || !S_ISDIR(st.st_mode)) {
        int e = real ? ENOTDIR : errno;
        free(real);
        return fb_fail(err, "--allow-write %s: %s", dir, strerror(e));
    }
    s->writes.allowed[s->writes.allowed_count++] = real;
    return 0;
}

/* Both paths canonical. */
static bool inside(const char *real, const char *root)
{
    size_t n = strlen(root);
    if (n == 1 && root[0] == '/')
        return true;
    return strncmp(real, root, n) == 0 && (real[n] == '/' || real[n] == '\0');
}

static bool inside_dir(const char *real, const char *dir)
{
    char *root = realpath(dir, NULL);
    bool in = root && inside(real, root);
    free(root);
    return in;
}

static int refuse(const char *verb, const char *word, fb_error *err)
{
    char shown[256];
    str_printable(word, shown, sizeof shown);
    return fb_fail(err,
                   "%s %s: a scene file may write only inside its own folder, by a relative path "
                   "without '..', hidden names or symbolic links (--allow-write DIR allows DIR)",
                   verb, shown);
}

/* A `..` or a name starting with '.' (a dotfile such as .bashrc): no scene needs either. The
 * walk that opens the file refuses them too (outfile.c); this says so before, in these words. */
static bool sneaky(const char *path)
{
    for (const char *p = path; *p;) {
        size_t n = strcspn(p, "/");
        if (n > 1 && p[0] == '.')
            return true;
        p += n + (p[n] == '/');
    }
    return false;
}

/* The workbench's own state (autosaves, history): a shared scene run from there may not write
 * there. */
static bool is_state_dir(const char *real)
{
    char dir[PATH_MAX], state[PATH_MAX];
    return state_dir(dir, sizeof dir) == 0 && realpath(dir, state) && strcmp(real, state) == 0;
}

/* The root the path lies in: the scene's folder (never the state folder) or an --allow-write
 * one (by name: what lies below it is walked without links when it is opened, outfile.c). An
 * absolute word only reaches an --allow-write folder. */
static size_t root_of(const fb_session *s, const fb_call *c, const char *word, const char *path)
{
    const fb_session *policy = s->writes.owner ? s->writes.owner : s;
    char *own = word[0] != '/' ? realpath(c->write_root, NULL) : NULL;
    size_t len = own && inside(path, own) && !is_state_dir(own) ? strlen(own) : 0;
    free(own);
    for (int i = 0; i < policy->writes.allowed_count && !len; i++)
        if (inside(path, policy->writes.allowed[i]))
            len = strlen(policy->writes.allowed[i]);
    return len;
}

/* From the line's own folder, unless that lies outside the folder the line may write to (a
 * shared scene, whose root is the current folder: scene_path.h; or an include from elsewhere):
 * then from that folder, where the write is allowed. `path` is that as the line names it, for
 * messages; `real` starts from the folder's real path, and is what will be opened. */
static int resolve_confined(const fb_session *s, const fb_call *c, const char *verb,
                            const char *word, fb_outpath *out, fb_error *err)
{
    char *own = word[0] != '/' && c->dir ? realpath(c->dir, NULL) : NULL;
    bool elsewhere = own && !inside_dir(own, c->write_root);
    if (elsewhere)
        snprintf(out->path, sizeof out->path, "%s/%s", c->write_root, word);
    else
        session_resolve_path(c, word, out->path, sizeof out->path);
    char *from = own && !elsewhere ? own : word[0] != '/' ? realpath(c->write_root, NULL) : NULL;
    int n = word[0] == '/' ? snprintf(out->real, sizeof out->real, "%s", word)
            : from         ? snprintf(out->real, sizeof out->real, "%s/%s", from, word)
                           : -1;
    if (from != own)
        free(from);
    free(own);
    if (n < 0 || (size_t)n >= sizeof out->real ||
        !(out->root_len = root_of(s, c, word, out->real)) || sneaky(out->real + out->root_len))
        return refuse(verb, word, err);
    return 0;
}

int session_output_path(fb_session *s, const fb_call *c, const char *verb, const char *word,
                        fb_outpath *out, fb_error *err)
{
    if (strcmp(word, "-") == 0) {
        if (s->writes.screen)
            return fb_fail(err, "%s -: standard output is the workbench's screen; name a file",
                           verb);
        outpath_plain(out, "-");
    } else if (c->write_root && !c->write_root[0]) {
        char shown[256];
        str_printable(word, shown, sizeof shown);
        session_printf(s, "%s %s: skipped: an autosave replays without writing files", verb, shown);
        return 1;
    } else if (!c->write_root || outfile_is_null_sink(word)) {
        char path[PATH_MAX];
        session_resolve_path(c, word, path, sizeof path);
        outpath_plain(out, path);
    } else {
        struct stat st;
        const fb_session *policy = s->writes.owner ? s->writes.owner : s;
        int exists =
            resolve_confined(s, c, verb, word, out, err) ? -1 : outfile_check(verb, out, &st, err);
        if (exists < 0)
            return -1;
        if (exists && session_has_read(policy, st.st_dev, st.st_ino))
            return fb_fail(err,
                           "%s %s: this run has read that file (a scene, an include or its data), "
                           "and a scene never replaces one",
                           verb, out->path);
    }
    return s->writes.none ? 1 : 0;
}
