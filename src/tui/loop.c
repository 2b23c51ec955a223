/* DESIGN
 * One thread, the stepping loop, owns the fb_session: every session call happens on it. The UI
 * thread never touches the model; it talks to the loop through what one mutex guards:
 *   - a command queue (UI -> loop): lines as the user typed them or a key produced them; the
 *     loop wakes on the condition variable, takes one at a time and runs it without the lock;
 *   - a sample ring (loop -> UI): every emitted sample, read by the UI from its own cursor;
 *   - a status snapshot and a message queue (loop -> UI), copied whole under the lock, so the
 *     UI never sees a torn sample or half a settings change;
 *   - the pacing the UI sets (paused, speed), the quit request, the wake-pipe state, and what a
 *     finished job or `ghost` hands over (document, ghost trace, sweep numbers);
 *   - when the loop's current work began (busy_since), and the cancel flag's raising and
 *     clearing: loop_cancel decides and raises under the lock that end_work clears both under,
 *     so a cancel meant for work that is ending can never land on the next command. The flag is
 *     atomic only so the session may poll it without the lock.
 * Everything else in fb_loop is the loop thread's own. The loop wakes the UI through a pipe the
 * UI polls beside its terminal; its timed waits run on the monotonic clock (base/clock.h), so
 * setting the date neither stalls nor hurries a slice.
 *
 * Pacing: model time follows wall time times the speed factor from an anchor (wall, model)
 * set at every pause, resume, speed change and command. Each slice advances to the latest
 * sample-grid time the wall clock allows (so slicing never changes the numbers: see sim.c),
 * clamped to the scene's next `run` end. A slice that finds itself more than a fraction of a
 * second of wall time behind does not try to catch up: it says "behind" and re-anchors.
 * Paused and idle, the loop sleeps on the condition variable: no timer, no wake-ups. */
#include "loop.h"

#include "background.h"
#include "key_text.h"

#include "fingerbench/base/array.h"
#include "fingerbench/base/cancel.h"
#include "fingerbench/base/clock.h"
#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/interpreter/session.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

enum { RING = 8192, MESSAGES = 512, QUEUE = 256, VIEW_LINES = 64 };

/* In step with the UI's 30 frames a second: a slice per frame, and half the wake-ups of 60. */
static const double SLICE_S = 1.0 / 30.0;
static const double MAX_LAG_WALL_S = 0.25;
/* Work shorter than this is a slice or a quick command: Ctrl-C then pauses as before. */
static const double CANCEL_AFTER_S = 0.15;

/* A command line, or (line NULL) a scene to play from the built-in defaults. */
typedef struct queued {
    char *line;
    bool interactive;
    fb_script *scene;
    bool at_once;       /* play it through now (a restore), not live */
    bool keep_settings; /* with the user's live settings changes again (a rerun) */
    char *remove_path;  /* a restored autosave: removed once its run is this session's */
    fb_chart *chart;    /* what the screen showed, for `export plot FILE` */
} queued;

struct fb_loop {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake;
    int pipe_fd[2];

    /* shared, under lock */
    bool quit;
    bool wake_pending;     /* a byte is in the pipe that the UI has not drained: no need for more */
    fb_cancel_flag cancel; /* raised by the UI (loop_cancel, loop_stop), cleared by the loop */
    double busy_since;     /* when the loop's current work began (clock_now); 0 when it waits */
    fb_loop_hook hook;     /* tests only: told of points where threads meet */
    void *hook_user;
    queued queue[QUEUE];
    int queue_head, queue_count;
    fb_sample ring[RING];
    uint64_t ring_written;
    fb_message messages[MESSAGES];
    int message_head, message_count;
    fb_status status;
    bool paused;
    double speed;
    bool pacing_changed;
    uint64_t commands_done;
    uint64_t answering; /* the number of the command now run, or of the last one done */

    /* the loop thread's own */
    fb_session *session;
    fb_script script;
    bool script_waiting, script_done;
    bool script_ran; /* the scene has a `run`: its end is announced */
    double script_target;
    bool run_pending; /* a typed `run`: pause when it ends */
    double run_target;
    double anchor_wall, anchor_model;
    bool lagging, failed;
    char autosave_path[1024];
    bool autosave_due, autosave_failed;
    double autosave_at;
    fb_message *outbox; /* this command's output, queued whole when it is done */
    int outbox_count, outbox_cap;
    bool job_started;          /* the command being run handed a job to the background */
    const fb_chart *shown;     /* the screen's chart when the command being run was typed */
    fb_background *background; /* sweeps and solves, beside the model */
    char *document;            /* under lock: a finished job's output, for the pager */
    fb_trace ghost;            /* under lock: a trace from `ghost FILE`, for the UI */
    char ghost_label[FB_LABEL_LEN];
    fb_sweep_result *sweep; /* under lock: a finished sweep's numbers, for the UI */
    long sweep_serial;      /* of the last one handed over */
    fb_spread_band *band;   /* under lock: the last run's spread band, new for the UI */
    bool band_new;          /* under lock: band (or its going) not yet taken */
    long band_serial;       /* of the last one handed over */

