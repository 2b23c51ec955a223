/* sweep: one run per value (and per material) of the current run's recipe, a table row each.
 * A case is a rerun (rerun.h) with the swept settings, so a row equals a direct run. */
#include "cmd_sweep.h"

#include "fingerbench/params.h"
#include "fingerbench/rerun.h"
#include "fingerbench/strutil.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { MAX_CASES = 10000, MAX_SWEEP_MATERIALS = 16 };

typedef struct sweep_plan {
    fb_knob knob;
    double from, step;
    int count;
    char materials[MAX_SWEEP_MATERIALS][FB_MATERIAL_NAME_LEN];
    int material_count;
    double duration;
} sweep_plan;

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

static int parse_plan(fb_session *s, fb_call *c, sweep_plan *plan, fb_error *err)
{
    memset(plan, 0, sizeof *plan);
    plan->duration = 45.0;
    if (call_need(c, 1, "a parameter to sweep", err))
        return -1;
    c->bad_word = 1;
    if (knob_find(c->words->word[1], &plan->knob, err)) {
        fb_error_prefix(err, "sweep: ");
        return -1;
    }
    const fb_knob *p = &plan->knob;
    double to = 0.0;
    int i = 2;
    if (call_value_in(c, &i, p->dim, p->min_si, p->max_si, "from", &plan->from, err) ||
        call_value_in(c, &i, p->dim, p->min_si, p->max_si, "to", &to, err))
        return -1;
    if (call_need(c, i, "`step S`", err) || strcmp(c->words->word[i], "step") != 0) {
        c->bad_word = i < c->words->count ? i : c->words->count - 1;
        return fb_fail(err, "sweep: expected `step S` after the range");
    }
    i++;
    int step_at = i;
    if (call_value(c, &i, p->dim, &plan->step, err))
        return -1;
    double span = (to - plan->from) / plan->step;
    c->bad_word = step_at;
    if (!(plan->step > 0.0) || !(span >= -1e-9) || span > MAX_CASES)
        return fb_fail(err, "sweep: the step must be > 0 and give at most %d values", MAX_CASES);
    plan->count = (int)floor(span + 1e-9) + 1;
    while (i < c->words->count) {
        const char *key = c->words->word[i++];
        if (call_need(c, i, "a value after it", err))
            return -1;
        if (strcmp(key, "material") == 0) {
            if (parse_materials(s, c, i++, plan, err))
                return -1;
        } else if (strcmp(key, "run") == 0) {
            if (call_value_in(c, &i, FB_DIM_TIME, 1e-3, 1e5, "the run", &plan->duration, err))
                return -1;
        } else {
            c->bad_word = i - 1;
            return fb_fail(err, "sweep: expected `material a,b` or `run T`, got '%s'", key);
        }
    }
    if ((long)plan->count * (plan->material_count ? plan->material_count : 1) > MAX_CASES) {
        c->bad_word = 1;
        return fb_fail(err, "sweep: more than %d cases", MAX_CASES);
    }
    return 0;
}

typedef struct sweep_row {
    double value, k1;
    double q_peak[3];
    double defl_peak;
} sweep_row;

static int run_case(const fb_session *s, const sweep_plan *plan, const char *material, double value,
                    sweep_row *row, fb_error *err)
{
    char overrides[256] = "";
    knob_line(&plan->knob, value, overrides, sizeof overrides);
    if (material)
        snprintf(overrides + strlen(overrides), sizeof overrides - strlen(overrides),
                 "material %s\n", material);
    fb_rerun how = {overrides, plan->duration, NULL, NULL};
    fb_session *child = session_rerun(s, &how, err);
    if (!child)
        return -1;
    fb_summary sum;
    int rc = session_summary(child, &sum) ? fb_fail(err, "sweep: out of memory") : 0;
    if (rc == 0) {
        row->value = value;
        config_joint_stiffness(session_config(child), 0, &row->k1, NULL);
        memcpy(row->q_peak, sum.q_peak, sizeof row->q_peak);
        row->defl_peak = sum.defl_peak;
        summary_free(&sum);
    }
    session_destroy(child);
    return rc;
}

