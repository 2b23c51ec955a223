/* sweep: one rerun (rerun.h) per case, a row each, so a row equals a direct run. Cases are
 * materials x first axis x second axis, in that order. Worker threads take cases in order
 * while the calling thread writes the rows in case order as they complete; a worker never
 * runs more than a window ahead of the rows written, so memory is bounded whatever the count.
 * The work reads only a copy of the scene, so it can run beside a live model (job.h). */
#define _GNU_SOURCE /* sched_getaffinity */
#include "cmd_sweep.h"

#include "fingerbench/base/clock.h"
#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/outfile.h"
#include "fingerbench/lang/rerun.h"
#include "fingerbench/lang/shard.h"
#include "fingerbench/lang/sweep_result.h"
#include "job_internal.h"
#include "quantity.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static const char CSV_HINT[] = "`csv! PATH` replaces it";

enum {
    MAX_SWEEP_MATERIALS = SWEEP_MAX_MATERIALS,
    MAX_COLUMNS = SWEEP_MAX_COLUMNS,
    MAX_THREADS = 256,
    CELL = 32
};
static const double MAX_CASES = 1e9;
/* Each thread's case replays the scene in a session of its own, which holds about this many
 * copies of its text (lines, agenda, record): together they stay within SCENES_BYTES, so a
 * scene of many `at` lines cannot multiply itself by `set threads 256`. */
static const double CASE_COPIES = 4.0, SCENES_BYTES = 256.0 * 1024 * 1024;
static const double PROGRESS_EVERY_S = 0.25;

typedef struct axis {
    fb_knob knob;
    double from, step;
    long count;
} axis;

typedef struct sweep_plan {
    axis axes[2];
    int axis_count;
    char materials[MAX_SWEEP_MATERIALS][FB_MATERIAL_NAME_LEN];
    int material_count;
    char current_material[FB_MATERIAL_NAME_LEN];
    double duration;
    fb_measure columns[MAX_COLUMNS];
    int column_count;
    fb_outpath csv; /* path "" for none; with the shard suffix */
    bool csv_replace;
    int threads; /* 0: as many as this process may use */
    int shard_k, shard_n;
    long first, end, total; /* the cases this run does, of all */
    uint64_t id;            /* of the sweep: its words and its scene */
    char ran[320];          /* what each case runs, for the header; "" for none */
} sweep_plan;

/* ---- parsing ---- */

static int parse_materials(fb_session *s, fb_call *c, int i, sweep_plan *plan, fb_error *err)
{
    char list[FB_MAX_LINE];
    snprintf(list, sizeof list, "%s", c->words->word[i]);
    c->bad_word = i;
    for (char *save = NULL, *name = strtok_r(list, ",", &save); name;
         name = strtok_r(NULL, ",", &save)) {
        if (plan->material_count == MAX_SWEEP_MATERIALS)
            return fb_fail(err, "sweep: at most %d materials", MAX_SWEEP_MATERIALS);
        if (!materials_find(&s->materials, name))
            return fb_fail(err, "sweep: no material '%s'", name);
        snprintf(plan->materials[plan->material_count++], FB_MATERIAL_NAME_LEN, "%s", name);
    }
    return 0;
}

static int parse_columns(fb_call *c, int i, sweep_plan *plan, fb_error *err)
{
    c->bad_word = i;
    if (measure_parse_list(c->words->word[i], plan->columns, MAX_COLUMNS, &plan->column_count,
                           err) == 0)
        return 0;
    fb_error_prefix(err, "sweep columns: ");
    return -1;
}

