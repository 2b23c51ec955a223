/* Commands that report: expect, keep, summary, info, csv, echo, help. They change nothing
 * in the run, so none is recorded. */
#include "cmd_output.h"
#include "cmd_files.h"
#include "cmd_input.h"
#include "fingerbench/base/angle.h"

#include "../studies/cmd_spread.h"
#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/words/columns.h"
#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/verbs/help.h"
#include "fingerbench/lang/words/params.h"
#include "fingerbench/lang/outputs/plot_axis.h"
#include "../interpreter/quantity.h"
#include "../studies/trace_check.h"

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

/* VALUE in the unit of what is checked, or `$NAME`: a value kept before. */
static int expected_value(fb_session *s, fb_call *c, fb_dim dim, double *v, fb_error *err)
{
    const fb_arg *value = call_arg(c, "VALUE");
    if (value->word[0] != '$')
        return arg_value(value, dim, v, err);
    const char *name = value->word + 1;
    const fb_keep *k = find_keep(s, name);
    if (!k)
        return fb_fail(err, "nothing was kept as '%s' (use `keep %s WHAT` first)", name, name);
    *v = k->value;
    return 0;
}

typedef enum op { OP_LT, OP_LE, OP_GT, OP_GE, OP_EQ } op;

static const char OPS[] = "<|<=|>|>=|==";

static op op_of(const char *word)
{
    static const char *const WORDS[] = {"<", "<=", ">", ">="};
    int k = 0;
    while (k < OP_EQ && strcmp(word, WORDS[k]) != 0)
        k++;
    return (op)k;
}

