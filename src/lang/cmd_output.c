/* Commands that report: expect, keep, summary, info, csv, echo, help. They change nothing
 * in the run, so none is recorded. */
#include "cmd_output.h"
#include "cmd_files.h"
#include "cmd_input.h"
#include "fingerbench/base/angle.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/columns.h"
#include "fingerbench/lang/commands.h"
#include "fingerbench/lang/help.h"
#include "fingerbench/lang/params.h"
#include "fingerbench/lang/plot_axis.h"
#include "quantity.h"
#include "trace_check.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The index of the value kept as `name`, or -1. */
static int keep_index(const fb_session *s, const char *name)
{
    for (int i = 0; i < s->keep_count; i++)
        if (strcmp(s->keeps[i].name, name) == 0)
            return i;
    return -1;
}

static const fb_keep *find_keep(const fb_session *s, const char *name)
{
    int i = keep_index(s, name);
    return i < 0 ? NULL : &s->keeps[i];
}

static int expected_value(fb_session *s, fb_call *c, int *i, fb_dim dim, double *v, fb_error *err)
{
    if (call_need(c, *i, "a value to compare with", err))
        return -1;
    const char *w = c->words->word[*i];
    if (w[0] != '$')
        return call_value(c, i, dim, v, err);
    const fb_keep *k = find_keep(s, w + 1);
    if (!k) {
        c->bad_word = *i;
        return fb_fail(err, "nothing was kept as '%s' (use `keep %s WHAT` first)", w + 1, w + 1);
    }
    *v = k->value;
    *i += 1;
    return 0;
}

typedef enum op { OP_LT, OP_LE, OP_GT, OP_GE, OP_EQ } op;

static int parse_op(fb_call *c, int i, op *out, fb_error *err)
{
    static const char *const OPS[] = {"<", "<=", ">", ">=", "=="};
    if (call_need(c, i, "a comparison (< <= > >= ==)", err))
        return -1;
    for (int k = 0; k < 5; k++)
        if (strcmp(c->words->word[i], OPS[k]) == 0) {
            *out = (op)k;
            return 0;
        }
    c->bad_word = i;
    return fb_fail(err, "expect: '%s' is not one of < <= > >= ==", c->words->word[i]);
}

/* `tol 0.1deg` (absolute) or `tol 1%` (relative to the expected value). */
static int parse_tolerance(fb_call *c, int *i, fb_dim dim, double expected, double *tol,
                           fb_error *err)
{
    if (*i >= c->words->count || strcmp(c->words->word[*i], "tol") != 0)
        return 0;
    *i += 1;
    if (call_need(c, *i, "a tolerance", err))
        return -1;
    const char *w = c->words->word[*i];
    size_t len = strlen(w);
    if (len > 1 && w[len - 1] == '%') {
        double pct = 0.0;
        if (call_value(c, i, FB_DIM_RATIO, &pct, err))
            return -1;
        *tol = fabs(expected) * pct;
        return 0;
    }
    if (call_value(c, i, dim, tol, err))
        return -1;
    if (*tol < 0.0) {
        c->bad_word = *i - 1;
        return fb_fail(err, "expect: a tolerance must be >= 0");
    }
    return 0;
}

static int holds(op o, double actual, double expected, double tol)
{
    switch (o) {
    case OP_LT:
        return actual < expected + tol;
    case OP_LE:
        return actual <= expected + tol;
    case OP_GT:
        return actual > expected - tol;
    case OP_GE:
        return actual >= expected - tol;
    case OP_EQ:
        return fabs(actual - expected) <= tol;
    }
    return 0;
}

static void report_failure(fb_session *s, const fb_call *c, const fb_quantity *q,
                           const char *op_word, double expected, int has_tol, double tol)
{
    char actual[160], want[48], tol_s[64] = "", where[300] = "";
    unit_format(q->value, q->dim, actual, sizeof actual);
    if (isnan(q->value))
        snprintf(actual, sizeof actual, q->why[0] ? "undefined (%s)" : "undefined", q->why);
    unit_format(expected, q->dim, want, sizeof want);
    if (has_tol) {
        snprintf(tol_s, sizeof tol_s, " tol ");
        unit_format(tol, q->dim, tol_s + 5, sizeof tol_s - 5);
    }
    if (c->where && c->where->line > 0)
        snprintf(where, sizeof where, "%s:%d: ", c->where->name, c->where->line);
    else if (c->where && c->where->name)
        snprintf(where, sizeof where, "%s: ", c->where->name);
    session_print_failure(s, "%sexpect failed: %s = %s, expected %s %s%s", where, q->label, actual,
                          op_word, want, tol_s);
}

