/* The command table: one entry per command, as tmux keeps its cmd-*.c entries. */
#include "fingerbench/lang/interpreter/commands.h"

#include "cmd_control.h"
#include "cmd_design.h"
#include "cmd_files.h"
#include "../studies/cmd_fit.h"
#include "cmd_heat.h"
#include "cmd_input.h"
#include "cmd_object.h"
#include "cmd_output.h"
#include "cmd_settings.h"
#include "../studies/cmd_solve.h"
#include "../studies/cmd_spread.h"
#include "../studies/cmd_sweep.h"
#include "cmd_time.h"
#include "cmd_tune.h"
#include "figure_export.h"
#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/interpreter/grammar.h"
#include "fingerbench/lang/interpreter/input_forms.h"
#include "fingerbench/lang/words/lexer.h"
#include "../interpreter/quantity.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    REC = FB_CMD_RECORDED,
    NOAT = FB_CMD_NOT_IN_AT,
    INPUT = FB_CMD_INPUT,
    SCENE = FB_CMD_PLAYS_SCENE,
    BY_ARG = FB_CMD_KEYED_BY_ARG,
    START = FB_CMD_INITIAL_STATE,
    PARAMS = FB_CMD_HELP_PARAMS,
    ANSWER = FB_CMD_RESULT,
    WB = FB_CMD_WORKBENCH,
    VIEW = FB_CMD_VIEW,
    BANG = FB_CMD_REPLACES,
    LATER = FB_CMD_SCHEDULES,
    COLUMNS = FB_CMD_HELP_COLUMNS
};

/* Stand for the control target's forms, written from the schedule table, and the control
 * law's options (any, or one at least), written from cmd_control.c's table of them. */
#define TARGET_FORMS "{target}"
#define CONTROL_OPTIONS "{options}"
#define CONTROL_CHANGES "{changes}"

