/* figure_export.h - `export plot FILE.svg [MODE]`, `export finger FILE.svg` and `export gnuplot
 * FILE.gp [MODE]`: figures for slides (the plot as the front end shows it, a replay of the run,
 * the last sweep); and `plot MODE|sweep [COLUMN]`, which picks what `export plot` draws. */
#ifndef FINGERBENCH_FIGURE_EXPORT_H
#define FINGERBENCH_FIGURE_EXPORT_H

#include "../interpreter/cmd_util.h"

/* How an existing file may be replaced, for outfile_create: NULL for `export!`, which may. */
const char *export_hint(const fb_call *c);

/* words[1] is plot, finger or gnuplot; the rest as above. */
int export_figure(fb_session *s, fb_call *c, fb_error *err);

int cmd_plot(fb_session *s, fb_call *c, fb_error *err);

#endif
