/* The one table of the workbench's keys (KEYS below) and what is made from it: the key found
 * for a code, the knobs' commands and the key bar. To add a key, add its row here and its words
 * in key_text.c; a new kind of action also needs its function in tui.c's KEY_ACTIONS. */
#include "keys.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/interpreter/knob.h"

#include <curses.h> /* the codes curses reads (KEY_F, KEY_ENTER ...): macros, no calls */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>


/* Rounds to the nanometre (or nano-unit), so repeated steps read 0.45, not 0.45000000000000001. */
static double tidy(double v)
{
    return nearbyint(v * 1e9) / 1e9;
}

static void thickness_knob(int dir, fb_status *st, char *cmd, size_t len, char *note,
                           size_t notelen)
{
    fb_knob k = {0};
    double t = tidy(st->cfg.thickness_m[0] + dir * THICKNESS_STEP_MM * 1e-3);
    if (knob_find("thickness", &k, NULL) || !knob_in_range(&k, t)) {
        snprintf(note, notelen, "thickness stays at %g mm: the range is %g .. %g mm",
                 st->cfg.thickness_m[0] * 1e3, k.min_si * 1e3, k.max_si * 1e3);
        return;
    }
    char num[32];
    format_exact(tidy(t * 1e3), num, sizeof num);
    snprintf(cmd, len, "thickness %smm", num);
    for (int i = 0; i < 3; i++)
        st->cfg.thickness_m[i] = t;
}

/* With control on, ] and [ move its target instead: degrees, or mm of deflection. */
static void target_command(int dir, fb_status *st, char *cmd, size_t len)
{
    bool defl = st->now.control_measure == 3;
    double v = fmax(0.0, tidy(st->now.target + dir * (defl ? TARGET_STEP_MM : TARGET_STEP_DEG)));
    char num[32];
    format_exact(v, num, sizeof num);
    snprintf(cmd, len, "control target %s%s", num, defl ? "mm" : "deg");
    st->now.target = v;
}

static void input_knob(int dir, fb_status *st, char *cmd, size_t len, char *note, size_t notelen)
{
    if (st->now.control_on) {
        target_command(dir, st, cmd, len);
        return;
    }
    const char *what = st->power_mode ? "power" : "force";
    const char *unit = st->power_mode ? "W/cm" : "N";
    double now = st->power_mode ? st->now.power : st->now.force;
    double v = tidy(now + dir * INPUT_STEP);
    fb_knob k = {0};
    if (knob_find(what, &k, NULL) || !knob_in_range(&k, v)) {
        snprintf(note, notelen, "%s stays at %g %s: the range is %g .. %g %s", what, now, unit,
                 k.min_si, k.max_si, unit);
        return;
    }
    char num[32];
    format_exact(v, num, sizeof num);
    snprintf(cmd, len, "%s %s%s", what, num, unit);
    *(st->power_mode ? &st->now.power : &st->now.force) = v;
}

/* Every step is to the next material, whichever the key. */
static void material_knob(int dir, fb_status *st, char *cmd, size_t len, char *note, size_t notelen)
{
    (void)dir, (void)note, (void)notelen;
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
}

#define PART(field)                                                                                \
    {                                                                                              \
        offsetof(fb_status, field), sizeof((fb_status *)0)->field                                  \
    }

