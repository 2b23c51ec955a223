/* history.h - the UI's own copy of recent samples (a ring), from which the plot, the finger's
 * trail and the pinned ghost trace are drawn. */
#ifndef FINGERBENCH_TUI_HISTORY_H
#define FINGERBENCH_TUI_HISTORY_H

#include "fingerbench/model/sample.h"

typedef struct fb_history {
    fb_sample *items;
    int cap, start, count;
} fb_history;

int history_init(fb_history *h, int cap);
void history_free(fb_history *h);
void history_clear(fb_history *h);

/* Appends; a sample earlier than the newest (a reset) starts the history afresh. */
void history_push(fb_history *h, const fb_sample *s);

/* The i-th oldest sample kept, 0 <= i < count. */
const fb_sample *history_at(const fb_history *h, int i);
const fb_sample *history_last(const fb_history *h);

int history_copy(fb_history *dst, const fb_history *src);

#endif
