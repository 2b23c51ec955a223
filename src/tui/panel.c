#include "panel.h"
#include "fingerbench/base/angle.h"

#include "fingerbench/model/spring.h"

#include <curses.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

enum { ITEMS = 12, ITEM_LEN = 96 };

typedef struct items {
    char text[ITEMS][ITEM_LEN];
    int ink[ITEMS];
    int count;
} items;

static void add(items *it, int ink, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

static void add(items *it, int ink, const char *fmt, ...)
{
    if (it->count == ITEMS)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(it->text[it->count], ITEM_LEN, fmt, ap);
    va_end(ap);
    it->ink[it->count++] = ink;
}

static void stiffness_item(items *it, const fb_status *st)
{
    const fb_config *cfg = &st->cfg;
    const double per_deg = FB_RAD_PER_DEG;
    bool same = st->stiffness[0] == st->stiffness[1] && st->stiffness[1] == st->stiffness[2] &&
                cfg->stiffness_source[0] == cfg->stiffness_source[1] &&
                cfg->stiffness_source[1] == cfg->stiffness_source[2];
    const char *src = spring_source_name(cfg->stiffness_source[0]);
    if (same)
        add(it, INK_NONE, "k %.3e N m/deg [%s]", st->stiffness[0] * per_deg, src);
    else
        add(it, INK_NONE, "k %.2e/%.2e/%.2e N m/deg", st->stiffness[0] * per_deg,
            st->stiffness[1] * per_deg, st->stiffness[2] * per_deg);
}

/* The input, or what the controller holds and whether its actuator is saturated. */
static void input_item(items *it, const fb_status *st)
{
    static const char *const MEASURES[] = {"q1", "q2", "q3", "defl"};
    const fb_sample *now = &st->now;
    if (!now->control_on) {
        add(it, INK_NONE, "%s %s (now %.3g %s)", st->power_mode ? "power" : "force", st->input,
            st->power_mode ? now->power : now->force, st->power_mode ? "W/cm" : "N");
        return;
    }
    const char *unit = now->control_measure == 3 ? "mm" : "deg";
    add(it, INK_NONE, "control %s %.2f -> %.2f %s, power %.3g W/cm",
        MEASURES[now->control_measure & 3], now->measured, now->target, unit, now->power);
    if (now->saturated)
        add(it, INK_ERROR, "SATURATED at %.3g W/cm", now->power);
}

/* "contact 0.0291 N at link 3", short enough to share a row at 80 columns. */
static void contact_item(items *it, const fb_sample *now)
{
    char links[24] = "";
    int touching = 0;
    for (int i = 0; i < 3; i++)
        if (now->contact_link_n[i] > 0.0)
            snprintf(links + strlen(links), sizeof links - strlen(links), " %d", i + 1);
    for (int i = 0; i < 3; i++)
        touching += now->contact_link_n[i] > 0.0;
    if (!touching) {
        add(it, INK_NONE, "contact %.4f N", now->contact_n);
        return;
    }
    add(it, INK_CONTACT, "contact %.4f N at link%s%s", now->contact_n, touching > 1 ? "s" : "",
        links);
}

/* The muscle's own temperature, short (the panel has three rows at 80 columns); past tmax
 * marked hot in the alarm colour and in words, and the limit's cut named. */
static void muscle_item(items *it, const fb_status *st)
{
    const fb_sample *now = &st->now;
    if (!st->power_mode)
        return;
    if (now->hot)
        add(it, INK_ERROR, "T %.0f C HOT > tmax %g C", now->temp_c, st->cfg.heat.tmax_c);
    else
        add(it, INK_NONE, "T %.0f C%s", now->temp_c, now->cut ? " limit: power cut" : "");
}

static void collect(items *it, const fb_status *st)
{
    const fb_config *cfg = &st->cfg;
    add(it, INK_NONE, "%s E %.4g GPa", cfg->material.name, cfg->material.youngs_pa / 1e9);
    add(it, INK_NONE, "thick %.2f/%.2f/%.2f mm", cfg->thickness_m[0] * 1e3,
        cfg->thickness_m[1] * 1e3, cfg->thickness_m[2] * 1e3);
    stiffness_item(it, st);
    add(it, INK_NONE, "model %s%s%s", config_variant_name(cfg->variant),
        cfg->inertia_from_links ? ", physical I" : "", cfg->limits_on ? ", stops" : "");
    input_item(it, st);
    const char *state = st->failed ? "STOPPED (error)" : st->paused ? "PAUSED" : "running";
    add(it, st->failed || st->lagging ? INK_ERROR : INK_NONE, "t %.2f s x%g %s%s", st->now.t,
        st->speed, state, st->lagging ? ", BEHIND real time" : "");
    muscle_item(it, st);
    add(it, INK_NONE, "peak q %.2f/%.2f/%.2f deg", st->peak_q[0], st->peak_q[1], st->peak_q[2]);
    add(it, INK_NONE, "peak defl %.2f mm", st->peak_defl);
    if (st->cfg.object_count)
        contact_item(it, &st->now);
    if (st->script[0])
        add(it, INK_NONE, "%s", st->script);
    if (st->unsaved)
        add(it, INK_NONE, "unsaved changes");
}

void panel_draw(void *window, const fb_status *st, const fb_theme *theme, bool one_per_line)
{
    WINDOW *w = window;
    int rows = getmaxy(w), cols = getmaxx(w);
    werase(w);
    items it = {.count = 0};
    collect(&it, st);
    int row = 0, col = 0;
    for (int i = 0; i < it.count && row < rows; i++) {
        int len = (int)strlen(it.text[i]);
        if (col > 0 && (one_per_line || col + len > cols)) {
            row++;
            col = 0;
            if (row >= rows)
                break;
        }
        wattron(w, theme_attr(theme, it.ink[i]));
        mvwprintw(w, row, col, "%.*s", cols - col, it.text[i]);
        wattroff(w, theme_attr(theme, it.ink[i]));
        col += len + 2;
    }
}
