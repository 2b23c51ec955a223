/* The run so far is replayed (rerun.h: a replay's samples equal the original's) with an
 * observer that compares each sample with the stored trace, linearly interpolated at its time;
 * only times inside the stored trace count. The stored trace is read whole: its columns only. */
#include "trace_check.h"

#include "fingerbench/rerun.h"
#include "quantity.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { MAX_TRACE_COLUMNS = 16 };

typedef struct stored {
    double *t, *v[MAX_TRACE_COLUMNS]; /* SI */
    long count, cap;
} stored;

typedef struct check {
    fb_measure columns[MAX_TRACE_COLUMNS];
    int column_count;
    stored trace;
    long cursor, compared;
    double worst, worst_t;
    int worst_column;
} check;

static int parse_columns(fb_call *c, int i, check *k, fb_error *err)
{
    char list[FB_MAX_LINE];
    snprintf(list, sizeof list, "%s", c->words->word[i]);
    c->bad_word = i;
    k->column_count = 0;
    for (char *save = NULL, *name = strtok_r(list, ",", &save); name;
         name = strtok_r(NULL, ",", &save)) {
        fb_measure *m = &k->columns[k->column_count];
        if (k->column_count == MAX_TRACE_COLUMNS)
            return fb_fail(err, "expect trace: at most %d columns", MAX_TRACE_COLUMNS);
        if (measure_parse_name(name, m, err) || m->stat != FB_STAT_FINAL || strchr(name, '_'))
            return fb_fail(err, "expect trace: '%s' is not a sample column (q1, w2, defl ...)",
                           name);
        if (m->dim != k->columns[0].dim)
            return fb_fail(err,
                           "expect trace: %s and %s have different units: one `expect "
                           "trace` per unit",
                           k->columns[0].label + 6, name);
        k->column_count++;
    }
    return 0;
}

/* Where each wanted column is in the header ("q1_deg"; "tip_x_mm" for x, y). */
static int map_header(check *k, char *header, int *time_at, int *at, const char *path,
                      fb_error *err)
{
    char names[MAX_TRACE_COLUMNS][64];
    for (int j = 0; j < k->column_count; j++) {
        unit_header(k->columns[j].label + 6, k->columns[j].dim, names[j], sizeof names[j]);
        at[j] = -1;
    }
    *time_at = -1;
    header[strcspn(header, "\r\n")] = '\0';
    int field = 0;
    for (char *save = NULL, *name = strtok_r(header, ",", &save); name;
         name = strtok_r(NULL, ",", &save), field++) {
        if (strcmp(name, "t_s") == 0)
            *time_at = field;
        for (int j = 0; j < k->column_count; j++)
            if (strcmp(name, names[j]) == 0 ||
                (strncmp(name, "tip_", 4) == 0 && strcmp(name + 4, names[j]) == 0))
                at[j] = field;
    }
    if (*time_at < 0)
        return fb_fail(err, "expect trace %s: no t_s column (is it a trace this program wrote?)",
                       path);
    for (int j = 0; j < k->column_count; j++)
        if (at[j] < 0)
            return fb_fail(err, "expect trace %s: no %s column", path, names[j]);
    return 0;
}

static int grow(stored *st, int columns)
{
    if (st->count < st->cap)
        return 0;
    long cap = st->cap ? st->cap * 2 : 1024;
    double *t = realloc(st->t, sizeof *t * (size_t)cap);
    if (!t)
        return -1;
    st->t = t;
    for (int j = 0; j < columns; j++) {
        double *v = realloc(st->v[j], sizeof *v * (size_t)cap);
        if (!v)
            return -1;
        st->v[j] = v;
    }
    st->cap = cap;
    return 0;
}

/* One data row into the arrays, in SI; -1 with the message when it is not numbers. */
static int add_row(check *k, char *line, int time_at, const int *at, fb_error *err)
{
    stored *st = &k->trace;
    if (grow(st, k->column_count))
        return fb_fail(err, "out of memory for the trace");
    int field = 0, found = 0;
    for (char *p = line; p && found <= k->column_count; field++) {
        char *end = NULL;
        errno = 0;
        double v = strtod(p, &end);
        bool number = end != p && errno == 0 && isfinite(v);
        if (field == time_at) {
            if (!number || (st->count > 0 && !(v > st->t[st->count - 1])))
                return fb_fail(err, "times must be numbers, rising");
            st->t[st->count] = v;
            found++;
        }
        for (int j = 0; j < k->column_count; j++)
            if (field == at[j]) {
                if (!number)
                    return fb_fail(err, "not a number in column %d", field + 1);
                st->v[j][st->count] = v * unit_display_scale(k->columns[j].dim);
                found++;
            }
        p = strchr(p, ',');
        p = p ? p + 1 : NULL;
    }
    if (found != k->column_count + 1)
        return fb_fail(err, "the row is short");
    st->count++;
    return 0;
}