/* One entry a line reads better than reflowed. */
/* clang-format off */
static const fb_command TABLE[] = {
    {"set", "NAME:param VALUE:value", "set a parameter (`help set` lists them, with units and ranges)", REC | BY_ARG | PARAMS, cmd_set, FB_FRONT_NONE},
    {"get", "NAME:param", "show a parameter, its range and source", 0, cmd_get, FB_FRONT_NONE},
    {"material", "NAME:material | list | define NAME:word E=VALUE:modulus rho=VALUE:density [yield=VALUE:modulus]", "choose, list or define a spring material", REC, cmd_material, FB_FRONT_NONE},
    {"thickness", "[JOINT:joint] VALUE:length", "spring thickness, all joints or joint 1..3", REC, cmd_thickness, FB_FRONT_NONE},
    {"stiffness", "[JOINT:joint] :source|VALUE:stiffness [r0 R0:length] [rout ROUT:length] [turns N:number] [width W:length] [thickness T:length]", "where the spring stiffness comes from; geometry may give the joint's own spiral", REC, cmd_stiffness, FB_FRONT_NONE},
    {"model", ":variant", "full dynamics, or the paper's (diagonal D, no Coriolis)", REC, cmd_model, FB_FRONT_NONE},
    {"preset", ":preset", "Table 2 finger (paper: no joint limits; physical: I = m l^2/12)", REC, cmd_preset, FB_FRONT_NONE},
    {"ambient", "T:celsius", "the room's temperature around the muscle (25 C; C or K)", REC, cmd_ambient, FB_FRONT_NONE},
    {"limit", "tmax on [band B:temp] | tmax off", "the thermal limit: cut the power where the muscle would pass tmax, give it back at tmax - band", REC, cmd_limit, FB_FRONT_NONE},
    {"muscle", ":musclemodel", "the muscle's heat: the paper's TF1, or a lumped energy balance C dT/dt = P - lambda T", REC, cmd_muscle, FB_FRONT_NONE},
    {"cooling", "natural | fan F:number | water", "thermal model: how the muscle is cooled (a factor on lambda)", REC, cmd_cooling, FB_FRONT_NONE},
    {"power", "", "muscle input power, W/cm", REC | INPUT, cmd_power, FB_FRONT_NONE},
    {"force", "", "tendon force input, N (the paper's FIS mode)", REC | INPUT, cmd_force, FB_FRONT_NONE},
    {"control", "q1|q2|q3|defl pid " CONTROL_OPTIONS " (" TARGET_FORMS ") | " TARGET_FORMS " | " CONTROL_CHANGES " | off", "closed-loop power control of a joint angle or the fingertip deflection", REC, cmd_control, FB_FRONT_NONE},
    {"tune", "control [for itae|ise|overshoot] [run D:time] [apply] ..", "search the control gains (Nelder-Mead on reruns), show the metrics before and after", NOAT, cmd_tune, FB_FRONT_NONE},
    {"fit", "NAME,..:modelparams|muscle to FILE.csv:path [columns q1,q2,q3:columns] [weights W,..:word] [sigma S,..:word] [linear] [from T0:time] [to T1:time] [apply] ..", "fit parameters to a measured trace (Levenberg-Marquardt on reruns)", NOAT, cmd_fit, FB_FRONT_NONE},
    {"object", "circle R:length at X:length Y:length [stiffness K:contactstiffness] [damping C:contactdamping] [pad P:length] .. | off", "a fixed circular object the finger closes on (up to 4; K 200 N/m, C 0.05 N s/m, pad 0 unless given), or none", REC, cmd_object, FB_FRONT_NONE},
    {"initial", "[q1 A1:angle] [q2 A2:angle] [q3 A3:angle] [w1 V1:angvel] [w2 V2:angvel] [w3 V3:angvel] ..", "joint angles and speeds now (others 0)", REC | START, cmd_initial, FB_FRONT_NONE},
    {"run", "DURATION:time | to TIME:time", "advance model time", NOAT, cmd_run, FB_FRONT_NONE},
    {"at", "TIME:time|+DURATION:time COMMAND:command", "run COMMAND at a model time", NOAT | LATER, cmd_at, FB_FRONT_NONE},
    {"reset", "", "rest state, t = 0, schedule cleared (settings kept)", NOAT, cmd_reset, FB_FRONT_NONE},
    {"expect", "[p5|p50|p95] WHAT:what <|<=|>|>=|== VALUE:number [tol T:number|P%:number] | trace FILE:path within TOL:number [columns q1,..:columns]", "check a value: q1, peak|min|maxabs|final q1, t90 q2, peak defl, k1 ..; or the run against a stored trace", 0, cmd_expect, FB_FRONT_NONE},
    {"keep", "NAME:word WHAT:what", "remember a value, for `expect WHAT OP $NAME`", 0, cmd_keep, FB_FRONT_NONE},
    {"summary", "[clear]", "print the run summary, or restart it from now", COLUMNS, cmd_summary, FB_FRONT_NONE},
    {"info", "", "what is set now, with units and sources", 0, cmd_info, FB_FRONT_NONE},
    {"csv", "PATH:path|-|off [with C,..:columns]", "write the trace as CSV from now on (written whole when it ends; with: add columns on request, temp_C)", 0, cmd_csv, FB_FRONT_NONE},
    {"csv!", "PATH:path [with C,..:columns]", "csv, replacing an existing file", BANG, cmd_csv, FB_FRONT_NONE},
    {"load", "PATH:path", "built-in defaults, then play the scene from t = 0 (live in the workbench; R replays it)", NOAT, cmd_load, FB_FRONT_LOAD},
    {"replay", "", "the scene loaded last, as written, from t = 0 (key R)", NOAT | WB, cmd_replay, FB_FRONT_REPLAY},
    {"rerun", "", "the scene loaded last again from t = 0, with the settings changed live kept (key r)", NOAT | WB, cmd_replay, FB_FRONT_RERUN},
    {"restore", "[N:number | list | remove N:number]", "replay an autosave left by an earlier session (list: the kept ones)", NOAT | WB, cmd_restore, FB_FRONT_RESTORE},
    {"include", "PATH:path", "run another scene (found by name: `help scenes`)", NOAT | SCENE, cmd_include, FB_FRONT_NONE},
    {"save", "PATH:path", "write a scene that replays this run", 0, cmd_save, FB_FRONT_NONE},
    {"save!", "PATH:path", "save, replacing an existing file", BANG, cmd_save, FB_FRONT_NONE},
    {"export", "spring [JOINT:joint] [ascii] FILE.stl:path|FILE.scad:path | plot FILE.svg:path [MODE:plotmode] | finger FILE.svg:path | gnuplot FILE.gp:path [MODE:plotmode]", "a printable spring (binary STL, ASCII with `ascii`, OpenSCAD), or a figure (SVG; gnuplot script and CSV): the plot as shown (`plot` picks it), in MODE from a replay of the run so far, or the finger", 0, cmd_export, FB_FRONT_EXPORT},
    {"export!", "spring [JOINT:joint] [ascii] FILE.stl:path|FILE.scad:path | plot FILE.svg:path [MODE:plotmode] | finger FILE.svg:path | gnuplot FILE.gp:path [MODE:plotmode]", "export, replacing files that exist", BANG, cmd_export, FB_FRONT_EXPORT},
    {"design", "spring [JOINT:joint] [for k = VALUE:stiffness] [outer D:length] [width W:length] [turns N:number] [thickness T:length] [nozzle WIDTH:length] [apply] [force] ..", "the printable spiral spring of a stiffness within the finger's envelope, its printability and strength checks; apply makes it the joint's geometry", NOAT | ANSWER, cmd_design, FB_FRONT_NONE},
    {"sweep", "NAME:knob FROM:number TO:number step S:number [x NAME2:knob FROM2:number TO2:number step S2:number] [material a,b:materials] [run T:time] [columns C,..:word] [csv PATH:path | csv! PATH:path] ..", "one run per case (NAME: a model's number parameter, power or force), a row each", NOAT, cmd_sweep, FB_FRONT_NONE},
    {"spread", "[E DE:number] [thickness DT:number] [width DW:number] [n N:number] [seed SEED:number] .. | off", "how far printed parts stray (sigma, normal cut at 3 sigma): runs and sweeps also run N cases of drawn parts and report p5, p50, p95", REC, cmd_spread, FB_FRONT_NONE},
    {"solve", "NAME:knob for WHAT:what = VALUE:number in LO:number HI:number [run D:time] [tol T:number] [apply] ..", "the value of NAME (or power, force) that makes WHAT meet VALUE", NOAT, cmd_solve, FB_FRONT_NONE},
    {"ghost", "FILE.csv:path [LABEL:word]", "show a stored trace (one this program wrote, or of its columns) beside the run", 0, cmd_ghost, FB_FRONT_NONE},
    {"plot", "[MODE:plotmode | sweep [COLUMN:word]]", "what the plot shows and `export plot FILE.svg` draws: a mode of the run, or the last sweep's COLUMN against its parameter, a line per material", VIEW, cmd_plot, FB_FRONT_PLOT},
    {"echo", "[TEXT:text]", "print a line", 0, cmd_echo, FB_FRONT_NONE},
    {"theme", "[dark|light|mono]", "the colours; light draws nothing in white", WB | VIEW, cmd_view_only, FB_FRONT_THEME},
    {"window", "[DURATION:time|all|follow]", "the plot's time axis: a span following the newest, or all", WB | VIEW, cmd_window, FB_FRONT_WINDOW},
    {"pin", "[LABEL:word]", "keep this trace to compare (up to " FB_STRINGIFY(FB_PINS_MAX) "; label default: abs 0.4mm)", WB | VIEW, cmd_pin, FB_FRONT_PIN},
    {"unpin", "LABEL:word|all", "drop a pinned trace, or all of them", WB | VIEW, cmd_view_only, FB_FRONT_UNPIN},
    {"help", "[COMMAND:cmdname|PARAMETER:param|keys|units|scenes]", "this list, one entry, the keys, units, or the scenes found by name", ANSWER, cmd_help, FB_FRONT_NONE},
};