/* NAME FROM TO step S, at words[*i]. */
static int parse_axis(fb_call *c, int *i, axis *a, fb_error *err)
{
    if (call_need(c, *i, "a parameter to sweep", err))
        return -1;
    c->bad_word = *i;
    if (knob_find(c->words->word[(*i)++], &a->knob, err)) {
        fb_error_prefix(err, "sweep: ");
        return -1;
    }
    const fb_knob *k = &a->knob;
    double to = 0.0;
    if (call_knob_value(c, i, k, "from", &a->from, err) || call_knob_value(c, i, k, "to", &to, err))
        return -1;
    if (call_need(c, *i, "`step S`", err) || strcmp(c->words->word[*i], "step") != 0) {
        c->bad_word = *i < c->words->count ? *i : c->words->count - 1;
        return fb_fail(err, "sweep: expected `step S` after the range");
    }
    int step_at = ++*i;
    if (call_value(c, i, k->dim, &a->step, err))
        return -1;
    double span = (to - a->from) / a->step;
    c->bad_word = step_at;
    if (!(a->step > 0.0) || !(span >= -1e-9) || span > MAX_CASES)
        return fb_fail(err, "sweep: the step must be > 0 and give at most %.0f values", MAX_CASES);
    a->count = (long)floor(span + 1e-9) + 1;
    return 0;
}

/* `x NAME ..`: another parameter than the first axis's (the one would override the other). */
static int parse_second_axis(fb_call *c, int *i, sweep_plan *plan, fb_error *err)
{
    int name_at = *i;
    axis *second = &plan->axes[1];
    if (parse_axis(c, i, second, err))
        return -1;
    const fb_knob *first = &plan->axes[0].knob;
    if (second->knob.kind == first->kind && second->knob.param == first->param) {
        c->bad_word = name_at;
        return fb_fail(err, "sweep: %s is on both axes; `x` takes another parameter",
                       second->knob.name);
    }
    plan->axis_count = 2;
    return 0;
}

/* `csv PATH` (or `csv! PATH`, which may replace a file): where the scene may write (confine.c);
 * a session that writes no files (a probe, a fuzzer) checks it and writes none. */
static int parse_csv(fb_session *s, fb_call *c, int i, sweep_plan *plan, fb_error *err)
{
    c->bad_word = i;
    plan->csv_replace = strcmp(c->words->word[i - 1], "csv!") == 0;
    plan->csv.path[0] = '\0';
    int may = session_output_path(s, c, "sweep csv", c->words->word[i], &plan->csv, err);
    if (may < 0)
        return -1;
    if (may > 0)
        plan->csv.path[0] = '\0';
    else if (strcmp(plan->csv.path, "-") == 0)
        return fb_fail(err, "sweep: the table is the output already; `csv` takes a file name");
    return 0;
}

static int parse_option(fb_session *s, fb_call *c, int *i, sweep_plan *plan, fb_error *err)
{
    const char *key = c->words->word[(*i)++];
    if (call_need(c, *i, "a value after it", err))
        return -1;
    if (strcmp(key, "x") == 0 && plan->axis_count == 1)
        return parse_second_axis(c, i, plan, err);
    if (strcmp(key, "material") == 0)
        return call_list(c, *i, "materials", err) || parse_materials(s, c, (*i)++, plan, err);
    if (strcmp(key, "columns") == 0)
        return call_list(c, *i, "columns", err) || parse_columns(c, (*i)++, plan, err);
    if (strcmp(key, "run") == 0)
        return call_value_in(c, i, FB_DIM_TIME, 1e-3, FB_MAX_RUN_S, "the run", &plan->duration,
                             err);
    if (strcmp(key, "csv") == 0 || strcmp(key, "csv!") == 0)
        return parse_csv(s, c, (*i)++, plan, err);
    c->bad_word = *i - 1;
    return fb_fail(err,
                   "sweep: expected `x NAME FROM TO step S`, `material a,b`, `run T`, "
                   "`columns c1,c2` or `csv PATH` (`csv! PATH` replaces), got '%s'",
                   key);
}

static void default_columns(sweep_plan *plan)
{
    static const char *const NAMES[] = {"k1", "peak_q1", "peak_q2", "peak_q3", "peak_defl"};
    plan->column_count = 5;
    for (int i = 0; i < 5; i++)
        measure_parse_name(NAMES[i], &plan->columns[i], NULL);
}

