#include "history.h"

#include <stdlib.h>
#include <string.h>

int history_init(fb_history *h, int cap)
{
    h->items = calloc((size_t)cap, sizeof *h->items);
    h->cap = h->items ? cap : 0;
    h->start = h->count = 0;
    return h->items ? 0 : -1;
}

void history_free(fb_history *h)
{
    free(h->items);
    memset(h, 0, sizeof *h);
}

void history_clear(fb_history *h)
{
    h->start = h->count = 0;
}

void history_push(fb_history *h, const fb_sample *s)
{
    if (h->cap == 0)
        return;
    const fb_sample *last = history_last(h);
    if (last && s->t < last->t)
        history_clear(h);
    if (h->count == h->cap) {
        h->items[h->start] = *s;
        h->start = (h->start + 1) % h->cap;
        return;
    }
    h->items[(h->start + h->count++) % h->cap] = *s;
}

const fb_sample *history_at(const fb_history *h, int i)
{
    return &h->items[(h->start + i) % h->cap];
}

const fb_sample *history_last(const fb_history *h)
{
    return h->count ? history_at(h, h->count - 1) : NULL;
}

int history_copy(fb_history *dst, const fb_history *src)
{
    if (dst->cap != src->cap) {
        history_free(dst);
        if (history_init(dst, src->cap))
            return -1;
    }
    memcpy(dst->items, src->items, sizeof *src->items * (size_t)src->cap);
    dst->start = src->start;
    dst->count = src->count;
    return 0;
}
