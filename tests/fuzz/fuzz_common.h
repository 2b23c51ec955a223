/* fuzz_common.h - what the fuzz targets share: a scratch folder to run in, and the library's
 * own limits turned on (no file written, a model-time budget per input), not a text filter
 * that spellings like "run\f1e5" or a quoted "save" slip past. */
#ifndef FINGERBENCH_FUZZ_COMMON_H
#define FINGERBENCH_FUZZ_COMMON_H

#include "fingerbench/lang/interpreter/session.h"

#include <stddef.h>
#include <stdint.h>

enum { FUZZ_MODEL_TIME_S = 1 };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Moves into a private temporary folder once per process. */
void fuzz_enter_scratch(void);

/* Copies the input as a C string; NULs become spaces, since a scene may hold them and the
 * reader is tested for them separately. The caller frees the result. */
char *fuzz_text(const uint8_t *data, size_t size);

/* The session writes no file and runs at most FUZZ_MODEL_TIME_S more of model time. */
void fuzz_limit(fb_session *s);

#endif