static int parse_plan(fb_session *s, fb_call *c, sweep_plan *plan, fb_error *err)
{
    memset(plan, 0, sizeof *plan); /* duration 0: the planned run (rerun.h) */
    default_columns(plan);
    snprintf(plan->current_material, sizeof plan->current_material, "%s",
             session_config(s)->material.name);
    int i = 1;
    if (parse_axis(c, &i, &plan->axes[0], err))
        return -1;
    plan->axis_count = 1;
    while (i < c->words->count)
        if (parse_option(s, c, &i, plan, err))
            return -1;
    double total = (double)plan->axes[0].count * (plan->material_count ? plan->material_count : 1);
    if (plan->axis_count == 2)
        total *= (double)plan->axes[1].count;
    if (total > MAX_CASES) {
        c->bad_word = 1;
        return fb_fail(err, "sweep: %.0f cases, more than the %.0f allowed", total, MAX_CASES);
    }
    plan->total = (long)total;
    plan->threads = (int)session_config(s)->sweep_threads;
    plan->shard_k = s->shard_index;
    plan->shard_n = s->shard_count > 0 ? s->shard_count : 1;
    shard_range(plan->total, plan->shard_k, plan->shard_n, &plan->first, &plan->end);
    char suffix[32];
    snprintf(suffix, sizeof suffix, ".%d-of-%d", plan->shard_k, plan->shard_n);
    if (plan->csv.path[0] && s->shard_count > 0 && outpath_swap_suffix(&plan->csv, "", suffix))
        return fb_fail(err, "sweep csv %s: the path is too long", plan->csv.path);
    int exists = plan->csv.path[0] ? outfile_check("sweep csv", &plan->csv, NULL, err) : 0;
    if (exists < 0)
        return -1;
    if (exists && !plan->csv_replace) {
        c->bad_word = c->words->count - 1;
        return fb_fail(err, "sweep csv %s: the file exists (%s)", plan->csv.path, CSV_HINT);
    }
    char words[FB_MAX_LINE];
    lexer_join(c->words, 0, words, sizeof words);
    plan->id = fnv1a(words, strlen(words), 14695981039346656037ULL);
    return 0;
}

/* ---- cases and cells ---- */

static void case_settings(const sweep_plan *plan, long index, double value[2],
                          const char **material)
{
    long rest = index;
    for (int a = plan->axis_count - 1; a >= 0; a--) {
        value[a] = plan->axes[a].from + (double)(rest % plan->axes[a].count) * plan->axes[a].step;
        rest /= plan->axes[a].count;
    }
    *material = plan->material_count ? plan->materials[rest] : plan->current_material;
}

typedef struct row {
    long index;
    bool done, failed;
    double values[MAX_COLUMNS];
    fb_error err;
} row;

static void run_case(const fb_scene_copy *scene, const sweep_plan *plan, fb_cancel_flag *cancel,
                     row *r)
{
    char overrides[512] = "", held[512] = "";
    double value[2];
    const char *material = NULL;
    case_settings(plan, r->index, value, &material);
    for (int a = 0; a < plan->axis_count; a++) {
        const fb_knob *k = &plan->axes[a].knob;
        knob_line(k, value[a], knob_is_held(k) ? held : overrides, sizeof held);
    }
    if (plan->material_count)
        snprintf(held + strlen(held), sizeof held - strlen(held), "material %s\n", material);
    fb_rerun how = {overrides, 0.0, NULL, NULL, cancel, held};
    fb_session *child = scene_copy_rerun(scene, &how, &r->err);
    r->failed = !child;
    if (child && measure_eval_list(child, plan->columns, plan->column_count, r->values, &r->err))
        r->failed = true;
    session_destroy(child);
}

/* The number a cell shows, the same on screen and in the CSV. */
static void format_cell(double si, fb_dim dim, bool knob, char *out)
{
    double v = si / unit_display_scale(dim);
    static const fb_dim FIXED[] = {FB_DIM_ANGLE, FB_DIM_LENGTH, FB_DIM_TIME, FB_DIM_ANGVEL,
                                   FB_DIM_TEMP,  FB_DIM_POWER,  FB_DIM_FORCE};
    bool fixed = false;
    for (size_t i = 0; i < sizeof FIXED / sizeof FIXED[0]; i++)
        fixed |= dim == FIXED[i];
    if (isnan(si))
        snprintf(out, CELL, "nan");
    else
        snprintf(out, CELL, knob ? "%.10g" : fixed ? "%.5f" : "%.5g", v);
}

