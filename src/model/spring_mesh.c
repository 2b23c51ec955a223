/* DESIGN
 * The part is drawn in the plane as one conforming triangulation and then extruded, so that it
 * is watertight by construction rather than by a union of overlapping solids:
 *   - the strip is a band of quads along the spiral angle theta, between the radial offsets
 *     r_c(theta) -/+ w(theta) of its centre line (w from spring_print_half_width);
 *   - each end of the band is the side of a lead-in, a solid sector of three rows of polar cells
 *     (gap, strip, or strip, gap) whose outermost circle's vertices are *the same vertices* as
 *     the hub's outer circle (the ring's inner circle) over that arc; the rest of each circle is
 *     sampled uniformly, and hub and ring are rings of quads between their two circles.
 * The boundary of the plane triangulation is every directed edge without its reverse; each gets
 * a wall of two triangles. The edge sort that finds them also proves every interior edge is
 * shared by exactly two triangles of opposite winding. */
#include "fingerbench/model/spring_mesh.h"

#include "fingerbench/base/array.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct plane {
    double (*xy)[2];
    int (*tri)[3];
    int count, cap, tri_count, tri_cap;
    int failed;
} plane;

static double spiral_growth_per_rad(const fb_spiral *s)
{
    return spiral_pitch(s) / (2.0 * M_PI);
}

double spring_print_half_width(const fb_spring_print *p, double r)
{
    double b = spiral_growth_per_rad(&p->spiral);
    return 0.5 * p->thickness_m * sqrt(1.0 + (b / r) * (b / r));
}

static int lead_segments(const fb_spring_print *p, double r)
{
    double step = 2.0 * M_PI / p->segments_per_turn;
    return (int)ceil(FB_LEAD_IN_THICKNESSES * p->thickness_m / (r * step) - 1e-9);
}

void spring_print_outline(const fb_spring_print *p, fb_spring_outline *out)
{
    const fb_spiral *s = &p->spiral;
    double w_in = spring_print_half_width(p, s->inner_radius_m);
    double w_out = spring_print_half_width(p, s->outer_radius_m);
    /* the hub keeps a wall of a nozzle round its bore even where that narrows the gap */
    out->hub_radius_m =
        fmax(s->inner_radius_m - w_in - p->nozzle_m, 0.5 * p->bore_diameter_m + p->nozzle_m);
    out->ring_radius_m = s->outer_radius_m + w_out + p->nozzle_m;
    out->hub_gap_m = s->inner_radius_m - w_in - out->hub_radius_m;
    out->ring_gap_m = out->ring_radius_m - s->outer_radius_m - w_out;
    out->hub_lead_segments = lead_segments(p, s->inner_radius_m);
    out->ring_lead_segments = lead_segments(p, s->outer_radius_m);
}

double spring_print_diameter(const fb_spring_print *p)
{
    fb_spring_outline o;
    spring_print_outline(p, &o);
    return 2.0 * (o.ring_radius_m + p->ring_width_m);
}

/* A lead-in of radial length l and tangential depth d bends as l / d^3 against the strip's
 * L / t^3 (same width h, same moment). */
double spring_print_lead_in_compliance(const fb_spring_print *p, double length_m)
{
    fb_spring_outline o;
    spring_print_outline(p, &o);
    const fb_spiral *s = &p->spiral;
    double step = 2.0 * M_PI / p->segments_per_turn, t = p->thickness_m;
    double l_hub = 2.0 * spring_print_half_width(p, s->inner_radius_m) + o.hub_gap_m;
    double l_ring = 2.0 * spring_print_half_width(p, s->outer_radius_m) + o.ring_gap_m;
    double d_hub = o.hub_lead_segments * step * o.hub_radius_m;
    double d_ring = o.ring_lead_segments * step * s->outer_radius_m;
    return (l_hub * pow(t / d_hub, 3) + l_ring * pow(t / d_ring, 3)) / length_m;
}

