/* loop.h - the background stepping loop: a thread that owns the session, paces model time to
 * wall time, plays the scene, and hands samples, status and messages to the UI thread. */
#ifndef FINGERBENCH_TUI_LOOP_H
#define FINGERBENCH_TUI_LOOP_H

#include "fingerbench/lang/outputs/chart.h"
#include "fingerbench/lang/interpreter/script.h"
#include "fingerbench/lang/studies/spread_band.h"
#include "fingerbench/lang/outputs/sweep_result.h"
#include "fingerbench/lang/outputs/trace_file.h"
#include "fingerbench/model/config.h"
#include "fingerbench/model/materials.h"
#include "fingerbench/model/sample.h"

#include <stdbool.h>
#include <stdint.h>

typedef struct fb_loop fb_loop;

enum { FB_STATUS_TEXT = 160 };

/* A consistent copy of what the panes show, taken under the loop's lock. */
typedef struct fb_status {
    fb_config cfg;
    fb_sample now;
    double peak_q[3], peak_defl;
    double speed;
    bool paused, lagging, failed, unsaved;
    bool autosave_failed; /* the last autosave could not be written */
    bool power_mode;
    char input[FB_STATUS_TEXT];  /* the schedule, in words */
    char script[FB_STATUS_TEXT]; /* what the scene is doing, "" when it is done */
    double stiffness[3];         /* N m/rad */
    /* the material names, comma-separated, for m and completion */
    char materials[FB_MATERIAL_NAMES_LEN];
    char job[FB_STATUS_TEXT]; /* a sweep or solve in the background, its progress; "" */
    uint64_t version;         /* changes whenever anything here does */
    uint64_t commands_done;   /* commands from loop_submit run so far */
} fb_status;

typedef struct fb_message {
    bool error;
    bool ack;         /* the line of a live command that ran and said nothing: that it worked */
    uint64_t command; /* the number of the command it answers (as commands_done counts) */
    char text[512];
} fb_message;

/* Starts the thread on a new session and the given script (taken over). With an
 * `autosave_path`, the scene is written there after every live change; with a `csv_path`,
 * the trace is written there from t = 0, within `csv_max` bytes (--csv-max; 0: the default).
 * `allow_write` (NULL-terminated, or NULL) lists the --allow-write folders; the script's line
 * budget holds for the scenes the session itself plays too (a sweep's cases). */
fb_loop *loop_start(fb_script *script, const char *autosave_path, const char *const *allow_write,
                    const char *csv_path, double csv_max, fb_error *err);

/* Stops the thread. The autosave stays if there are unsaved live changes, else it goes.
 * Returns whether it stayed, written whole with them. */
bool loop_stop(fb_loop *loop);

/* Cancels the loop's work in progress if it has run for more than a moment (a long `run`,
 * `sweep` or scene line, or a slow slice); the loop then pauses and says what was kept.
 * Returns false, doing nothing, when the loop is idle or only at a quick slice. */
bool loop_cancel(fb_loop *loop);

/* For tests: the points where the UI's and the loop's threads meet, so a test can hold one
 * thread at such a point while the other goes on. The hook runs with the loop's lock held. */
typedef enum fb_loop_point {
    FB_LOOP_WORK_BEGUN,     /* on the loop thread: a command or a slice begins */
    FB_LOOP_CANCEL_DECIDED, /* in loop_cancel: the work is cancelled, the flag not yet raised */
} fb_loop_point;
typedef void (*fb_loop_hook)(void *user, fb_loop_point point);
void loop_set_hook(fb_loop *loop, fb_loop_hook hook, void *user);

/* Queues a command line; `interactive` marks a user's live change for the record. */
void loop_submit(fb_loop *loop, const char *line, bool interactive);

/* Queues `export plot FILE` with the chart the screen shows (taken over: freed after it ran). */
void loop_submit_chart(fb_loop *loop, const char *line, fb_chart *chart);

/* Queues a scene (taken over) to play from the built-in defaults at t = 0: live, or, with the
 * `restored_path` of an autosave, through at once, after which that autosave is removed. With
 * `keep_settings`, the settings changed live so far are applied again after the scene's own,
 * before its first `run` (session_live_settings). */
void loop_play(fb_loop *loop, fb_script *scene, const char *restored_path, bool keep_settings);

/* Removes an autosave scene and its lock file beside it. */
void loop_remove_autosave(const char *path);

void loop_set_paused(fb_loop *loop, bool paused);
void loop_set_speed(fb_loop *loop, double speed);

/* Readable when there is something new for the UI; drain it with loop_drain_wakeups. */
int loop_wake_fd(const fb_loop *loop);
void loop_drain_wakeups(fb_loop *loop);

/* Copies samples newer than *cursor (at most max) and moves the cursor on; if the UI fell
 * behind by more than the ring holds, the oldest are skipped. */
int loop_read_samples(fb_loop *loop, uint64_t *cursor, fb_sample *out, int max);

void loop_status(fb_loop *loop, fb_status *out);

/* A finished sweep's table (lines joined by newlines) for the pager, or NULL; the caller
 * frees it. */
char *loop_take_document(fb_loop *loop);

/* The numbers of a sweep finished since the last call (the caller frees them with
 * sweep_result_free), or NULL. */
fb_sweep_result *loop_take_sweep(fb_loop *loop);
/* Whether the spread band changed since the last call; *band the new one (the caller's to free)
 * or NULL for none any more. */
bool loop_take_band(fb_loop *loop, fb_spread_band **band);

/* The oldest view command (plot, theme, window, pin, unpin) a scene or an `at` ran, for the
 * UI to carry out as if typed (the caller frees it), or NULL. */
char *loop_take_view_line(fb_loop *loop);

/* A trace loaded by `ghost FILE [LABEL]` (taken over: trace_free it), or false. */
bool loop_take_ghost(fb_loop *loop, fb_trace *out, char *label, size_t len);

/* Takes the oldest queued output lines (at most max); returns how many. */
int loop_take_messages(fb_loop *loop, fb_message *out, int max);

#endif