typedef struct table {
    int count;
    char names[MAX_COLUMNS + 3][64];
    int width[MAX_COLUMNS + 3];
} table;

static void table_layout(const sweep_plan *plan, table *t)
{
    t->count = 0;
    for (int a = 0; a < plan->axis_count; a++)
        unit_header(plan->axes[a].knob.name, plan->axes[a].knob.dim, t->names[t->count++], 64);
    snprintf(t->names[t->count++], 64, "material");
    for (int k = 0; k < plan->column_count; k++)
        measure_header(&plan->columns[k], t->names[t->count++], 64);
    for (int k = 0; k < t->count; k++) {
        int len = (int)strlen(t->names[k]);
        t->width[k] = len > 10 ? len : 10;
    }
}

/* The cells of a case, as text; the table line and the CSV line from them. */
static void row_lines(const sweep_plan *plan, const table *t, const row *r, char *screen, char *csv,
                      size_t len)
{
    char cells[MAX_COLUMNS + 3][CELL];
    double value[2];
    const char *material = NULL;
    case_settings(plan, r->index, value, &material);
    int n = 0;
    for (int a = 0; a < plan->axis_count; a++)
        format_cell(value[a], plan->axes[a].knob.dim, true, cells[n++]);
    snprintf(cells[n++], CELL, "%s", material);
    for (int k = 0; k < plan->column_count; k++)
        format_cell(r->values[k], plan->columns[k].dim, false, cells[n++]);
    size_t s = 0, c = 0;
    for (int k = 0; k < n; k++) {
        bool left = k == plan->axis_count;
        s += (size_t)snprintf(screen + s, len - s, left ? "%s%-*s" : "%s%*s", k ? " " : "",
                              t->width[k], cells[k]);
        c += (size_t)snprintf(csv + c, len - c, "%s%s", k ? "," : "", cells[k]);
        s = s < len ? s : len - 1;
        c = c < len ? c : len - 1;
    }
}

/* ---- the job: workers and the writer ---- */

typedef struct sweep_job {
    fb_job base;
    sweep_plan plan;
    fb_scene_copy *scene;
    table table;
    /* shared by the threads, under lock */
    pthread_mutex_t lock;
    pthread_cond_t row_done, room;
    row *window;
    long window_size, next, written;
    int busy;
    bool stop;
    fb_cancel_flag *cancel;
    fb_sweep_result *result; /* the writer's, then the session's (`plot sweep`) */
} sweep_job;

static void *sweep_worker(void *arg)
{
    sweep_job *job = arg;
    row *r = malloc(sizeof *r);
    pthread_mutex_lock(&job->lock);
    while (r) {
        while (!job->stop && job->next < job->plan.end &&
               job->next >= job->written + job->window_size)
            pthread_cond_wait(&job->room, &job->lock);
        if (job->stop || job->next >= job->plan.end)
            break;
        memset(r, 0, sizeof *r);
        r->index = job->next++;
        job->busy++;
        pthread_mutex_unlock(&job->lock);
        run_case(job->scene, &job->plan, job->cancel, r);
        pthread_mutex_lock(&job->lock);
        r->done = true;
        job->window[r->index % job->window_size] = *r;
        job->stop |= r->failed;
        job->busy--;
        pthread_cond_signal(&job->row_done);
    }
    if (!r)
        job->stop = true;
    pthread_cond_signal(&job->row_done);
    pthread_mutex_unlock(&job->lock);
    free(r);
    return NULL;
}

