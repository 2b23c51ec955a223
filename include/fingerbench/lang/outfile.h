/* outfile.h - how every output file is made: a temporary file beside the target, with the mode
 * the target should get, later renamed over it, so a reader sees the old file or the new one. */
#ifndef FINGERBENCH_OUTFILE_H
#define FINGERBENCH_OUTFILE_H

#include "fingerbench/base/error.h"

#include <stdbool.h>
#include <stddef.h>

/* Creates the temporary file for `path` (its name in tmp, `verb` names the command in
 * errors) and returns its descriptor, or -1. Its mode is that of the file it will replace,
 * or 0666 less the umask for a new one; an existing target must be a regular file, or the
 * null sink: then the descriptor is the device itself and tmp is "" (no file to rename or
 * remove; unlink("") does nothing). */
int outfile_create_beside(const char *verb, const char *path, char *tmp, size_t tmplen,
                          fb_error *err);

/* Exactly "/dev/null", the null device: writing to it can harm nothing, so it is the one
 * special file accepted as an output (to time a run or check it without keeping it). */
bool outfile_is_null_sink(const char *path);

/* fsync, which the null sink does not support and does not need: 0, or -1 with errno. */
int outfile_sync(int fd);

/* Puts the finished temporary file in place of path (nothing to do for the null sink): 0, or
 * -1 with errno. */
int outfile_commit(const char *tmp, const char *path);

#endif
