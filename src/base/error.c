/* DESIGN
 * Layer: base (include/fingerbench/base, src/base). It includes only the C library, POSIX and
 * GSL: the model, the language and the front ends all build on it, so it may know none of them. */
#include "fingerbench/base/error.h"

#include <gsl/gsl_errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int fb_fail(fb_error *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        err->located = 0;
    }
    return -1;
}

void fb_error_prefix(fb_error *err, const char *fmt, ...)
{
    if (!err)
        return;
    char prefix[FB_ERROR_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    size_t plen = strnlen(prefix, sizeof prefix - 1);
    size_t mlen = strnlen(err->msg, sizeof err->msg - 1);
    if (plen + mlen >= sizeof err->msg)
        mlen = sizeof err->msg - 1 - plen;
    memmove(err->msg + plen, err->msg, mlen);
    memcpy(err->msg, prefix, plen);
    err->msg[plen + mlen] = '\0';
}

static void turn_off_gsl_handler(void)
{
    gsl_set_error_handler_off();
}

void fb_gsl_errors_returned(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, turn_off_gsl_handler);
}
