#include "keys.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/params.h"
#include "fingerbench/model/schedule.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double THICKNESS_STEP_M = 0.05e-3;
static const double INPUT_STEP = 0.1;

/* Rounds to the nanometre (or nano-unit), so repeated steps read 0.45, not 0.45000000000000001. */
static double tidy(double v)
{
    return nearbyint(v * 1e9) / 1e9;
}

static int thickness_command(int dir, fb_status *st, char *cmd, size_t len, char *note,
                             size_t notelen)
{
    const fb_param *p = params_find("thickness");
    double t = tidy(st->cfg.thickness_m[0] + dir * THICKNESS_STEP_M);
    if (t < p->min_si - 1e-12 || t > p->max_si + 1e-12) {
        snprintf(note, notelen, "thickness stays at %g mm: the range is %g .. %g mm",
                 st->cfg.thickness_m[0] * 1e3, p->min_si * 1e3, p->max_si * 1e3);
        return 1;
    }
    char num[32];
    format_exact(tidy(t * 1e3), num, sizeof num);
    snprintf(cmd, len, "thickness %smm", num);
    for (int i = 0; i < 3; i++)
        st->cfg.thickness_m[i] = t;
    return 1;
}

/* With control on, ] and [ move its target instead: 1 deg, or 0.5 mm of deflection. */
static int target_command(int dir, fb_status *st, char *cmd, size_t len)
{
    bool defl = st->now.control_measure == 3;
    double v = fmax(0.0, tidy(st->now.target + dir * (defl ? 0.5 : 1.0)));
    char num[32];
    format_exact(v, num, sizeof num);
    snprintf(cmd, len, "control target %s%s", num, defl ? "mm" : "deg");
    st->now.target = v;
    return 1;
}

static int input_command(int dir, fb_status *st, char *cmd, size_t len, char *note, size_t notelen)
{
    if (st->now.control_on)
        return target_command(dir, st, cmd, len);
    const char *what = st->power_mode ? "power" : "force";
    const char *unit = st->power_mode ? "W/cm" : "N";
    double now = st->power_mode ? st->now.power : st->now.force;
    double v = tidy(now + dir * INPUT_STEP);
    if (v < 0.0 || v > FB_INPUT_MAX) {
        snprintf(note, notelen, "%s stays at %g %s: the range is 0 .. %d %s", what, now, unit,
                 FB_INPUT_MAX, unit);
        return 1;
    }
    char num[32];
    format_exact(v, num, sizeof num);
    snprintf(cmd, len, "%s %s%s", what, num, unit);
    *(st->power_mode ? &st->now.power : &st->now.force) = v;
    return 1;
}

static int material_command(fb_status *st, char *cmd, size_t len)
{
    char names[sizeof st->materials];
    snprintf(names, sizeof names, "%s", st->materials);
    const char *first = NULL, *next = NULL;
    bool found = false;
    for (char *save = NULL, *n = strtok_r(names, ", ", &save); n; n = strtok_r(NULL, ", ", &save)) {
        if (!first)
            first = n;
        if (found && !next)
            next = n;
        found = found || strcmp(n, st->cfg.material.name) == 0;
    }
    const char *chosen = next ? next : first ? first : "abs";
    snprintf(cmd, len, "material %s", chosen);
    snprintf(st->cfg.material.name, sizeof st->cfg.material.name, "%s", chosen);
    return 1;
}

int keys_knob_command(int key, fb_status *st, char *cmd, size_t cmdlen, char *note, size_t notelen)
{
    cmd[0] = note[0] = '\0';
    switch (key) {
    case 'm':
        return material_command(st, cmd, cmdlen);
    case '+':
    case '=':
        return thickness_command(1, st, cmd, cmdlen, note, notelen);
    case '-':
        return thickness_command(-1, st, cmd, cmdlen, note, notelen);
    case ']':
        return input_command(1, st, cmd, cmdlen, note, notelen);
    case '[':
        return input_command(-1, st, cmd, cmdlen, note, notelen);
    case 'r':
        snprintf(cmd, cmdlen, "reset");
        return 1;
    default:
        return 0;
    }
}

double keys_next_speed(int key, double speed)
{
    double next = key == '>' ? speed * 2.0 : speed / 2.0;
    return fmin(64.0, fmax(0.25, next));
}

/* Each key's label, long and short, and the order labels are dropped in when even the short
 * ones do not fit (0: never): `q quit`, `: cmd` and `? help` always stay. */
static const struct {
    const char *wide, *narrow;
    int drop;
} BAR[] = {
    {"q quit", "q quit", 0},        {"spc pause", "spc pause", 7}, {"m material", "m mat", 6},
    {"+/- thickness", "+- thk", 5}, {"]/[ power", "][ pwr", 4},    {">/< speed", ">< spd", 3},
    {"Tab plot", "Tab plot", 2},    {"p pin", "p pin", 9},         {"r reset", "r rst", 8},
    {"R replay", "R rpl", 1},       {": command", ": cmd", 0},     {"? help", "? help", 0},
};
enum { BAR_COUNT = sizeof BAR / sizeof BAR[0] };

static int bar_text(bool wide, int dropped, char *out, size_t len)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < BAR_COUNT; i++)
        if (BAR[i].drop == 0 || BAR[i].drop > dropped)
            used +=
                (size_t)snprintf(out + used, len - used, "%s%s", used ? (wide ? "  " : " ") : "",
                                 wide ? BAR[i].wide : BAR[i].narrow);
    return (int)used;
}

const char *keys_bar(int width)
{
    static char bar[256];
    if (bar_text(true, 0, bar, sizeof bar) <= width)
        return bar;
    for (int dropped = 0; dropped < BAR_COUNT; dropped++)
        if (bar_text(false, dropped, bar, sizeof bar) <= width)
            break;
    return bar;
}