    char *view_lines[VIEW_LINES]; /* under lock: a scene's view commands, for the UI to run */
    int view_count;
};

static void free_chart(fb_chart *chart)
{
    if (chart)
        chart_free(chart);
    free(chart);
}

/* Called with the lock held. */
static void wake_ui(fb_loop *loop)
{
    if (loop->wake_pending)
        return;
    loop->wake_pending = true;
    char byte = 1;
    ssize_t n = write(loop->pipe_fd[1], &byte, 1);
    (void)n; /* a full pipe already means "wake up" */
}

/* Called with the lock held. */
static void push_message(fb_loop *loop, const fb_message *from)
{
    if (loop->message_count == MESSAGES) {
        loop->message_head = (loop->message_head + 1) % MESSAGES;
        loop->message_count--;
    }
    fb_message *m = &loop->messages[(loop->message_head + loop->message_count++) % MESSAGES];
    *m = *from;
}

/* A new line of this command's output, or NULL when out of memory. Runs on the loop thread
 * only; the outbox is its own. */
static fb_message *outbox_add(fb_loop *loop, bool error, bool ack)
{
    if (array_reserve((void **)&loop->outbox, &loop->outbox_cap, loop->outbox_count,
                      sizeof *loop->outbox, 32))
        return NULL;
    fb_message *m = &loop->outbox[loop->outbox_count++];
    m->error = error;
    m->ack = ack;
    m->command = loop->answering;
    return m;
}

static void on_output(void *user, fb_output_kind kind, const char *line)
{
    fb_message *m = outbox_add(user, kind == FB_OUTPUT_FAILURE, false);
    if (!m)
        return;
    /* A line wider than a message (a very wide table row) is cut visibly, never silently. */
    if (snprintf(m->text, sizeof m->text, "%s", line) >= (int)sizeof m->text)
        memcpy(m->text + sizeof m->text - 4, "...", 4);
}

/* Queues the outbox in one go, so the UI never shows half of one command's output. */
static void flush_output(fb_loop *loop)
{
    if (loop->outbox_count == 0)
        return;
    pthread_mutex_lock(&loop->lock);
    for (int i = 0; i < loop->outbox_count; i++)
        push_message(loop, &loop->outbox[i]);
    wake_ui(loop);
    pthread_mutex_unlock(&loop->lock);
    loop->outbox_count = 0;
}

static void on_sample(const fb_sample *sample, void *user)
{
    fb_loop *loop = user;
    pthread_mutex_lock(&loop->lock);
    loop->ring[loop->ring_written % RING] = *sample;
    loop->ring_written++;
    pthread_mutex_unlock(&loop->lock);
}

static void report_error(fb_loop *loop, const fb_error *err)
{
    if (!session_cancelled(loop->session)) {
        on_output(loop, FB_OUTPUT_FAILURE, err->msg);
        return;
    }
    char kept[160];
    snprintf(kept, sizeof kept, "cancelled: paused at t = %.3f s, everything before it is kept",
             sim_time(session_sim(loop->session)));
    on_output(loop, FB_OUTPUT_INFO, kept);
    pthread_mutex_lock(&loop->lock);
    loop->paused = true;
    pthread_mutex_unlock(&loop->lock);
}

static void anchor(fb_loop *loop)
{
    loop->anchor_wall = clock_now();
    loop->anchor_model = sim_time(session_sim(loop->session));
}

static void describe_script(const fb_loop *loop, char *out, size_t len)
{
    if (loop->script_done || loop->script.count == 0)
        snprintf(out, len, "%s", loop->run_pending ? "running a typed `run`" : "");
    else if (loop->script_waiting)
        snprintf(out, len, "scene: running to %g s", loop->script_target);
    else
        snprintf(out, len, "scene: line %d of %d", loop->script.next, loop->script.count);
}

static void publish(fb_loop *loop)
{
    flush_output(loop);
    const fb_session *s = loop->session;
    const fb_sim *sim = session_sim(s);
    fb_status st;
    memset(&st, 0, sizeof st);
    st.cfg = *session_config(s);
    sim_sample_now(sim, &st.now);
    /* The sample at the present time counts, as it does for `summary` and `expect`. */
    const fb_summary *sum = sim_summary(sim);
    bool due = sim_sample_due(sim);
    for (int i = 0; i < 3; i++)
        st.peak_q[i] = sum->count && !(due && st.now.q_deg[i] > sum->q_peak[i]) ? sum->q_peak[i]
                                                                                : st.now.q_deg[i];
    st.peak_defl =
        sum->count && !(due && st.now.defl_mm > sum->defl_peak) ? sum->defl_peak : st.now.defl_mm;
    st.power_mode = sim_input_mode(sim) == FB_INPUT_POWER;
    schedule_describe(sim_input(sim), st.power_mode ? "W/cm" : "N", st.input, sizeof st.input);
    for (int i = 0; i < 3; i++)
        if (config_joint_stiffness(&st.cfg, i, &st.stiffness[i], NULL))
            st.stiffness[i] = NAN;
    describe_script(loop, st.script, sizeof st.script);
    materials_list_names(session_materials(s), st.materials, (int)sizeof st.materials);
    st.lagging = loop->lagging;
    st.failed = loop->failed;
    st.unsaved = session_has_unsaved_changes(s);
    background_progress(loop->background, st.job, sizeof st.job);
    st.autosave_failed = loop->autosave_failed;
    /* Called after each slice or command only: paused and idle, the loop sleeps and nothing is
     * published, so every call is news for the UI. */
    pthread_mutex_lock(&loop->lock);
    st.paused = loop->paused;
    st.speed = loop->speed;
    st.commands_done = loop->commands_done;
    st.version = loop->status.version + 1;
    loop->status = st;
    wake_ui(loop);
    pthread_mutex_unlock(&loop->lock);
}

