/* headless.h - the runner without a terminal: plays scenes and -c commands, prints, and exits
 * 0 when all is well, 1 when an expectation failed, 2 on any error. */
#ifndef FINGERBENCH_HEADLESS_H
#define FINGERBENCH_HEADLESS_H

#include "options.h"

int headless_run(const fb_options *opts);

/* --merge OUT SHARD...: 0 when the shards joined, 2 with a message otherwise. */
int headless_merge(const fb_options *opts);

#endif
