/* figure_export.h - `export plot FILE.svg [MODE]`, `export finger FILE.svg` and `export gnuplot
 * FILE.gp [MODE]`: figures of the run so far for slides, drawn from a replay of it. */
#ifndef FINGERBENCH_FIGURE_EXPORT_H
#define FINGERBENCH_FIGURE_EXPORT_H

#include "cmd_util.h"

/* words[1] is plot, finger or gnuplot; the rest as above. */
int export_figure(fb_session *s, fb_call *c, fb_error *err);

#endif
