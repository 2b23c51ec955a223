/* figure.h - the finger pane: the stick figure drawn from the library's forward kinematics
 * (base, heavy links, joint marks, stops, dotted tendon, fingertip trail), zoomed to its extent,
 * with a legend line under it. */
#ifndef FINGERBENCH_TUI_FIGURE_H
#define FINGERBENCH_TUI_FIGURE_H

#include "canvas.h"
#include "figure_fit.h"
#include "history.h"
#include "loop.h"
#include "theme.h"

typedef struct fb_figure {
    fb_canvas canvas;
    fb_figure_view view;
} fb_figure;

void figure_draw(void *window, fb_figure *fig, const fb_status *st, const fb_history *h,
                 const fb_theme *theme);
void figure_free(fb_figure *fig);

#endif