/* "thickness 0.45mm" -> "thickness 0.45 mm": a value's unit apart from its number, as the
 * panel shows them. Only words that start as numbers are touched (names such as pla2x keep
 * theirs), and an exponent (1e-4) stays whole. */
static void spaced_units(const char *line, char *out, size_t len)
{
    size_t n = 0;
    bool number = false;
    for (const char *p = line; *p && n + 2 < len; p++) {
        bool word_start = p == line || p[-1] == ' ';
        if (word_start)
            number = strchr("0123456789.+-", *p) != NULL;
        bool exponent = (*p == 'e' || *p == 'E') && p[1] && strchr("0123456789+-", p[1]);
        if (number && !word_start && strchr("0123456789.", p[-1]) &&
            strchr("+-0123456789.", *p) == NULL && !exponent) {
            out[n++] = ' ';
            number = false;
        }
        out[n++] = *p;
    }
    out[n] = '\0';
}

/* A live command that worked and said nothing is acknowledged: its line replaces a standing
 * error on the message line, which would otherwise seem to answer it. */
static void acknowledge(fb_loop *loop, const char *line)
{
    fb_message *m = outbox_add(loop, false, true);
    if (m)
        spaced_units(line, m->text, sizeof m->text);
}

static void run_typed(fb_loop *loop, const queued *q)
{
    fb_error err = {{0}, 0};
    fb_source where = {"command line", 0, NULL, q->interactive, NULL};
    double before = sim_time(session_sim(loop->session)), target = 0.0;
    const fb_command *cmd = commands_of_line(q->line);
    if (cmd && (cmd->flags & FB_CMD_PLAYS_SCENE)) {
        /* A scene typed at the command line plays live, as one given at start does. */
        fb_script next;
        script_init(&next);
        next.cancel = &loop->cancel;
        next.max_lines = loop->script.max_lines;
        if (script_add_text(&next, q->line, "command line", ".", &err)) {
            script_free(&next);
            report_error(loop, &err);
            return;
        }
        script_free(&loop->script);
        loop->script = next;
        loop->script_done = loop->script_waiting = false;
        return;
    }
    loop->shown = q->chart;
    int said = loop->outbox_count;
    loop->job_started = false;
    int rc = session_execute_deferred(loop->session, q->line, &where, &target, &err);
    loop->shown = NULL;
    if (rc < 0)
        report_error(loop, &err);
    else if (q->interactive && loop->outbox_count == said && !loop->job_started)
        acknowledge(loop, q->line); /* a job says more when it ends */
    if (rc == 1) {
        loop->run_pending = true;
        loop->run_target = target;
        pthread_mutex_lock(&loop->lock);
        loop->paused = false;
        pthread_mutex_unlock(&loop->lock);
    }
    if (sim_time(session_sim(loop->session)) < before) { /* a reset abandons the scene */
        loop->script_done = true;
        loop->run_pending = false;
    }
    loop->failed = false;
    if (q->interactive)
        loop->autosave_due = true;
}

/* Writes the autosave scene at most once a second (each write is an fsync), and always
 * the latest: a burst of knob presses costs one write, not one each. */
static void autosave(fb_loop *loop)
{
    double now = clock_now();
    if (!loop->autosave_due || !loop->autosave_path[0] || now - loop->autosave_at < 1.0)
        return;
    loop->autosave_due = false;
    loop->autosave_at = now;
    fb_error err = {{0}, 0};
    if (!session_has_unsaved_changes(loop->session))
        return;
    bool failed = session_autosave(loop->session, loop->autosave_path, &err) != 0;
    if (failed && !loop->autosave_failed) {
        fb_error_prefix(&err, "autosave failed, live changes are not kept: ");
        report_error(loop, &err);
    }
    loop->autosave_failed = failed;
}

static void step_script(fb_loop *loop)
{
    if (loop->script_done || loop->script_waiting)
        return;
    fb_error err = {{0}, 0};
    double target = 0.0;
    int rc = session_script_step(loop->session, &loop->script, &target, &err);
    if (rc == 1) {
        loop->script_waiting = true;
        loop->script_ran = true;
        loop->script_target = target;
        return;
    }
    if (rc < 0)
        report_error(loop, &err);
    else if (loop->script_ran) {
        char note[128];
        snprintf(note, sizeof note,
                 "the scene ended at t = %g s: r reruns it with your settings, R as written",
                 sim_time(session_sim(loop->session)));
        on_output(loop, FB_OUTPUT_INFO, note);
    }
    loop->script_done = true;
}

