/* shard.h - a sweep's cases split across processes or machines (--shard K/N, a deterministic
 * split by case index) and the shard CSVs joined back into the unsharded run's bytes (--merge). */
#ifndef FINGERBENCH_SHARD_H
#define FINGERBENCH_SHARD_H

#include "fingerbench/base/error.h"

#include <stddef.h>
#include <stdint.h>

/* Shard k of n holds the cases [*first, *end) of total (<= 1e9): contiguous blocks in case order,
 * so a merge is a concatenation. */
void shard_range(long total, int k, int n, long *first, long *end);

/* Reads "K/N" (0 <= K < N <= 100000). */
int shard_parse(const char *text, int *k, int *n, fb_error *err);

/* The first line of a shard's CSV: which shard, which cases, and the sweep's identity. */
void shard_format_header(char *out, size_t len, int k, int n, long first, long end, long total,
                         uint64_t sweep_id);

/* Joins shard CSVs (any order) into out_path, written whole or not at all. Refuses shards of
 * different sweeps, a missing or repeated shard, and rows out of place, saying which file. */
int shard_merge(const char *out_path, const char *const *paths, int count, fb_error *err);

#endif
