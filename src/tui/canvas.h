/* canvas.h - a grid of dots drawn into a curses window: braille cells (2x4 dots each) where the
 * terminal speaks UTF-8, else one glyph per cell; each cell keeps the colour it was last given. */
#ifndef FINGERBENCH_TUI_CANVAS_H
#define FINGERBENCH_TUI_CANVAS_H

#include <stdbool.h>
#include <stdint.h>
#include <wchar.h>

typedef struct fb_canvas {
    int cols, rows;
    bool braille;
    uint8_t *bits; /* per cell: braille dot bits, or non-zero for "set" */
    uint8_t *ink;  /* per cell: the ink (series) last drawn there */
    uint8_t *mark; /* per cell: non-zero where a mark glyph replaces the dots */
} fb_canvas;

/* Glyphs and colour pairs per ink, given by the caller when drawing. */
typedef struct fb_inks {
    const char *ascii;    /* one glyph per ink for ASCII drawing; index 0 unused */
    const short *pairs;   /* colour pair per ink, or NULL without colour */
    const int *attrs;     /* extra attributes per ink (A_DIM, A_BOLD), or NULL */
    const wchar_t *marks; /* a mark's glyph per ink when drawing braille, or NULL */
} fb_inks;

/* How a line is drawn: one dot wide, two dots wide (heavier), or every other dot. */
typedef enum fb_stroke { STROKE_THIN, STROKE_HEAVY, STROKE_DOTTED } fb_stroke;

int canvas_resize(fb_canvas *c, int cols, int rows, bool braille);
void canvas_free(fb_canvas *c);
void canvas_clear(fb_canvas *c);

int canvas_width(const fb_canvas *c);  /* in dots */
int canvas_height(const fb_canvas *c); /* in dots, 0 at the top */

void canvas_dot(fb_canvas *c, int x, int y, uint8_t ink);
void canvas_stroke(fb_canvas *c, int x0, int y0, int x1, int y1, uint8_t ink, fb_stroke style);

/* A line on from the last one, which ended at (x0, y0): its dots follow the dash pattern `dots`
 * (8 dots a period, bit i for dot i) from *phase on, where it leaves off for the next line. In
 * braille only: one glyph a cell shows every dot. */
void canvas_dashed(fb_canvas *c, int x0, int y0, int x1, int y1, uint8_t ink, unsigned dots,
                   int *phase);

/* A mark (a joint, a stop, a series' sign): the whole cell holding dot (x, y) shows the ink's
 * mark glyph, in that ink whatever is drawn over it. */
void canvas_mark(fb_canvas *c, int x, int y, uint8_t ink);

/* Draws every cell (blank ones as spaces) at (top, left) of the window. */
void canvas_render(const fb_canvas *c, void *window, int top, int left, const fb_inks *inks);

#endif
