/* job_internal.h - what a kind of job (sweep, solve) fills in, and how a command hands its job
 * to the session: inline, or to the front end's runner. */
#ifndef FINGERBENCH_JOB_INTERNAL_H
#define FINGERBENCH_JOB_INTERNAL_H

#include "../interpreter/cmd_util.h"
#include "fingerbench/lang/studies/job.h"

struct fb_job {
    const char *name;
    int (*run)(fb_job *job, const fb_job_io *io, fb_error *err);
    int (*finish)(fb_job *job, fb_session *s, fb_error *err); /* NULL: nothing to apply */
    void (*destroy)(fb_job *job);
    fb_source where; /* of the command, for `apply` */
    char where_name[256];
};

/* Takes the job over: runs it now, or hands it to the front end's runner. */
int session_start_job(fb_session *s, fb_job *job, const fb_call *c, fb_error *err);

#endif
