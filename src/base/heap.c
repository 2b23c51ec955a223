#include "fingerbench/base/heap.h"

#include <stdlib.h> /* defines __GLIBC__ on glibc */

#ifdef __GLIBC__
#include <malloc.h>
#endif

/* glibc's largest mmap threshold on 64-bit: blocks below it come from the arenas, so a freed
 * record is reused, and an arena keeps up to this much free space at its top. */
enum { KEEP_BYTES = 32 * 1024 * 1024 };

void heap_keep_freed(void)
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, KEEP_BYTES);
    mallopt(M_TRIM_THRESHOLD, KEEP_BYTES);
#endif
}
