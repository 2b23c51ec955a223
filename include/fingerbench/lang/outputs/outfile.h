/* outfile.h - how every output file is made: a temporary file beside the target, with the mode
 * the target should get, later renamed over it, so a reader sees the old file or the new one. */
#ifndef FINGERBENCH_OUTFILE_H
#define FINGERBENCH_OUTFILE_H

#include "fingerbench/base/error.h"

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>

/* Where an output goes. `path` is shown in messages and, unconfined, opened as it is (links
 * followed: the user's own path). A scene's write is confined to the folder real[0, root_len):
 * the file is reached from there by the rest of `real`, one name at a time, entering no hidden
 * name or `..` and following no symbolic link, so the file opened is the file checked however
 * the folders change in between. */
typedef struct fb_outpath {
    char path[PATH_MAX + 32]; /* room for a shard's suffix */
    char real[PATH_MAX + 32]; /* confined: the canonical root, then the path below it */
    size_t root_len;          /* 0: not confined */
} fb_outpath;

/* An unconfined target (typed paths, command-line options, the workbench's own state). */
void outpath_plain(fb_outpath *t, const char *path);

/* The same target with `drop` taken off its end (if it ends so) and `add` put on: FILE.gp's
 * FILE.csv, a shard's PATH.K-of-N. -1 when it does not fit. */
int outpath_swap_suffix(fb_outpath *t, const char *drop, const char *add);

/* A temporary file being written in the target's folder, renamed over the target at commit. */
typedef struct fb_outfile {
    int dir_fd;              /* the target's folder; -1 for the null sink (nothing to rename) */
    char name[NAME_MAX + 1]; /* the target's name in it */
    char tmp[NAME_MAX + 1];  /* the temporary file's */
    bool replaces;           /* a file was there when it was made */
} fb_outfile;

/* Whether the target may be written now: a missing file (0), a regular one (1, its identity
 * in *found), or the null sink (0); a folder, a device, a FIFO, or for a confined target a link
 * or a hidden name on the way, is refused (-1, the message starts with `verb`). */
struct stat;
int outfile_check(const char *verb, const fb_outpath *t, struct stat *found, fb_error *err);

/* Creates the temporary file for `t` and returns its descriptor, or -1. Its mode is that of
 * the file it will replace, or 0666 less the umask for a new one. With `exists_hint` an
 * existing target is refused, the hint saying how to replace it ("`csv!` replaces it"). For
 * the null sink the descriptor is the device itself. */
int outfile_create(const char *verb, const fb_outpath *t, const char *exists_hint, fb_outfile *f,
                   fb_error *err);

/* Renames the finished temporary file over the target (nothing for the null sink) and lets
 * the folder go: 0, or -1 with errno, the temporary file removed. */
int outfile_commit(fb_outfile *f);

/* Removes the temporary file (the target is left as it was) and lets the folder go. */
void outfile_discard(fb_outfile *f);

/* Exactly "/dev/null", the null device: writing to it can harm nothing, so it is the one
 * special file accepted as an output (to time a run or check it without keeping it). */
bool outfile_is_null_sink(const char *path);

/* fsync, which the null sink does not support and does not need: 0, or -1 with errno. */
int outfile_sync(int fd);

#endif
