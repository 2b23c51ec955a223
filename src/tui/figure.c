#include "figure.h"

#include "fingerbench/model/contact.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { TRAIL_SAMPLES = 300, TRAIL_STRIDE = 6, ZOOM_TRAIL_SAMPLES = 100 };

static const double BASE_HALF_MM = 4.0, BASE_BACK_MM = 1.5;

typedef struct pose {
    double joint[4][2];     /* base (MCP), PIP, DIP, fingertip, mm */
    double tendon[3][2][2]; /* per link: its two ends, offset e to the flexion side */
    double base[2][2];      /* the wall behind the MCP joint */
} pose;

static pose pose_of(const fb_sample *s, const fb_config *cfg)
{
    pose p;
    memcpy(p.joint, s->joint_mm, sizeof p.joint);
    double e = cfg->offset_m * 1e3;
    for (int i = 0; i < 3; i++) {
        const double *a = s->joint_mm[i], *b = s->joint_mm[i + 1];
        double dx = b[0] - a[0], dy = b[1] - a[1], len = hypot(dx, dy);
        double nx = len > 0.0 ? -dy / len * e : 0.0, ny = len > 0.0 ? dx / len * e : 0.0;
        double ends[2][2] = {{a[0] + nx, a[1] + ny}, {b[0] + nx, b[1] + ny}};
        memcpy(p.tendon[i], ends, sizeof ends);
    }
    double ux = cos(cfg->phi0_rad), uy = sin(cfg->phi0_rad);
    double wall[2][2] = {
        {-uy * BASE_HALF_MM - ux * BASE_BACK_MM, ux * BASE_HALF_MM - uy * BASE_BACK_MM},
        {uy * BASE_HALF_MM - ux * BASE_BACK_MM, -ux * BASE_HALF_MM - uy * BASE_BACK_MM}};
    memcpy(p.base, wall, sizeof wall);
    return p;
}

/* An object's centre and radius, mm. */
static void object_mm(const fb_object *o, double centre[2], double *radius)
{
    centre[0] = o->x * 1e3;
    centre[1] = o->y * 1e3;
    *radius = o->radius * 1e3;
}

/* What the zoom must keep in view: the pose now, the objects, and the fingertip's last second;
 * older trail may fall off the edge rather than keep a finger that has curled up small. */
static fb_box extent(const pose *p, const fb_config *cfg, const fb_history *h)
{
    fb_box b = box_empty();
    for (int k = 0; k < cfg->object_count; k++) {
        double c[2], r;
        object_mm(&cfg->objects[k], c, &r);
        box_add(&b, c[0] - r, c[1] - r);
        box_add(&b, c[0] + r, c[1] + r);
    }
    for (int i = 0; i < 4; i++)
        box_add(&b, p->joint[i][0], p->joint[i][1]);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 2; k++)
            box_add(&b, p->tendon[i][k][0], p->tendon[i][k][1]);
    for (int k = 0; k < 2; k++)
        box_add(&b, p->base[k][0], p->base[k][1]);
    int first = h->count > ZOOM_TRAIL_SAMPLES ? h->count - ZOOM_TRAIL_SAMPLES : 0;
    for (int i = first; i < h->count; i += TRAIL_STRIDE)
        box_add(&b, history_at(h, i)->joint_mm[3][0], history_at(h, i)->joint_mm[3][1]);
    return b;
}

static void segment(fb_canvas *c, const fb_figure_view *v, const double a[2], const double b[2],
                    int ink, fb_stroke style)
{
    canvas_stroke(c, figure_dot_x(v, a[0]), figure_dot_y(v, a[1]), figure_dot_x(v, b[0]),
                  figure_dot_y(v, b[1]), (uint8_t)ink, style);
}

static void trail(fb_canvas *c, const fb_figure_view *v, const fb_history *h)
{
    int first = h->count > TRAIL_SAMPLES ? h->count - TRAIL_SAMPLES : 0;
    for (int i = first; i < h->count; i += TRAIL_STRIDE) {
        const fb_sample *s = history_at(h, i);
        int ink = i - first > TRAIL_SAMPLES / 2 ? INK_TRAIL_NEW : INK_TRAIL_OLD;
        canvas_dot(c, figure_dot_x(v, s->joint_mm[3][0]), figure_dot_y(v, s->joint_mm[3][1]),
                   (uint8_t)ink);
    }
}

/* Each object as a ring of dots at the finger's scale (braille: a circle; ASCII: a ring of o). */
static void draw_objects(fb_canvas *c, const fb_figure_view *v, const fb_config *cfg)
{
    for (int k = 0; k < cfg->object_count; k++) {
        double centre[2], r;
        object_mm(&cfg->objects[k], centre, &r);
        /* about two points a dot of circumference, so that the ring has no gaps */
        int n = (int)fmin(4000.0, fmax(24.0, 4.0 * M_PI * r * v->scale * fmax(v->aspect, 1.0)));
        for (int i = 0; i < n; i++) {
            double a = 2.0 * M_PI * i / n;
            canvas_dot(c, figure_dot_x(v, centre[0] + r * cos(a)),
                       figure_dot_y(v, centre[1] + r * sin(a)), INK_OBJECT);
        }
    }
}

