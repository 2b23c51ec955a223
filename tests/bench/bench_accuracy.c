/* bench_accuracy: how far the angles of a run are from the same run under rk8pd at rtol 1e-12.
 * First the default 45 s run at rtol 1e-3 .. 1e-10 for rkf45, rkck and rodas4, with the time
 * per run, so that the default tolerance is a measured choice; then, under the default
 * settings, the worst case over every shipped scene, the benchmark sweep's 1001 cases and the
 * property test's random parameter sets. Usage: bench_accuracy [REPEATS [SCENES_DIR]] */
#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/model/sim.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../random_cases.h"
#include "bench_util.h"

typedef struct trace {
    double (*q)[3];
    int n, cap;
} trace;

static void keep(const fb_sample *s, void *user)
{
    trace *t = user;
    if (t->n == t->cap) {
        t->cap = t->cap ? 2 * t->cap : 8192;
        t->q = realloc(t->q, sizeof t->q[0] * (size_t)t->cap);
        if (!t->q) {
            fprintf(stderr, "bench_accuracy: out of memory\n");
            exit(1);
        }
    }
    memcpy(t->q[t->n++], s->q_deg, sizeof t->q[0]);
}

/* The largest angle difference; infinite when the traces have different lengths. */
static double worst_difference(const trace *a, const trace *b)
{
    if (a->n != b->n)
        return INFINITY;
    double worst = 0.0;
    for (int i = 0; i < a->n; i++)
        for (int j = 0; j < 3; j++)
            worst = fmax(worst, fabs(a->q[i][j] - b->q[i][j]));
    return worst;
}

static void reference_solver(fb_config *c)
{
    c->stepper = FB_STEPPER_RK8PD;
    c->rtol = 1e-12;
    c->atol = 1e-14;
    c->max_steps_per_s = 1e9;
}

static void default_solver(fb_config *c)
{
    fb_config d;
    config_defaults(&d);
    c->stepper = d.stepper;
    c->rtol = d.rtol;
    c->atol = d.atol;
}

/* One sim run into `out`: the default scene, or a constant input for t_end seconds. Returns
 * the wall time, or -1 if the run stopped with an error. */
static double run_sim(const fb_config *cfg, trace *out, fb_sim_stats *stats, int constant,
                      fb_input_mode mode, double level, double t_end)
{
    fb_error err = {{0}, 0};
    out->n = 0;
    double t0 = bench_now();
    fb_sim *sim = sim_create(cfg, &err);
    if (!sim) {
        fprintf(stderr, "bench_accuracy: %s\n", err.msg);
        exit(1);
    }
    sim_set_sink(sim, keep, out);
    int rc = 0;
    if (constant) {
        fb_schedule in = schedule_constant(level);
        rc = sim_set_input(sim, mode, &in, &err) || sim_advance_to(sim, t_end, &err);
        sim_flush(sim);
    } else {
        bench_default_scene(sim, "bench_accuracy");
    }
    if (stats)
        *stats = sim_stats(sim);
    sim_destroy(sim);
    return rc ? -1.0 : bench_now() - t0;
}

static void tolerance_table(int repeats)
{
    static trace reference, trial;
    fb_config cfg;
    config_defaults(&cfg);
    fb_config ref = cfg;
    reference_solver(&ref);
    fb_sim_stats st;
    run_sim(&ref, &reference, &st, 0, FB_INPUT_POWER, 0, 0);
    printf("default 45 s run against rk8pd at rtol 1e-12 (%lu RHS evaluations)\n", st.rhs_evals);
    const fb_stepper steppers[] = {FB_STEPPER_RKF45, FB_STEPPER_RKCK, FB_STEPPER_RODAS4};
    for (int k = 0; k < 3; k++) {
        for (int e = 3; e <= 10; e++) {
            fb_config c = cfg;
            c.stepper = steppers[k];
            c.rtol = pow(10.0, -e);
            c.atol = 1e-10;
            double best = INFINITY;
            for (int r = 0; r < repeats; r++)
                best = fmin(best, run_sim(&c, &trial, &st, 0, FB_INPUT_POWER, 0, 0));
            printf("%-6s rtol 1e-%-2d  max angle error %9.2e deg  min time %6.3f ms  rhs %6lu  "
                   "steps %5lu\n",
                   config_stepper_name(c.stepper), e, worst_difference(&trial, &reference),
                   best * 1e3, st.rhs_evals, st.steps);
        }
    }
}

typedef struct worst_case {
    double error;
    char what[96];
    int cases, skipped;
} worst_case;

static void note(worst_case *w, double error, const char *what)
{
    w->cases++;
    if (error > w->error || w->cases == 1) {
        w->error = error;
        snprintf(w->what, sizeof w->what, "%.95s", what);
    }
}

static void discard(void *user, fb_output_kind kind, const char *line)
{
    (void)user;
    (void)kind;
    (void)line;
}