static int thread_count(int wanted, long cases, size_t scene_bytes)
{
    int n = wanted;
    cpu_set_t set;
    if (n <= 0 && sched_getaffinity(0, sizeof set, &set) == 0)
        n = CPU_COUNT(&set);
    if (n <= 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        n = cores > 0 ? (int)cores : 1;
    }
    n = n < MAX_THREADS ? n : MAX_THREADS;
    double room = SCENES_BYTES / (CASE_COPIES * (double)scene_bytes + 1.0);
    n = room < n ? (room >= 1.0 ? (int)room : 1) : n;
    return cases < n ? (int)(cases > 0 ? cases : 1) : n;
}

typedef struct writer {
    const fb_job_io *io;
    FILE *csv;
    fb_outfile file;
    int csv_errno;
    double started, reported;
} writer;

/* The numbers of a row, for the chart: kept up to SWEEP_KEPT_ROWS. */
static void keep_row(sweep_job *job, const row *r)
{
    double value[2] = {0.0, 0.0};
    const char *material = NULL;
    case_settings(&job->plan, r->index, value, &material);
    int m = 0;
    while (m < job->result->material_count - 1 && strcmp(job->result->materials[m], material))
        m++;
    if (sweep_result_add(job->result, value, m, r->values))
        job->result->total = -1; /* out of memory: no chart */
}

static void emit(sweep_job *job, writer *w, const row *r)
{
    char screen[2048], line[2048];
    row_lines(&job->plan, &job->table, r, screen, line, sizeof line);
    keep_row(job, r);
    if (w->io->print)
        w->io->print(w->io->print_user, FB_OUTPUT_RESULT, screen);
    if (w->csv && w->csv_errno == 0 &&
        (job->plan.shard_n > 1 ? fprintf(w->csv, "%ld,%s\n", r->index, line)
                               : fprintf(w->csv, "%s\n", line)) < 0)
        w->csv_errno = errno ? errno : EIO;
}

static void report_progress(sweep_job *job, writer *w, bool last)
{
    double now = clock_now();
    bool first = job->written == job->plan.first;
    if (!w->io->progress || (!last && !first && now - w->reported < PROGRESS_EVERY_S))
        return;
    w->reported = now;
    long done = job->written - job->plan.first, total = job->plan.end - job->plan.first;
    double left = done > 0 ? (now - w->started) * (double)(total - done) / (double)done : NAN;
    w->io->progress(w->io->progress_user, "sweep", done, total, last ? 0.0 : left);
}

/* Writes rows in case order as they complete, until all are written or the work stopped. */
static void write_rows(sweep_job *job, writer *w)
{
    pthread_mutex_lock(&job->lock);
    while (job->written < job->plan.end) {
        row *slot = &job->window[job->written % job->window_size];
        if (slot->done && slot->index == job->written && !slot->failed) {
            row r = *slot;
            slot->done = false;
            job->written++;
            pthread_cond_broadcast(&job->room);
            pthread_mutex_unlock(&job->lock);
            emit(job, w, &r);
            report_progress(job, w, false);
            pthread_mutex_lock(&job->lock);
            continue;
        }
        if (job->stop && job->busy == 0)
            break;
        if (cancel_raised(w->io->cancel)) {
            job->stop = true;
            pthread_cond_broadcast(&job->room);
        }
        struct timespec until = clock_deadline(0.05);
        pthread_cond_timedwait(&job->row_done, &job->lock, &until);
    }
    pthread_mutex_unlock(&job->lock);
    report_progress(job, w, true);
}

static int open_csv(sweep_job *job, writer *w, fb_error *err)
{
    const sweep_plan *plan = &job->plan;
    if (!plan->csv.path[0])
        return 0;
    int fd =
        outfile_create("sweep csv", &plan->csv, plan->csv_replace ? NULL : CSV_HINT, &w->file, err);
    w->csv = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!w->csv) {
        if (fd >= 0) {
            close(fd);
            outfile_discard(&w->file);
            fb_fail(err, "sweep csv %s: %s", plan->csv.path, strerror(errno));
        }
        return -1;
    }
    if (plan->shard_n > 1) {
        char first[256];
        shard_format_header(first, sizeof first, plan->shard_k, plan->shard_n, plan->first,
                            plan->end, plan->total, plan->id);
        fprintf(w->csv, "%s\ncase,", first);
    }
    for (int k = 0; k < job->table.count; k++)
        fprintf(w->csv, "%s%s", k ? "," : "", job->table.names[k]);
    fputc('\n', w->csv);
    return 0;
}