/* A mark where a link presses on an object: its point closest to the centre, inside R + P. */
static void contact_marks(fb_canvas *c, const fb_figure_view *v, const fb_config *cfg,
                          const fb_sample *s)
{
    for (int link = 0; link < 3; link++) {
        if (!(s->contact_link_n[link] > 0.0))
            continue;
        for (int k = 0; k < cfg->object_count; k++) {
            double centre[2], r, p[2];
            object_mm(&cfg->objects[k], centre, &r);
            contact_nearest(s->joint_mm[link], s->joint_mm[link + 1], centre, p);
            if (hypot(p[0] - centre[0], p[1] - centre[1]) < r + cfg->objects[k].pad * 1e3)
                canvas_mark(c, figure_dot_x(v, p[0]), figure_dot_y(v, p[1]), INK_CONTACT);
        }
    }
}

static void draw_pose(fb_canvas *c, const fb_figure_view *v, const pose *p, const fb_sample *s)
{
    segment(c, v, p->base[0], p->base[1], INK_BASE, STROKE_HEAVY);
    for (int i = 0; i < 3; i++)
        segment(c, v, p->tendon[i][0], p->tendon[i][1], INK_TENDON, STROKE_DOTTED);
    for (int i = 0; i < 3; i++)
        segment(c, v, p->joint[i], p->joint[i + 1], INK_LINK, STROKE_HEAVY);
    for (int i = 0; i < 3; i++)
        canvas_mark(c, figure_dot_x(v, p->joint[i][0]), figure_dot_y(v, p->joint[i][1]),
                    s->on_stop[i] ? INK_STOP : INK_JOINT);
}

/* The legend names each ink with the very glyph the pane draws it in: spaced out if it fits,
 * else tight, and entries that still do not fit are left off from the end. */
static void legend(WINDOW *w, int row, int cols, const fb_theme *theme, bool objects)
{
    /* With objects theirs come before the tendon and the tip, so that a narrow pane still
     * names the object. */
    static const int PLAIN[] = {INK_JOINT, INK_STOP, INK_LINK, INK_TENDON, INK_TRAIL_NEW};
    static const int WITH_OBJECTS[] = {INK_JOINT,   INK_STOP,   INK_LINK,     INK_OBJECT,
                                       INK_CONTACT, INK_TENDON, INK_TRAIL_NEW};
    static const char *const NAMES[INK_COUNT] = {
        [INK_JOINT] = "joint",    [INK_STOP] = "stop",     [INK_LINK] = "link",
        [INK_TENDON] = "tendon",  [INK_TRAIL_NEW] = "tip", [INK_OBJECT] = "object",
        [INK_CONTACT] = "contact"};
    const int *inks = objects ? WITH_OBJECTS : PLAIN;
    const int n = objects ? 7 : 5;
    int wide = -2;
    for (int i = 0; i < n; i++)
        wide += theme_sample_width(theme, inks[i]) + 1 + (int)strlen(NAMES[inks[i]]) + 2;
    int inner = wide <= cols ? 1 : 0, outer = wide <= cols ? 2 : 1;
    wmove(w, row, 0);
    for (int i = 0, x = 0; i < n; i++) {
        const char *name = NAMES[inks[i]];
        int width = theme_sample_width(theme, inks[i]) + inner + (int)strlen(name);
        if (x + width > cols)
            break;
        wattron(w, theme_attr(theme, inks[i]));
        mvwaddstr(w, row, x, theme_sample(theme, inks[i]));
        wattroff(w, theme_attr(theme, inks[i]));
        wprintw(w, "%*s%s", inner, "", name);
        x += width + outer;
    }
}

/* "q2 q3 on stop", or nothing. */
static void stop_note(WINDOW *w, int cols, const fb_sample *s, const fb_theme *theme)
{
    char note[32] = "";
    for (int i = 0; i < 3; i++)
        if (s->on_stop[i])
            snprintf(note + strlen(note), sizeof note - strlen(note), "q%d ", i + 1);
    if (!note[0])
        return;
    snprintf(note + strlen(note), sizeof note - strlen(note), "on stop");
    int len = (int)strlen(note);
    if (len + 8 > cols)
        return;
    wattron(w, theme_attr(theme, INK_STOP));
    mvwaddstr(w, 0, cols - len, note);
    wattroff(w, theme_attr(theme, INK_STOP));
}

void figure_draw(void *window, fb_figure *fig, const fb_status *st, const fb_history *h,
                 const fb_theme *theme)
{
    WINDOW *w = window;
    int rows = getmaxy(w), cols = getmaxx(w);
    werase(w);
    if (rows < 5 || cols < 8)
        return;
    wattron(w, A_BOLD);
    mvwaddnstr(w, 0, 0, "finger", cols);
    wattroff(w, A_BOLD);
    fb_canvas *c = &fig->canvas;
    if (c->cols != cols || c->rows != rows - 2 || c->braille != theme->braille)
        canvas_resize(c, cols, rows - 2, theme->braille);
    canvas_clear(c);
    const fb_sample *s = &st->now;
    pose p = pose_of(s, &st->cfg);
    fb_box box = extent(&p, &st->cfg, h);
    figure_view_follow(&fig->view, &box, canvas_width(c), canvas_height(c), c->braille ? 1.0 : 2.0);
    draw_objects(c, &fig->view, &st->cfg);
    trail(c, &fig->view, h);
    draw_pose(c, &fig->view, &p, s);
    contact_marks(c, &fig->view, &st->cfg, s);
    canvas_render(c, w, 1, 0, &theme->inks);
    legend(w, rows - 1, cols, theme, st->cfg.object_count > 0);
    stop_note(w, cols, s, theme);
}

void figure_free(fb_figure *fig)
{
    canvas_free(&fig->canvas);
}
