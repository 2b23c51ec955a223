/* Every output is reached through a descriptor of its folder, and written to a temporary file
 * made there with O_EXCL|O_NOFOLLOW, then renamed: nothing is written through a name that
 * could have been swapped for a link since it was checked. */
#include "fingerbench/lang/outputs/outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static const char NULL_SINK[] = "/dev/null";

void outpath_plain(fb_outpath *t, const char *path)
{
    snprintf(t->path, sizeof t->path, "%s", path);
    t->real[0] = '\0';
    t->root_len = 0;
}

static int swap_suffix(char *s, size_t size, const char *drop, const char *add)
{
    size_t n = strlen(s), k = strlen(drop);
    if (n > k && strcmp(s + n - k, drop) == 0)
        n -= k;
    return snprintf(s + n, size - n, "%s", add) < (int)(size - n) ? 0 : -1;
}

int outpath_swap_suffix(fb_outpath *t, const char *drop, const char *add)
{
    int rc = swap_suffix(t->path, sizeof t->path, drop, add);
    return t->root_len ? rc | swap_suffix(t->real, sizeof t->real, drop, add) : rc;
}

bool outfile_is_null_sink(const char *path)
{
    struct stat st;
    return strcmp(path, NULL_SINK) == 0 && stat(path, &st) == 0 && S_ISCHR(st.st_mode);
}

int outfile_sync(int fd)
{
    struct stat st;
    if (fsync(fd) == 0)
        return 0;
    int e = errno;
    if (e == EINVAL && fstat(fd, &st) == 0 && S_ISCHR(st.st_mode))
        return 0;
    errno = e;
    return -1;
}

static int set_name(const char *verb, const char *path, const char *name, char *out, fb_error *err)
{
    if (strlen(name) > NAME_MAX)
        return fb_fail(err, "%s %s: a name in it is too long", verb, path);
    strcpy(out, name);
    return 0;
}