/* The rows so far are kept whatever happened: the file is renamed into place, unless there are
 * none and it would replace a file (a sweep that failed at once leaves that as it was). */
static int close_csv(const sweep_job *job, writer *w, fb_error *err)
{
    if (!w->csv)
        return 0;
    int e = w->csv_errno;
    if (job->written == job->plan.first && w->file.replaces) {
        fclose(w->csv);
        outfile_discard(&w->file);
        return 0;
    }
    if ((fflush(w->csv) != 0 || outfile_sync(fileno(w->csv)) != 0) && !e)
        e = errno;
    if (fclose(w->csv) != 0 && !e)
        e = errno;
    if (!e && outfile_commit(&w->file) != 0)
        e = errno;
    if (!e)
        return 0;
    outfile_discard(&w->file);
    return fb_fail(err, "sweep csv %s: %s; nothing was written", job->plan.csv.path, strerror(e));
}

static void print_header(sweep_job *job, const fb_job_io *io)
{
    char line[2048];
    size_t n = 0;
    for (int k = 0; k < job->table.count && n < sizeof line; k++) {
        bool left = k == job->plan.axis_count;
        n += (size_t)snprintf(line + n, sizeof line - n, left ? "%s%-*s" : "%s%*s", k ? " " : "",
                              job->table.width[k], job->table.names[k]);
    }
    char ran[sizeof job->plan.ran + 32];
    snprintf(ran, sizeof ran, "each case runs %s", job->plan.ran);
    if (io->print && job->plan.ran[0])
        io->print(io->print_user, FB_OUTPUT_RESULT, ran);
    if (io->print)
        io->print(io->print_user, FB_OUTPUT_RESULT, line);
}

/* Why the rows stopped short, if they did. */
static int outcome(sweep_job *job, bool cancelled, fb_error *err)
{
    const sweep_plan *plan = &job->plan;
    long done = job->written - plan->first, total = plan->end - plan->first;
    char kept[1300] = "";
    if (plan->csv.path[0] && done > 0)
        snprintf(kept, sizeof kept, " (in %.400s)", plan->csv.path);
    const row *failed = &job->window[job->written % job->window_size];
    if (job->written < plan->end && failed->done && failed->failed && !cancelled) {
        double value[2];
        const char *material;
        case_settings(plan, failed->index, value, &material);
        *err = failed->err;
        fb_error_prefix(err, "sweep case %ld (%s = %g %s, %s): ", failed->index,
                        plan->axes[0].knob.name,
                        value[0] / unit_display_scale(plan->axes[0].knob.dim),
                        unit_display(plan->axes[0].knob.dim), material);
        return -1;
    }
    if (job->written < plan->end)
        return fb_fail(err, "sweep %s: %ld of %ld cases done; their rows are kept%s",
                       cancelled ? "cancelled" : "stopped", done, total, kept);
    return 0;
}

