/* session.h - one workbench session: settings, the simulation, the `at` schedule, the record that
 * `save` writes, outputs and expectations. Every front end drives the model through this. */
#ifndef FINGERBENCH_SESSION_H
#define FINGERBENCH_SESSION_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/error.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/interpreter/script.h"
#include "fingerbench/lang/outputs/trace_file.h"
#include "fingerbench/model/materials.h"
#include "fingerbench/model/sim.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct fb_session fb_session;

/* Long what-if work detached from its session (job.h), and the front end's taker of it: the
 * session keeps the runner, job.h says what it is given. */
typedef struct fb_job fb_job;
typedef int (*fb_job_runner)(void *user, fb_job *job, fb_error *err);

/* Where a line came from, for messages: "scenes/x.scene:12:7: ..." or "command line: ...". */
typedef struct fb_source {
    const char *name; /* a path, or "command line" */
    int line;         /* 0 when there is no line number */
    const char *dir;  /* folder that relative paths on this line start from; NULL: "." */
    bool interactive; /* typed or keyed by a user now (a live change), not read from a scene */
    /* The folder of the scene file this line came from: what it writes is confined there (and
     * to --allow-write ones); FB_WRITES_NONE (""): it writes nothing (an autosave). NULL: typed
     * or -c, the user's own. */
    const char *write_root;
} fb_source;

typedef enum fb_output_kind {
    FB_OUTPUT_INFO,    /* results, tables, help */
    FB_OUTPUT_FAILURE, /* a failed expectation */
    FB_OUTPUT_RESULT,  /* what a what-if command found (solve, sweep rows): kept by --quiet */
    FB_OUTPUT_WARNING  /* the model went where it should not (past tmax): kept by --quiet */
} fb_output_kind;

/* Receives every line the session prints. */
typedef void (*fb_print_fn)(void *user, fb_output_kind kind, const char *line);

fb_session *session_create(fb_error *err);
void session_destroy(fb_session *s);

void session_set_output(fb_session *s, fb_print_fn print, void *user);

/* Long work (runs, sweeps, include expansion) stops within a few milliseconds of `flag` being
 * raised, with an error; NULL: never. The caller owns the flag, raises and clears it. */
void session_set_cancel(fb_session *s, fb_cancel_flag *flag);
fb_cancel_flag *session_cancel_flag(const fb_session *s);

/* --allow-write DIR: lines from scene files may also write inside DIR (it must exist). */
int session_allow_write(fb_session *s, const char *dir, fb_error *err);

/* --max-lines: scenes run later may expand to at most `lines` lines (0: FB_SCRIPT_MAX_LINES). */
void session_set_line_budget(fb_session *s, long lines);

/* --csv-max: a run whose CSV would grow past `bytes` is refused before it starts (0: the
 * default, FB_CSV_BUDGET_BYTES), and one that gets there all the same (the rate raised by an
 * `at` line) stops at the last row that fits. */
#define FB_CSV_BUDGET_BYTES 1e9
void session_set_csv_budget(fb_session *s, double bytes);

/* The session checks every path but writes no file (for fuzzing). */
void session_set_no_writes(fb_session *s, bool no_writes);

/* A sweep's table and a solve's answer begin with what each of their runs runs ("45 s; power
 * 3.4 W/cm, off at 20 s"): the workbench's, where the scene has moved on since it was loaded. */
void session_set_rerun_headers(fb_session *s, bool on);

/* Every sweep the session runs from now on runs only shard k of n of its cases (shard.h; n = 0:
 * all of them). */
void session_set_shard(fb_session *s, int k, int n);

/* Standard output is a screen (the workbench): `csv -` is refused, `quit` told of the q key. */
void session_set_screen_output(fb_session *s, bool screen);

/* Runs stop with an error once model time would pass `seconds` (0: no limit; for fuzzing). */
void session_set_time_budget(fb_session *s, double seconds);
/* The flag is raised: a failure just returned was the cancel. */
bool session_cancelled(const fb_session *s);

/* The room for a ghost's or a pin's label, with its NUL. */
enum { FB_LABEL_LEN = 32 };
/* The most traces the workbench pins at once: a macro, so `pin`'s summary and help, and the
 * key's note, print the number it keeps. */
#define FB_PINS_MAX 4
/* The most bytes of `at` lines a session schedules between restarts (its record keeps them). */
enum { FB_AGENDA_MAX_BYTES = 32 * 1024 * 1024 };

/* A front end's own part of a command (commands.h: the entry's `front`), run after the
 * language has checked and carried out its part; a failure fails the line. The hook is called
 * on the thread that runs the session: one that owns a screen hands the words over to it. */
typedef int (*fb_front_fn)(void *user, const fb_words *w, fb_error *err);
void session_set_front_hook(fb_session *s, int front_id, fb_front_fn fn, void *user);
/* Whether a front end acts on the command (then the language does not say what it would do). */
bool session_front_acts(const fb_session *s, int front_id);

/* Writes a text into out as snprintf does (lines joined by '\n'); returns the length needed. */
typedef int (*fb_text_fn)(char *out, size_t len);

