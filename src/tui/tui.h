/* tui.h - the curses workbench: plots, the stick-figure finger, live knobs and a readline
 * command line, over a background stepping loop. */
#ifndef FINGERBENCH_TUI_H
#define FINGERBENCH_TUI_H

#include "options.h"

/* Runs the workbench until the user quits; returns the process exit status. */
int tui_run(const fb_options *opts);

#endif
