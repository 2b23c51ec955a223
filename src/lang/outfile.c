#include "fingerbench/lang/outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static mode_t mode_for(const char *path)
{
    struct stat st;
    if (stat(path, &st) == 0)
        return st.st_mode & 07777;
    mode_t mask = umask(0);
    umask(mask);
    return 0666 & ~mask;
}

static const char NULL_SINK[] = "/dev/null";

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

int outfile_commit(const char *tmp, const char *path)
{
    return tmp[0] ? rename(tmp, path) : 0;
}

int outfile_create_beside(const char *verb, const char *path, char *tmp, size_t tmplen,
                          fb_error *err)
{
    struct stat st;
    if (outfile_is_null_sink(path) && tmplen > 0) {
        tmp[0] = '\0';
        int fd = open(NULL_SINK, O_WRONLY | O_CLOEXEC);
        if (fd < 0)
            return fb_fail(err, "%s %s: %s", verb, path, strerror(errno));
        return fd;
    }
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        return fb_fail(err, "%s %s: that is a folder", verb, path);
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
        return fb_fail(err, "%s %s: not a regular file", verb, path);
    char dir_copy[PATH_MAX];
    snprintf(dir_copy, sizeof dir_copy, "%s", path);
    if ((size_t)snprintf(tmp, tmplen, "%s/.fingerbench-%s-XXXXXX", dirname(dir_copy), verb) >=
        tmplen)
        return fb_fail(err, "%s %s: the path is too long", verb, path);
    int fd = mkstemp(tmp);
    if (fd < 0)
        return fb_fail(err, "%s %s: cannot write in its folder: %s", verb, path, strerror(errno));
    fcntl(fd, F_SETFD, FD_CLOEXEC);
    if (fchmod(fd, mode_for(path)) != 0) {
        int e = errno;
        close(fd);
        unlink(tmp);
        return fb_fail(err, "%s %s: %s", verb, path, strerror(e));
    }
    return fd;
}