/* clang-format on */
enum { TABLE_COUNT = sizeof TABLE / sizeof TABLE[0] };

const fb_command *commands_table(int *count)
{
    *count = TABLE_COUNT;
    return TABLE;
}

static void target_forms(char *out, size_t len)
{
    input_target_grammar("target", "number", out, len);
}

static void any_options(char *out, size_t len)
{
    control_options_grammar(false, out, len);
}

static void some_options(char *out, size_t len)
{
    control_options_grammar(true, out, len);
}

/* The marks a grammar in the table may hold, and what writes what each stands for. */
static const struct mark {
    const char *text;
    void (*write)(char *out, size_t len);
} MARKS[] = {
    {TARGET_FORMS, target_forms}, {CONTROL_OPTIONS, any_options}, {CONTROL_CHANGES, some_options}};

/* The mark that comes first in g, or NULL. */
static const struct mark *next_mark(const char *g, const char **at)
{
    const struct mark *first = NULL;
    *at = NULL;
    for (size_t i = 0; i < sizeof MARKS / sizeof MARKS[0]; i++) {
        const char *p = strstr(g, MARKS[i].text);
        if (p && (!*at || p < *at)) {
            *at = p;
            first = &MARKS[i];
        }
    }
    return first;
}

void commands_grammar(const fb_command *cmd, char *out, size_t outlen)
{
    if (cmd->flags & FB_CMD_INPUT) {
        input_forms_grammar(cmd->name, out, outlen);
        return;
    }
    char part[FB_GRAMMAR_LEN];
    const char *g = cmd->grammar, *at = NULL;
    *out = '\0';
    for (const struct mark *m; (m = next_mark(g, &at)); g = at + strlen(m->text)) {
        m->write(part, sizeof part);
        size_t used = strlen(out);
        snprintf(out + used, outlen - used, "%.*s%s", (int)(at - g), g, part);
    }
    size_t used = strlen(out);
    snprintf(out + used, outlen - used, "%s", g);
}

