/* pager.h - the overlay that shows long output (help, info, summary, sweep tables, long
 * messages) and pages it like less: it takes every key while open, so none reaches a knob. */
#ifndef FINGERBENCH_TUI_PAGER_H
#define FINGERBENCH_TUI_PAGER_H

#include <stdbool.h>

enum { PAGER_MAX_COLUMNS = 128 };

/* A table (a sweep's) is never wrapped: wider than the window, its first column (the swept
 * parameter, and the words beside it: the material) stays and the others scroll by whole
 * columns, Left/Right. Its columns are the runs of characters between gutters, the positions
 * blank on every one of its lines. */
typedef struct fb_pager_table {
    int from, to; /* its lines; from == to: none */
    int columns;
    int end[PAGER_MAX_COLUMNS]; /* where each column ends (exclusive), in bytes */
    int fixed;                  /* the columns that stay: 1 .. */
    int shift;                  /* the first column shown after them (fixed ..) */
} fb_pager_table;

typedef struct fb_pager {
    char **lines;
    int count, cap;
    int top;
    fb_pager_table table;
    bool searching; /* typing a `/` pattern */
    char query[64];
    char note[64]; /* "pattern not found" and the like, shown in the bar */
} fb_pager;

typedef enum fb_pager_action {
    PAGER_KEPT,   /* the key paged, searched, or was ignored */
    PAGER_CLOSED, /* Esc, q, Enter */
    PAGER_COMMAND /* `:`: closed, and the command line wanted */
} fb_pager_action;

void pager_free(fb_pager *p);
void pager_clear(fb_pager *p);
bool pager_is_open(const fb_pager *p);

/* Appends text (several lines if it holds newlines), wrapped at `width` columns. */
int pager_add(fb_pager *p, const char *text, int width);

/* Appends a table, unwrapped; text that has no columns is added as pager_add would. */
int pager_add_table(fb_pager *p, const char *text, int width);

/* The columns of the table a window `width` wide shows: the fixed ones, and shift .. *last. */
void pager_table_shown(const fb_pager *p, int width, int *last);

/* Acts on one key; `page` is the number of text rows shown, `width` the window's columns. */
fb_pager_action pager_key(fb_pager *p, int key, int page, int width);

/* Draws the text rows and a bar with the position and the keys, into a curses window. */
void pager_draw(const fb_pager *p, void *window);

#endif
