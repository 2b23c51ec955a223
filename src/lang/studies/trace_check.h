/* trace_check.h - `expect trace FILE.csv within TOL [columns q1,q2,q3]`: the run so far against
 * a stored trace, interpolated onto the run's sample times; the worst column, time and error. */
#ifndef FINGERBENCH_TRACE_CHECK_H
#define FINGERBENCH_TRACE_CHECK_H

#include "../interpreter/cmd_util.h"

int cmd_expect_trace(fb_session *s, fb_call *c, fb_error *err);

#endif
