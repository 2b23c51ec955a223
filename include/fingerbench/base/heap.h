/* heap.h - the allocator's policy for a process that runs many cases in a row: memory a case
 * frees stays with the process for the next case instead of going back to the kernel. */
#ifndef FINGERBENCH_HEAP_H
#define FINGERBENCH_HEAP_H

/* Called once at start by a program (the front ends, the benchmarks). A sweep's case frees its
 * summary and stepper at its end and the next asks for the same again: with the C library's
 * default trimming each case handed its pages back and faulted them in anew (about 19 page
 * faults and one madvise per case). Where the C library has no such knobs it does nothing. */
void heap_keep_freed(void);

#endif