/* The latest of the lines that fit a message line ("thickness 0.45mm; material nylon"), after
 * how many more there are. */
static void describe_kept(char *const *lines, int count, char *out, size_t len)
{
    int first = count;
    size_t width = 0;
    while (first > 0 && (first == count || width + strlen(lines[first - 1]) + 2 <= 40))
        width += strlen(lines[--first]) + 2;
    out[0] = '\0';
    if (first > 0)
        snprintf(out, len, "(%d more) ", first);
    for (int i = first; i < count; i++) {
        size_t used = strlen(out);
        snprintf(out + used, len - used, "%s%s", i > first ? "; " : "", lines[i]);
    }
}

/* The user's settings again, after the scene's own up to its first `run`: they hold from
 * t = 0 as live changes (so `save` and the next rerun keep them); the scene's later lines still
 * apply at their times. `kept` is the lines, taken apart here. */
static void apply_kept(fb_loop *loop, char *kept)
{
    fb_source where = {"rerun", 0, NULL, true, NULL};
    char *lines[512];
    int count = 0;
    for (char *save = NULL, *line = strtok_r(kept, "\n", &save); line;
         line = strtok_r(NULL, "\n", &save)) {
        fb_error err = {{0}, 0};
        if (session_execute(loop->session, line, &where, &err))
            report_error(loop, &err);
        if (count < (int)(sizeof lines / sizeof lines[0]))
            lines[count++] = line;
    }
    char said[300], note[400];
    describe_kept(lines, count, said, sizeof said);
    snprintf(note, sizeof note, "rerun with %s%s", count ? "your settings: " : "",
             count ? said : "the scene's settings (none changed)");
    on_output(loop, FB_OUTPUT_INFO, note);
}

/* `load`, R, r and restore: the built-in defaults, then the scene from t = 0, live or at once. */
static void play_scene(fb_loop *loop, const queued *q)
{
    fb_error err = {{0}, 0};
    char *kept = q->keep_settings ? session_live_settings(loop->session) : NULL;
    script_free(&loop->script);
    loop->script = *q->scene;
    loop->script.cancel = &loop->cancel;
    loop->script_done = loop->script_waiting = loop->run_pending = false;
    loop->script_ran = false;
    loop->failed = false;
    if (session_restart(loop->session, &err)) {
        report_error(loop, &err);
        loop->script_done = true;
        free(kept);
        return;
    }
    if (!q->at_once) {
        /* The scene's settings now, before any command queued after it: a key pressed with R
         * then turns the scene's knob, not one the scene sets back. */
        step_script(loop);
        if (kept) {
            apply_kept(loop, kept);
            loop->autosave_due = true;
        } else {
            on_output(loop, FB_OUTPUT_INFO, "the scene as written from t = 0 (defaults first)");
        }
        free(kept);
        pthread_mutex_lock(&loop->lock);
        loop->paused = false;
        pthread_mutex_unlock(&loop->lock);
        return;
    }
    free(kept);
    loop->script_done = true;
    if (session_play(loop->session, &loop->script, &err)) {
        report_error(loop, &err);
        return;
    }
    session_mark_live(loop->session);
    loop->autosave_due = true;
    loop->autosave_at = 0.0;
    autosave(loop);
    if (loop->autosave_failed)
        return; /* the old autosave is all there is of that work: keep it */
    char note[1200];
    const char *name = strrchr(q->remove_path, '/');
    snprintf(note, sizeof note, "restored %s to t = %g s (paused: space goes on)",
             name ? name + 1 : q->remove_path, sim_time(session_sim(loop->session)));
    on_output(loop, FB_OUTPUT_INFO, note);
    pthread_mutex_lock(&loop->lock);
    loop->paused = true;
    pthread_mutex_unlock(&loop->lock);
}

/* The latest grid time the wall clock allows, clamped to what the scene or a typed run waits
 * for. */
static double slice_target(fb_loop *loop, double speed)
{
    double hz = session_config(loop->session)->sample_hz;
    double t = loop->anchor_model + (clock_now() - loop->anchor_wall) * speed;
    t = floor(t * hz + 1e-6) / hz;
    if (!loop->script_done && loop->script_waiting && t > loop->script_target)
        t = loop->script_target;
    if (loop->run_pending && t > loop->run_target)
        t = loop->run_target;
    return t;
}

