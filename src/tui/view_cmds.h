/* view_cmds.h - the workbench's own commands, which change only what is shown and never the
 * run (the table's FB_CMD_VIEW rows): typed, or handed over from a scene's line by the loop. */
#ifndef FINGERBENCH_TUI_VIEW_CMDS_H
#define FINGERBENCH_TUI_VIEW_CMDS_H

#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/model/config.h"
#include "history.h"
#include "pins.h"
#include "plot_view.h"
#include "theme.h"

#include <stddef.h>

typedef struct fb_view_targets {
    fb_theme *theme;
    fb_plot_view *plot;
    fb_pins *pins;
    const fb_history *history;    /* the live trace, for pin */
    const fb_config *cfg;         /* for pin's default label */
    const fb_sweep_result *sweep; /* the last sweep's, for `plot sweep`; NULL before one */
} fb_view_targets;

/* Returns 0 when the words are not a view command (msg untouched), 1 when it was carried out
 * and -1 when it was refused; either way msg then says what happened. */
int view_command(const fb_view_targets *t, const fb_words *w, char *msg, size_t len);

/* The p and P keys: pin with the default label; unpin the newest pin. */
void view_pin_now(const fb_view_targets *t, char *msg, size_t len, bool *error);
void view_unpin_newest(const fb_view_targets *t, char *msg, size_t len);

#endif
