/* DESIGN
 * One job thread at a time. The loop thread starts it (background_start, from the session's job
 * runner) and collects it (background_collect); the job itself reads only its copy of the scene,
 * so it never touches the loop's session. Between the two threads: this struct's mutex, over
 * the queue of waiting jobs, whether a thread runs and has ended, the job's result (rc, err),
 * the progress figures and the output text. Once the thread has ended and been joined, the loop
 * thread reads the result and text without the lock: nothing else writes them then. The job's
 * cancel flag is its own, raised under the lock (background_cancel) so it cannot land on the
 * next queued job, and atomic so the job may poll it without the lock; Esc stops the sweep, not
 * the model. Nothing here waits with a timeout: the job wakes the loop through its callback. */
#include "background.h"

#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { QUEUED_MAX = 16, KEPT_LINES = 20000 };

struct fb_background {
    pthread_mutex_t lock;
    void (*wake)(void *user);
    void *wake_user;
    fb_cancel_flag cancel;
    pthread_t thread;
    bool running, ended; /* a thread exists; it has returned and waits to be joined */
    fb_job *job;
    int rc;
    fb_error err;
    fb_job *queued[QUEUED_MAX];
    int queued_count;
    char *text; /* the running job's output */
    size_t text_len, text_cap;
    long lines, dropped;
    char what[16];
    long done, total;
    double left;
};

/* Called with the lock held. */
static void append_line(fb_background *bg, const char *line)
{
    size_t n = strlen(line) + 1;
    if (bg->text_len + n + 1 > bg->text_cap) {
        size_t cap = (bg->text_cap + n + 1) * 2;
        char *grown = realloc(bg->text, cap);
        if (!grown)
            return;
        bg->text = grown;
        bg->text_cap = cap;
    }
    memcpy(bg->text + bg->text_len, line, n - 1);
    bg->text_len += n;
    bg->text[bg->text_len - 1] = '\n';
    bg->text[bg->text_len] = '\0';
    bg->lines++;
}

static void on_print(void *user, fb_output_kind kind, const char *line)
{
    fb_background *bg = user;
    (void)kind;
    pthread_mutex_lock(&bg->lock);
    if (bg->lines >= KEPT_LINES)
        bg->dropped++;
    else
        append_line(bg, line);
    pthread_mutex_unlock(&bg->lock);
}

static void on_progress(void *user, const char *what, long done, long total, double left)
{
    fb_background *bg = user;
    pthread_mutex_lock(&bg->lock);
    snprintf(bg->what, sizeof bg->what, "%s", what);
    bg->done = done;
    bg->total = total;
    bg->left = left;
    pthread_mutex_unlock(&bg->lock);
    bg->wake(bg->wake_user);
}

static void *job_main(void *arg)
{
    fb_background *bg = arg;
    fb_job_io io = {on_print, bg, on_progress, bg, &bg->cancel};
    fb_error err = {{0}, 0};
    int rc = job_run(bg->job, &io, &err);
    pthread_mutex_lock(&bg->lock);
    bg->rc = rc;
    bg->err = err;
    bg->ended = true;
    pthread_mutex_unlock(&bg->lock);
    bg->wake(bg->wake_user);
    return NULL;
}

/* Called with the lock held and no thread running. */
static int launch(fb_background *bg, fb_job *job, fb_error *err)
{
    bg->job = job;
    bg->text_len = 0;
    bg->lines = bg->dropped = 0;
    bg->done = bg->total = 0;
    bg->left = NAN;
    snprintf(bg->what, sizeof bg->what, "%s", job_name(job));
    cancel_clear(&bg->cancel);
    bg->ended = false;
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &old); /* signals are the UI thread's */
    int rc = pthread_create(&bg->thread, NULL, job_main, bg);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (rc != 0) {
        bg->job = NULL;
        job_free(job);
        return fb_fail(err, "cannot start a thread for the %s", bg->what);
    }
    bg->running = true;
    return 0;
}

