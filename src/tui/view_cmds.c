#include "view_cmds.h"

#include "fingerbench/lang/commands.h"
#include "fingerbench/lang/grammar.h"
#include "fingerbench/lang/lexer.h"
#include "fingerbench/lang/units.h"

#include <stdio.h>
#include <string.h>

static int refuse(char *msg, size_t len, const char *text)
{
    snprintf(msg, len, "%s", text);
    return -1;
}

/* The usage line of the command the words name, from its grammar. */
static int refuse_usage(const fb_words *w, char *msg, size_t len)
{
    char usage[FB_GRAMMAR_LEN];
    commands_usage(commands_find(w->word[0]), usage, sizeof usage);
    snprintf(msg, len, "usage: %s", usage);
    return -1;
}

static int theme_cmd(const fb_view_targets *t, const fb_words *w, char *msg, size_t len)
{
    if (w->count == 1) {
        char names[THEME_NAMES_LEN];
        theme_names(names, sizeof names);
        snprintf(msg, len, "theme %s (themes: %s)", theme_name(t->theme->name), names);
        return 1;
    }
    int name = theme_by_name(w->word[1]);
    if (w->count > 2 || name < 0)
        return refuse_usage(w, msg, len);
    theme_set(t->theme, (fb_theme_name)name);
    snprintf(msg, len, "theme %s%s", theme_name(t->theme->name),
             name != THEME_MONO && !t->theme->can_color ? " (this terminal has no colour)" : "");
    return 1;
}

static int window_cmd(const fb_view_targets *t, const fb_words *w, char *msg, size_t len)
{
    if (w->count > 3)
        return refuse_usage(w, msg, len);
    if (w->count == 1) {
        char what[96];
        plot_view_describe(t->plot, what, sizeof what);
        snprintf(msg, len, "window: %s", what);
        return 1;
    }
    const char *arg = w->word[1];
    if (w->count == 2 && strcmp(arg, "all") == 0) {
        plot_view_show_all(t->plot);
    } else if (w->count == 2 && strcmp(arg, "follow") == 0) {
        plot_view_follow(t->plot);
    } else {
        double s;
        fb_error err;
        if (unit_parse(arg, w->count == 3 ? w->word[2] : NULL, FB_DIM_TIME, &s, &err)) {
            snprintf(msg, len, "window: %s", err.msg);
            return -1;
        }
        if (!(s >= PLOT_MIN_WINDOW_S && s <= PLOT_MAX_WINDOW_S)) {
            snprintf(msg, len, "window: %g s is outside %d .. %d s", s, PLOT_MIN_WINDOW_S,
                     PLOT_MAX_WINDOW_S);
            return -1;
        }
        plot_view_set_window(t->plot, s);
    }
    char what[96];
    plot_view_describe(t->plot, what, sizeof what);
    snprintf(msg, len, "window: %s", what);
    return 1;
}

static int pin_cmd(const fb_view_targets *t, const fb_words *w, char *msg, size_t len)
{
    const char *label = w->count > 1 ? w->word[1] : "";
    if (t->history->count == 0)
        return refuse(msg, len, "pin: there is no trace yet");
    char why[160];
    int slot = pins_add(t->pins, label, t->cfg, t->history, why, sizeof why);
    if (slot < 0)
        return refuse(msg, len, why);
    snprintf(msg, len, "pinned '%s' (%d of %d; unpin LABEL|all drops)", t->pins->slot[slot].label,
             pins_count(t->pins), PINS_MAX);
    return 1;
}

static int unpin_cmd(const fb_view_targets *t, const fb_words *w, char *msg, size_t len)
{
    const char *label = w->word[1];
    int n = pins_remove(t->pins, label);
    if (n == 0 && strcmp(label, "all") != 0) {
        snprintf(msg, len, "unpin: no pin '%.60s'", label);
        return -1;
    }
    snprintf(msg, len, "unpinned %d; %d left", n, pins_count(t->pins));
    return 1;
}

static int plot_sweep_cmd(const fb_view_targets *t, const fb_words *w, char *msg, size_t len)
{
    if (!t->sweep)
        return refuse(msg, len, "plot sweep: no sweep has finished yet");
    int column = w->count > 2 ? sweep_result_column(t->sweep, w->word[2]) : 0;
    if (column < 0) {
        char names[600];
        sweep_result_list_columns(t->sweep, names, sizeof names);
        snprintf(msg, len, "plot sweep: no column '%.40s' (the sweep has %s)", w->word[2], names);
        return -1;
    }
    if (plot_view_set_sweep(t->plot, t->sweep, column, msg, len))
        return -1;
    t->plot->mode = PLOT_SWEEP;
    snprintf(msg, len, "plot: %s (Tab: the next plot)", t->plot->sweep.title);
    return 1;
}

static int plot_cmd(const fb_view_targets *t, const fb_words *w, char *msg, size_t len)
{
    char names[200];
    plot_mode_list(names, sizeof names);
    int mode = w->count > 1 ? plot_mode_by_name(w->word[1]) : (int)t->plot->mode;
    if (mode < 0 || w->count > 3 || (w->count > 2 && mode != PLOT_SWEEP))
        return refuse_usage(w, msg, len);
    if (mode == PLOT_SWEEP && w->count > 1)
        return plot_sweep_cmd(t, w, msg, len);
    t->plot->mode = (fb_plot_mode)mode;
    plot_view_rescale(t->plot);
    snprintf(msg, len, "plot: %s (plots: %s)", plot_mode_info(t->plot->mode)->name, names);
    return 1;
}

typedef int (*view_fn)(const fb_view_targets *t, const fb_words *w, char *msg, size_t len);

/* By the command table's front id: the table names them. */
static const view_fn VIEWS[FB_FRONT_COUNT] = {
    [FB_FRONT_THEME] = theme_cmd, [FB_FRONT_WINDOW] = window_cmd, [FB_FRONT_PIN] = pin_cmd,
    [FB_FRONT_UNPIN] = unpin_cmd, [FB_FRONT_PLOT] = plot_cmd,
};

int view_command(const fb_view_targets *t, const fb_words *w, char *msg, size_t len)
{
    const fb_command *cmd = w->count > 0 ? commands_find(w->word[0]) : NULL;
    if (!cmd || !VIEWS[cmd->front])
        return 0;
    /* Checked by the grammar as a scene's line is: the same words, the same verdict. */
    int bad;
    fb_error err;
    if (commands_check_words(w, &bad, &err)) {
        snprintf(msg, len, "%s", err.msg);
        return -1;
    }
    return VIEWS[cmd->front](t, w, msg, len);
}

void view_pin_now(const fb_view_targets *t, char *msg, size_t len, bool *error)
{
    static fb_words none = {.count = 1};
    *error = pin_cmd(t, &none, msg, len) < 0;
}

void view_unpin_newest(const fb_view_targets *t, char *msg, size_t len)
{
    int slot = pins_newest(t->pins);
    if (slot < 0) {
        snprintf(msg, len, "no pins to drop");
        return;
    }
    char label[PIN_LABEL_LEN];
    snprintf(label, sizeof label, "%s", t->pins->slot[slot].label);
    pins_remove(t->pins, label);
    snprintf(msg, len, "unpinned '%s'; %d left", label, pins_count(t->pins));
}
