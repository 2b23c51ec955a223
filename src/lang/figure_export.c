/* Figures are drawn from a replay of the run so far (rerun.h), so they hold every sample and
 * need nothing from a front end. SVG is written by hand (a few elements: no dependency for
 * that); the axes get round ticks (1, 2 or 5 times a power of ten). Files go through the
 * write confinement (confine.c) and are written whole or not at all. */
#include "figure_export.h"

#include "fingerbench/lang/rerun.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 800, H = 500, LEFT = 80, RIGHT = 30, TOP = 50, BOTTOM = 60, MAX_SERIES = 3 };

typedef struct mode {
    const char *name, *title, *unit;
    int count;
    const char *series[MAX_SERIES];
    double (*value)(const fb_sample *s, int i);
} mode;

static double angle(const fb_sample *s, int i)
{
    return s->q_deg[i];
}
static double speed(const fb_sample *s, int i)
{
    return s->w_degs[i];
}
static double forces(const fb_sample *s, int i)
{
    return i == 0 ? s->force : s->tendon;
}
static double temperature(const fb_sample *s, int i)
{
    (void)i;
    return s->temp;
}
static double power(const fb_sample *s, int i)
{
    (void)i;
    return s->power;
}
static double deflection(const fb_sample *s, int i)
{
    (void)i;
    return s->defl_mm;
}

/* One entry a line reads better than reflowed. */
/* clang-format off */
static const mode MODES[] = {
    {"angles", "joint angles", "deg", 3, {"q1", "q2", "q3"}, angle},
    {"velocities", "joint speeds", "deg/s", 3, {"w1", "w2", "w3"}, speed},
    {"forces", "muscle and tendon force", "N", 2, {"force", "tendon"}, forces},
    {"temperature", "muscle temperature above ambient", "K", 1, {"temp"}, temperature},
    {"power", "heating power", "W/cm", 1, {"power"}, power},
    {"deflection", "fingertip deflection", "mm", 1, {"defl"}, deflection},
};
/* clang-format on */
enum { MODE_COUNT = sizeof MODES / sizeof MODES[0] };
static const char *const INKS[] = {"#1f77b4", "#d62728", "#2ca02c"};

typedef struct samples {
    fb_sample *s;
    long count, cap;
    int failed;
} samples;

static void collect(const fb_sample *sample, void *user)
{
    samples *set = user;
    if (set->count == set->cap) {
        long cap = set->cap ? set->cap * 2 : 4096;
        fb_sample *grown = realloc(set->s, sizeof *grown * (size_t)cap);
        if (!grown) {
            set->failed = 1;
            return;
        }
        set->s = grown;
        set->cap = cap;
    }
    set->s[set->count++] = *sample;
}

static int replay(fb_session *s, samples *set, fb_error *err)
{
    if (sim_time(s->sim) <= 0.0)
        return fb_fail(err, "export: nothing has run yet");
    fb_rerun how = {NULL, -1.0, collect, set, NULL, NULL};
    fb_session *copy = session_rerun(s, &how, err);
    if (!copy)
        return -1;
    if (sim_sample_due(session_sim(copy))) {
        fb_sample now;
        sim_sample_now(session_sim(copy), &now);
        collect(&now, set);
    }
    session_destroy(copy);
    return set->failed ? fb_fail(err, "export: out of memory for the samples") : 0;
}

typedef struct axis {
    double lo, hi, step;
} axis;

/* lo..hi widened to round ticks, about five of them. */
static axis round_axis(double lo, double hi)
{
    if (!(hi > lo)) {
        lo -= 1.0;
        hi += 1.0;
    }
    double raw = (hi - lo) / 5.0, mag = pow(10.0, floor(log10(raw))), f = raw / mag;
    double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
    return (axis){floor(lo / step + 1e-9) * step, ceil(hi / step - 1e-9) * step, step};
}

static double px(const axis *a, double v, double from, double to)
{
    return from + (v - a->lo) / (a->hi - a->lo) * (to - from);
}