int cmd_expect(fb_session *s, fb_call *c, fb_error *err)
{
    if (c->words->count > 1 && strcmp(c->words->word[1], "trace") == 0)
        return cmd_expect_trace(s, c, err);
    int i = 1;
    fb_quantity q;
    op o = OP_EQ;
    double expected = 0.0, tol = 0.0;
    if (quantity_read(s, c, &i, &q, err))
        return -1;
    int op_at = i++;
    if (parse_op(c, op_at, &o, err) || expected_value(s, c, &i, q.dim, &expected, err))
        return -1;
    int has_tol = i < c->words->count && strcmp(c->words->word[i], "tol") == 0;
    if (parse_tolerance(c, &i, q.dim, expected, &tol, err) || call_end(c, i, err))
        return -1;
    if (o == OP_EQ && !has_tol) {
        c->bad_word = op_at;
        return fb_fail(err, "expect ... == needs a tolerance: add `tol VALUE` (or `tol 1%%`)");
    }
    s->expect_count++;
    if (!isnan(q.value) && holds(o, q.value, expected, tol))
        return 0;
    s->expect_failures++;
    report_failure(s, c, &q, c->words->word[op_at], expected, has_tol, tol);
    return 0;
}

int cmd_keep(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a name to keep the value under", err))
        return -1;
    const char *name = c->words->word[1];
    if (strlen(name) >= sizeof s->keeps[0].name || !name[0] || name[0] == '$') {
        c->bad_word = 1;
        return fb_fail(err, "keep: '%s' is not a usable name", name);
    }
    int i = 2;
    fb_quantity q;
    if (quantity_read(s, c, &i, &q, err) || call_end(c, i, err))
        return -1;
    int found = keep_index(s, name);
    fb_keep *slot = found < 0 ? NULL : &s->keeps[found];
    if (!slot) {
        if (s->keep_count == FB_KEEP_MAX) {
            c->bad_word = 1;
            return fb_fail(err, "keep: at most %d values can be kept", FB_KEEP_MAX);
        }
        slot = &s->keeps[s->keep_count++];
        snprintf(slot->name, sizeof slot->name, "%s", name);
    }
    slot->value = q.value;
    return 0;
}

int cmd_summary(fb_session *s, fb_call *c, fb_error *err)
{
    bool clear = c->words->count > 1 && strcmp(c->words->word[1], "clear") == 0;
    if (call_end(c, clear ? 2 : 1, err))
        return -1;
    if (clear)
        sim_clear_summary(s->sim);
    else
        session_print_summary(s);
    return 0;
}

typedef struct csv_args {
    const char *path; /* a file, "-" or "off" */
    fb_column_id extra[FB_COLUMN_COUNT];
    int extra_count;
} csv_args;

/* PATH [with C,..]: the columns on request (temp_C ...) the trace is to have too. */
static int read_csv_args(fb_call *c, csv_args *a, fb_error *err)
{
    const fb_words *w = c->words;
    if (call_need(c, 1, "a file name, - for standard output, or off", err))
        return -1;
    a->path = w->word[1];
    a->extra_count = 0;
    if (w->count > 2 && strcmp(w->word[2], "with") == 0 && strcmp(a->path, "off") != 0) {
        if (call_need(c, 3, "the columns to add (temp_C ..)", err) || call_end(c, 4, err))
            return -1;
        char list[FB_MAX_LINE];
        snprintf(list, sizeof list, "%s", w->word[3]);
        c->bad_word = 3;
        for (char *save = NULL, *name = strtok_r(list, ",", &save); name;
             name = strtok_r(NULL, ",", &save)) {
            int k = column_find(name);
            if (k < 0)
                return fb_fail(err, "csv with: no column '%s'", name);
            if (a->extra_count < FB_COLUMN_COUNT)
                a->extra[a->extra_count++] = (fb_column_id)k;
        }
        return 0;
    }
    return call_end(c, 2, err);
}

