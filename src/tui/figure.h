/* figure.h - the finger pane: the stick figure drawn to scale from the library's forward
 * kinematics (base, links, joints, stops, tendon) with a fading trail of the fingertip. */
#ifndef FINGERBENCH_TUI_FIGURE_H
#define FINGERBENCH_TUI_FIGURE_H

#include "canvas.h"
#include "history.h"
#include "loop.h"
#include "theme.h"

void figure_draw(void *window, fb_canvas *canvas, const fb_status *st, const fb_history *h,
                 const fb_theme *theme);

#endif
