#include "fingerbench/summary.h"

#include "fingerbench/array.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void summary_init(fb_summary *s)
{
    memset(s, 0, sizeof *s);
}

void summary_free(fb_summary *s)
{
    for (int i = 0; i < 3; i++) {
        free(s->rise[i].t);
        free(s->rise[i].value);
    }
    summary_init(s);
}

int summary_copy(fb_summary *dst, const fb_summary *src)
{
    summary_init(dst);
    *dst = *src;
    for (int i = 0; i < 3; i++) {
        fb_rise *r = &dst->rise[i];
        size_t bytes = sizeof(double) * (size_t)src->rise[i].count;
        r->t = bytes ? malloc(bytes) : NULL;
        r->value = bytes ? malloc(bytes) : NULL;
        r->cap = src->rise[i].count;
        if (bytes && (!r->t || !r->value)) {
            for (int j = 0; j <= i; j++) {
                free(dst->rise[j].t);
                free(dst->rise[j].value);
            }
            summary_init(dst);
            return -1;
        }
        if (bytes) {
            memcpy(r->t, src->rise[i].t, bytes);
            memcpy(r->value, src->rise[i].value, bytes);
        }
    }
    return 0;
}

static int rise_push(fb_rise *r, double t, double value)
{
    int cap_t = r->cap, cap_v = r->cap;
    if (array_reserve((void **)&r->t, &cap_t, r->count, sizeof(double), 256) ||
        array_reserve((void **)&r->value, &cap_v, r->count, sizeof(double), 256))
        return -1;
    r->cap = cap_t < cap_v ? cap_t : cap_v;
    r->t[r->count] = t;
    r->value[r->count] = value;
    r->count++;
    return 0;
}

int summary_add(fb_summary *s, const fb_sample *x)
{
    int first = s->count == 0;
    for (int i = 0; i < 3; i++) {
        if (first || x->q_deg[i] > s->q_peak[i]) {
            s->q_peak[i] = x->q_deg[i];
            if (rise_push(&s->rise[i], x->t, x->q_deg[i]))
                return -1;
        }
        if (first || x->q_deg[i] < s->q_min[i])
            s->q_min[i] = x->q_deg[i];
        if (first || x->w_degs[i] > s->w_peak[i])
            s->w_peak[i] = x->w_degs[i];
        if (first || x->w_degs[i] < s->w_min[i])
            s->w_min[i] = x->w_degs[i];
    }
    if (first || x->defl_mm > s->defl_peak) {
        s->defl_peak = x->defl_mm;
        s->defl_peak_t = x->t;
    }
    s->final = *x;
    s->count++;
    return 0;
}

double summary_t90(const fb_summary *s, int joint)
{
    const fb_rise *r = &s->rise[joint];
    if (s->count == 0 || !(s->q_peak[joint] > 0.0))
        return NAN;
    double threshold = 0.9 * s->q_peak[joint];
    /* The record rises strictly, so its first entry at or above the threshold is the
     * first sample that reached it. */
    int lo = 0, hi = r->count - 1;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (r->value[mid] >= threshold)
            hi = mid;
        else
            lo = mid + 1;
    }
    return r->t[lo];
}