int cmd_csv(fb_session *s, fb_call *c, fb_error *err)
{
    csv_args a;
    if (read_csv_args(c, &a, err))
        return -1;
    c->bad_word = 1;
    if (strcmp(a.path, "off") == 0)
        return session_open_trace(s, NULL, false, NULL, 0, err);
    fb_outpath path;
    int may = session_output_path(s, c, "csv", a.path, &path, err);
    if (may != 0)
        return may < 0 ? -1 : 0;
    return session_open_trace(s, &path, strcmp(c->words->word[0], "csv!") == 0, a.extra,
                              a.extra_count, err);
}

/* Checked in full, as the workbench would check it, so a scene's mistake shows wherever it
 * is played; where no front end acts on it (headless), it says so. */
int cmd_view_only(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_grammar(c, err))
        return -1;
    const fb_command *cmd = commands_find(c->words->word[0]);
    if (!session_front_acts(s, cmd->front))
        session_printf(s, "%s: changes only what the workbench shows; type it at its command line",
                       cmd->name);
    return 0;
}

int cmd_window(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_grammar(c, err))
        return -1;
    const fb_words *w = c->words;
    int i = 1;
    double span = 0.0;
    if (w->count > 1 && strcmp(w->word[1], "all") != 0 && strcmp(w->word[1], "follow") != 0 &&
        call_value_in(c, &i, FB_DIM_TIME, PLOT_MIN_WINDOW_S, PLOT_MAX_WINDOW_S, "the span", &span,
                      err)) {
        fb_error_prefix(err, "window: ");
        return -1;
    }
    return cmd_view_only(s, c, err);
}

int cmd_pin(fb_session *s, fb_call *c, fb_error *err)
{
    /* The label goes into the workbench's legend and figures: checked where it is written. */
    if (c->words->count > 1 && call_label(c, 1, FB_LABEL_LEN, err))
        return -1;
    return cmd_view_only(s, c, err);
}

int cmd_echo(fb_session *s, fb_call *c, fb_error *err)
{
    (void)err;
    char text[FB_MAX_LINE + FB_MAX_WORDS] = "";
    size_t used = 0;
    for (int i = 1; i < c->words->count; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "%s%s", i > 1 ? " " : "",
                                 c->words->word[i]);
    session_printf(s, "%s", text);
    return 0;
}

static void help_param(fb_session *s, const fb_param *p)
{
    char value[64], range[96];
    params_format(session_config(s), p, value, sizeof value);
    if (p->kind == FB_PARAM_NUMBER) {
        params_format_range(p, range, sizeof range);
        session_printf(s, "%-10s %s (now %s; valid %s; source: %s)", p->name, p->description, value,
                       range, p->source);
    } else {
        session_printf(s, "%-10s %s (now %s; source: %s)", p->name, p->description, value,
                       p->source);
    }
}

/* The summaries there are: one set for every column of the table. */
static void help_summary_columns(fb_session *s)
{
    char names[1024];
    columns_list(names, sizeof names);
    session_printf(s, "  peak, min, maxabs, final of: %s", names);
    session_printf(s, "  t90 of: q1, q2, q3");
}

/* Where the command acts, before its summary: the table's flag says it. */
static const char *acts_where(const fb_command *cmd)
{
    return cmd->flags & FB_CMD_WORKBENCH ? "workbench: " : "";
}

/* Usage, what it does, each argument with its unit and range, an example. */
static void help_command(fb_session *s, const fb_command *cmd)
{
    const fb_command_help *h = help_for_command(cmd->name);
    char usage[1024];
    commands_usage(cmd, usage, sizeof usage);
    session_printf(s, "usage: %s", usage);
    session_printf(s, "  %s%s", acts_where(cmd), cmd->summary);
    if (cmd->flags & FB_CMD_INPUT)
        input_help(s, cmd->name);
    if (!h)
        return;
    for (const char *line = h->arguments; line && *line;) {
        const char *nl = strchr(line, '\n');
        int len = nl ? (int)(nl - line) : (int)strlen(line);
        session_printf(s, "  %.*s", len, line);
        line = nl ? nl + 1 : NULL;
    }
    session_printf(s, "example: %s", h->example);
}

