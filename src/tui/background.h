/* background.h - the workbench's what-if jobs (sweep, solve) on a thread of their own beside the
 * stepping loop, one at a time in the order given: progress for the status line, a cancel of
 * their own (the model keeps running), and each job's output kept whole for the pager. */
#ifndef FINGERBENCH_TUI_BACKGROUND_H
#define FINGERBENCH_TUI_BACKGROUND_H

#include "fingerbench/lang/studies/job.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct fb_background fb_background;

/* `wake` is called from the job's thread when there is progress or a finished job to collect. */
fb_background *background_create(void (*wake)(void *user), void *user);

/* Cancels the running job, drops the queued ones, and waits for the thread. */
void background_destroy(fb_background *bg);

/* Takes the job over: starts it now, or after the ones before it. */
int background_start(fb_background *bg, fb_job *job, fb_error *err);

/* Cancels the running job (its rows so far are kept); false when none runs. */
bool background_cancel(fb_background *bg);

/* On the session's thread: if a job has ended, applies it (job_finish) and returns 1 with its
 * output lines joined by newlines in *text (the caller frees it; NULL when it failed, or was
 * cancelled before a row: a cancelled job's rows end with the line that says so) and
 * *message: the outcome in one line, *failed when it is an error. 0 when none has ended. */
int background_collect(fb_background *bg, fb_session *s, char **text, char *message, size_t len,
                       bool *failed);

/* "sweep: 12 of 455 cases, about 3 s left", or "" when no job runs. */
void background_progress(fb_background *bg, char *out, size_t len);

#endif