static void svg_axes(FILE *out, const axis *x, const axis *y, const char *xlabel,
                     const char *ylabel, const char *title)
{
    fprintf(out,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 "
            "%d %d\" font-family=\"sans-serif\" font-size=\"14\">\n"
            "<title>%s</title>\n<rect width=\"%d\" height=\"%d\" fill=\"white\"/>\n"
            "<text x=\"%d\" y=\"30\" text-anchor=\"middle\" font-size=\"18\">%s</text>\n",
            W, H, W, H, title, W, H, W / 2, title);
    fprintf(out,
            "<g class=\"axes\" stroke=\"black\" fill=\"none\">\n<rect x=\"%d\" y=\"%d\" "
            "width=\"%d\" height=\"%d\"/>\n",
            LEFT, TOP, W - LEFT - RIGHT, H - TOP - BOTTOM);
    for (double v = x->lo; v <= x->hi + x->step * 1e-6; v += x->step) {
        double p = px(x, v, LEFT, W - RIGHT);
        fprintf(out, "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\"/>\n", p, H - BOTTOM, p,
                H - BOTTOM + 6);
        fprintf(out,
                "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\" stroke=\"none\" "
                "fill=\"black\">%g</text>\n",
                p, H - BOTTOM + 22, fabs(v) < x->step * 1e-6 ? 0.0 : v);
    }
    for (double v = y->lo; v <= y->hi + y->step * 1e-6; v += y->step) {
        double p = px(y, v, H - BOTTOM, TOP);
        fprintf(out, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\"/>\n", LEFT - 6, p, LEFT, p);
        fprintf(out,
                "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\" stroke=\"none\" "
                "fill=\"black\">%g</text>\n",
                LEFT - 10, p + 5, fabs(v) < y->step * 1e-6 ? 0.0 : v);
    }
    fprintf(out, "</g>\n<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%s</text>\n", W / 2, H - 15,
            xlabel);
    fprintf(out,
            "<text x=\"20\" y=\"%d\" text-anchor=\"middle\" transform=\"rotate(-90 20 %d)\">"
            "%s</text>\n",
            H / 2, H / 2, ylabel);
}

static void svg_series(FILE *out, const samples *set, const mode *m, int i, const axis *x,
                       const axis *y)
{
    fprintf(out,
            "<polyline class=\"series\" id=\"%s\" fill=\"none\" stroke=\"%s\" "
            "stroke-width=\"2\" points=\"",
            m->series[i], INKS[i]);
    for (long k = 0; k < set->count; k++)
        fprintf(out, "%s%.2f,%.2f", k ? " " : "", px(x, set->s[k].t, LEFT, W - RIGHT),
                px(y, m->value(&set->s[k], i), H - BOTTOM, TOP));
    fprintf(out, "\"/>\n");
    int ly = TOP + 20 + 20 * i;
    fprintf(out,
            "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"%s\" stroke-width=\"2\"/>"
            "<text x=\"%d\" y=\"%d\">%s</text>\n",
            W - RIGHT - 90, ly, W - RIGHT - 60, ly, INKS[i], W - RIGHT - 52, ly + 5, m->series[i]);
}

static void value_range(const samples *set, const mode *m, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (long k = 0; k < set->count; k++)
        for (int i = 0; i < m->count; i++) {
            double v = m->value(&set->s[k], i);
            *lo = fmin(*lo, v);
            *hi = fmax(*hi, v);
        }
}

static void write_plot_svg(FILE *out, const samples *set, const mode *m)
{
    double lo, hi;
    value_range(set, m, &lo, &hi);
    axis x = round_axis(0.0, set->s[set->count - 1].t), y = round_axis(lo, hi);
    char ylabel[64], title[96];
    snprintf(ylabel, sizeof ylabel, "%s (%s)", m->title, m->unit);
    snprintf(title, sizeof title, "fingerbench: %s", m->title);
    svg_axes(out, &x, &y, "t (s)", ylabel, title);
    for (int i = 0; i < m->count; i++)
        svg_series(out, set, m, i, &x, &y);
    fprintf(out, "</svg>\n");
}