static int load_trace(check *k, const char *path, fb_error *err)
{
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) /* a FIFO would hang the open */
        return fb_fail(err, "expect trace %s: not a regular file", path);
    FILE *in = fopen(path, "re");
    if (!in)
        return fb_fail(err, "expect trace %s: %s", path, strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    int time_at = -1, at[MAX_TRACE_COLUMNS], rc = 0;
    long lineno = 0;
    while (rc == 0 && getline(&line, &cap, in) >= 0) {
        lineno++;
        if (line[0] == '#' || line[strspn(line, " \t\r\n")] == '\0')
            continue;
        if (time_at < 0)
            rc = map_header(k, line, &time_at, at, path, err);
        else if (add_row(k, line, time_at, at, err)) {
            fb_error_prefix(err, "expect trace %s:%ld: ", path, lineno);
            rc = -1;
        }
    }
    free(line);
    fclose(in);
    if (rc == 0 && k->trace.count < 2)
        rc = fb_fail(err, "expect trace %s: fewer than two rows of data", path);
    return rc;
}

static void compare(const fb_sample *sample, void *user)
{
    check *k = user;
    const stored *st = &k->trace;
    double t = sample->t;
    if (t < st->t[0] - 1e-9 || t > st->t[st->count - 1] + 1e-9)
        return;
    while (k->cursor + 2 < st->count && st->t[k->cursor + 1] <= t)
        k->cursor++;
    long a = k->cursor;
    double w = (t - st->t[a]) / (st->t[a + 1] - st->t[a]);
    w = w < 0.0 ? 0.0 : w > 1.0 ? 1.0 : w;
    for (int j = 0; j < k->column_count; j++) {
        double want = st->v[j][a] + w * (st->v[j][a + 1] - st->v[j][a]);
        double off = fabs(measure_sample_value(&k->columns[j], sample) - want);
        if (!(off <= k->worst)) { /* NaN counts as worst */
            k->worst = isnan(off) ? INFINITY : off;
            k->worst_t = t;
            k->worst_column = j;
        }
    }
    k->compared++;
}

static int parse(fb_session *s, fb_call *c, check *k, char *path, double *tol, fb_error *err)
{
    if (call_need(c, 2, "a trace file", err))
        return -1;
    session_resolve_path(s, c->words->word[2], path, PATH_MAX);
    static const char *const DEFAULT[] = {"q1", "q2", "q3"};
    for (int j = 0; j < 3; j++)
        measure_parse_name(DEFAULT[j], &k->columns[j], NULL);
    k->column_count = 3;
    int n = c->words->count;
    if (n >= 2 && strcmp(c->words->word[n - 2], "columns") == 0) {
        if (parse_columns(c, n - 1, k, err))
            return -1;
        n -= 2;
    }
    c->bad_word = 3;
    if (call_need(c, 3, "`within TOL`", err) || strcmp(c->words->word[3], "within") != 0)
        return fb_fail(err, "expect trace: expected `within TOL` after the file");
    int i = 4;
    if (call_value(c, &i, k->columns[0].dim, tol, err))
        return -1;
    if (i < n || i > n) {
        c->bad_word = i < c->words->count ? i : c->words->count - 1;
        return fb_fail(err, "expect trace: expected `columns q1,q2` or the end");
    }
    return 0;
}

static void free_check(check *k)
{
    free(k->trace.t);
    for (int j = 0; j < MAX_TRACE_COLUMNS; j++)
        free(k->trace.v[j]);
    free(k);
}

static void report(fb_session *s, const fb_call *c, const check *k, const char *path, double tol)
{
    const fb_measure *m = &k->columns[k->worst_column];
    char off[48], within[48], where[300] = "";
    unit_format(k->worst, m->dim, off, sizeof off);
    unit_format(tol, m->dim, within, sizeof within);
    if (c->where && c->where->line > 0)
        snprintf(where, sizeof where, "%s:%d: ", c->where->name, c->where->line);
    session_print_failure(s,
                          "%sexpect failed: trace %s: %s is %s off at t = %g s (within %s; %ld "
                          "samples compared)",
                          where, path, m->label + 6, off, k->worst_t, within, k->compared);
}

int cmd_expect_trace(fb_session *s, fb_call *c, fb_error *err)
{
    check *k = calloc(1, sizeof *k);
    char path[PATH_MAX];
    double tol = 0.0;
    if (!k)
        return fb_fail(err, "out of memory");
    int rc = parse(s, c, k, path, &tol, err);
    if (rc == 0 && sim_time(s->sim) <= 0.0)
        rc = fb_fail(err, "expect trace: nothing has run yet");
    if (rc == 0)
        rc = load_trace(k, path, err);
    fb_session *replay = NULL;
    if (rc == 0) {
        fb_rerun how = {NULL, -1.0, compare, k, NULL, NULL};
        replay = session_rerun(s, &how, err);
        rc = replay ? 0 : -1;
    }
    if (replay && sim_sample_due(session_sim(replay))) {
        fb_sample now;
        sim_sample_now(session_sim(replay), &now);
        compare(&now, k);
    }
    session_destroy(replay);
    if (rc == 0 && k->compared == 0)
        rc = fb_fail(err, "expect trace %s: no sample of the run lies in its times", path);
    if (rc == 0 && !(k->worst <= tol)) {
        s->expect_failures++;
        report(s, c, k, path, tol);
    }
    free_check(k);
    return rc;
}