static void advance(fb_loop *loop, double speed)
{
    fb_session *s = loop->session;
    double now = sim_time(session_sim(s));
    double target = slice_target(loop, speed);
    if (target - now > MAX_LAG_WALL_S * speed) {
        loop->lagging = true;
        target = now + MAX_LAG_WALL_S * speed;
        target = fmin(target, slice_target(loop, speed));
    } else if (target - now < SLICE_S * speed * 2.0) {
        loop->lagging = false;
    }
    if (target > now) {
        fb_error err = {{0}, 0};
        if (session_run_to(s, target, &err)) {
            report_error(loop, &err);
            loop->failed = !session_cancelled(s);
            pthread_mutex_lock(&loop->lock);
            loop->paused = true;
            pthread_mutex_unlock(&loop->lock);
        }
    }
    now = sim_time(session_sim(s));
    if (loop->lagging)
        anchor(loop);
    if (loop->script_waiting && now >= loop->script_target - 1e-9)
        loop->script_waiting = false;
    if (loop->run_pending && now >= loop->run_target - 1e-9) {
        loop->run_pending = false;
        pthread_mutex_lock(&loop->lock);
        loop->paused = true;
        pthread_mutex_unlock(&loop->lock);
    }
}

/* Waits for the next slice, a command, or (paused and idle) only for a command. */
static void wait_for_work(fb_loop *loop, bool busy)
{
    if (loop->queue_count > 0 || loop->quit || loop->pacing_changed)
        return;
    if (!busy) {
        pthread_cond_wait(&loop->wake, &loop->lock);
        return;
    }
    struct timespec until = clock_deadline(SLICE_S);
    pthread_cond_timedwait(&loop->wake, &loop->lock, &until);
}

/* Called with the lock held. */
static void tell_hook(fb_loop *loop, fb_loop_point point)
{
    if (loop->hook)
        loop->hook(loop->hook_user, point);
}

static void begin_work(fb_loop *loop)
{
    pthread_mutex_lock(&loop->lock);
    loop->busy_since = clock_now();
    tell_hook(loop, FB_LOOP_WORK_BEGUN);
    pthread_mutex_unlock(&loop->lock);
}

/* A cancel is for the work it interrupted, not the next; one raised to quit stays. */
static void end_work(fb_loop *loop)
{
    pthread_mutex_lock(&loop->lock);
    loop->busy_since = 0.0;
    if (!loop->quit)
        cancel_clear(&loop->cancel);
    pthread_mutex_unlock(&loop->lock);
}

/* From the job's thread: progress to show, or a job to collect. */
static void wake_from_job(void *user)
{
    fb_loop *loop = user;
    pthread_mutex_lock(&loop->lock);
    pthread_cond_signal(&loop->wake);
    pthread_mutex_unlock(&loop->lock);
}

static void take_ghost(void *user, const char *label, fb_trace *trace)
{
    fb_loop *loop = user;
    pthread_mutex_lock(&loop->lock);
    trace_free(&loop->ghost);
    loop->ghost = *trace;
    snprintf(loop->ghost_label, sizeof loop->ghost_label, "%s", label);
    pthread_mutex_unlock(&loop->lock);
}

/* The chart the UI showed when the command now running was typed. */
static const fb_chart *shown_chart(void *user)
{
    const fb_loop *loop = user;
    return loop->shown;
}

/* A view command of a scene or an `at` (plot, theme ...) acts on the screen, which is the UI
 * thread's: the line goes there, in order; the UI runs it as if typed. */
static int hand_over_view(void *user, const fb_words *w, fb_error *err)
{
    fb_loop *loop = user;
    char line[FB_MAX_LINE];
    if (lexer_join(w, 0, line, sizeof line))
        return fb_fail(err, "%s: the line is too long", w->word[0]);
    pthread_mutex_lock(&loop->lock);
    bool room = loop->view_count < VIEW_LINES;
    char *copy = room ? strdup(line) : NULL;
    if (copy) {
        loop->view_lines[loop->view_count++] = copy;
        wake_ui(loop);
    }
    pthread_mutex_unlock(&loop->lock);
    if (!copy)
        return fb_fail(err, "%s: %s", w->word[0],
                       room ? "out of memory" : "the screen has not caught up; try again");
    return 0;
}

static void register_view_hooks(fb_session *s, fb_loop *loop)
{
    int count;
    const fb_command *table = commands_table(&count);
    for (int i = 0; i < count; i++)
        if (table[i].flags & FB_CMD_VIEW)
            session_set_front_hook(s, table[i].front, hand_over_view, loop);
}

static int run_in_background(void *user, fb_job *job, fb_error *err)
{
    fb_loop *loop = user;
    loop->job_started = true;
    return background_start(loop->background, job, err);
}

/* A sweep's numbers, new since the last, go to the UI for `plot sweep`. */
static void hand_over_sweep(fb_loop *loop)
{
    const fb_sweep_result *r = session_last_sweep(loop->session);
    if (!r || r->serial == loop->sweep_serial)
        return;
    fb_sweep_result *copy = sweep_result_copy(r);
    if (!copy)
        return;
    loop->sweep_serial = r->serial;
    pthread_mutex_lock(&loop->lock);
    sweep_result_free(loop->sweep);
    loop->sweep = copy;
    pthread_mutex_unlock(&loop->lock);
}

/* The last run's spread band, new since the last (or gone: `spread off`, a load), goes to the
 * UI to draw around the live trace. */
