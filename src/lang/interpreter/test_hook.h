/* test_hook.h - deterministic cancellation for tests, off unless its variable is set: a rerun (a
 * case of sweep, solve, fit or tune, a replay) with FINGERBENCH_CANCEL_AT=T raises its cancel
 * flag as its model time reaches T; with FINGERBENCH_HOLD_AT=T it waits at T until the flag is
 * raised (by a key, a signal, another thread), so a test's cancel always meets work in progress. */
#ifndef FINGERBENCH_TEST_HOOK_H
#define FINGERBENCH_TEST_HOOK_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/error.h"

#include <stdbool.h>

typedef struct fb_test_hook {
    bool cancel, hold;         /* armed */
    double cancel_at, hold_at; /* model seconds */
    bool held;                 /* the hold is over: cancelled, or it waited its longest */
} fb_test_hook;

/* Arms the hook from the environment; -1 with the message for a value that is no time. */
int test_hook_read(fb_test_hook *h, fb_error *err);

/* At a sample at model time t of a run whose flag is `cancel`: raises it, or waits, when due. */
void test_hook_sample(fb_test_hook *h, double t, fb_cancel_flag *cancel);

#endif
