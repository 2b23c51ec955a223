/* samples_file.h - reads an input schedule from a two-column text file (time in s, value).
 * Space, tab or comma separated; '#' comments; one header line allowed; what csvread.h refuses
 * is refused, and times must rise within the longest run. */
#ifndef FINGERBENCH_SAMPLES_FILE_H
#define FINGERBENCH_SAMPLES_FILE_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/error.h"
#include "fingerbench/model/schedule.h"

/* `cancel` (NULL: none) is checked at every line. */
int samples_file_read(const char *path, fb_cancel_flag *cancel, fb_schedule *out, fb_error *err);

#endif