static void hand_over_band(fb_loop *loop)
{
    long serial = 0;
    const fb_spread_band *b = session_spread_band(loop->session, &serial);
    if (serial == loop->band_serial)
        return;
    fb_spread_band *copy = b ? malloc(sizeof *copy) : NULL;
    if (b && !copy)
        return;
    if (copy)
        *copy = *b;
    loop->band_serial = serial;
    pthread_mutex_lock(&loop->lock);
    free(loop->band);
    loop->band = copy;
    loop->band_new = true;
    pthread_mutex_unlock(&loop->lock);
}

bool loop_take_band(fb_loop *loop, fb_spread_band **band)
{
    pthread_mutex_lock(&loop->lock);
    bool changed = loop->band_new;
    *band = changed ? loop->band : NULL;
    if (changed)
        loop->band = NULL;
    loop->band_new = false;
    pthread_mutex_unlock(&loop->lock);
    return changed;
}

/* A finished job: one line of output goes to the message line, a table to the pager. */
static void collect_job(fb_loop *loop)
{
    char *text = NULL, message[FB_ERROR_LEN];
    bool failed = false;
    if (!background_collect(loop->background, loop->session, &text, message, sizeof message,
                            &failed))
        return;
    char *first_nl = text ? strchr(text, '\n') : NULL;
    if (text && first_nl && first_nl[1] == '\0') {
        *first_nl = '\0';
        on_output(loop, FB_OUTPUT_RESULT, text);
    } else if (text) {
        on_output(loop, FB_OUTPUT_RESULT, message);
        pthread_mutex_lock(&loop->lock);
        free(loop->document);
        loop->document = text;
        text = NULL;
        pthread_mutex_unlock(&loop->lock);
    } else {
        on_output(loop, failed ? FB_OUTPUT_FAILURE : FB_OUTPUT_INFO, message);
    }
    free(text);
    loop->autosave_due = true; /* `solve ... apply` changed a setting */
    hand_over_sweep(loop);
}

static void *loop_main(void *arg)
{
    fb_loop *loop = arg;
    anchor(loop);
    publish(loop);
    pthread_mutex_lock(&loop->lock);
    while (!loop->quit) {
        while (loop->queue_count > 0 && !loop->quit) {
            queued q = loop->queue[loop->queue_head];
            loop->queue_head = (loop->queue_head + 1) % QUEUE;
            loop->queue_count--;
            loop->answering = loop->commands_done + 1;
            pthread_mutex_unlock(&loop->lock);
            begin_work(loop);
            if (q.scene)
                play_scene(loop, &q);
            else
                run_typed(loop, &q);
            end_work(loop);
            if (q.remove_path && !loop->autosave_failed &&
                session_has_unsaved_changes(loop->session))
                loop_remove_autosave(q.remove_path);
            free(q.line);
            free(q.scene);
            free(q.remove_path);
            free_chart(q.chart);
            anchor(loop);
            pthread_mutex_lock(&loop->lock);
            loop->commands_done++;
            loop->answering = loop->commands_done;
        }
        if (loop->quit)
            break;
        bool paused = loop->paused;
        double speed = loop->speed;
        if (loop->pacing_changed) {
            loop->pacing_changed = false;
            pthread_mutex_unlock(&loop->lock);
            anchor(loop);
            pthread_mutex_lock(&loop->lock);
        }
        pthread_mutex_unlock(&loop->lock);
        begin_work(loop);
        if (!paused) {
            step_script(loop);
            advance(loop, speed);
        } else if (!loop->script_done && !loop->script_waiting) {
            step_script(loop); /* settings lines of a scene apply even while paused */
        }
        end_work(loop);
        collect_job(loop);
        hand_over_band(loop);
        autosave(loop);
        publish(loop);
        pthread_mutex_lock(&loop->lock);
        bool busy =
            !loop->paused || (!loop->script_done && !loop->script_waiting) || loop->autosave_due;
        wait_for_work(loop, busy);
    }
    pthread_mutex_unlock(&loop->lock);
    return NULL;
}

