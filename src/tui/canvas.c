#include "canvas.h"

#include <curses.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

/* Braille dot bits by (column, row) within a cell. */
static const uint8_t BRAILLE_BIT[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};

int canvas_resize(fb_canvas *c, int cols, int rows, bool braille)
{
    if (cols < 1 || rows < 1)
        cols = rows = 1;
    size_t n = (size_t)cols * (size_t)rows;
    uint8_t *bits = calloc(n, 1), *ink = calloc(n, 1), *mark = calloc(n, 1);
    if (!bits || !ink || !mark) {
        free(bits);
        free(ink);
        free(mark);
        return -1;
    }
    canvas_free(c);
    c->cols = cols;
    c->rows = rows;
    c->braille = braille;
    c->bits = bits;
    c->ink = ink;
    c->mark = mark;
    return 0;
}

void canvas_free(fb_canvas *c)
{
    free(c->bits);
    free(c->ink);
    free(c->mark);
    memset(c, 0, sizeof *c);
}

void canvas_clear(fb_canvas *c)
{
    size_t n = (size_t)c->cols * (size_t)c->rows;
    memset(c->bits, 0, n);
    memset(c->ink, 0, n);
    memset(c->mark, 0, n);
}

int canvas_width(const fb_canvas *c)
{
    return c->cols * (c->braille ? 2 : 1);
}

int canvas_height(const fb_canvas *c)
{
    return c->rows * (c->braille ? 4 : 1);
}

void canvas_dot(fb_canvas *c, int x, int y, uint8_t ink)
{
    if (x < 0 || y < 0 || x >= canvas_width(c) || y >= canvas_height(c))
        return;
    int col = c->braille ? x / 2 : x, row = c->braille ? y / 4 : y;
    size_t i = (size_t)row * (size_t)c->cols + (size_t)col;
    c->bits[i] |= c->braille ? BRAILLE_BIT[y % 4][x % 2] : 1;
    if (!c->mark[i]) /* a mark keeps its own glyph and colour under lines drawn later */
        c->ink[i] = ink;
}

/* Calls visit at every dot of the line from (x0, y0) to (x1, y1), both ends included, with the
 * dot's step number from 0. */
typedef void (*dot_visit)(void *ctx, int x, int y, int step);
static void walk_line(int x0, int y0, int x1, int y1, dot_visit visit, void *ctx)
{
    int dx = abs(x1 - x0), dy = -abs(y1 - y0);
    int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1, e = dx + dy;
    for (int step = 0; step < 100000; step++) {
        visit(ctx, x0, y0, step);
        if (x0 == x1 && y0 == y1)
            return;
        int e2 = 2 * e;
        if (e2 >= dy) {
            e += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            e += dx;
            y0 += sy;
        }
    }
}

typedef struct stroke {
    fb_canvas *c;
    uint8_t ink;
    fb_stroke style;
    bool steep;
} stroke;

/* One step of a stroke: a heavy one doubles each dot across the line's main direction. */
static void stroke_dot(void *ctx, int x, int y, int step)
{
    const stroke *s = ctx;
    if (s->style == STROKE_DOTTED && step % 2)
        return;
    canvas_dot(s->c, x, y, s->ink);
    if (s->style == STROKE_HEAVY)
        canvas_dot(s->c, x + (s->steep ? 1 : 0), y + (s->steep ? 0 : 1), s->ink);
}

void canvas_stroke(fb_canvas *c, int x0, int y0, int x1, int y1, uint8_t ink, fb_stroke style)
{
    /* One glyph a cell cannot show weight; a dotted line there skips every other cell. */
    if (!c->braille && style == STROKE_HEAVY)
        style = STROKE_THIN;
    stroke s = {c, ink, style, abs(y1 - y0) > abs(x1 - x0)};
    walk_line(x0, y0, x1, y1, stroke_dot, &s);
}

typedef struct dashes {
    fb_canvas *c;
    uint8_t ink;
    unsigned dots;
    int *phase;
} dashes;

static void dash_dot(void *ctx, int x, int y, int step)
{
    const dashes *d = ctx;
    if (step == 0)
        return; /* where the last line ended */
    *d->phase = (*d->phase + 1) % 8;
    if ((d->dots >> *d->phase) & 1)
        canvas_dot(d->c, x, y, d->ink);
}

void canvas_dashed(fb_canvas *c, int x0, int y0, int x1, int y1, uint8_t ink, unsigned dots,
                   int *phase)
{
    dashes d = {c, ink, c->braille ? dots : 0xFF, phase};
    walk_line(x0, y0, x1, y1, dash_dot, &d);
}

void canvas_mark(fb_canvas *c, int x, int y, uint8_t ink)
{
    if (x < 0 || y < 0 || x >= canvas_width(c) || y >= canvas_height(c))
        return;
    canvas_dot(c, x, y, ink);
    int col = c->braille ? x / 2 : x, row = c->braille ? y / 4 : y;
    c->mark[(size_t)row * (size_t)c->cols + (size_t)col] = 1;
}

static attr_t ink_attr(const fb_inks *inks, uint8_t ink)
{
    return inks->attrs ? (attr_t)inks->attrs[ink] : 0;
}

static short ink_pair(const fb_inks *inks, uint8_t ink)
{
    return inks->pairs ? inks->pairs[ink] : 0;
}

void canvas_render(const fb_canvas *c, void *window, int top, int left, const fb_inks *inks)
{
    WINDOW *w = window;
    for (int row = 0; row < c->rows; row++) {
        wmove(w, top + row, left);
        for (int col = 0; col < c->cols; col++) {
            size_t i = (size_t)row * (size_t)c->cols + (size_t)col;
            if (!c->bits[i]) {
                waddch(w, ' ');
                continue;
            }
            attr_t a = ink_attr(inks, c->ink[i]);
            short pair = ink_pair(inks, c->ink[i]);
            if (c->braille) {
                wchar_t glyph[2] = {(wchar_t)(0x2800 + c->bits[i]), 0};
                if (c->mark[i] && inks->marks && inks->marks[c->ink[i]])
                    glyph[0] = inks->marks[c->ink[i]];
                cchar_t cell;
                setcchar(&cell, glyph, a, pair, NULL);
                wadd_wch(w, &cell);
            } else {
                waddch(w, (chtype)(unsigned char)inks->ascii[c->ink[i]] | a | COLOR_PAIR(pair));
            }
        }
    }
}
