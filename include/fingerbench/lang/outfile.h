/* outfile.h - how every output file is made: a temporary file beside the target, with the mode
 * the target should get, later renamed over it, so a reader sees the old file or the new one. */
#ifndef FINGERBENCH_OUTFILE_H
#define FINGERBENCH_OUTFILE_H

#include "fingerbench/base/error.h"

#include <stddef.h>

/* Creates the temporary file for `path` (its name in tmp, `verb` names the command in
 * errors) and returns its descriptor, or -1. Its mode is that of the file it will replace,
 * or 0666 less the umask for a new one; an existing target must be a regular file. */
int outfile_create_beside(const char *verb, const char *path, char *tmp, size_t tmplen,
                          fb_error *err);

#endif
