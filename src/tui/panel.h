/* panel.h - the parameter pane: material, thickness, stiffness with its convention, model,
 * input and its present value, time, speed, run state and the peaks so far. */
#ifndef FINGERBENCH_TUI_PANEL_H
#define FINGERBENCH_TUI_PANEL_H

#include "loop.h"
#include "theme.h"

#include <stdbool.h>

/* `one_per_line` for a tall narrow pane; otherwise items flow across rows. */
void panel_draw(void *window, const fb_status *st, const fb_theme *theme, bool one_per_line);

#endif
