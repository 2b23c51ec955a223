/* array.h - growing arrays: the one place that doubles a buffer's capacity, so the modules that
 * keep lists (records, schedules, scripts, summaries) do not each write it again. */
#ifndef FINGERBENCH_ARRAY_H
#define FINGERBENCH_ARRAY_H

#include <stddef.h>

/* Makes room for at least `count + 1` items of `size` bytes in *items (capacity *cap), doubling
 * from `first`. Returns -1, leaving the array as it was, when memory runs out. */
int array_reserve(void **items, int *cap, int count, size_t size, int first);

#endif