/* `tol 0.1deg` (absolute) or `tol 1%` (relative to the expected value). */
static int parse_tolerance(fb_call *c, fb_dim dim, double expected, double *tol, fb_error *err)
{
    double pct = 0.0;
    if (args_has(&c->args, "P%")) {
        if (call_number(c, "P%", FB_DIM_RATIO, &pct, err))
            return -1;
        *tol = fabs(expected) * pct;
        return 0;
    }
    if (!args_has(&c->args, "T"))
        return 0;
    if (call_number(c, "T", dim, tol, err))
        return -1;
    if (*tol < 0.0)
        return fb_fail(err, "expect: a tolerance must be >= 0");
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

/* WHAT now, or with `p5|p50|p95` at that percentile of the last run's spread. */
static int read_checked(fb_session *s, fb_call *c, fb_quantity *q, fb_error *err)
{
    const char *which = args_which(&c->args, "p5|p50|p95");
    if (!which)
        return quantity_read(s, c, call_arg(c, "WHAT"), q, err);
    fb_measure m;
    if (measure_parse(c, call_arg(c, "WHAT"), &m, err) ||
        spread_value(s, &m, which, &q->value, err))
        return -1;
    q->dim = m.dim;
    q->why[0] = '\0';
    snprintf(q->label, sizeof q->label, "%s %.40s", which, m.label);
    return 0;
}

int cmd_expect(fb_session *s, fb_call *c, fb_error *err)
{
    if (args_has(&c->args, "trace"))
        return cmd_expect_trace(s, c, err);
    fb_quantity q;
    double expected = 0.0, tol = 0.0;
    const char *op_word = args_which(&c->args, OPS);
    op o = op_of(op_word);
    if (read_checked(s, c, &q, err) || expected_value(s, c, q.dim, &expected, err) ||
        parse_tolerance(c, q.dim, expected, &tol, err))
        return -1;
    int has_tol = args_has(&c->args, "tol");
    if (o == OP_EQ && !has_tol) {
        call_arg(c, op_word);
        return fb_fail(err, "expect ... == needs a tolerance: add `tol VALUE` (or `tol 1%%`)");
    }
    s->expect_count++;
    if (!isnan(q.value) && holds(o, q.value, expected, tol))
        return 0;
    s->expect_failures++;
    report_failure(s, c, &q, op_word, expected, has_tol, tol);
    return 0;
}

int cmd_keep(fb_session *s, fb_call *c, fb_error *err)
{
    const char *name = call_arg(c, "NAME")->word;
    if (strlen(name) >= sizeof s->keeps[0].name || !name[0] || name[0] == '$')
        return fb_fail(err, "keep: '%s' is not a usable name", name);
    fb_quantity q;
    if (quantity_read(s, c, call_arg(c, "WHAT"), &q, err))
        return -1;
    int found = keep_index(s, name);
    fb_keep *slot = found < 0 ? NULL : &s->keeps[found];
    if (!slot) {
        if (s->keep_count == FB_KEEP_MAX) {
            call_arg(c, "NAME");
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
    (void)err;
    if (args_has(&c->args, "clear"))
        sim_clear_summary(s->sim);
    else
        session_print_summary(s);
    return 0;
}

/* The columns on request a `with C,..` slot names (temp_C ..), into extra; -1 for a name that
 * is no column. */
static int csv_extra_columns(fb_call *c, fb_column_id *extra, int *count, fb_error *err)
{
    *count = 0;
    const fb_arg *with = args_has(&c->args, "C,..") ? call_arg(c, "C,..") : NULL;
    if (!with)
        return 0;
    if (call_list(c, with, "columns", err))
        return -1;
    char list[FB_MAX_LINE];
    snprintf(list, sizeof list, "%s", with->word);
    for (char *save = NULL, *name = strtok_r(list, ",", &save); name;
         name = strtok_r(NULL, ",", &save)) {
        int k = column_find(name);
        if (k < 0)
            return fb_fail(err, "csv with: no column '%s'", name);
        if (*count < FB_COLUMN_COUNT)
            extra[(*count)++] = (fb_column_id)k;
    }
    return 0;
}

int cmd_csv(fb_session *s, fb_call *c, fb_error *err)
{
    c->bad_word = 1;
    if (args_has(&c->args, "off"))
        return session_open_trace(s, NULL, false, NULL, 0, err);
    fb_column_id extra[FB_COLUMN_COUNT];
    int extra_count = 0;
    if (csv_extra_columns(c, extra, &extra_count, err))
        return -1;
    const char *word = args_has(&c->args, "-") ? "-" : args_word(&c->args, "PATH");
    fb_outpath path;
    int may = session_output_path(s, c, "csv", word, &path, err);
    if (may != 0)
        return may < 0 ? -1 : 0;
    return session_open_trace(s, &path, c->command->flags & FB_CMD_REPLACES, extra, extra_count,
                              err);
}

/* Checked in full by its grammar, as the workbench would check it, so a scene's mistake shows
 * wherever it is played; where no front end acts on it (headless), it says so. */
int cmd_view_only(fb_session *s, fb_call *c, fb_error *err)
{
    (void)err;
    const fb_command *cmd = c->command;
    if (!session_front_acts(s, cmd->front))
        session_printf(s, "%s: changes only what the workbench shows; type it at its command line",
                       cmd->name);
    return 0;
}

int cmd_window(fb_session *s, fb_call *c, fb_error *err)
{
    double span = 0.0;
    const fb_arg *duration = call_arg(c, "DURATION");
    if (duration && plot_window_span(duration, &span, err)) {
        fb_error_prefix(err, "window: ");
        return -1;
    }
    return cmd_view_only(s, c, err);
}

int cmd_pin(fb_session *s, fb_call *c, fb_error *err)
{
    /* The label goes into the workbench's legend and figures: checked where it is written. */
    if (args_has(&c->args, "LABEL") && call_label(c, "LABEL", FB_LABEL_LEN, err))
        return -1;
    return cmd_view_only(s, c, err);
}

int cmd_echo(fb_session *s, fb_call *c, fb_error *err)
{
    (void)err;
    char text[FB_MAX_LINE + FB_MAX_WORDS] = "";
    const fb_arg *rest = args_at(&c->args, "TEXT", 0);
    size_t used = 0;
    for (int i = rest ? rest->at : c->words->count; i < c->words->count; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "%s%s", used ? " " : "",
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
        input_help(s, cmd);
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
        [FB_DIM_LIN_STIFFNESS] = "contact stiffness",
        [FB_DIM_LIN_DAMPING] = "contact damping",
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
    if (!s->hooks.view.keys)
        return fb_fail(err, "help keys: this front end has no keys");
    char text[4096];
    if (s->hooks.view.keys(text, sizeof text) >= (int)sizeof text)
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
    int n = 0;
    if (c->args.count == 0) {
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
    if (args_has(&c->args, "keys"))
        return help_keys(s, err);
    if (args_has(&c->args, "units")) {
        help_units(s);
        return 0;
    }
    if (args_has(&c->args, "scenes"))
        return cmd_help_scenes(s, err);
    /* a name may be a command's and a parameter's (power) */
    const char *what = c->args.arg[0].word;
    const fb_command *cmd = commands_find(what);
    const fb_param *p = params_find(what);
    if (cmd) {
        help_command(s, cmd);
        if (cmd->flags & FB_CMD_HELP_COLUMNS)
            help_summary_columns(s);
        if (cmd->flags & FB_CMD_HELP_PARAMS) {
            const fb_param *table = params_table(&n);
            for (int i = 0; i < n; i++)
                help_param(s, &table[i]);
        }
    }
    if (p)
        help_param(s, p);
    return 0;
}