void commands_usage(const fb_command *cmd, char *out, size_t outlen)
{
    char grammar[FB_GRAMMAR_LEN];
    commands_grammar(cmd, grammar, sizeof grammar);
    grammar_usage(cmd->name, grammar, out, outlen);
}

const fb_command *commands_find(const char *name)
{
    for (int i = 0; i < TABLE_COUNT; i++)
        if (strcmp(TABLE[i].name, name) == 0)
            return &TABLE[i];
    return NULL;
}

const fb_command *commands_of_line(const char *line)
{
    fb_words *w = malloc(sizeof *w);
    int bad = 0;
    const fb_command *cmd = NULL;
    if (w && lexer_split(line, w, &bad, NULL) == 0 && w->count > 0)
        cmd = commands_find(w->word[0]);
    free(w);
    return cmd;
}

static bool grammar_of(const char *name, char *out, size_t len)
{
    const fb_command *cmd = commands_find(name);
    if (cmd && out)
        commands_grammar(cmd, out, len);
    return cmd != NULL;
}

static const char *command_at(int i)
{
    return i >= 0 && i < TABLE_COUNT ? TABLE[i].name : NULL;
}

static const fb_grammar_book BOOK = {grammar_of, command_at, measure_first_words,
                                     measure_takes_column};

const fb_grammar_book *commands_book(void)
{
    return &BOOK;
}

int commands_parse(const fb_words *w, fb_args *args, int *bad, fb_error *err)
{
    const fb_command *cmd = commands_find(w->word[0]);
    if (!cmd) {
        args->line = w;
        args->count = 0;
        return 0;
    }
    if (grammar_parse(&BOOK, w, args, bad, err) == 0)
        return 0;
    char usage[FB_GRAMMAR_LEN], close[160], why[sizeof err->msg];
    commands_usage(cmd, usage, sizeof usage);
    snprintf(why, sizeof why, "%s", err->msg);
    if (*bad >= w->count)
        *bad = w->count - 1;
    else if (args->count < 0 && grammar_suggest(&BOOK, w, *bad, NULL, close, sizeof close))
        return fb_fail(err, "%s: %s (did you mean %s? usage: %s)", cmd->name, why, close, usage);
    return fb_fail(err, "%s: %s (usage: %s)", cmd->name, why, usage);
}

int commands_check_words(const fb_words *w, int *bad, fb_error *err)
{
    fb_args *args = malloc(sizeof *args);
    if (!args)
        return fb_fail(err, "out of memory");
    int rc = commands_parse(w, args, bad, err);
    free(args);
    return rc;
}

/* What people type to leave a program, from shells, editors and REPLs: none is a command. */
static const char *const LEAVING[] = {"quit", "exit", "q",   ":q",    ":q!",
                                      ":wq",  ":x",   "bye", "logout"};

bool commands_means_leaving(const char *word)
{
    for (size_t i = 0; i < sizeof LEAVING / sizeof LEAVING[0]; i++)
        if (strcmp(word, LEAVING[i]) == 0)
            return true;
    return false;
}

const char *commands_closest(const char *name)
{
    return str_closest(name, TABLE, TABLE_COUNT, sizeof TABLE[0]);
}
