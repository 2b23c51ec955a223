/* cmd_sweep.h - the exec function of `sweep NAME FROM TO step S [x NAME2 ..] [material a,b]
 * [run T] [columns ..] [csv PATH]`, for the command table. */
#ifndef FINGERBENCH_CMD_SWEEP_H
#define FINGERBENCH_CMD_SWEEP_H

#include "../interpreter/cmd_util.h"
#include "fingerbench/lang/studies/job.h"
#include "fingerbench/lang/studies/rerun.h"
#include "../interpreter/quantity.h"

int cmd_sweep(fb_session *s, fb_call *c, fb_error *err);

/* With a spread set (and a session that may write: not a rerun, probe or fuzzer), runs its
 * cases of drawn parts over the run's `duration` from t = 0, for `summary` and `expect p95 ..`;
 * nothing otherwise. */
int sweep_spread_run(fb_session *s, fb_call *c, double duration, fb_error *err);

/* On a job's thread: the nominal, p5, p50 and p95 of `what` over the spread's cases of a rerun
 * of the scene with the knob at value (a sweep of one value), on `threads` threads. */
int sweep_spread_at(const fb_scene_copy *scene, const fb_knob *knob, double value,
                    const fb_spread *spread, int threads, const fb_measure *what,
                    const fb_job_io *io, double figures[4], fb_error *err);

#endif
