/* Running jobs: inline through the session's own output, or handed to a front end. */
#include "job_internal.h"

#include <stdio.h>

const char *job_name(const fb_job *job)
{
    return job->name;
}

int job_run(fb_job *job, const fb_job_io *io, fb_error *err)
{
    return job->run(job, io, err);
}

int job_finish(fb_job *job, fb_session *s, fb_error *err)
{
    return job->finish ? job->finish(job, s, err) : 0;
}

void job_free(fb_job *job)
{
    if (job)
        job->destroy(job);
}

void session_set_job_runner(fb_session *s, fb_job_runner runner, void *user)
{
    s->hooks.job_runner = runner;
    s->hooks.job_runner_user = user;
}

void session_set_progress(fb_session *s,
                          void (*progress)(void *user, const char *what, long done, long total,
                                           double seconds_left),
                          void *user)
{
    s->hooks.progress = progress;
    s->hooks.progress_user = user;
}

int session_start_job(fb_session *s, fb_job *job, const fb_call *c, fb_error *err)
{
    const fb_source *where = c->where;
    snprintf(job->where_name, sizeof job->where_name, "%s",
             where && where->name ? where->name : "command line");
    job->where = (fb_source){job->where_name, where ? where->line : 0, NULL,
                             where && where->interactive, where ? where->write_root : NULL};
    if (s->hooks.job_runner)
        return s->hooks.job_runner(s->hooks.job_runner_user, job, err);
    fb_job_io io = {s->hooks.print, s->hooks.print_user, s->hooks.progress, s->hooks.progress_user,
                    s->cancel};
    int rc = job_run(job, &io, err);
    if (rc == 0)
        rc = job_finish(job, s, err);
    job_free(job);
    return rc;
}