typedef struct sweep_job {
    const fb_session *s;
    const sweep_plan *plan;
    sweep_row *rows;
    int *failed; /* per case: 0, or 1 with its message in errors */
    fb_error *errors;
    int count, next, stop;
    pthread_mutex_t lock;
} sweep_job;

static const char *case_material(const sweep_plan *plan, int i)
{
    return plan->material_count ? plan->materials[i / plan->count] : NULL;
}

static double case_value(const sweep_plan *plan, int i)
{
    return plan->from + (i % plan->count) * plan->step;
}

/* Each worker takes the next case; every case is its own session, so threads share no GSL
 * object and nothing else but this job's counter. */
static void *sweep_worker(void *arg)
{
    sweep_job *job = arg;
    for (;;) {
        pthread_mutex_lock(&job->lock);
        int i = job->stop ? job->count : job->next++;
        pthread_mutex_unlock(&job->lock);
        if (i >= job->count)
            return NULL;
        if (run_case(job->s, job->plan, case_material(job->plan, i), case_value(job->plan, i),
                     &job->rows[i], &job->errors[i])) {
            job->failed[i] = 1;
            pthread_mutex_lock(&job->lock);
            job->stop = 1;
            pthread_mutex_unlock(&job->lock);
        }
    }
}

static int thread_count(const fb_session *s, int cases)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    int n = session_config(s)->sweep_threads > 0 ? (int)session_config(s)->sweep_threads
                                                 : (int)(cores > 0 ? cores : 1);
    return n < cases ? n : cases;
}

static int run_all(const fb_session *s, sweep_job *job, fb_error *err)
{
    enum { MAX_THREADS = 256 };
    pthread_t threads[MAX_THREADS];
    int n = thread_count(s, job->count), started = 0;
    for (; started < n && started < MAX_THREADS; started++)
        if (pthread_create(&threads[started], NULL, sweep_worker, job) != 0)
            break;
    if (started == 0)
        sweep_worker(job);
    for (int i = 0; i < started; i++)
        pthread_join(threads[i], NULL);
    for (int i = 0; i < job->count; i++)
        if (job->failed[i]) {
            const fb_knob *p = &job->plan->knob;
            *err = job->errors[i];
            fb_error_prefix(err, "sweep case %s = %g %s: ", p->name,
                            case_value(job->plan, i) / unit_display_scale(p->dim),
                            unit_display(p->dim));
            return -1;
        }
    return 0;
}

static void print_rows(fb_session *s, const sweep_plan *plan, const sweep_row *rows, int count)
{
    double scale = unit_display_scale(plan->knob.dim);
    session_printf(s, "%-8s %10s %12s %10s %10s %10s %10s", "material", plan->knob.name,
                   "k1 N m/deg", "peak q1", "peak q2", "peak q3", "defl mm");
    for (int i = 0; i < count; i++) {
        const char *material = case_material(plan, i);
        session_printf(s, "%-8s %10.5g %12.4e %10.5f %10.5f %10.5f %10.5f",
                       material ? material : session_config(s)->material.name,
                       rows[i].value / scale, rows[i].k1 * M_PI / 180.0, rows[i].q_peak[0],
                       rows[i].q_peak[1], rows[i].q_peak[2], rows[i].defl_peak);
    }
}

int cmd_sweep(fb_session *s, fb_call *c, fb_error *err)
{
    sweep_plan plan;
    if (parse_plan(s, c, &plan, err))
        return -1;
    int count = plan.count * (plan.material_count ? plan.material_count : 1);
    sweep_job job = {s,
                     &plan,
                     calloc((size_t)count, sizeof(sweep_row)),
                     calloc((size_t)count, sizeof(int)),
                     calloc((size_t)count, sizeof(fb_error)),
                     count,
                     0,
                     0,
                     PTHREAD_MUTEX_INITIALIZER};
    int rc = -1;
    if (!job.rows || !job.failed || !job.errors)
        fb_fail(err, "sweep: out of memory for %d cases", count);
    else if ((rc = run_all(s, &job, err)) == 0)
        print_rows(s, &plan, job.rows, count);
    free(job.rows);
    free(job.failed);
    free(job.errors);
    return rc;
}
