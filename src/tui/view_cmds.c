#include "view_cmds.h"

#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/outputs/plot_axis.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int refuse(char *msg, size_t len, const char *text)
{
    snprintf(msg, len, "%s", text);
    return -1;
}

static int theme_cmd(const fb_view_targets *t, const fb_args *a, char *msg, size_t len)
{
    const char *word = args_which(a, "dark|light|mono");
    if (!word) {
        char names[THEME_NAMES_LEN];
        theme_names(names, sizeof names);
        snprintf(msg, len, "theme %s (themes: %s)", theme_name(t->theme->name), names);
        return 1;
    }
    int name = theme_by_name(word);
    theme_set(t->theme, (fb_theme_name)name);
    snprintf(msg, len, "theme %s%s", theme_name(t->theme->name),
             name != THEME_MONO && !t->theme->can_color ? " (this terminal has no colour)" : "");
    return 1;
}

static int window_cmd(const fb_view_targets *t, const fb_args *a, char *msg, size_t len)
{
    const fb_arg *duration = args_at(a, "DURATION", 0);
    double span = 0.0;
    fb_error err;
    if (args_has(a, "all")) {
        plot_view_show_all(t->plot);
    } else if (args_has(a, "follow")) {
        plot_view_follow(t->plot);
    } else if (duration) {
        if (plot_window_span(duration, &span, &err)) {
            snprintf(msg, len, "window: %s", err.msg);
            return -1;
        }
        plot_view_set_window(t->plot, span);
    }
    char what[96];
    plot_view_describe(t->plot, what, sizeof what);
    snprintf(msg, len, "window: %s", what);
    return 1;
}

static int pin_cmd(const fb_view_targets *t, const fb_args *a, char *msg, size_t len)
{
    const char *label = args_word(a, "LABEL");
    if (t->history->count == 0)
        return refuse(msg, len, "pin: there is no trace yet");
    char why[160];
    int slot = pins_add(t->pins, label ? label : "", t->cfg, t->history, why, sizeof why);
    if (slot < 0)
        return refuse(msg, len, why);
    snprintf(msg, len, "pinned '%s' (%d of %d; unpin LABEL|all drops)", t->pins->slot[slot].label,
             pins_count(t->pins), PINS_MAX);
    return 1;
}

static int unpin_cmd(const fb_view_targets *t, const fb_args *a, char *msg, size_t len)
{
    bool all = args_has(a, "all");
    const char *label = all ? "all" : args_word(a, "LABEL");
    int n = pins_remove(t->pins, label);
    if (n == 0 && !all) {
        snprintf(msg, len, "unpin: no pin '%.60s'", label);
        return -1;
    }
    snprintf(msg, len, "unpinned %d; %d left", n, pins_count(t->pins));
    return 1;
}

static int plot_sweep_cmd(const fb_view_targets *t, const fb_args *a, char *msg, size_t len)
{
    if (!t->sweep)
        return refuse(msg, len, "plot sweep: no sweep has finished yet");
    const char *name = args_word(a, "COLUMN");
    int column = name ? sweep_result_column(t->sweep, name) : 0;
    if (column < 0) {
        char names[600];
        sweep_result_list_columns(t->sweep, names, sizeof names);
        snprintf(msg, len, "plot sweep: no column '%.40s' (the sweep has %s)", name, names);
        return -1;
    }
    if (plot_view_set_sweep(t->plot, t->sweep, column, msg, len))
        return -1;
    t->plot->mode = PLOT_SWEEP;
    snprintf(msg, len, "plot: %s (Tab: the next plot)", t->plot->sweep.title);
    return 1;
}

static int plot_cmd(const fb_view_targets *t, const fb_args *a, char *msg, size_t len)
{
    if (args_has(a, "sweep"))
        return plot_sweep_cmd(t, a, msg, len);
    char names[200];
    plot_mode_list(names, sizeof names);
    const char *mode = args_word(a, "MODE");
    if (mode)
        t->plot->mode = (fb_plot_mode)plot_mode_by_name(mode);
    plot_view_rescale(t->plot);
    snprintf(msg, len, "plot: %s (plots: %s)", plot_mode_info(t->plot->mode)->name, names);
    return 1;
}

typedef int (*view_fn)(const fb_view_targets *t, const fb_args *a, char *msg, size_t len);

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
    /* Read by the grammar as a scene's line is: the same words, the same verdict. */
    fb_args *a = malloc(sizeof *a);
    int bad, rc = -1;
    fb_error err;
    if (!a)
        snprintf(msg, len, "%s: out of memory", cmd->name);
    else if (commands_parse(w, a, &bad, &err))
        snprintf(msg, len, "%s", err.msg);
    else
        rc = VIEWS[cmd->front](t, a, msg, len);
    free(a);
    return rc;
}

void view_pin_now(const fb_view_targets *t, char *msg, size_t len, bool *error)
{
    static const fb_args none = {0};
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