fb_background *background_create(void (*wake)(void *user), void *user)
{
    fb_background *bg = calloc(1, sizeof *bg);
    if (!bg)
        return NULL;
    pthread_mutex_init(&bg->lock, NULL);
    bg->wake = wake;
    bg->wake_user = user;
    return bg;
}

void background_destroy(fb_background *bg)
{
    if (!bg)
        return;
    cancel_raise(&bg->cancel);
    if (bg->running)
        pthread_join(bg->thread, NULL);
    job_free(bg->job);
    for (int i = 0; i < bg->queued_count; i++)
        job_free(bg->queued[i]);
    pthread_mutex_destroy(&bg->lock);
    free(bg->text);
    free(bg);
}

int background_start(fb_background *bg, fb_job *job, fb_error *err)
{
    pthread_mutex_lock(&bg->lock);
    int rc = 0;
    if (!bg->running)
        rc = launch(bg, job, err);
    else if (bg->queued_count < QUEUED_MAX)
        bg->queued[bg->queued_count++] = job;
    else {
        job_free(job);
        rc = fb_fail(err, "%s: %d jobs are already waiting (Esc cancels the running one)",
                     job_name(job), QUEUED_MAX);
    }
    pthread_mutex_unlock(&bg->lock);
    return rc;
}

bool background_cancel(fb_background *bg)
{
    pthread_mutex_lock(&bg->lock);
    bool running = bg->running && !bg->ended;
    if (running)
        cancel_raise(&bg->cancel);
    pthread_mutex_unlock(&bg->lock);
    return running;
}

static void outcome(fb_background *bg, fb_session *s, char **text, char *message, size_t len,
                    bool *failed)
{
    fb_error err = bg->err;
    int rc = bg->rc == 0 ? job_finish(bg->job, s, &err) : -1;
    bool cancelled = cancel_raised(&bg->cancel);
    *failed = rc != 0 && !cancelled;
    *text = NULL;
    /* A cancelled job's rows are kept: shown like a finished one's, under a line that says so. */
    bool rows = bg->lines > 1;
    if (rc != 0 && !(cancelled && rows)) {
        snprintf(message, len, "%s", err.msg);
        return;
    }
    if (bg->dropped)
        append_line(bg, "(further rows are not shown here: `csv PATH` keeps them all)");
    if (rc != 0)
        append_line(bg, err.msg);
    *text = bg->text;
    bg->text = NULL;
    bg->text_len = bg->text_cap = 0;
    if (rc != 0)
        snprintf(message, len, "%s", err.msg);
    else
        snprintf(message, len, "%s done", job_name(bg->job));
}

int background_collect(fb_background *bg, fb_session *s, char **text, char *message, size_t len,
                       bool *failed)
{
    pthread_mutex_lock(&bg->lock);
    bool ended = bg->running && bg->ended;
    pthread_mutex_unlock(&bg->lock);
    if (!ended)
        return 0;
    pthread_join(bg->thread, NULL);
    outcome(bg, s, text, message, len, failed);
    pthread_mutex_lock(&bg->lock);
    job_free(bg->job);
    bg->job = NULL;
    bg->running = false;
    if (bg->queued_count > 0) {
        fb_job *next = bg->queued[0];
        memmove(bg->queued, bg->queued + 1, sizeof *bg->queued * (size_t)--bg->queued_count);
        fb_error err = {{0}, 0};
        if (launch(bg, next, &err))
            snprintf(message, len, "%s", err.msg);
    }
    pthread_mutex_unlock(&bg->lock);
    return 1;
}

void background_progress(fb_background *bg, char *out, size_t len)
{
    pthread_mutex_lock(&bg->lock);
    if (!bg->running || bg->ended)
        snprintf(out, len, "%s", "");
    else if (bg->total == 0)
        snprintf(out, len, "%s running (Esc cancels)", bg->what);
    else if (isnan(bg->left))
        snprintf(out, len, "%s: %ld of %ld cases (Esc cancels)", bg->what, bg->done, bg->total);
    else
        snprintf(out, len, "%s: %ld of %ld cases, about %.0f s left (Esc cancels)", bg->what,
                 bg->done, bg->total, ceil(bg->left));
    pthread_mutex_unlock(&bg->lock);
}