int spring_print_check(const fb_spring_print *p, fb_error *err)
{
    const fb_spiral *s = &p->spiral;
    if (!(s->inner_radius_m > 0.0) || !(s->outer_radius_m > s->inner_radius_m) ||
        !(s->turns > 0.0) || !isfinite(s->outer_radius_m) || !isfinite(s->turns))
        return fb_fail(err, "the spiral needs 0 < r0 < rout and turns > 0");
    if (!(p->thickness_m > 0.0) || !(s->width_m > 0.0) || !isfinite(s->width_m))
        return fb_fail(err, "the strip needs a thickness and a width above 0");
    if (p->segments_per_turn < 16 || p->segments_per_turn > 3600)
        return fb_fail(err, "segments per turn must be 16 .. 3600");
    if (!(p->bore_diameter_m > 0.0) || !(p->nozzle_m > 0.0) || !isfinite(p->bore_diameter_m))
        return fb_fail(err, "the hub bore and the nozzle must be above 0");
    fb_spring_outline o;
    spring_print_outline(p, &o);
    double radial = 2.0 * spring_print_half_width(p, s->inner_radius_m);
    /* the lead-ins stand where the neighbouring turn passes: the pitch must clear them too */
    double lead = fmax(o.hub_lead_segments, o.ring_lead_segments) / (double)p->segments_per_turn;
    if (!(spiral_pitch(s) * (1.0 - lead) > radial))
        return fb_fail(err,
                       "the turns would touch: the pitch %.4g mm must exceed the strip's %.4g mm "
                       "and its lead-ins",
                       spiral_pitch(s) * 1e3, radial * 1e3);
    if (!(o.hub_gap_m > 0.0))
        return fb_fail(err,
                       "the strip starts inside the hub: a %.4g mm bore and a %.4g mm wall need "
                       "r0 above %.4g mm",
                       p->bore_diameter_m * 1e3, p->nozzle_m * 1e3,
                       (0.5 * p->bore_diameter_m + p->nozzle_m + 0.5 * radial) * 1e3);
    if (!(p->ring_width_m > 0.0) || !isfinite(p->ring_width_m))
        return fb_fail(err, "the ring width must be above 0");
    return 0;
}

static int plane_vertex(plane *p, double r, double angle)
{
    if (array_reserve((void **)&p->xy, &p->cap, p->count, sizeof *p->xy, 1024)) {
        p->failed = 1;
        return 0;
    }
    p->xy[p->count][0] = r * cos(angle);
    p->xy[p->count][1] = r * sin(angle);
    return p->count++;
}

static void plane_triangle(plane *p, int a, int b, int c)
{
    if (array_reserve((void **)&p->tri, &p->tri_cap, p->tri_count, sizeof *p->tri, 2048)) {
        p->failed = 1;
        return;
    }
    int *t = p->tri[p->tri_count++];
    t[0] = a;
    t[1] = b;
    t[2] = c;
}

/* The polar cell between angles i and i + 1, radii inner .. outer, counter-clockwise. */
static void plane_quad(plane *p, int in0, int out0, int out1, int in1)
{
    plane_triangle(p, in0, out0, out1);
    plane_triangle(p, in0, out1, in1);
}

/* A ring of quads between radii r_in and r_out. Over the arc angle[0..n-1] (increasing) one of
 * its circles is the given band vertices `shared`; the rest is sampled every `step`. */
static void plane_annulus(plane *p, const int *shared, const double *angle, int n, int shared_outer,
                          double r_in, double r_out, double step)
{
    double gap = angle[0] + 2.0 * M_PI - angle[n - 1];
    int extra = (int)ceil(gap / step - 1e-9) - 1, total = n + (extra > 0 ? extra : 0);
    int *on_shared = malloc(sizeof(int) * (size_t)total),
        *on_other = malloc(sizeof(int) * (size_t)total);
    if (!on_shared || !on_other) {
        p->failed = 1;
    } else {
        double r_shared = shared_outer ? r_out : r_in, r_other = shared_outer ? r_in : r_out;
        for (int i = 0; i < total; i++) {
            double a = i < n ? angle[i] : angle[n - 1] + gap * (i - n + 1) / (total - n + 1);
            on_shared[i] = i < n ? shared[i] : plane_vertex(p, r_shared, a);
            on_other[i] = plane_vertex(p, r_other, a);
        }
        const int *in = shared_outer ? on_other : on_shared,
                  *out = shared_outer ? on_shared : on_other;
        for (int i = 0; i < total; i++) {
            int j = (i + 1) % total;
            plane_quad(p, in[i], out[i], out[j], in[j]);
        }
    }
    free(on_shared);
    free(on_other);
}

typedef struct band {
    int *inner, *outer;
    int segments;
} band;

