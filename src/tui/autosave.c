/* A session holds an flock on autosave-PID-START.lock while it runs; an autosave whose lock
 * file is gone or can be taken belongs to a session that ended (or was killed: the kernel
 * drops the lock with the process). The autosave of an older version, autosave.scene (and
 * its .restore), has no lock and counts as left behind. */
#include "autosave.h"

#include "fingerbench/lang/words/scene_path.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

static int make_dirs(const char *path)
{
    char dir[1024];
    snprintf(dir, sizeof dir, "%s", path);
    for (char *p = dir + 1;; p++) {
        if (*p != '/' && *p != '\0')
            continue;
        char was = *p;
        *p = '\0';
        if (mkdir(dir, 0700) != 0 && errno != EEXIST)
            return -1;
        if (was == '\0')
            return 0;
        *p = was;
    }
}

int autosave_claim(fb_autosave *a, char *why, size_t len)
{
    memset(a, 0, sizeof *a);
    a->lock_fd = -1;
    if (state_dir(a->dir, sizeof a->dir)) {
        a->dir[0] = '\0';
        snprintf(why, len, "HOME and XDG_STATE_HOME are not set");
        return -1;
    }
    if (make_dirs(a->dir)) {
        snprintf(why, len, "cannot make %s: %s", a->dir, strerror(errno));
        a->dir[0] = '\0';
        return -1;
    }
    long pid = (long)getpid(), start = (long)time(NULL);
    snprintf(a->path, sizeof a->path, "%s/autosave-%ld-%ld.scene", a->dir, pid, start);
    snprintf(a->lock, sizeof a->lock, "%s/autosave-%ld-%ld.lock", a->dir, pid, start);
    a->lock_fd = open(a->lock, O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (a->lock_fd < 0 || flock(a->lock_fd, LOCK_EX | LOCK_NB) != 0) {
        snprintf(why, len, "cannot lock %s: %s", a->lock, strerror(errno));
        if (a->lock_fd >= 0)
            close(a->lock_fd);
        a->lock_fd = -1;
        a->path[0] = '\0';
        return -1;
    }
    return 0;
}

void autosave_release(fb_autosave *a)
{
    if (a->lock_fd < 0)
        return;
    unlink(a->lock);
    close(a->lock_fd);
    a->lock_fd = -1;
}

static bool ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcmp(s + n - m, tail) == 0;
}

/* True when no running session holds the lock beside this autosave. */
static bool left_behind(const char *path)
{
    if (!ends_with(path, ".scene"))
        return true;
    char lock[1100];
    snprintf(lock, sizeof lock, "%.*s.lock", (int)(strlen(path) - 6), path);
    int fd = open(lock, O_RDWR | O_CLOEXEC);
    if (fd < 0)
        return true;
    bool free_now = flock(fd, LOCK_EX | LOCK_NB) == 0;
    close(fd);
    return free_now;
}

/* A plain file of this user's that no one else may have written: anything else in the state
 * folder was put there by someone else, and is not offered. */
static bool trusted(const char *path, struct stat *st)
{
    return lstat(path, st) == 0 && S_ISREG(st->st_mode) && st->st_uid == getuid() &&
           !(st->st_mode & (S_IWGRP | S_IWOTH));
}

static int newest_first(const void *x, const void *y)
{
    const fb_orphan *a = x, *b = y;
    return a->when < b->when ? 1 : a->when > b->when ? -1 : strcmp(a->path, b->path);
}

int autosave_orphans(const fb_autosave *a, fb_orphan *out, int max)
{
    DIR *d = a->dir[0] ? opendir(a->dir) : NULL;
    if (!d)
        return 0;
    int n = 0;
    for (struct dirent *e; n < max && (e = readdir(d)) != NULL;) {
        if (strncmp(e->d_name, "autosave", 8) != 0 ||
            !(ends_with(e->d_name, ".scene") || ends_with(e->d_name, ".scene.restore")))
            continue;
        fb_orphan *o = &out[n];
        struct stat st;
        if (snprintf(o->path, sizeof o->path, "%s/%s", a->dir, e->d_name) >= (int)sizeof o->path ||
            strcmp(o->path, a->path) == 0 || !trusted(o->path, &st) || !left_behind(o->path))
            continue;
        o->when = st.st_mtime;
        n++;
    }
    closedir(d);
    qsort(out, (size_t)n, sizeof *out, newest_first);
    return n;
}
