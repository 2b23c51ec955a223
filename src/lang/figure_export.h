/* figure_export.h - `export plot FILE.svg [MODE]`, `export finger FILE.svg` and `export gnuplot
 * FILE.gp [MODE]`: figures for slides, of the plot as the front end shows it, or of a replay of
 * the run so far. */
#ifndef FINGERBENCH_FIGURE_EXPORT_H
#define FINGERBENCH_FIGURE_EXPORT_H

#include "cmd_util.h"

/* words[1] is plot, finger or gnuplot; the rest as above. */
int export_figure(fb_session *s, fb_call *c, fb_error *err);

#endif