fb_loop *loop_start(fb_script *script, const char *autosave_path, const char *const *allow_write,
                    const char *csv_path, double csv_max, fb_error *err)
{
    fb_loop *loop = calloc(1, sizeof *loop);
    if (!loop) {
        fb_fail(err, "out of memory");
        return NULL;
    }
    if (autosave_path)
        snprintf(loop->autosave_path, sizeof loop->autosave_path, "%s", autosave_path);
    loop->session = session_create(err);
    if (!loop->session || pipe(loop->pipe_fd) != 0) {
        if (loop->session)
            fb_fail(err, "cannot make the wake-up pipe: %s", strerror(errno));
        session_destroy(loop->session);
        free(loop);
        return NULL;
    }
    for (int i = 0; i < 2; i++) {
        fcntl(loop->pipe_fd[i], F_SETFL, O_NONBLOCK);
        fcntl(loop->pipe_fd[i], F_SETFD, FD_CLOEXEC);
    }
    for (int i = 0; allow_write && allow_write[i]; i++)
        if (session_allow_write(loop->session, allow_write[i], err)) {
            session_destroy(loop->session);
            close(loop->pipe_fd[0]);
            close(loop->pipe_fd[1]);
            free(loop);
            return NULL;
        }
    if (csv_path && session_open_csv(loop->session, csv_path, err)) {
        fb_error_prefix(err, "--csv %s: ", csv_path);
        session_destroy(loop->session);
        close(loop->pipe_fd[0]);
        close(loop->pipe_fd[1]);
        free(loop);
        return NULL;
    }
    session_set_output(loop->session, on_output, loop);
    session_set_cancel(loop->session, &loop->cancel);
    session_set_screen_output(loop->session, true); /* `csv -` would write over the screen */
    session_set_rerun_headers(loop->session, true);
    session_want_spread_band(loop->session, true);
    session_set_csv_budget(loop->session, csv_max);
    session_set_line_budget(loop->session, script->max_lines);
    loop->background = background_create(wake_from_job, loop);
    if (loop->background)
        session_set_job_runner(loop->session, run_in_background, loop);
    fb_view_hooks view = {loop, take_ghost, shown_chart, keys_help_text};
    session_set_view(loop->session, &view);
    register_view_hooks(loop->session, loop);
    session_set_sample_observer(loop->session, on_sample, loop);
    loop->script = *script;
    script_init(script);
    loop->script.cancel = &loop->cancel;
    loop->speed = 1.0;
    pthread_mutex_init(&loop->lock, NULL);
    clock_cond_init(&loop->wake);
    /* The loop must never take a signal meant for the UI (SIGWINCH, SIGINT ...). */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &old);
    int rc = pthread_create(&loop->thread, NULL, loop_main, loop);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (rc != 0) {
        fb_fail(err, "cannot start the stepping thread: %s", strerror(rc));
        session_destroy(loop->session);
        free(loop);
        return NULL;
    }
    return loop;
}

bool loop_stop(fb_loop *loop)
{
    if (!loop)
        return false;
    pthread_mutex_lock(&loop->lock);
    loop->quit = true;
    cancel_raise(&loop->cancel); /* whatever the loop is doing, it ends now */
    pthread_cond_signal(&loop->wake);
    pthread_mutex_unlock(&loop->lock);
    pthread_join(loop->thread, NULL);
    background_destroy(loop->background);
    free(loop->document);
    trace_free(&loop->ghost);
    sweep_result_free(loop->sweep);
    free(loop->band);
    for (int i = 0; i < loop->view_count; i++)
        free(loop->view_lines[i]);
    bool kept = false;
    if (loop->autosave_path[0] && !session_has_unsaved_changes(loop->session))
        unlink(loop->autosave_path);
    else if (loop->autosave_path[0])
        kept = session_autosave(loop->session, loop->autosave_path, NULL) == 0;
    session_finish(loop->session, NULL);
    for (int i = 0; i < loop->queue_count; i++) {
        free(loop->queue[(loop->queue_head + i) % QUEUE].line);
        free_chart(loop->queue[(loop->queue_head + i) % QUEUE].chart);
    }
    script_free(&loop->script);
    free(loop->outbox);
    session_destroy(loop->session);
    close(loop->pipe_fd[0]);
    close(loop->pipe_fd[1]);
    pthread_mutex_destroy(&loop->lock);
    pthread_cond_destroy(&loop->wake);
    free(loop);
    return kept;
}

bool loop_take_ghost(fb_loop *loop, fb_trace *out, char *label, size_t len)
{
    pthread_mutex_lock(&loop->lock);
    bool some = loop->ghost.count > 0;
    if (some) {
        *out = loop->ghost;
        memset(&loop->ghost, 0, sizeof loop->ghost);
        snprintf(label, len, "%s", loop->ghost_label);
    }
    pthread_mutex_unlock(&loop->lock);
    return some;
}

fb_sweep_result *loop_take_sweep(fb_loop *loop)
{
    pthread_mutex_lock(&loop->lock);
    fb_sweep_result *r = loop->sweep;
    loop->sweep = NULL;
    pthread_mutex_unlock(&loop->lock);
    return r;
}

char *loop_take_view_line(fb_loop *loop)
{
    pthread_mutex_lock(&loop->lock);
    char *line = loop->view_count > 0 ? loop->view_lines[0] : NULL;
    if (line) {
        loop->view_count--;
        memmove(loop->view_lines, loop->view_lines + 1,
                sizeof loop->view_lines[0] * (size_t)loop->view_count);
    }
    pthread_mutex_unlock(&loop->lock);
    return line;
}

char *loop_take_document(fb_loop *loop)
{
    pthread_mutex_lock(&loop->lock);
    char *text = loop->document;
    loop->document = NULL;
    pthread_mutex_unlock(&loop->lock);
    return text;
}

bool loop_cancel(fb_loop *loop)
{
    if (loop->background && background_cancel(loop->background))
        return true;
    pthread_mutex_lock(&loop->lock);
    bool due = loop->busy_since != 0.0 && clock_now() - loop->busy_since >= CANCEL_AFTER_S;
    if (due) {
        tell_hook(loop, FB_LOOP_CANCEL_DECIDED);
        cancel_raise(&loop->cancel);
    }
    pthread_mutex_unlock(&loop->lock);
    return due;
}