/* The user's own path: links followed, and a link's file is replaced, not the link. */
static int open_plain(const char *verb, const char *path, char *name, fb_error *err)
{
    char real[PATH_MAX], dir[PATH_MAX], base[PATH_MAX];
    const char *p = realpath(path, real) ? real : path;
    snprintf(dir, sizeof dir, "%s", p);
    snprintf(base, sizeof base, "%s", p);
    if (set_name(verb, path, basename(base), name, err))
        return -1;
    int fd = open(dirname(dir), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return fb_fail(err, "%s %s: cannot write in its folder: %s", verb, path, strerror(errno));
    return fd;
}

/* "..", ".bashrc", ".ssh": no scene needs to write there. */
static bool hidden(const char *name)
{
    return name[0] == '.' && name[1] != '\0';
}

/* One folder further down from `dir` (which it closes), following no link. */
static int step_down(const char *verb, const char *path, int dir, const char *part, fb_error *err)
{
    int next = openat(dir, part, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int e = errno;
    struct stat st;
    bool link =
        next < 0 && fstatat(dir, part, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
    close(dir);
    if (next >= 0)
        return next;
    if (link)
        return fb_fail(err, "%s %s: '%s' is a symbolic link, which a scene's write never follows",
                       verb, path, part);
    return fb_fail(err, "%s %s: cannot write in its folder: %s", verb, path, strerror(e));
}

/* From the root down, a name at a time: the folder's descriptor, the last name in `name`. */
static int open_confined(const char *verb, const fb_outpath *t, char *name, fb_error *err)
{
    char root[PATH_MAX];
    snprintf(root, sizeof root, "%.*s", (int)t->root_len, t->real);
    int dir = open(root, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0)
        return fb_fail(err, "%s %s: %s: %s", verb, t->path, root, strerror(errno));
    for (const char *p = t->real + t->root_len;;) {
        p += strspn(p, "/");
        size_t n = strcspn(p, "/");
        char part[NAME_MAX + 1];
        if (n > NAME_MAX || n == 0) {
            close(dir);
            return fb_fail(err, "%s %s: %s", verb, t->path,
                           n ? "a name in it is too long" : "that is a folder");
        }
        memcpy(part, p, n);
        part[n] = '\0';
        p += n;
        if (hidden(part)) {
            close(dir);
            return fb_fail(err,
                           "%s %s: '%s' is hidden or leads out, and a scene never writes there",
                           verb, t->path, part);
        }
        if (*p == '\0') {
            strcpy(name, part);
            return dir;
        }
        if (strcmp(part, ".") != 0 && (dir = step_down(verb, t->path, dir, part, err)) < 0)
            return -1;
    }
}

/* The target's folder, the target's name in it, and what is there now (st_mode 0: nothing). */
static int reach(const char *verb, const fb_outpath *t, char *name, struct stat *st, fb_error *err)
{
    int dir =
        t->root_len ? open_confined(verb, t, name, err) : open_plain(verb, t->path, name, err);
    if (dir < 0)
        return -1;
    if (fstatat(dir, name, st, AT_SYMLINK_NOFOLLOW) != 0)
        st->st_mode = 0;
    const char *why = NULL;
    if (S_ISLNK(st->st_mode) && t->root_len)
        why = "that is a symbolic link, which a scene's write never follows";
    else if (S_ISLNK(st->st_mode))
        st->st_mode = 0; /* a dangling link the user named: it is replaced */
    else if (S_ISDIR(st->st_mode))
        why = "that is a folder";
    else if (st->st_mode && !S_ISREG(st->st_mode))
        why = "not a regular file";
    if (why) {
        close(dir);
        return fb_fail(err, "%s %s: %s", verb, t->path, why);
    }
    return dir;
}

int outfile_check(const char *verb, const fb_outpath *t, struct stat *found, fb_error *err)
{
    if (outfile_is_null_sink(t->path))
        return 0;
    char name[NAME_MAX + 1];
    struct stat st;
    int dir = reach(verb, t, name, &st, err);
    if (dir < 0)
        return -1;
    close(dir);
    if (found)
        *found = st;
    return st.st_mode != 0;
}

/* A new name in `dir`, never an existing file or a link: O_EXCL|O_NOFOLLOW. */
static int make_temp(int dir, const char *verb, char *tmp, size_t len)
{
    static atomic_ulong counter;
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    unsigned long seed = (unsigned long)now.tv_nsec ^ ((unsigned long)getpid() << 20);
    for (int tries = 0; tries < 100; tries++) {
        unsigned long r = (seed + atomic_fetch_add(&counter, 1) * 2654435761UL) & 0xffffff;
        snprintf(tmp, len, ".fingerbench-%s-%06lx", verb, r);
        int fd = openat(dir, tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    return -1;
}

int outfile_create(const char *verb, const fb_outpath *t, const char *exists_hint, fb_outfile *f,
                   fb_error *err)
{
    f->dir_fd = -1;
    f->tmp[0] = '\0';
    f->replaces = false;
    if (outfile_is_null_sink(t->path)) {
        int fd = open(NULL_SINK, O_WRONLY | O_CLOEXEC);
        return fd >= 0 ? fd : fb_fail(err, "%s %s: %s", verb, t->path, strerror(errno));
    }
    struct stat st;
    int dir = reach(verb, t, f->name, &st, err);
    if (dir < 0)
        return -1;
    f->replaces = st.st_mode != 0;
    mode_t mask = umask(0);
    umask(mask);
    mode_t mode = f->replaces ? st.st_mode & 07777 : 0666 & ~mask;
    if (f->replaces && exists_hint) {
        close(dir);
        return fb_fail(err, "%s %s: the file exists (%s)", verb, t->path, exists_hint);
    }
    int fd = make_temp(dir, verb, f->tmp, sizeof f->tmp);
    if (fd < 0 || fchmod(fd, mode) != 0) {
        int e = errno;
        if (fd >= 0) {
            close(fd);
            unlinkat(dir, f->tmp, 0);
        }
        close(dir);
        return fb_fail(err, "%s %s: cannot write in its folder: %s", verb, t->path, strerror(e));
    }
    f->dir_fd = dir;
    return fd;
}

int outfile_commit(fb_outfile *f)
{
    if (f->dir_fd < 0)
        return 0;
    int rc = renameat(f->dir_fd, f->tmp, f->dir_fd, f->name);
    int e = errno;
    if (rc != 0)
        unlinkat(f->dir_fd, f->tmp, 0);
    close(f->dir_fd);
    f->dir_fd = -1;
    errno = e;
    return rc;
}

void outfile_discard(fb_outfile *f)
{
    if (f->dir_fd < 0)
        return;
    unlinkat(f->dir_fd, f->tmp, 0);
    close(f->dir_fd);
    f->dir_fd = -1;
}
