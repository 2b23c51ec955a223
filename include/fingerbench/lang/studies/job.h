/* job.h - long what-if work (a sweep, a solve) detached from its session: it reads only a copy
 * of the scene, so a front end can run it on a thread of its own while the model goes on. */
#ifndef FINGERBENCH_JOB_H
#define FINGERBENCH_JOB_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/lang/interpreter/session.h"

/* Where a running job reports; the functions may be called from the job's thread. */
typedef struct fb_job_io {
    fb_print_fn print; /* its output lines (results, notes) */
    void *print_user;
    /* cases done of total, and the estimated seconds left (NAN before it can tell) */
    void (*progress)(void *user, const char *what, long done, long total, double seconds_left);
    void *progress_user;
    fb_cancel_flag *cancel; /* raised: stop soon, keep what is done; may be NULL */
} fb_job_io;

const char *job_name(const fb_job *job);

/* Runs the work; touches no session, so any thread may call it. */
int job_run(fb_job *job, const fb_job_io *io, fb_error *err);

/* Back on the session's thread after job_run: applies what the job found (`solve ... apply`). */
int job_finish(fb_job *job, fb_session *s, fb_error *err);

void job_free(fb_job *job);

/* A front end that runs jobs itself takes each one over (fb_job_runner, session.h; and later
 * calls job_run, job_finish and job_free); without one, the session runs them inline with its
 * own output. */
void session_set_job_runner(fb_session *s, fb_job_runner runner, void *user);

/* Progress of inline jobs (headless: a line on a terminal's stderr). */
void session_set_progress(fb_session *s,
                          void (*progress)(void *user, const char *what, long done, long total,
                                           double seconds_left),
                          void *user);

#endif