/* What the language asks of a front end's view: the view's state is the front end's (the
 * workbench's screen), the session keeps only these hooks. Any of them may be NULL. */
struct fb_chart;
typedef struct fb_view_hooks {
    void *user;
    /* Takes the trace of `ghost FILE [LABEL]` over (trace_free it) to show beside the run;
     * without it, `ghost` only reads and checks the file. */
    void (*take_ghost)(void *user, const char *label, fb_trace *trace);
    /* The chart shown while the command now running was typed (the workbench's plot), which
     * `export plot FILE` writes; NULL: none (a replay is drawn). The front end keeps it. */
    const struct fb_chart *(*shown)(void *user);
    /* The front end's keys, for `help keys` (the keys are the front end's, not the language's). */
    fb_text_fn keys;
} fb_view_hooks;
void session_set_view(fb_session *s, const fb_view_hooks *view);

/* The numbers of the last finished sweep (sweep_result.h), or NULL. */
struct fb_sweep_result;
const struct fb_sweep_result *session_last_sweep(const fb_session *s);

/* Runs one command line. On an error returns -1 with the message prefixed by the source and
 * column; nothing of the failed command is applied. */
int session_execute(fb_session *s, const char *line, const fb_source *where, fb_error *err);

/* Runs a scene file (relative includes resolve against its folder); stops at the first error. */
int session_run_file(fb_session *s, const char *path, fb_error *err);

/* Runs scene text held in memory (the embedded default scene, -c), named `name` in messages. */
int session_run_text(fb_session *s, const char *text, const char *name, fb_error *err);

/* Runs a loaded script to its end, carrying out each `run` at once. */
int session_play(fb_session *s, fb_script *script, fb_error *err);

/* Runs script lines until one asks to advance time: returns 1 with the model time it wants in
 * *run_to (the caller advances, paced or not), 0 at the end, -1 on an error. */
int session_script_step(fb_session *s, fb_script *script, double *run_to, fb_error *err);

/* Executes one line the way a script would: a `run` is not carried out but handed back, as in
 * session_script_step. Returns 1 with *run_to set, 0, or -1. */
int session_execute_deferred(fb_session *s, const char *line, const fb_source *where,
                             double *run_to, fb_error *err);

/* Called with every sample emitted (beside the CSV trace), for live displays. */
void session_set_sample_observer(fb_session *s, fb_sample_sink observer, void *user);

/* Advances model time to t (>= now), running `at` commands on the way. Front ends that slice
 * time (the workbench) call this with grid times. */
int session_run_to(fb_session *s, double t, fb_error *err);

/* Back to the built-in defaults, as a new session starts: settings, materials, schedule,
 * record and kept values; t = 0. Outputs (the CSV, the print function) stay. */
int session_restart(fb_session *s, fb_error *err);

/* The settings a user changed live (typed or keyed, in the settings or during the run), as
 * command lines in order, for the scene again with them: not the inputs (the scene's play),
 * nor `initial` or a typed `at` line. The caller frees it; NULL when out of memory. */
char *session_live_settings(const fb_session *s);

/* Emits the last grid sample and closes the trace; call once when a front end is done. */
int session_finish(fb_session *s, fb_error *err);

/* Opens (or with NULL closes) the CSV trace, replacing a file there (as --csv may); "-" is
 * standard output. */
int session_open_csv(fb_session *s, const char *path, fb_error *err);

/* The text `save` would write now; the caller frees it (NULL: out of memory). */
char *session_scene_text(const fb_session *s);

/* Writes the scene that reproduces the current run (see save in the README). */
int session_save(fb_session *s, const char *path, bool overwrite, fb_error *err);

/* Writes the same scene atomically, replacing the file, without clearing the unsaved mark:
 * the workbench keeps one after every live change, so a killed session loses nothing. */
int session_autosave(fb_session *s, const char *path, fb_error *err);

/* Prints the run summary through the output function. */
void session_print_summary(fb_session *s);
/* One warning line if the run's muscle passed its tmax: when first, and its peak. */
void session_warn_hot(fb_session *s);

/* The run summary over every sample up to now, the one at the present time included (it is
 * emitted only with the next advance); the caller frees it with summary_free. -1: no memory. */
int session_summary(const fb_session *s, fb_summary *out);

int session_expect_failures(const fb_session *s);
/* Expectations checked since the start (or the last reset), passed or failed. */
int session_expect_count(const fb_session *s);
/* Whether the model has run since the start (or the last reset). */
bool session_has_run(const fb_session *s);
bool session_has_unsaved_changes(const fb_session *s);
/* A restored run is a live change again: nothing of it is saved but the autosave it came from,
 * and its settings are the user's, which a rerun keeps (session_live_settings). */
void session_mark_live(fb_session *s);

/* Read-only views for front ends. */
const fb_sim *session_sim(const fb_session *s);
const fb_config *session_config(const fb_session *s);
const fb_material_table *session_materials(const fb_session *s);

#endif
