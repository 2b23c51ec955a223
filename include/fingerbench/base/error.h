/* error.h - how the library hands a failure back to its caller.
 * A function that can fail returns -1 and fills an fb_error; only a front end prints it. */
#ifndef FINGERBENCH_ERROR_H
#define FINGERBENCH_ERROR_H

#include <stddef.h>

enum { FB_ERROR_LEN = 512 };

typedef struct fb_error {
    char msg[FB_ERROR_LEN];
    int located; /* the message already says where (file:line:col) */
} fb_error;

/* Formats the message into err (if err is not NULL) and returns -1, so that
 * callers can write `return fb_fail(err, ...)`. */
int fb_fail(fb_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Prefixes an existing message, e.g. with "scene.scene:12:7: ". */
void fb_error_prefix(fb_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* GSL's default error handler aborts the process (leaving a terminal raw); the library turns
 * it off before its first GSL call and checks every status instead. Idempotent. */
void fb_gsl_errors_returned(void);

#endif
