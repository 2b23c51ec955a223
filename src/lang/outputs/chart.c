/* SVG by hand: a few elements (rect, line, polyline, circle, text), so no dependency for it.
 * Panels are stacked in the plot area and share the x axis; the legend sits at the top right. */
#include "fingerbench/lang/outputs/chart.h"

#include "fingerbench/base/numfmt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { W = 800, H = 500, LEFT = 80, RIGHT = 30, TOP = 50, BOTTOM = 60, GAP = 18 };

static const char *const OKABE_ITO[OKABE_COUNT] = {
    [OKABE_BLACK] = "#000000",      [OKABE_ORANGE] = "#E69F00", [OKABE_SKY_BLUE] = "#56B4E9",
    [OKABE_GREEN] = "#009E73",      [OKABE_YELLOW] = "#F0E442", [OKABE_BLUE] = "#0072B2",
    [OKABE_VERMILLION] = "#D55E00", [OKABE_PURPLE] = "#CC79A7"};

/* -1: grey, for what is drawn behind (the fingertip's path) and sweeps of many lines. */
static const int INK_COLOURS[CHART_INKS] = {
    OKABE_BLUE,     OKABE_VERMILLION, OKABE_GREEN, OKABE_ORANGE, OKABE_PURPLE,
    OKABE_SKY_BLUE, OKABE_BLACK,      -1,          -1,           -1};

const char *okabe_ito_hex(fb_okabe_ito colour)
{
    return OKABE_ITO[colour >= 0 && colour < OKABE_COUNT ? colour : OKABE_BLACK];
}

const char *chart_ink_color(int ink)
{
    int colour = INK_COLOURS[((ink % CHART_INKS) + CHART_INKS) % CHART_INKS];
    return colour < 0 ? "#7F7F7F" : OKABE_ITO[colour];
}

unsigned chart_style_dots(fb_chart_style style)
{
    switch (style) {
    case CHART_DASHED:
        return 0x3F; /* 6 on, 2 off */
    case CHART_DOTTED:
        return 0x55; /* 1 on, 1 off */
    case CHART_DASH_DOT:
        return 0x27; /* 3 on, 2 off, 1 on, 2 off */
    default:
        return 0xFF;
    }
}

void chart_init(fb_chart *c, const char *title, const char *xlabel)
{
    memset(c, 0, sizeof *c);
    snprintf(c->title, sizeof c->title, "%s", title);
    snprintf(c->xlabel, sizeof c->xlabel, "%s", xlabel);
    c->panels = 1;
}

void chart_free(fb_chart *c)
{
    for (int i = 0; i < c->count; i++) {
        free(c->series[i].x);
        free(c->series[i].y);
    }
    free(c->series);
    c->series = NULL;
    c->count = c->cap = 0;
}

int chart_copy(fb_chart *dst, const fb_chart *src)
{
    *dst = *src;
    dst->series = NULL;
    dst->count = dst->cap = 0;
    for (int i = 0; i < src->count; i++) {
        const fb_chart_series *from = &src->series[i];
        fb_chart_series *to =
            chart_add_series(dst, from->id, from->label, from->panel, from->ink, from->style);
        for (long k = 0; to && k < from->count; k++)
            if (chart_push(to, from->x[k], from->y[k]))
                to = NULL;
        if (!to) {
            chart_free(dst);
            return -1;
        }
    }
    return 0;
}

fb_chart_series *chart_add_series(fb_chart *c, const char *id, const char *label, int panel,
                                  int ink, fb_chart_style style)
{
    if (c->count == c->cap) {
        int cap = c->cap ? c->cap * 2 : 8;
        fb_chart_series *grown = realloc(c->series, sizeof *grown * (size_t)cap);
        if (!grown)
            return NULL;
        c->series = grown;
        c->cap = cap;
    }
    fb_chart_series *s = &c->series[c->count++];
    memset(s, 0, sizeof *s);
    snprintf(s->id, sizeof s->id, "%s", id);
    snprintf(s->label, sizeof s->label, "%s", label);
    s->panel = panel >= 0 && panel < CHART_MAX_PANELS ? panel : 0;
    s->ink = ((ink % CHART_INKS) + CHART_INKS) % CHART_INKS;
    s->style = style;
    return s;
}

int chart_push(fb_chart_series *s, double x, double y)
{
    if (s->count == s->cap) {
        long cap = s->cap ? s->cap * 2 : 1024;
        double *nx = realloc(s->x, sizeof *nx * (size_t)cap);
        if (!nx)
            return -1;
        s->x = nx;
        double *ny = realloc(s->y, sizeof *ny * (size_t)cap);
        if (!ny)
            return -1;
        s->y = ny;
        s->cap = cap;
    }
    s->x[s->count] = x;
    s->y[s->count++] = y;
    return 0;
}