/* Every key of the workbench. The order is the bar's, the help's and the README's. */
static const fb_key KEYS[] = {
    {.codes = {'q', KEY_F(10)},
     .over_pager = KEY_F(10),
     .text = KT_QUIT,
     .bar_wide = "q quit",
     .bar_narrow = "q quit",
     .action = FB_ACT_QUIT},
    {.codes = {' '},
     .text = KT_PAUSE,
     .bar_wide = "spc pause",
     .bar_narrow = "spc pause",
     .bar_drop = 7,
     .action = FB_ACT_PAUSE},
    {.codes = {'m'},
     .text = KT_MATERIAL,
     .bar_wide = "m material",
     .bar_narrow = "m mat",
     .bar_drop = 6,
     .action = FB_ACT_KNOB,
     .knob = material_knob,
     .sets = {PART(cfg.material)}},
    {.codes = {'+', '=', '-'},
     .down = '-',
     .text = KT_THICKNESS,
     .bar_wide = "+/- thickness",
     .bar_narrow = "+- thk",
     .bar_drop = 5,
     .action = FB_ACT_KNOB,
     .knob = thickness_knob,
     .sets = {PART(cfg.thickness_m)}},
    {.codes = {']', '['},
     .down = '[',
     .text = KT_INPUT,
     .bar_wide = "]/[ power",
     .bar_narrow = "][ pwr",
     .bar_drop = 4,
     .action = FB_ACT_KNOB,
     .knob = input_knob,
     .sets = {PART(now.power), PART(now.force), PART(now.target)}},
    {.codes = {'>', '<'},
     .down = '<',
     .text = KT_SPEED,
     .bar_wide = ">/< speed",
     .bar_narrow = ">< spd",
     .bar_drop = 1,
     .action = FB_ACT_SPEED},
    {.codes = {'\t'},
     .text = KT_PLOT,
     .bar_wide = "Tab plot",
     .bar_narrow = "Tab plot",
     .bar_drop = 2,
     .action = FB_ACT_PLOT_MODE},
    {.codes = {'z', 'Z'}, .down = 'Z', .text = KT_ZOOM, .action = FB_ACT_ZOOM},
    {.codes = {'p', 'P'},
     .down = 'P',
     .text = KT_PIN,
     .bar_wide = "p pin",
     .bar_narrow = "p pin",
     .bar_drop = 9,
     .action = FB_ACT_PIN},
    {.codes = {'r'},
     .text = KT_RERUN,
     .bar_wide = "r rerun (yours)",
     .bar_narrow = "r rerun",
     .bar_drop = 8,
     .action = FB_ACT_REPLAY,
     .command = "rerun"},
    {.codes = {'R'},
     .text = KT_REPLAY,
     .bar_wide = "R as written",
     .bar_narrow = "R orig",
     .bar_drop = 3,
     .action = FB_ACT_REPLAY,
     .command = "replay"},
    {.codes = {':'},
     .text = KT_COMMAND,
     .bar_wide = ": command",
     .bar_narrow = ": cmd",
     .action = FB_ACT_COMMAND_LINE},
    {.codes = {'?', 'h', KEY_F(1)},
     .text = KT_HELP,
     .bar_wide = "? help",
     .bar_narrow = "? help",
     .action = FB_ACT_HELP},
    {.codes = {'\r', '\n', KEY_ENTER}, .text = KT_LAST_MESSAGE, .action = FB_ACT_LAST_MESSAGE},
    {.codes = {12}, .text = KT_REPAINT, .action = FB_ACT_REPAINT},
    {.codes = {27}, .text = KT_CANCEL, .action = FB_ACT_CANCEL},
    {.text = KT_CTRL_C},
    {.codes = {KEY_RESIZE}, .over_pager = KEY_RESIZE, .action = FB_ACT_RESIZE},
};
enum { KEY_COUNT = sizeof KEYS / sizeof KEYS[0] };

const fb_key *keys_table(int *count)
{
    *count = KEY_COUNT;
    return KEYS;
}

const fb_key *keys_find(int code)
{
    for (int i = 0; i < KEY_COUNT; i++)
        for (int j = 0; j < 4 && KEYS[i].codes[j]; j++)
            if (KEYS[i].codes[j] == code)
                return &KEYS[i];
    return NULL;
}

int keys_direction(const fb_key *k, int code)
{
    return k->down && code == k->down ? -1 : 1;
}

bool keys_over_pager(const fb_key *k, int code)
{
    return k && k->over_pager && code == k->over_pager;
}

void keys_command(const fb_key *k, int dir, fb_status *st, char *cmd, size_t cmdlen, char *note,
                  size_t notelen)
{
    cmd[0] = note[0] = '\0';
    if (k->action == FB_ACT_SEND)
        snprintf(cmd, cmdlen, "%s", k->command);
    else if (k->action == FB_ACT_KNOB)
        k->knob(dir, st, cmd, cmdlen, note, notelen);
}

void keys_keep_knobs(fb_status *fresh, const fb_status *ours)
{
    for (int i = 0; i < KEY_COUNT; i++)
        for (int j = 0; j < 3 && KEYS[i].sets[j].size; j++)
            memcpy((char *)fresh + KEYS[i].sets[j].at, (const char *)ours + KEYS[i].sets[j].at,
                   KEYS[i].sets[j].size);
}

double keys_next_speed(int dir, double speed)
{
    double next = dir > 0 ? speed * 2.0 : speed / 2.0;
    return fmin(SPEED_MAX, fmax(SPEED_MIN, next));
}

static int bar_text(bool wide, int dropped, char *out, size_t len)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < KEY_COUNT; i++) {
        const fb_key *k = &KEYS[i];
        if (k->bar_wide && (k->bar_drop == 0 || k->bar_drop > dropped))
            used +=
                (size_t)snprintf(out + used, len - used, "%s%s", used ? (wide ? "  " : " ") : "",
                                 wide ? k->bar_wide : k->bar_narrow);
    }
    return (int)used;
}

const char *keys_bar(int width)
{
    static char bar[256];
    if (bar_text(true, 0, bar, sizeof bar) <= width)
        return bar;
    for (int dropped = 0; dropped < KEY_COUNT; dropped++)
        if (bar_text(false, dropped, bar, sizeof bar) <= width)
            break;
    return bar;
}