static void plane_band(plane *p, const fb_spring_print *sp, band *bd)
{
    const fb_spiral *s = &sp->spiral;
    double b = spiral_growth_per_rad(s);
    int n = bd->segments;
    for (int k = 0; k <= n; k++) {
        double theta = 2.0 * M_PI * s->turns * k / n, rc = s->inner_radius_m + b * theta;
        double w = spring_print_half_width(sp, rc);
        bd->inner[k] = plane_vertex(p, rc - w, theta);
        bd->outer[k] = plane_vertex(p, rc + w, theta);
    }
    for (int k = 0; k < n; k++)
        plane_quad(p, bd->inner[k], bd->outer[k], bd->outer[k + 1], bd->inner[k + 1]);
}

/* A lead-in: columns of vertices at radius[0..2] over angle[0..m]; column `joined` is the
 * strip's end, whose two vertices (rows strip_row, strip_row + 1) are given. The vertices of row
 * `circle_row` are handed back, for the hub or the ring to share. */
typedef struct lead_in {
    double angle0, radius[3];
    int m, joined, strip_row, circle_row, strip_in, strip_out;
} lead_in;

static void plane_lead_in(plane *p, const lead_in *li, double step, int *circle, double *angle)
{
    int col[3][2];
    for (int j = 0; j <= li->m; j++) {
        angle[j] = li->angle0 + step * j;
        for (int row = 0; row < 3; row++) {
            int given = j == li->joined && (row == li->strip_row || row == li->strip_row + 1);
            col[row][j % 2] = given ? (row == li->strip_row ? li->strip_in : li->strip_out)
                                    : plane_vertex(p, li->radius[row], angle[j]);
        }
        circle[j] = col[li->circle_row][j % 2];
        if (j > 0)
            for (int row = 0; row < 2; row++)
                plane_quad(p, col[row][(j - 1) % 2], col[row + 1][(j - 1) % 2], col[row + 1][j % 2],
                           col[row][j % 2]);
    }
}

static int plane_spring(plane *p, const fb_spring_print *sp, fb_error *err)
{
    const fb_spiral *s = &sp->spiral;
    fb_spring_outline o;
    spring_print_outline(sp, &o);
    band bd = {0};
    bd.segments = (int)ceil(s->turns * sp->segments_per_turn - 1e-9);
    int m_hub = o.hub_lead_segments, m_ring = o.ring_lead_segments;
    bd.inner = malloc(sizeof(int) * (size_t)(bd.segments + 1));
    bd.outer = malloc(sizeof(int) * (size_t)(bd.segments + 1));
    int *circle = malloc(sizeof(int) * (size_t)(m_hub + m_ring + 2));
    double *angle = malloc(sizeof(double) * (size_t)(m_hub + m_ring + 2));
    int rc = 0;
    if (!bd.inner || !bd.outer || !circle || !angle) {
        rc = fb_fail(err, "out of memory for the spring mesh");
    } else {
        plane_band(p, sp, &bd);
        double step = 2.0 * M_PI / sp->segments_per_turn, end = 2.0 * M_PI * s->turns;
        double w_in = spring_print_half_width(sp, s->inner_radius_m);
        double w_out = spring_print_half_width(sp, s->outer_radius_m);
        lead_in hub = {-m_hub * step,
                       {o.hub_radius_m, s->inner_radius_m - w_in, s->inner_radius_m + w_in},
                       m_hub,
                       m_hub,
                       1,
                       0,
                       bd.inner[0],
                       bd.outer[0]};
        lead_in ring = {end,
                        {s->outer_radius_m - w_out, s->outer_radius_m + w_out, o.ring_radius_m},
                        m_ring,
                        0,
                        0,
                        2,
                        bd.inner[bd.segments],
                        bd.outer[bd.segments]};
        plane_lead_in(p, &hub, step, circle, angle);
        plane_annulus(p, circle, angle, m_hub + 1, 1, 0.5 * sp->bore_diameter_m, o.hub_radius_m,
                      step);
        plane_lead_in(p, &ring, step, circle, angle);
        plane_annulus(p, circle, angle, m_ring + 1, 0, o.ring_radius_m,
                      o.ring_radius_m + sp->ring_width_m, step);
    }
    free(bd.inner);
    free(bd.outer);
    free(circle);
    free(angle);
    if (!rc && p->failed)
        rc = fb_fail(err, "out of memory for the spring mesh");
    return rc;
}

typedef struct edge {
    int lo, hi, from, to;
} edge;