/* A scene through a session, every emitted sample kept; the reference first sets its solver. */
static int run_scene(const char *path, int reference, trace *out)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    if (!s)
        return -1;
    session_set_output(s, discard, NULL);
    out->n = 0;
    session_set_sample_observer(s, keep, out);
    const char *solver[] = {"set stepper rk8pd", "set rtol 1e-12", "set atol 1e-14"};
    fb_source where = {"bench", 0, NULL, false, NULL};
    int rc = 0;
    for (int i = 0; reference && i < 3 && !rc; i++)
        rc = session_execute(s, solver[i], &where, &err);
    rc = rc || session_run_file(s, path, &err) || session_finish(s, &err);
    if (rc)
        fprintf(stderr, "bench_accuracy: %s: %s\n", path, err.msg);
    session_destroy(s);
    return rc;
}

static int scene_name(const struct dirent *d)
{
    size_t n = strlen(d->d_name);
    return n > 6 && strcmp(d->d_name + n - 6, ".scene") == 0;
}

static void shipped_scenes(const char *dir, worst_case *w)
{
    static trace ref, run;
    struct dirent **names;
    int n = scandir(dir, &names, scene_name, alphasort);
    for (int i = 0; i < n; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]->d_name);
        if (run_scene(path, 1, &ref) || run_scene(path, 0, &run))
            w->skipped++;
        else
            note(w, worst_difference(&run, &ref), names[i]->d_name);
        free(names[i]);
    }
    if (n >= 0)
        free(names);
}

static void sweep_cases(worst_case *w)
{
    static trace ref, run;
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    fb_source where = {"bench", 0, NULL, false, NULL};
    for (size_t i = 0; i < BENCH_EXTRA_MATERIALS; i++)
        if (session_execute(s, bench_extra_materials[i], &where, &err)) {
            fprintf(stderr, "bench_accuracy: %s\n", err.msg);
            exit(1);
        }
    const char *names[] = {"abs", "nylon", "pla", "petg", "tpu", "m1",
                           "m2",  "m3",    "m4",  "m5",   "m6"};
    for (int m = 0; m < 11; m++)
        for (int k = 0; k <= 90; k++) {
            fb_config cfg = *session_config(s);
            cfg.material = *materials_find(session_materials(s), names[m]);
            for (int j = 0; j < 3; j++)
                cfg.thickness_m[j] = (0.30 + 0.01 * k) * 1e-3;
            fb_config ref_cfg = cfg;
            reference_solver(&ref_cfg);
            default_solver(&cfg);
            char what[96];
            snprintf(what, sizeof what, "%s %.2f mm", names[m], 0.30 + 0.01 * k);
            if (run_sim(&ref_cfg, &ref, NULL, 0, FB_INPUT_POWER, 0, 0) < 0 ||
                run_sim(&cfg, &run, NULL, 0, FB_INPUT_POWER, 0, 0) < 0)
                w->skipped++;
            else
                note(w, worst_difference(&run, &ref), what);
        }
    session_destroy(s);
}

/* The property test's cases (same generator and seed), 3 s each, under the default solver. */
static void property_cases(worst_case *w)
{
    static trace ref, run;
    unsigned long long rng = 20261212ULL;
    for (int k = 0; k < 60; k++) {
        fb_config cfg;
        random_config(&cfg, &rng, k);
        double level = uniform(&rng) * 10.0;
        fb_input_mode mode = k % 4 == 1 ? FB_INPUT_FORCE : FB_INPUT_POWER;
        fb_config ref_cfg = cfg;
        reference_solver(&ref_cfg);
        default_solver(&cfg);
        char what[96];
        snprintf(what, sizeof what, "random set %d", k);
        if (run_sim(&ref_cfg, &ref, NULL, 1, mode, level, 3.0) < 0 ||
            run_sim(&cfg, &run, NULL, 1, mode, level, 3.0) < 0)
            w->skipped++;
        else
            note(w, worst_difference(&run, &ref), what);
    }
}

static void print_worst(const char *group, const worst_case *w)
{
    printf("%-16s %4d cases (%d not run)  worst %9.2e deg  (%s)\n", group, w->cases, w->skipped,
           w->error, w->what);
}

int main(int argc, char **argv)
{
    int repeats = argc > 1 ? atoi(argv[1]) : 21;
    if (repeats < 1)
        repeats = 1;
    tolerance_table(repeats);
    fb_config d;
    config_defaults(&d);
    printf("\nthe default solver (%s, rtol %g, atol %g) against rk8pd at rtol 1e-12:\n",
           config_stepper_name(d.stepper), d.rtol, d.atol);
    worst_case scenes = {0, "", 0, 0}, sweep = {0, "", 0, 0}, property = {0, "", 0, 0};
    if (argc > 2) {
        shipped_scenes(argv[2], &scenes);
        print_worst("shipped scenes", &scenes);
    }
    sweep_cases(&sweep);
    print_worst("sweep cases", &sweep);
    property_cases(&property);
    print_worst("property sets", &property);
    double worst = fmax(fmax(scenes.error, sweep.error), property.error);
    printf("worst case over all: %.2e deg\n", worst);
    return 0;
}
