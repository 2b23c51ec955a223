/* cancel.h - a request to stop long work, raised by any thread or a signal handler and polled
 * by the library between integration steps, script lines and sweep cases (well under 50 ms). */
#ifndef FINGERBENCH_CANCEL_H
#define FINGERBENCH_CANCEL_H

#include <stdatomic.h>
#include <stdbool.h>

/* Lock-free, so a signal handler may raise it. Zero: go on. */
typedef atomic_int fb_cancel_flag;

static inline void cancel_raise(fb_cancel_flag *flag)
{
    atomic_store_explicit(flag, 1, memory_order_relaxed);
}

static inline void cancel_clear(fb_cancel_flag *flag)
{
    atomic_store_explicit(flag, 0, memory_order_relaxed);
}

/* A NULL flag is never raised. */
static inline bool cancel_raised(fb_cancel_flag *flag)
{
    return flag && atomic_load_explicit(flag, memory_order_relaxed) != 0;
}

#endif
