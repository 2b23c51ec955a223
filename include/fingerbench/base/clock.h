/* clock.h - time as the program paces and waits by it: the monotonic clock, which a change of
 * the wall-clock date (by hand, or NTP) never moves, and deadlines on it for condition waits. */
#ifndef FINGERBENCH_CLOCK_H
#define FINGERBENCH_CLOCK_H

#include <pthread.h>
#include <time.h>

/* Seconds on the monotonic clock (from an arbitrary start: only differences mean anything). */
double clock_now(void);

/* The monotonic time `seconds` from now, for pthread_cond_timedwait on a condition variable
 * made by clock_cond_init. */
struct timespec clock_deadline(double seconds);

/* A condition variable whose timed waits run on the monotonic clock. Returns 0, or an errno. */
int clock_cond_init(pthread_cond_t *cond);

#endif