void chart_fit_y(fb_chart *c, int max_ticks)
{
    for (int p = 0; p < c->panels; p++) {
        double lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < c->count; i++)
            for (long k = 0; c->series[i].panel == p && k < c->series[i].count; k++)
                if (isfinite(c->series[i].y[k])) {
                    lo = fmin(lo, c->series[i].y[k]);
                    hi = fmax(hi, c->series[i].y[k]);
                }
        axis_fit(lo, hi, max_ticks, &c->y[p]);
    }
}

/* Text for an element's content or attribute: labels come from users (a pin's, a ghost's). */
static void put_escaped(FILE *out, const char *text)
{
    for (const char *p = text; *p; p++) {
        switch (*p) {
        case '<':
            fputs("&lt;", out);
            break;
        case '>':
            fputs("&gt;", out);
            break;
        case '&':
            fputs("&amp;", out);
            break;
        case '"':
            fputs("&quot;", out);
            break;
        default:
            fputc(*p, out);
        }
    }
}

/* Where panel p lies on the page, top and bottom pixel rows. */
typedef struct frame {
    double top, bottom;
} frame;

static frame panel_frame(const fb_chart *c, int p)
{
    int n = c->panels > 0 ? c->panels : 1;
    double height = (double)(H - TOP - BOTTOM - GAP * (n - 1)) / n;
    double top = TOP + p * (height + GAP);
    return (frame){top, top + height};
}

static double px(const fb_axis *a, double v)
{
    return LEFT + (v - a->lo) / (a->hi - a->lo) * (W - LEFT - RIGHT);
}

static double py(const fb_axis *a, const frame *f, double v)
{
    return f->bottom + (v - a->lo) / (a->hi - a->lo) * (f->top - f->bottom);
}

static void write_tick_label(FILE *out, double v, double step)
{
    fprintf(out, "%.*f", axis_decimals(step), fabs(v) < step * 1e-9 ? 0.0 : v);
}

static void write_x_axis(FILE *out, const fb_chart *c, const fb_axis *x)
{
    frame last = panel_frame(c, c->panels - 1);
    fprintf(out, "<g class=\"x-axis\" data-lo=\"%.9g\" data-hi=\"%.9g\" stroke=\"black\">\n", x->lo,
            x->hi);
    for (int k = 0; k < x->ticks; k++) {
        double p = px(x, x->tick[k]);
        fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>", p, last.bottom, p,
                last.bottom + 6);
        fprintf(out,
                "<text class=\"tick\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" "
                "stroke=\"none\">",
                p, last.bottom + 22);
        write_tick_label(out, x->tick[k], x->step);
        fprintf(out, "</text>\n");
    }
    fprintf(out, "</g>\n<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">", W / 2, H - 15);
    put_escaped(out, c->xlabel);
    fprintf(out, "</text>\n");
}

static void write_panel(FILE *out, const fb_chart *c, int p)
{
    frame f = panel_frame(c, p);
    const fb_axis *y = &c->y[p];
    fprintf(out,
            "<g class=\"panel\" data-lo=\"%.9g\" data-hi=\"%.9g\" stroke=\"black\" "
            "fill=\"none\">\n<rect x=\"%d\" y=\"%.1f\" width=\"%d\" height=\"%.1f\"/>\n",
            y->lo, y->hi, LEFT, f.top, W - LEFT - RIGHT, f.bottom - f.top);
    for (int k = 0; k < y->ticks; k++) {
        double q = py(y, &f, y->tick[k]);
        fprintf(out, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\"/>", LEFT - 6, q, LEFT, q);
        fprintf(out,
                "<text class=\"tick\" x=\"%d\" y=\"%.1f\" text-anchor=\"end\" stroke=\"none\" "
                "fill=\"black\">",
                LEFT - 10, q + 5);
        write_tick_label(out, y->tick[k], y->step);
        fprintf(out, "</text>\n");
    }
    double mid = (f.top + f.bottom) / 2.0;
    fprintf(out,
            "</g>\n<text x=\"20\" y=\"%.1f\" text-anchor=\"middle\" transform=\"rotate(-90 20 "
            "%.1f)\">",
            mid, mid);
    put_escaped(out, c->ylabel[p]);
    fprintf(out, "</text>\n");
}

/* The dashes of chart_style_dots, two pixels a dot, over its shortest period: "12 4" for 6 on
 * and 2 off, "2 2" for every other dot. */
static void write_dasharray(FILE *out, unsigned dots)
{
    if (dots == 0xFF)
        return;
    int period = 8;
    while (period > 1 && ((dots >> period / 2) & 0xFF) == (dots & ((1u << (8 - period / 2)) - 1)))
        period /= 2;
    fprintf(out, " stroke-dasharray=\"");
    for (int i = 0, run = 0; i < period; i++) {
        run++;
        if (i == period - 1 || ((dots >> i) & 1) != ((dots >> (i + 1)) & 1)) {
            fprintf(out, "%s%d", i + 1 == run ? "" : " ", 2 * run);
            run = 0;
        }
    }
    fprintf(out, "\"");
}

