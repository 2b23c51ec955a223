/* Where a line may write. A scene file is mailed data: its lines may write only by a relative
 * path without `..` or dotfiles that resolves, symlinks followed, inside the scene's folder,
 * the current folder or an --allow-write folder. Typed lines and -c are the user's own. */
#include "session_internal.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/outfile.h"

#include <errno.h>
#include <libgen.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int session_allow_write(fb_session *s, const char *dir, fb_error *err)
{
    if (s->allowed_count == FB_ALLOW_MAX)
        return fb_fail(err, "--allow-write: at most %d folders", FB_ALLOW_MAX);
    struct stat st;
    char *real = realpath(dir, NULL);
    if (!real || stat(real, &st) != 0 || !S_ISDIR(st.st_mode)) {
        int e = real ? ENOTDIR : errno;
        free(real);
        return fb_fail(err, "--allow-write %s: %s", dir, strerror(e));
    }
    s->allowed[s->allowed_count++] = real;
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

/* A `..` or a name starting with '.' (a dotfile such as .bashrc): no scene needs either. */
static bool sneaky(const char *word)
{
    for (const char *p = word; *p;) {
        const char *end = strchr(p, '/');
        size_t n = end ? (size_t)(end - p) : strlen(p);
        if (n > 1 && p[0] == '.')
            return true;
        p += n + (end != NULL);
    }
    return false;
}

/* The file a path names, symlinks resolved: the file itself if it exists, else its folder's
 * real path and its name (outputs are written beside and renamed, so a dangling link is
 * replaced, not followed). */
static int real_target(const char *path, char *out)
{
    if (realpath(path, out))
        return 0;
    if (errno != ENOENT)
        return -1;
    char dir_copy[PATH_MAX], name_copy[PATH_MAX], dir_real[PATH_MAX];
    snprintf(dir_copy, sizeof dir_copy, "%s", path);
    snprintf(name_copy, sizeof name_copy, "%s", path);
    if (!realpath(dirname(dir_copy), dir_real))
        return -1;
    int n = snprintf(out, PATH_MAX, "%s/%s", dir_real, basename(name_copy));
    return n < PATH_MAX ? 0 : -1;
}

static int check_confined(const fb_session *s, const char *verb, const char *word, const char *path,
                          fb_error *err)
{
    const fb_session *policy = s->policy ? s->policy : s;
    if (outfile_is_null_sink(path))
        return 0; /* what is written there is gone: no place is reached */
    char real[PATH_MAX];
    bool ok = !sneaky(word) && real_target(path, real) == 0;
    if (ok) {
        bool in = word[0] != '/' && (inside_dir(real, s->write_root) || inside_dir(real, "."));
        for (int i = 0; i < policy->allowed_count && !in; i++)
            in = inside(real, policy->allowed[i]);
        ok = in;
    }
    if (ok)
        return 0;
    char shown[256];
    str_printable(word, shown, sizeof shown);
    return fb_fail(err,
                   "%s %s: a scene file may write only inside its own folder or the current one, "
                   "by a relative path without '..' or dotfiles (--allow-write DIR allows DIR)",
                   verb, shown);
}

/* From the line's own folder, unless that lies outside the folder the line may write to (a
 * shared scene, whose root is the current folder: scene_path.h; or an include from elsewhere):
 * then from that folder, where the write is allowed, not from one where it would be refused. */
static void resolve_output(const fb_session *s, const char *word, char *out, size_t outlen)
{
    char *from =
        word[0] != '/' && s->write_root && s->base_dir ? realpath(s->base_dir, NULL) : NULL;
    bool elsewhere = from && !inside_dir(from, s->write_root);
    free(from);
    if (elsewhere)
        snprintf(out, outlen, "%s/%s", s->write_root, word);
    else
        session_resolve_path(s, word, out, outlen);
}

int session_output_path(fb_session *s, const char *verb, const char *word, char *out, size_t outlen,
                        fb_error *err)
{
    if (strcmp(word, "-") == 0) {
        if (s->screen_output)
            return fb_fail(err, "%s -: standard output is the workbench's screen; name a file",
                           verb);
        snprintf(out, outlen, "-");
    } else {
        resolve_output(s, word, out, outlen);
        if (s->write_root && check_confined(s, verb, word, out, err))
            return -1;
    }
    return s->no_writes ? 1 : 0;
}