static int edge_order(const void *a, const void *b)
{
    const edge *x = a, *y = b;
    if (x->lo != y->lo)
        return x->lo < y->lo ? -1 : 1;
    return (x->hi > y->hi) - (x->hi < y->hi);
}

static void mesh_add(fb_mesh *m, int a, int b, int c)
{
    int *t = m->triangle[m->triangle_count++];
    t[0] = a;
    t[1] = b;
    t[2] = c;
}

/* A wall under each boundary edge (interior on its left, so the wall faces right: outwards). */
static int mesh_walls(fb_mesh *m, const plane *p, edge *edges, fb_error *err)
{
    int n = 3 * p->tri_count, top = p->count;
    for (int i = 0; i < p->tri_count; i++)
        for (int j = 0; j < 3; j++) {
            int a = p->tri[i][j], b = p->tri[i][(j + 1) % 3];
            edges[3 * i + j] = (edge){a < b ? a : b, a < b ? b : a, a, b};
        }
    qsort(edges, (size_t)n, sizeof *edges, edge_order);
    for (int i = 0; i < n;) {
        int same = 1;
        while (i + same < n && edge_order(&edges[i], &edges[i + same]) == 0)
            same++;
        if (same > 2 || (same == 2 && edges[i].from == edges[i + 1].from))
            return fb_fail(err, "internal error: the spring mesh is not manifold at vertex %d",
                           edges[i].lo);
        if (same == 1) {
            int u = edges[i].from, v = edges[i].to;
            mesh_add(m, u, v, v + top);
            mesh_add(m, u, v + top, u + top);
        }
        i += same;
    }
    return 0;
}

static int mesh_extrude(const plane *p, double height, fb_mesh *m, fb_error *err)
{
    m->vertex_count = 2 * p->count;
    m->vertex = malloc(sizeof *m->vertex * (size_t)m->vertex_count);
    /* top, bottom, and at most two wall triangles per triangle edge */
    m->triangle = malloc(sizeof *m->triangle * (size_t)(8 * p->tri_count));
    edge *edges = malloc(sizeof *edges * (size_t)(3 * p->tri_count));
    int rc = 0;
    if (!m->vertex || !m->triangle || !edges) {
        rc = fb_fail(err, "out of memory for the spring mesh");
    } else {
        for (int i = 0; i < p->count; i++) {
            double *bottom = m->vertex[i], *top = m->vertex[i + p->count];
            bottom[0] = top[0] = p->xy[i][0];
            bottom[1] = top[1] = p->xy[i][1];
            bottom[2] = 0.0;
            top[2] = height;
        }
        for (int i = 0; i < p->tri_count; i++) {
            const int *t = p->tri[i];
            mesh_add(m, t[0] + p->count, t[1] + p->count, t[2] + p->count);
            mesh_add(m, t[0], t[2], t[1]);
        }
        rc = mesh_walls(m, p, edges, err);
    }
    free(edges);
    return rc;
}

static double plane_area2(const plane *p, int i)
{
    const double *a = p->xy[p->tri[i][0]], *b = p->xy[p->tri[i][1]], *c = p->xy[p->tri[i][2]];
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

int spring_mesh_build(const fb_spring_print *sp, fb_mesh *out, fb_error *err)
{
    memset(out, 0, sizeof *out);
    if (spring_print_check(sp, err))
        return -1;
    plane p = {0};
    int rc = plane_spring(&p, sp, err);
    for (int i = 0; !rc && i < p.tri_count; i++)
        if (!(plane_area2(&p, i) > 0.0))
            rc = fb_fail(err,
                         "the spring outline folds over itself near (%.3f, %.3f) mm: "
                         "use more segments per turn",
                         p.xy[p.tri[i][0]][0] * 1e3, p.xy[p.tri[i][0]][1] * 1e3);
    if (!rc)
        rc = mesh_extrude(&p, sp->spiral.width_m, out, err);
    free(p.xy);
    free(p.tri);
    if (rc)
        mesh_free(out);
    return rc;
}

void mesh_free(fb_mesh *m)
{
    free(m->vertex);
    free(m->triangle);
    memset(m, 0, sizeof *m);
}

void mesh_triangle_normal(const fb_mesh *m, int i, double n[3])
{
    const double *a = m->vertex[m->triangle[i][0]], *b = m->vertex[m->triangle[i][1]],
                 *c = m->vertex[m->triangle[i][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3 && len > 0.0; k++)
        n[k] /= len;
}