static void write_stroke(FILE *out, const fb_chart_series *s)
{
    if (s->style == CHART_TRAIL)
        fprintf(out, "stroke-width=\"1.5\" stroke-dasharray=\"4 3\"");
    else if (s->style == CHART_JOINTS)
        fprintf(out, "stroke-width=\"6\" stroke-linecap=\"round\"");
    else
        fprintf(out, "stroke-width=\"2\"");
    if (s->style != CHART_TRAIL)
        write_dasharray(out, chart_style_dots(s->style));
}

static bool has_points(const fb_chart_series *s)
{
    for (long k = 0; k < s->count; k++)
        if (isfinite(s->x[k]) && isfinite(s->y[k]))
            return true;
    return false;
}

/* A series with no point in the window (a pin from before it) is left out: an empty polyline
 * is valid SVG, but some converters (ImageMagick) stop drawing at it. */
static void write_series(FILE *out, const fb_chart *c, const fb_axis *x, const fb_chart_series *s)
{
    if (!has_points(s))
        return;
    frame f = panel_frame(c, s->panel);
    const fb_axis *y = &c->y[s->panel];
    fprintf(out, "<polyline class=\"series\" id=\"");
    put_escaped(out, s->id);
    fprintf(out, "\" fill=\"none\" stroke=\"%s\" ", chart_ink_color(s->ink));
    write_stroke(out, s);
    fprintf(out, " points=\"");
    bool first = true;
    char pair[2 * NUMFMT_ROOM + 2];
    for (long k = 0; k < s->count; k++)
        if (isfinite(s->x[k]) && isfinite(s->y[k])) {
            char *p = pair;
            if (!first)
                *p++ = ' ';
            p = numfmt_fixed(p, px(x, s->x[k]), 2);
            *p++ = ',';
            p = numfmt_fixed(p, py(y, &f, s->y[k]), 2);
            fwrite(pair, 1, (size_t)(p - pair), out);
            first = false;
        }
    fprintf(out, "\"/>\n");
    for (long k = 0; s->style == CHART_JOINTS && k < s->count; k++)
        fprintf(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"5\" fill=\"black\"/>\n", px(x, s->x[k]),
                py(y, &f, s->y[k]));
}

/* On a pale box, so that it reads over the lines it may lie on. */
static void write_legend(FILE *out, const fb_chart *c)
{
    int row = 0, rows = 0;
    size_t widest = 0;
    for (int i = 0; i < c->count; i++)
        if (c->series[i].label[0]) {
            rows++;
            widest = strlen(c->series[i].label) > widest ? strlen(c->series[i].label) : widest;
        }
    if (rows == 0)
        return;
    int box = 56 + 8 * (int)widest;
    fprintf(out,
            "<g class=\"legend\">\n<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" "
            "fill=\"white\" fill-opacity=\"0.85\" stroke=\"#cccccc\"/>\n",
            W - RIGHT - 4 - box, TOP + 6, box, 20 * rows + 8);
    for (int i = 0; i < c->count; i++) {
        const fb_chart_series *s = &c->series[i];
        if (!s->label[0])
            continue;
        int ly = TOP + 20 + 20 * row++;
        fprintf(out, "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"%s\" ", W - RIGHT - 40,
                ly, W - RIGHT - 10, ly, chart_ink_color(s->ink));
        write_stroke(out, s);
        fprintf(out, "/><text x=\"%d\" y=\"%d\" text-anchor=\"end\">", W - RIGHT - 46, ly + 5);
        put_escaped(out, s->label);
        fprintf(out, "</text>\n");
    }
    fprintf(out, "</g>\n");
}

/* With one scale both ways, x spans more of its unit, as the plot area is wider than tall. */
static fb_axis x_axis_of(const fb_chart *c)
{
    if (!c->equal_scale)
        return c->x;
    fb_axis x;
    double span = (c->y[0].hi - c->y[0].lo) * (double)(W - LEFT - RIGHT) /
                  (panel_frame(c, 0).bottom - panel_frame(c, 0).top);
    axis_ticks(c->x.lo, c->x.lo + span, 8, &x);
    return x;
}

void chart_write_svg(const fb_chart *c, FILE *out)
{
    fprintf(out,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 "
            "%d %d\" font-family=\"sans-serif\" font-size=\"14\">\n<title>",
            W, H, W, H);
    put_escaped(out, c->title);
    fprintf(out,
            "</title>\n<rect width=\"%d\" height=\"%d\" fill=\"white\"/>\n"
            "<text x=\"%d\" y=\"30\" text-anchor=\"middle\" font-size=\"18\">",
            W, H, W / 2);
    put_escaped(out, c->title);
    fprintf(out, "</text>\n");
    fb_axis x = x_axis_of(c);
    for (int p = 0; p < c->panels; p++)
        write_panel(out, c, p);
    write_x_axis(out, c, &x);
    for (int i = 0; i < c->count; i++)
        write_series(out, c, &x, &c->series[i]);
    write_legend(out, c);
    if (c->note[0]) {
        fprintf(out, "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">", W - RIGHT, TOP - 8);
        put_escaped(out, c->note);
        fprintf(out, "</text>\n");
    }
    fprintf(out, "</svg>\n");
}