/* The finger now (links and joints) over the fingertip's trail, in mm, one scale both ways. */
static void write_finger_svg(FILE *out, const samples *set)
{
    double lo = INFINITY, hi = -INFINITY;
    for (long k = 0; k < set->count; k++)
        for (int j = 0; j < 4; j++)
            for (int d = 0; d < 2; d++) {
                lo = fmin(lo, set->s[k].joint_mm[j][d]);
                hi = fmax(hi, set->s[k].joint_mm[j][d]);
            }
    axis a = round_axis(lo, hi), x = a;
    /* one scale both ways: x spans more millimetres, as the area is wider than tall */
    x.hi = a.lo + (a.hi - a.lo) * (double)(W - LEFT - RIGHT) / (double)(H - TOP - BOTTOM);
    svg_axes(out, &x, &a, "x (mm)", "y (mm)", "fingerbench: the finger and its fingertip's trail");
    fprintf(out, "<g class=\"trail\"><polyline id=\"trail\" fill=\"none\" stroke=\"#999999\" "
                 "stroke-dasharray=\"4 3\" points=\"");
    for (long k = 0; k < set->count; k++)
        fprintf(out, "%s%.2f,%.2f", k ? " " : "", px(&x, set->s[k].joint_mm[3][0], LEFT, W - RIGHT),
                px(&a, set->s[k].joint_mm[3][1], H - BOTTOM, TOP));
    fprintf(out, "\"/></g>\n<g class=\"finger\" stroke=\"#1f77b4\" stroke-width=\"6\" "
                 "stroke-linecap=\"round\">\n<polyline id=\"finger\" fill=\"none\" points=\"");
    const fb_sample *now = &set->s[set->count - 1];
    for (int j = 0; j < 4; j++)
        fprintf(out, "%s%.2f,%.2f", j ? " " : "", px(&x, now->joint_mm[j][0], LEFT, W - RIGHT),
                px(&a, now->joint_mm[j][1], H - BOTTOM, TOP));
    fprintf(out, "\"/>\n");
    for (int j = 0; j < 4; j++)
        fprintf(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"5\" fill=\"black\" stroke=\"none\"/>\n",
                px(&x, now->joint_mm[j][0], LEFT, W - RIGHT),
                px(&a, now->joint_mm[j][1], H - BOTTOM, TOP));
    fprintf(out, "</g>\n<text x=\"%d\" y=\"%d\" text-anchor=\"end\">t = %g s</text>\n</svg>\n",
            W - RIGHT, TOP - 8, now->t);
}

/* A CSV of the series (display units) and a script that plots it to FILE.png. */
static void write_gnuplot(FILE *script, FILE *data, const samples *set, const mode *m,
                          const char *data_name, const char *png_name)
{
    fprintf(data, "t_s");
    for (int i = 0; i < m->count; i++)
        fprintf(data, ",%s", m->series[i]);
    fputc('\n', data);
    for (long k = 0; k < set->count; k++) {
        fprintf(data, "%.10g", set->s[k].t);
        for (int i = 0; i < m->count; i++)
            fprintf(data, ",%.10g", m->value(&set->s[k], i));
        fputc('\n', data);
    }
    fprintf(script,
            "# fingerbench: %s of the run; `gnuplot FILE.gp` in this folder writes %s\n"
            "set datafile separator ','\nset terminal png size %d,%d\nset output '%s'\n"
            "set title 'fingerbench: %s'\nset xlabel 't (s)'\nset ylabel '%s (%s)'\n"
            "set key top right\nset grid\nplot ",
            m->title, png_name, W, H, png_name, m->title, m->title, m->unit);
    for (int i = 0; i < m->count; i++)
        fprintf(script, "%s'%s' using 1:%d skip 1 with lines lw 2 lc rgb '%s' title '%s'",
                i ? ", " : "", data_name, i + 2, INKS[i], m->series[i]);
    fprintf(script, "\n");
}