static int sweep_run(fb_job *base, const fb_job_io *io, fb_error *err)
{
    sweep_job *job = (sweep_job *)base;
    int n = thread_count(job->plan.threads, job->plan.end - job->plan.first,
                         scene_copy_bytes(job->scene));
    job->window_size = 4L * n;
    job->window = calloc((size_t)job->window_size, sizeof *job->window);
    if (!job->window)
        return fb_fail(err, "sweep: out of memory");
    job->next = job->written = job->plan.first;
    job->cancel = io->cancel;
    writer w = {io, NULL, {-1, "", "", false}, 0, clock_now(), clock_now()};
    if (open_csv(job, &w, err))
        return -1;
    print_header(job, io);
    report_progress(job, &w, false);
    pthread_t threads[MAX_THREADS];
    int started = 0;
    for (; started < n; started++)
        if (pthread_create(&threads[started], NULL, sweep_worker, job) != 0)
            break;
    if (started == 0) {
        job->stop = true;
        fb_fail(err, "sweep: cannot start a thread");
    } else {
        write_rows(job, &w);
    }
    pthread_mutex_lock(&job->lock);
    job->stop = true;
    pthread_cond_broadcast(&job->room);
    pthread_mutex_unlock(&job->lock);
    for (int i = 0; i < started; i++)
        pthread_join(threads[i], NULL);
    bool cancelled = cancel_raised(io->cancel);
    int rc = started == 0 ? -1 : outcome(job, cancelled, err);
    fb_error close_err = {{0}, 0};
    if (close_csv(job, &w, &close_err) && rc == 0) {
        *err = close_err;
        rc = -1;
    }
    return rc;
}

/* The rows' numbers go to the session, for `plot sweep`. */
static int sweep_finish(fb_job *base, fb_session *s, fb_error *err)
{
    sweep_job *job = (sweep_job *)base;
    (void)err;
    if (job->result->total >= 0) {
        job->result->serial = s->last_sweep ? s->last_sweep->serial + 1 : 1;
        sweep_result_free(s->last_sweep);
        s->last_sweep = job->result;
        job->result = NULL;
    }
    return 0;
}

/* What the result names: the parameters, the materials and the columns of the table. */
static fb_sweep_result *result_for(const sweep_plan *plan)
{
    fb_sweep_result *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    r->axis_count = plan->axis_count;
    for (int a = 0; a < plan->axis_count; a++) {
        snprintf(r->axis_name[a], sizeof r->axis_name[a], "%s", plan->axes[a].knob.name);
        r->axis_dim[a] = plan->axes[a].knob.dim;
    }
    r->material_count = plan->material_count ? plan->material_count : 1;
    for (int m = 0; m < r->material_count; m++)
        snprintf(r->materials[m], sizeof r->materials[m], "%s",
                 plan->material_count ? plan->materials[m] : plan->current_material);
    r->column_count = plan->column_count;
    for (int k = 0; k < plan->column_count; k++) {
        snprintf(r->column_name[k], sizeof r->column_name[k], "%s", plan->columns[k].label);
        for (char *p = r->column_name[k]; *p; p++)
            *p = *p == ' ' ? '_' : *p;
        r->column_dim[k] = plan->columns[k].dim;
    }
    r->total = plan->end - plan->first;
    return r;
}

static void sweep_destroy(fb_job *base)
{
    sweep_job *job = (sweep_job *)base;
    sweep_result_free(job->result);
    scene_copy_free(job->scene);
    free(job->window);
    pthread_mutex_destroy(&job->lock);
    pthread_cond_destroy(&job->row_done);
    pthread_cond_destroy(&job->room);
    free(job);
}

int cmd_sweep(fb_session *s, fb_call *c, fb_error *err)
{
    sweep_job *job = calloc(1, sizeof *job);
    if (!job)
        return fb_fail(err, "sweep: out of memory");
    if (parse_plan(s, c, &job->plan, err)) {
        free(job);
        return -1;
    }
    job->base = (fb_job){"sweep", sweep_run, sweep_finish, sweep_destroy, {0}, ""};
    pthread_mutex_init(&job->lock, NULL);
    clock_cond_init(&job->row_done);
    clock_cond_init(&job->room);
    job->scene = scene_copy_make(s, job->plan.duration, err);
    if (!job->scene) {
        sweep_destroy(&job->base);
        return -1;
    }
    job->plan.id = scene_copy_hash(job->scene, job->plan.id);
    if (s->rerun_headers)
        scene_copy_describe(job->scene, job->plan.ran, sizeof job->plan.ran);
    job->result = result_for(&job->plan);
    if (!job->result) {
        sweep_destroy(&job->base);
        return fb_fail(err, "sweep: out of memory");
    }
    table_layout(&job->plan, &job->table);
    c->bad_word = 0;
    return session_start_job(s, &job->base, c, err);
}
