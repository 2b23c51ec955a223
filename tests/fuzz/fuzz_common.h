/* fuzz_common.h - what the fuzz targets share: a scratch folder to run in (so nothing a scene
 * says can write outside it), and the filter that keeps runs short and files unwritten. */
#ifndef FINGERBENCH_FUZZ_COMMON_H
#define FINGERBENCH_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Moves into a private temporary folder once per process. */
void fuzz_enter_scratch(void);

/* Copies the input as a C string (NULs become spaces, since a scene may hold them and the
 * reader is tested for them separately) and drops lines that would write files or run long:
 * save, csv, sweep and run. The caller frees the result. */
char *fuzz_text(const uint8_t *data, size_t size, int keep_runs);

#endif