/* Every dimension: the unit a bare number is read in (and shown in), and the units taken. */
static void help_units(fb_session *s)
{
    static const char *const NAMES[FB_DIM_COUNT] = {
        [FB_DIM_LENGTH] = "length",
        [FB_DIM_ANGLE] = "angle",
        [FB_DIM_MASS] = "mass",
        [FB_DIM_INERTIA] = "inertia",
        [FB_DIM_STIFFNESS] = "stiffness",
        [FB_DIM_ROT_DAMPING] = "damping",
        [FB_DIM_ACCEL] = "acceleration",
        [FB_DIM_MODULUS] = "modulus",
        [FB_DIM_DENSITY] = "density",
        [FB_DIM_TIME] = "time",
        [FB_DIM_FREQ] = "frequency",
        [FB_DIM_POWER] = "power",
        [FB_DIM_FORCE] = "force",
        [FB_DIM_RATIO] = "ratio",
        [FB_DIM_ANGVEL] = "angular speed",
        [FB_DIM_TEMP] = "temperature rise",
        [FB_DIM_TORQUE] = "torque",
        [FB_DIM_CELSIUS] = "temperature",
    };
    session_printf(s, "units: a bare number is in the unit shown; another unit of the same kind "
                      "is converted (0.4mm, 0.4 mm, 4e-4m)");
    for (int d = 1; d < FB_DIM_COUNT; d++) {
        char list[256];
        unit_list((fb_dim)d, list, sizeof list);
        const char *shown = unit_display((fb_dim)d);
        session_printf(s, "  %-14s shown in %-10s takes %s", NAMES[d] ? NAMES[d] : "",
                       *shown ? shown : "-", list);
    }
}

/* The front end's keys, a line each (headless too, so the README and man page can be checked). */
static int help_keys(fb_session *s, fb_error *err)
{
    if (!s->key_help)
        return fb_fail(err, "help keys: this front end has no keys");
    char text[4096];
    if (s->key_help(text, sizeof text) >= (int)sizeof text)
        return fb_fail(err, "help keys: the key help is longer than %zu bytes", sizeof text);
    for (char *line = text, *next; line; line = next) {
        next = strchr(line, '\n');
        if (next)
            *next++ = '\0';
        session_printf(s, "%s", line);
    }
    return 0;
}

int cmd_help(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_end(c, 2, err))
        return -1;
    int n = 0;
    if (c->words->count == 1) {
        const fb_command *table = commands_table(&n);
        session_printf(s, "commands (help COMMAND for one, help set for the parameters, help keys, "
                          "help units):");
        for (int i = 0; i < n; i++) {
            char usage[1024];
            commands_usage(&table[i], usage, sizeof usage);
            session_printf(s, "  %-44s %s%s", usage, acts_where(&table[i]), table[i].summary);
        }
        return 0;
    }
    const char *what = c->words->word[1];
    if (strcmp(what, "keys") == 0)
        return help_keys(s, err);
    if (strcmp(what, "units") == 0) {
        help_units(s);
        return 0;
    }
    if (strcmp(what, "scenes") == 0)
        return cmd_help_scenes(s, err);
    const fb_command *cmd = commands_find(what);
    const fb_param *p = params_find(what);
    if (cmd) {
        help_command(s, cmd);
        if (strcmp(cmd->name, "summary") == 0)
            help_summary_columns(s);
        if (cmd->flags & FB_CMD_HELP_PARAMS) {
            const fb_param *table = params_table(&n);
            for (int i = 0; i < n; i++)
                help_param(s, &table[i]);
        }
    }
    if (p)
        help_param(s, p);
    if (!cmd && !p) {
        c->bad_word = 1;
        return fb_fail(err, "help: no command or parameter '%s' (also: help keys, help units)",
                       what);
    }
    return 0;
}