static const mode *find_mode(fb_call *c, int i, fb_error *err)
{
    if (i >= c->words->count)
        return &MODES[0];
    for (int k = 0; k < MODE_COUNT; k++)
        if (strcmp(c->words->word[i], MODES[k].name) == 0)
            return &MODES[k];
    c->bad_word = i;
    fb_fail(err,
            "export: no plot '%s' (angles, velocities, forces, temperature, power, "
            "deflection)",
            c->words->word[i]);
    return NULL;
}

/* Renders into memory with `draw`, then writes the file whole. */
static int write_text(const char *path, void (*draw)(FILE *, const samples *, const mode *),
                      const samples *set, const mode *m, fb_error *err)
{
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    if (!out)
        return fb_fail(err, "export: out of memory");
    draw(out, set, m);
    int rc = fclose(out) != 0 ? fb_fail(err, "export: out of memory")
                              : session_write_atomically("export", path, text, err);
    free(text);
    return rc;
}

static void draw_plot(FILE *out, const samples *set, const mode *m)
{
    write_plot_svg(out, set, m);
}

static void draw_finger(FILE *out, const samples *set, const mode *m)
{
    (void)m;
    write_finger_svg(out, set);
}

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* FILE.gp, and beside it FILE.csv (its data) and the name of FILE.png (its output). */
static int export_gnuplot(fb_session *s, const char *path, const samples *set, const mode *m,
                          fb_error *err)
{
    char stem[PATH_MAX], data_path[PATH_MAX + 8], png[PATH_MAX + 8];
    snprintf(stem, sizeof stem, "%s", path);
    size_t n = strlen(stem);
    if (n > 3 && strcmp(stem + n - 3, ".gp") == 0)
        stem[n - 3] = '\0';
    snprintf(data_path, sizeof data_path, "%s.csv", stem);
    snprintf(png, sizeof png, "%s.png", base_name(stem));
    char *script = NULL, *data = NULL;
    size_t script_len = 0, data_len = 0;
    FILE *a = open_memstream(&script, &script_len), *b = open_memstream(&data, &data_len);
    int rc = a && b ? 0 : fb_fail(err, "export: out of memory");
    if (rc == 0)
        write_gnuplot(a, b, set, m, base_name(data_path), png);
    if (a)
        fclose(a);
    if (b)
        fclose(b);
    (void)s;
    if (rc == 0)
        rc = session_write_atomically("export", data_path, data, err);
    if (rc == 0)
        rc = session_write_atomically("export", path, script, err);
    free(script);
    free(data);
    return rc;
}

int export_figure(fb_session *s, fb_call *c, fb_error *err)
{
    const char *what = c->words->word[1];
    bool finger = strcmp(what, "finger") == 0, gnuplot = strcmp(what, "gnuplot") == 0;
    if (call_need(c, 2, gnuplot ? "a file name (FILE.gp)" : "a file name (FILE.svg)", err) ||
        call_end(c, finger ? 3 : 4, err))
        return -1;
    const mode *m = finger ? &MODES[0] : find_mode(c, 3, err);
    if (!m)
        return -1;
    c->bad_word = 2;
    char path[PATH_MAX];
    int may = session_output_path(s, "export", c->words->word[2], path, sizeof path, err);
    if (may != 0)
        return may < 0 ? -1 : 0;
    if (strcmp(path, "-") == 0)
        return fb_fail(err, "export: give a file name");
    samples set = {NULL, 0, 0, 0};
    int rc = replay(s, &set, err);
    if (rc == 0 && set.count == 0)
        rc = fb_fail(err, "export: no samples yet");
    if (rc == 0)
        rc = gnuplot ? export_gnuplot(s, path, &set, m, err)
                     : write_text(path, finger ? draw_finger : draw_plot, &set, m, err);
    free(set.s);
    if (rc == 0)
        session_printf(s, "export: wrote %s", path);
    return rc;
}