void loop_set_hook(fb_loop *loop, fb_loop_hook hook, void *user)
{
    pthread_mutex_lock(&loop->lock);
    loop->hook = hook;
    loop->hook_user = user;
    pthread_mutex_unlock(&loop->lock);
}

/* A dropped command counts as done: the UI, which shows what the queued ones ask for until
 * they are done, then shows the model's real state again. */
static void enqueue(fb_loop *loop, queued q, bool made)
{
    pthread_mutex_lock(&loop->lock);
    if (!made || loop->queue_count == QUEUE) {
        loop->commands_done++;
        fb_message dropped = {true, false, loop->commands_done, ""};
        snprintf(dropped.text, sizeof dropped.text,
                 "too many commands queued; this one was dropped");
        push_message(loop, &dropped);
        loop->status.commands_done = loop->commands_done;
        loop->status.version++;
        wake_ui(loop);
        free(q.line);
        if (q.scene)
            script_free(q.scene);
        free(q.scene);
        free(q.remove_path);
        free_chart(q.chart);
    } else {
        loop->queue[(loop->queue_head + loop->queue_count++) % QUEUE] = q;
        pthread_cond_signal(&loop->wake);
    }
    pthread_mutex_unlock(&loop->lock);
}

void loop_submit(fb_loop *loop, const char *line, bool interactive)
{
    queued q = {strdup(line), interactive, NULL, false, false, NULL, NULL};
    enqueue(loop, q, q.line != NULL);
}

void loop_submit_chart(fb_loop *loop, const char *line, fb_chart *chart)
{
    queued q = {strdup(line), true, NULL, false, false, NULL, chart};
    enqueue(loop, q, q.line != NULL);
}

void loop_play(fb_loop *loop, fb_script *scene, const char *restored_path, bool keep_settings)
{
    queued q = {NULL,
                true,
                malloc(sizeof *scene),
                restored_path != NULL,
                keep_settings,
                restored_path ? strdup(restored_path) : NULL,
                NULL};
    bool made = q.scene && (!restored_path || q.remove_path);
    if (q.scene)
        *q.scene = *scene;
    else
        script_free(scene);
    script_init(scene);
    enqueue(loop, q, made);
}

void loop_remove_autosave(const char *path)
{
    char lock[1100];
    snprintf(lock, sizeof lock, "%.1024s", path);
    char *dot = strrchr(lock, '.');
    if (dot && strcmp(dot, ".scene") == 0)
        snprintf(dot, sizeof lock - (size_t)(dot - lock), ".lock");
    unlink(path);
    if (strcmp(lock, path) != 0)
        unlink(lock);
}

/* Sets what the UI controls of the pacing (NULL: leave as is); the loop re-anchors. */
static void set_pacing(fb_loop *loop, const bool *paused, const double *speed)
{
    pthread_mutex_lock(&loop->lock);
    if (paused)
        loop->paused = *paused;
    if (speed)
        loop->speed = *speed;
    loop->pacing_changed = true;
    pthread_cond_signal(&loop->wake);
    pthread_mutex_unlock(&loop->lock);
}

void loop_set_paused(fb_loop *loop, bool paused)
{
    set_pacing(loop, &paused, NULL);
}

void loop_set_speed(fb_loop *loop, double speed)
{
    set_pacing(loop, NULL, &speed);
}

int loop_wake_fd(const fb_loop *loop)
{
    return loop->pipe_fd[0];
}

void loop_drain_wakeups(fb_loop *loop)
{
    char buf[256];
    pthread_mutex_lock(&loop->lock);
    loop->wake_pending = false;
    while (read(loop->pipe_fd[0], buf, sizeof buf) > 0)
        ;
    pthread_mutex_unlock(&loop->lock);
}

int loop_read_samples(fb_loop *loop, uint64_t *cursor, fb_sample *out, int max)
{
    pthread_mutex_lock(&loop->lock);
    if (loop->ring_written - *cursor > RING)
        *cursor = loop->ring_written - RING;
    int n = 0;
    while (*cursor < loop->ring_written && n < max)
        out[n++] = loop->ring[(*cursor)++ % RING];
    pthread_mutex_unlock(&loop->lock);
    return n;
}

void loop_status(fb_loop *loop, fb_status *out)
{
    pthread_mutex_lock(&loop->lock);
    *out = loop->status;
    pthread_mutex_unlock(&loop->lock);
}

int loop_take_messages(fb_loop *loop, fb_message *out, int max)
{
    pthread_mutex_lock(&loop->lock);
    int n = 0;
    while (loop->message_count > 0 && n < max) {
        out[n++] = loop->messages[loop->message_head];
        loop->message_head = (loop->message_head + 1) % MESSAGES;
        loop->message_count--;
    }
    pthread_mutex_unlock(&loop->lock);
    return n;
}
