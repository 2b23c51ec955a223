/* The command table: one entry per command, as tmux keeps its cmd-*.c entries. */
#include "fingerbench/lang/commands.h"

#include "cmd_control.h"
#include "cmd_files.h"
#include "cmd_fit.h"
#include "cmd_input.h"
#include "cmd_output.h"
#include "cmd_settings.h"
#include "cmd_solve.h"
#include "cmd_sweep.h"
#include "cmd_time.h"
#include "cmd_tune.h"
#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/input_forms.h"

#include <stdio.h>
#include <string.h>

enum { REC = FB_CMD_RECORDED, NOAT = FB_CMD_NOT_IN_AT, INPUT = FB_CMD_INPUT };

/* One entry a line reads better than reflowed. */
/* clang-format off */
static const fb_command TABLE[] = {
    {"set", "set NAME VALUE", "set a parameter (`help set` lists them, with units and ranges)", REC, cmd_set},
    {"get", "get NAME", "show a parameter, its range and source", 0, cmd_get},
    {"material", "material NAME | list | define NAME E=.. rho=..", "choose, list or define a spring material", REC, cmd_material},
    {"thickness", "thickness [JOINT] VALUE", "spring thickness, all joints or joint 1..3", REC, cmd_thickness},
    {"stiffness", "stiffness [JOINT] paper|geometry|measured|theoretical|VALUE", "where the spring stiffness comes from", REC, cmd_stiffness},
    {"model", "model full|paper", "full dynamics, or the paper's (diagonal D, no Coriolis)", REC, cmd_model},
    {"preset", "preset default|paper|physical", "Table 2 finger (paper: no joint limits; physical: I = m l^2/12)", REC, cmd_preset},
    {"power", "power", "muscle input power, W/cm", REC | INPUT, cmd_power},
    {"force", "force", "tendon force input, N (the paper's FIS mode)", REC | INPUT, cmd_force},
    {"control", "control q1|q2|q3|defl pid [kp K] [ki K] [kd K] [rate R] [delay D] [noise N] [seed S] [pmax P] target V|steps T V ..|ramp A B over T|sine O A F | control TARGET | control OPTIONS | control off", "closed-loop power control of a joint angle or the fingertip deflection", REC, cmd_control},
    {"tune", "tune control [for itae|ise|overshoot] [run D] [apply]", "search the control gains (Nelder-Mead on reruns), show the metrics before and after", NOAT, cmd_tune},
    {"fit", "fit NAME[,NAME..]|muscle to FILE.csv [columns q1,q2,q3] [weights W,..] [from T0] [to T1] [apply]", "fit parameters to a measured trace (Levenberg-Marquardt on reruns)", NOAT, cmd_fit},
    {"initial", "initial [q1 A] [q2 A] [q3 A] [w1 V] ..", "joint angles and speeds now (others 0)", REC, cmd_initial},
    {"run", "run DURATION | run to TIME", "advance model time", NOAT, cmd_run},
    {"at", "at TIME|+DURATION COMMAND", "run COMMAND at a model time", NOAT, cmd_at},
    {"reset", "reset", "rest state, t = 0, schedule cleared (settings kept)", NOAT, cmd_reset},
    {"expect", "expect WHAT OP VALUE [tol T|P%] | expect trace FILE within TOL [columns q1,..]", "check a value: q1, peak|min|maxabs|final q1, t90 q2, peak defl, k1 ..; or the run against a stored trace", 0, cmd_expect},
    {"keep", "keep NAME WHAT", "remember a value, for `expect WHAT OP $NAME`", 0, cmd_keep},
    {"summary", "summary [clear]", "print the run summary, or restart it from now", 0, cmd_summary},
    {"info", "info", "what is set now, with units and sources", 0, cmd_info},
    {"csv", "csv PATH|-|off", "write the trace as CSV from now on (written whole when it ends)", 0, cmd_csv},
    {"csv!", "csv! PATH", "csv, replacing an existing file", 0, cmd_csv},
    {"load", "load PATH", "built-in defaults, then play the scene from t = 0 (live in the workbench; R replays it)", NOAT, cmd_load},
    {"restore", "restore [N|list|remove N]", "workbench: replay an autosave left by an earlier session (list: the kept ones)", NOAT, cmd_restore},
    {"include", "include PATH", "run another scene (found by name: `help scenes`)", NOAT, cmd_include},
    {"save", "save PATH", "write a scene that replays this run", 0, cmd_save},
    {"save!", "save! PATH", "save, replacing an existing file", 0, cmd_save},
    {"export", "export spring [JOINT] FILE.stl|FILE.scad | plot FILE.svg [MODE] | finger FILE.svg | gnuplot FILE.gp [MODE]", "a printable spring (STL, OpenSCAD), or a figure of the run so far (SVG, gnuplot script and CSV)", 0, cmd_export},
    {"sweep", "sweep NAME FROM TO step S [x NAME2 FROM2 TO2 step S2] [material a,b] [run T] [columns C,..] [csv PATH]", "one run per case (NAME: a number parameter, power or force), a row each", NOAT, cmd_sweep},
    {"solve", "solve NAME for WHAT = VALUE in LO HI [run D] [tol T] [apply]", "the value of NAME (or power, force) that makes WHAT meet VALUE", NOAT, cmd_solve},
    {"ghost", "ghost FILE.csv [LABEL]", "show a stored trace (one this program wrote, or of its columns) beside the run", 0, cmd_ghost},
    {"echo", "echo TEXT", "print a line", 0, cmd_echo},
    {"theme", "theme [dark|light|mono]", "workbench colours; light draws nothing in white", 0, cmd_view_only},
    {"window", "window [DURATION|all|follow]", "the plot's time axis: a span following the newest, or all", 0, cmd_view_only},
    {"pin", "pin [LABEL]", "keep this trace to compare (up to 4; label default: abs 0.4mm)", 0, cmd_view_only},
    {"unpin", "unpin LABEL|all", "drop a pinned trace, or all of them", 0, cmd_view_only},
    {"help", "help [COMMAND|PARAMETER|keys|units|scenes]", "this list, one entry, the keys, units, or the scenes found by name", 0, cmd_help},
};

/* clang-format on */
enum { TABLE_COUNT = sizeof TABLE / sizeof TABLE[0] };

const fb_command *commands_table(int *count)
{
    *count = TABLE_COUNT;
    return TABLE;
}

void commands_usage(const fb_command *cmd, char *out, size_t outlen)
{
    char forms[512] = "";
    if (cmd->flags & FB_CMD_INPUT)
        input_forms_usage(forms, sizeof forms);
    snprintf(out, outlen, "%s%s%s", cmd->usage, *forms ? " " : "", forms);
}

const fb_command *commands_find(const char *name)
{
    for (int i = 0; i < TABLE_COUNT; i++)
        if (strcmp(TABLE[i].name, name) == 0)
            return &TABLE[i];
    return NULL;
}

const char *commands_closest(const char *name)
{
    return str_closest(name, TABLE, TABLE_COUNT, sizeof TABLE[0]);
}
