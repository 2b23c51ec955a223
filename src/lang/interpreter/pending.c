/* The `at` agenda: a binary heap on (time, order given), so that scheduling and running n
 * entries costs O(n log n) in any order (50 000 given in reverse took 17 s as a sorted array). */
#include "session_internal.h"

#include "fingerbench/base/array.h"

#include <stdlib.h>

static bool earlier(const fb_pending *a, const fb_pending *b)
{
    return a->t < b->t || (a->t == b->t && a->seq < b->seq);
}

static void swap(fb_pending *a, fb_pending *b)
{
    fb_pending t = *a;
    *a = *b;
    *b = t;
}

int pending_push(fb_session *s, const fb_pending *p)
{
    if (array_reserve((void **)&s->agenda.items, &s->agenda.cap, s->agenda.count,
                      sizeof *s->agenda.items, 16))
        return -1;
    int i = s->agenda.count++;
    s->agenda.items[i] = *p;
    while (i > 0 && earlier(&s->agenda.items[i], &s->agenda.items[(i - 1) / 2])) {
        swap(&s->agenda.items[i], &s->agenda.items[(i - 1) / 2]);
        i = (i - 1) / 2;
    }
    return 0;
}

void pending_pop(fb_session *s, fb_pending *out)
{
    fb_pending *h = s->agenda.items;
    *out = h[0];
    h[0] = h[--s->agenda.count];
    for (int i = 0;;) {
        int l = 2 * i + 1, r = l + 1, least = i;
        if (l < s->agenda.count && earlier(&h[l], &h[least]))
            least = l;
        if (r < s->agenda.count && earlier(&h[r], &h[least]))
            least = r;
        if (least == i)
            return;
        swap(&h[i], &h[least]);
        i = least;
    }
}

static int by_time(const void *a, const void *b)
{
    const fb_pending *x = *(const fb_pending *const *)a, *y = *(const fb_pending *const *)b;
    return earlier(x, y) ? -1 : earlier(y, x) ? 1 : 0;
}

const fb_pending **pending_in_order(const fb_session *s)
{
    const fb_pending **order = malloc(sizeof *order * (size_t)(s->agenda.count + 1));
    if (!order)
        return NULL;
    for (int i = 0; i < s->agenda.count; i++)
        order[i] = &s->agenda.items[i];
    qsort(order, (size_t)s->agenda.count, sizeof *order, by_time);
    return order;
}
