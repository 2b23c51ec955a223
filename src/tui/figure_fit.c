#include "figure_fit.h"

#include <math.h>

static const double MARGIN = 0.02;  /* of the box's larger side, all round */
static const double MIN_SIDE = 4.0; /* mm: a box never thinner than this */
static const double SHRINK = 0.75;

fb_box box_empty(void)
{
    return (fb_box){INFINITY, INFINITY, -INFINITY, -INFINITY};
}

void box_add(fb_box *b, double x, double y)
{
    if (!isfinite(x) || !isfinite(y))
        return;
    b->x0 = fmin(b->x0, x);
    b->y0 = fmin(b->y0, y);
    b->x1 = fmax(b->x1, x);
    b->y1 = fmax(b->y1, y);
}

static void widen(double *lo, double *hi)
{
    double mid = (*lo + *hi) / 2.0, half = fmax((*hi - *lo) / 2.0, MIN_SIDE / 2.0);
    *lo = mid - half;
    *hi = mid + half;
}

/* The box as drawn: never degenerate (a straight finger has no height), with a margin. */
static fb_box padded(const fb_box *in)
{
    fb_box b = *in;
    if (!(b.x0 <= b.x1 && b.y0 <= b.y1))
        b = (fb_box){-1.0, -1.0, 1.0, 1.0};
    widen(&b.x0, &b.x1);
    widen(&b.y0, &b.y1);
    double pad = MARGIN * fmax(b.x1 - b.x0, b.y1 - b.y0);
    return (fb_box){b.x0 - pad, b.y0 - pad, b.x1 + pad, b.y1 + pad};
}

void figure_view_fit(fb_figure_view *v, const fb_box *box, int width, int height, double aspect)
{
    fb_box b = padded(box);
    double w = width > 1 ? width - 1 : 1, h = height > 1 ? height - 1 : 1;
    double bw = b.x1 - b.x0, bh = b.y1 - b.y0;
    v->aspect = aspect;
    v->scale = fmin(h / bh, w / (bw * aspect));
    v->cx = (w - bw * v->scale * aspect) / 2.0 - b.x0 * v->scale * aspect;
    v->cy = (h - bh * v->scale) / 2.0 + b.y1 * v->scale;
    v->width = width;
    v->height = height;
    v->set = true;
}

/* The box the view shows, in millimetres. */
static fb_box shown(const fb_figure_view *v)
{
    double sx = v->scale * v->aspect;
    return (fb_box){-v->cx / sx, (v->cy - (v->height - 1)) / v->scale, (v->width - 1 - v->cx) / sx,
                    v->cy / v->scale};
}

bool figure_view_follow(fb_figure_view *v, const fb_box *box, int width, int height, double aspect)
{
    bool same_canvas = v->set && v->width == width && v->height == height && v->aspect == aspect;
    if (same_canvas) {
        fb_box s = shown(v), b = padded(box);
        bool inside = b.x0 >= s.x0 && b.x1 <= s.x1 && b.y0 >= s.y0 && b.y1 <= s.y1;
        bool fills =
            (b.x1 - b.x0) >= SHRINK * (s.x1 - s.x0) || (b.y1 - b.y0) >= SHRINK * (s.y1 - s.y0);
        if (inside && fills)
            return false;
    }
    figure_view_fit(v, box, width, height, aspect);
    return true;
}

int figure_dot_x(const fb_figure_view *v, double x_mm)
{
    return (int)lround(v->cx + x_mm * v->scale * v->aspect);
}

int figure_dot_y(const fb_figure_view *v, double y_mm)
{
    return (int)lround(v->cy - y_mm * v->scale);
}
