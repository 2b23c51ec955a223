/* quantity.h - the values a scene can name in `expect` and `keep`: sample columns now
 * (q1, force, defl ...), run summaries (peak q1, t90 q2 ...) and parameters, all in SI. */
#ifndef FINGERBENCH_QUANTITY_H
#define FINGERBENCH_QUANTITY_H

#include "session_internal.h"

typedef struct fb_quantity {
    double value; /* SI; NAN where undefined (t90 of a peak that is not positive) */
    fb_dim dim;
    char label[48];
} fb_quantity;

/* Reads WHAT at words[*i] (one word, or two for `peak q1`), moving *i past it. */
int quantity_read(fb_session *s, fb_call *c, int *i, fb_quantity *out, fb_error *err);

#endif
