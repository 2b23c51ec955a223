/* Printable springs: the STL that `export spring` writes (binary, and ASCII with `ascii`) is read
 * back and checked as a solid (closed, manifold, outward), against the geometry (box, volume),
 * the binary against the ASCII, and the .scad is rendered by OpenSCAD where it is installed. */
#include "helpers.h"

#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/model/config.h"
#include "fingerbench/model/spring.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct stl {
    double (*v)[3]; /* three per facet */
    double (*normal)[3];
    int facets;
} stl;

static void stl_reserve(stl *s, int *cap)
{
    if (s->facets < *cap)
        return;
    *cap = *cap ? 2 * *cap : 4096;
    s->v = realloc(s->v, sizeof *s->v * 3 * (size_t)*cap);
    s->normal = realloc(s->normal, sizeof *s->normal * (size_t)*cap);
    assert_true(s->v && s->normal);
}

static stl stl_read_ascii(FILE *f)
{
    stl s = {0};
    int cap = 0, nv = 0;
    char line[512];
    while (fgets(line, sizeof line, f)) {
        double a, b, c;
        stl_reserve(&s, &cap);
        if (sscanf(line, " facet normal %lf %lf %lf", &a, &b, &c) == 3) {
            s.normal[s.facets][0] = a, s.normal[s.facets][1] = b, s.normal[s.facets][2] = c;
        } else if (sscanf(line, " vertex %lf %lf %lf", &a, &b, &c) == 3) {
            assert_true(nv < 3 * (s.facets + 1));
            s.v[nv][0] = a, s.v[nv][1] = b, s.v[nv][2] = c;
            if (++nv % 3 == 0)
                s.facets++;
        }
    }
    assert_int_equal(nv, 3 * s.facets);
    return s;
}

static double float_le(const unsigned char *p)
{
    uint32_t bits =
        (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
    float v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

/* 80 bytes of header, the count, then 50 bytes a facet: the file's size must say the same. */
static stl stl_read_binary(FILE *f)
{
    unsigned char head[84], facet[50];
    assert_int_equal(fread(head, 1, sizeof head, f), sizeof head);
    long count = (long)((uint32_t)head[80] | (uint32_t)head[81] << 8 | (uint32_t)head[82] << 16 |
                        (uint32_t)head[83] << 24);
    stl s = {0};
    int cap = 0;
    while (fread(facet, 1, sizeof facet, f) == sizeof facet) {
        stl_reserve(&s, &cap);
        for (int k = 0; k < 3; k++)
            s.normal[s.facets][k] = float_le(facet + 4 * k);
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                s.v[3 * s.facets + j][k] = float_le(facet + 12 + 12 * j + 4 * k);
        assert_int_equal(facet[48] | facet[49], 0);
        s.facets++;
    }
    assert_true(feof(f));
    assert_int_equal(s.facets, count);
    return s;
}

/* ASCII STL starts "solid"; binary must not (ours does not). */
static stl stl_read(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    char start[6] = "";
    size_t n = fread(start, 1, 5, f);
    rewind(f);
    stl s = n == 5 && memcmp(start, "solid", 5) == 0 ? stl_read_ascii(f) : stl_read_binary(f);
    fclose(f);
    return s;
}

static void stl_free(stl *s)
{
    free(s->v);
    free(s->normal);
}

typedef struct point {
    double x[3];
    int at;
} point;

static int point_order(const void *a, const void *b)
{
    const point *p = a, *q = b;
    for (int k = 0; k < 3; k++)
        if (p->x[k] != q->x[k])
            return p->x[k] < q->x[k] ? -1 : 1;
    return 0;
}

typedef struct dedge {
    long from, to;
} dedge;

static int dedge_order(const void *a, const void *b)
{
    const dedge *p = a, *q = b;
    if (p->from != q->from)
        return p->from < q->from ? -1 : 1;
    return (p->to > q->to) - (p->to < q->to);
}

/* Merges equal coordinates into vertex ids, then requires every directed edge once and its
 * reverse once: each edge in exactly two triangles, wound consistently. */
static void assert_closed_manifold(const stl *s)
{
    int n = 3 * s->facets;
    point *p = malloc(sizeof *p * (size_t)n);
    long *id = malloc(sizeof *id * (size_t)n);
    dedge *e = malloc(sizeof *e * (size_t)n);
    assert_true(p && id && e);
    for (int i = 0; i < n; i++) {
        memcpy(p[i].x, s->v[i], sizeof p[i].x);
        p[i].at = i;
    }
    qsort(p, (size_t)n, sizeof *p, point_order);
    long next = -1;
    for (int i = 0; i < n; i++) {
        if (i == 0 || point_order(&p[i - 1], &p[i]) != 0)
            next++;
        id[p[i].at] = next;
    }
    for (int f = 0; f < s->facets; f++)
        for (int j = 0; j < 3; j++)
            e[3 * f + j] = (dedge){id[3 * f + j], id[3 * f + (j + 1) % 3]};
    qsort(e, (size_t)n, sizeof *e, dedge_order);
    for (int i = 0; i < n; i++) {
        assert_true(e[i].from != e[i].to);
        if (i > 0)
            assert_true(dedge_order(&e[i - 1], &e[i]) != 0); /* no directed edge twice */
        dedge back = {e[i].to, e[i].from};
        assert_non_null(bsearch(&back, e, (size_t)n, sizeof *e, dedge_order));
    }
    free(p);
    free(id);
    free(e);
}

static void cross(const double *a, const double *b, const double *c, double out[3])
{
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
           v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}

/* Divergence theorem: positive only if the windings, hence the normals, face outwards. */
static double stl_volume(const stl *s)
{
    double vol = 0.0;
    for (int f = 0; f < s->facets; f++) {
        const double *a = s->v[3 * f], *b = s->v[3 * f + 1], *c = s->v[3 * f + 2];
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) /
               6.0;
    }
    return vol;
}

static void assert_normals_follow_winding(const stl *s)
{
    for (int f = 0; f < s->facets; f++) {
        double n[3];
        cross(s->v[3 * f], s->v[3 * f + 1], s->v[3 * f + 2], n);
        double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        assert_true(len > 0.0);
        double dot = (n[0] * s->normal[f][0] + n[1] * s->normal[f][1] + n[2] * s->normal[f][2]);
        assert_true(dot / len > 0.999);
    }
}

typedef struct spring_case {
    const char *setup;                        /* commands before the export */
    double r0, rout, turns, t, h, bore, ring; /* mm, as set */
} spring_case;

static fb_session *session_with(const char *commands)
{
    fb_error err;
    fb_session *s = session_create(&err);
    assert_non_null(s);
    if (session_run_text(s, commands, "test", &err))
        fail_msg("%s", err.msg);
    return s;
}

static void export_as(fb_session *s, const char *command, const char *what, char *path, size_t len)
{
    snprintf(path, len, "/tmp/fingerbench-test-%d-%s", (int)getpid(), what);
    char line[600];
    snprintf(line, sizeof line, "%s %s", command, path);
    fb_error err;
    if (session_execute(s, line, NULL, &err))
        fail_msg("%s", err.msg);
}

static void export_to(fb_session *s, const char *what, char *path, size_t len)
{
    export_as(s, "export spring", what, path, len);
}

/* The numbers a .scad names (`r0 = 7;`), read back as the file gives them. */
typedef struct scad_params {
    double r0, rout, turns, t, h, bore, ring, r_hub, r_ring, lead_hub, lead_ring, segments;
} scad_params;

static scad_params scad_read(const char *path)
{
    static const char *const NAMES[] = {"r0",     "rout",     "turns",     "t",
                                        "h",      "bore",     "ring",      "r_hub",
                                        "r_ring", "lead_hub", "lead_ring", "segments_per_turn"};
    enum { COUNT = sizeof NAMES / sizeof NAMES[0] };
    scad_params p = {0};
    double *slot[COUNT] = {&p.r0,   &p.rout,  &p.turns,  &p.t,        &p.h,         &p.bore,
                           &p.ring, &p.r_hub, &p.r_ring, &p.lead_hub, &p.lead_ring, &p.segments};
    int found[COUNT] = {0};
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[512], name[64];
    double v;
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "%63[a-z_0-9] = %lf;", name, &v) == 2)
            for (int k = 0; k < COUNT; k++)
                if (strcmp(name, NAMES[k]) == 0) {
                    *slot[k] = v;
                    found[k] = 1;
                }
    fclose(f);
    for (int k = 0; k < COUNT; k++)
        if (!found[k])
            fail_msg("%s names no %s", path, NAMES[k]);
    return p;
}

/* Half the strip's radial extent at radius r (the thickness normal to the spiral). */
static double half_width(const scad_params *p, double r)
{
    double b = (p->rout - p->r0) / p->turns / (2.0 * M_PI);
    return 0.5 * p->t * sqrt(1.0 + (b / r) * (b / r));
}

/* The plane area of hub, ring and lead-ins as the mesh draws them: polygons of the given
 * segments per turn (mm^2). */
static double mounts_area(const scad_params *p)
{
    double step = 2.0 * M_PI / p->segments, polygon = 0.5 * p->segments * sin(step);
    double hub = polygon * (p->r_hub * p->r_hub - 0.25 * p->bore * p->bore);
    double outer = p->r_ring + p->ring;
    double ring = polygon * (outer * outer - p->r_ring * p->r_ring);
    double top = p->r0 + half_width(p, p->r0), low = p->rout - half_width(p, p->rout);
    double leads = 0.5 * sin(step) *
                   (p->lead_hub * (top * top - p->r_hub * p->r_hub) +
                    p->lead_ring * (p->r_ring * p->r_ring - low * low));
    return hub + ring + leads;
}

static void stl_box(const stl *m, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = INFINITY;
        hi[k] = -INFINITY;
    }
    for (int i = 0; i < 3 * m->facets; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m->v[i][k]);
            hi[k] = fmax(hi[k], m->v[i][k]);
        }
}

/* The strip's length from the mesh alone: its volume less the mounts', over h t. */
static double stl_strip_length(const stl *m, const scad_params *p)
{
    return (stl_volume(m) / p->h - mounts_area(p)) / p->t;
}

static void check_case(const spring_case *c)
{
    fb_session *s = session_with(c->setup);
    char path[512], scad[512];
    export_to(s, "spring.stl", path, sizeof path);
    export_to(s, "spring.scad", scad, sizeof scad);
    stl m = stl_read(path);
    scad_params p = scad_read(scad);
    assert_true(m.facets > 1000);
    assert_closed_manifold(&m);
    assert_normals_follow_winding(&m);
    assert_near(p.r0, c->r0, 1e-9);
    assert_near(p.rout, c->rout, 1e-9);
    assert_near(p.h, c->h, 1e-9);

    /* the ring stands a nozzle (0.4 mm) outside the strip's outer edge */
    double lo[3], hi[3];
    stl_box(&m, lo, hi);
    double outer = c->rout + half_width(&p, c->rout) + 0.4 + c->ring;
    for (int k = 0; k < 2; k++) {
        assert_near(hi[k], outer, 1e-3 * outer);
        assert_near(lo[k], -outer, 1e-3 * outer);
    }
    assert_near(lo[2], 0.0, 1e-9);
    assert_near(hi[2], c->h, 1e-6);

    fb_spiral sp = {c->r0 * 1e-3, c->rout * 1e-3, c->turns, c->h * 1e-3};
    double length = spiral_length_closed_form(&sp) * 1e3;
    assert_near(stl_strip_length(&m, &p), length, 1e-3 * length);
    stl_free(&m);
    unlink(path);
    unlink(scad);
    session_destroy(s);
}

static void default_spring_is_a_closed_solid_of_the_right_size(void **state)
{
    (void)state;
    spring_case c = {"stiffness geometry", 7, 19, 3, 0.4, 5, 3, 1};
    check_case(&c);
}

static void other_springs_too(void **state)
{
    (void)state;
    spring_case nylon = {"stiffness geometry\nmaterial nylon\nthickness 0.8 mm\n"
                         "set width 3 mm\nset bore 2 mm\nset ring 1.5 mm",
                         7,
                         19,
                         3,
                         0.8,
                         3,
                         2,
                         1.5};
    check_case(&nylon);
    spring_case odd = {"stiffness geometry\nset r0 4 mm\nset turns 2.5\nset rout 14 mm\n"
                       "set width 6 mm",
                       4,
                       14,
                       2.5,
                       0.4,
                       6,
                       3,
                       1};
    check_case(&odd);
}

/* The binary STL is the ASCII one in floats: the same facets, vertices within a float's
 * rounding of the ASCII's 1e-6 mm, and both closed manifolds. */
static void binary_stl_is_the_ascii_one(void **state)
{
    (void)state;
    fb_session *s = session_with("thickness 0.6 mm");
    char bin_path[512], text_path[512];
    export_as(s, "export! spring", "binary.stl", bin_path, sizeof bin_path);
    export_as(s, "export! spring 1 ascii", "ascii.stl", text_path, sizeof text_path);
    stl bin = stl_read(bin_path), text = stl_read(text_path);
    FILE *f = fopen(text_path, "r");
    char start[6] = "";
    assert_int_equal(fread(start, 1, 5, f), 5);
    fclose(f);
    assert_string_equal(start, "solid");
    assert_true(bin.facets > 1000);
    assert_int_equal(bin.facets, text.facets);
    for (int i = 0; i < 3 * bin.facets; i++)
        for (int k = 0; k < 3; k++)
            assert_true(fabs(bin.v[i][k] - text.v[i][k]) <= 2e-6 + 1e-7 * fabs(text.v[i][k]));
    for (int f = 0; f < bin.facets; f++)
        for (int k = 0; k < 3; k++)
            assert_true(fabs(bin.normal[f][k] - text.normal[f][k]) <= 1e-6);
    assert_closed_manifold(&bin);
    assert_closed_manifold(&text);
    assert_normals_follow_winding(&bin);
    stl_free(&bin);
    stl_free(&text);
    unlink(bin_path);
    unlink(text_path);
    session_destroy(s);
}

static void header_gives_parameters_and_stiffness(void **state)
{
    (void)state;
    fb_session *s = session_with("stiffness geometry\nthickness 0.6 mm");
    char path[512];
    export_to(s, "head.scad", path, sizeof path);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char text[4096] = "";
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    fb_spiral sp = {7e-3, 19e-3, 3.0, 5e-3};
    double k = 1.607e9 * 5e-3 * pow(0.6e-3, 3) / (12.0 * spiral_length_closed_form(&sp));
    char want[96];
    snprintf(want, sizeof want, "k = E h t^3 / (12 L) = %.4g N m/deg (%.4g N m/rad)",
             k * M_PI / 180.0, k);
    assert_non_null(strstr(text, want));
    assert_non_null(strstr(text, "[geometry]"));
    assert_non_null(strstr(text, "\nt = 0.6;"));
    assert_non_null(strstr(text, "\nrout = 19;"));
    unlink(path);
    session_destroy(s);
}

/* OpenSCAD renders the .scad (its own union of strip, hub and ring) to an STL that must have
 * the volume of ours. */
static void scad_renders_in_openscad(void **state)
{
    (void)state;
    if (system("command -v openscad >/dev/null 2>&1") != 0) {
        print_message("openscad is not installed: the .scad check is skipped\n");
        skip();
    }
    fb_session *s = session_with("stiffness geometry");
    char scad[512], ours[512], theirs[600], cmd[1400];
    export_to(s, "render.scad", scad, sizeof scad);
    export_to(s, "render.stl", ours, sizeof ours);
    snprintf(theirs, sizeof theirs, "%s.openscad.stl", scad);
    snprintf(cmd, sizeof cmd, "timeout 60 openscad -o '%s' '%s' >/dev/null 2>&1", theirs, scad);
    assert_int_equal(system(cmd), 0);
    stl a = stl_read(ours), b = stl_read(theirs);
    assert_true(b.facets > 100);
    double va = stl_volume(&a), vb = stl_volume(&b);
    assert_near(vb, va, 0.01 * va);
    stl_free(&a);
    stl_free(&b);
    unlink(scad);
    unlink(ours);
    unlink(theirs);
    session_destroy(s);
}

static void unprintable_springs_are_refused(void **state)
{
    (void)state;
    fb_session *s = session_with("stiffness geometry\nset pitch 0.41 mm");
    fb_error err;
    assert_int_equal(session_execute(s, "export spring /tmp/x.stl", NULL, &err), -1);
    assert_non_null(strstr(err.msg, "turns would touch"));
    assert_int_equal(session_execute(s, "export spring 4 /tmp/x.stl", NULL, &err), -1);
    assert_int_equal(session_execute(s, "export spring /tmp/x.obj", NULL, &err), -1);
    assert_non_null(strstr(err.msg, ".stl or .scad"));
    assert_int_equal(access("/tmp/x.stl", F_OK), -1);
    session_destroy(s);
}

/* The simulated k of joint 1, N m/rad, as `get k1` has it. */
static double joint_k(fb_session *s)
{
    double k = NAN;
    fb_error err;
    if (config_joint_stiffness(session_config(s), 0, &k, &err))
        fail_msg("%s", err.msg);
    return k;
}

/* The spring exported for joint 1 has the simulated k twice over, computed from the file alone:
 * from the .scad's numbers (Eq. 2 in closed form) and from the .stl's volume. */
static void assert_export_matches(fb_session *s, const char *what)
{
    char scad[512], mesh[512];
    export_as(s, "export! spring", "k.scad", scad, sizeof scad);
    export_as(s, "export! spring", "k.stl", mesh, sizeof mesh);
    scad_params p = scad_read(scad);
    stl m = stl_read(mesh);
    const fb_config *cfg = session_config(s);
    double e_mm = cfg->material.youngs_pa * 1e-6; /* N/mm^2, so that k comes in N mm/rad */
    fb_spiral sp = {p.r0 * 1e-3, p.rout * 1e-3, p.turns, p.h * 1e-3};
    double l_scad = spiral_length_closed_form(&sp) * 1e3, l_mesh = stl_strip_length(&m, &p);
    double k = joint_k(s), strip = e_mm * p.h * pow(p.t, 3) / 12.0 * 1e-3;
    print_message("%s: k %.5g N m/rad, from the scad %.5g, from the stl %.5g\n", what, k,
                  strip / l_scad, strip / l_mesh);
    assert_near(strip / l_scad, k, 0.01 * k);
    assert_near(strip / l_mesh, k, 0.01 * k);
    stl_free(&m);
    unlink(scad);
    unlink(mesh);
}

static void exported_springs_have_the_simulated_k(void **state)
{
    (void)state;
    const char *materials[] = {"abs", "nylon"}, *thickness[] = {"0.4", "0.6", "0.8"};
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 3; j++) {
            char setup[128];
            snprintf(setup, sizeof setup, "material %s\nthickness %s mm", materials[i],
                     thickness[j]);
            fb_session *s = session_with(setup);
            assert_export_matches(s, setup);
            session_destroy(s);
        }
    fb_session *typed = session_with("stiffness 1 1.2e-4 Nm/deg");
    assert_export_matches(typed, "typed");
    session_destroy(typed);

    char trace[256];
    snprintf(trace, sizeof trace, "/tmp/fingerbench-test-%d-fit.csv", (int)getpid());
    char text[512];
    snprintf(text, sizeof text, "csv! %s\npower 3.4W/cm\nstiffness 1 1.5e-4 Nm/deg\nrun 3s", trace);
    fb_session *measured = session_with(text);
    fb_error err;
    assert_int_equal(session_finish(measured, &err), 0);
    session_destroy(measured);
    snprintf(text, sizeof text, "power 3.4W/cm\nfit k1 to %s columns q1,q2,q3 apply", trace);
    fb_session *fitted = session_with(text);
    assert_near(joint_k(fitted), 1.5e-4 * 180.0 / M_PI, 1e-3 * 1.5e-4 * 180.0 / M_PI);
    assert_export_matches(fitted, "fitted");
    session_destroy(fitted);
    unlink(trace);
}

/* A check that fails, or a k no spiral in the envelope has, writes nothing. */
static void refused_exports_leave_no_file(void **state)
{
    (void)state;
    char path[256];
    snprintf(path, sizeof path, "/tmp/fingerbench-test-%d-refused.stl", (int)getpid());
    char line[300];
    snprintf(line, sizeof line, "export spring %s", path);
    fb_session *s = session_with("material abs"); /* ABS 0.4 mm: over its yield at the stop */
    fb_error err;
    assert_int_equal(session_execute(s, line, NULL, &err), -1);
    assert_non_null(strstr(err.msg, "bending stress"));
    assert_non_null(strstr(err.msg, "export!"));
    assert_int_equal(access(path, F_OK), -1);
    session_destroy(s);
    s = session_with("stiffness 1 0.5 Nm/deg");
    snprintf(line, sizeof line, "export! spring %s", path);
    assert_int_equal(session_execute(s, line, NULL, &err), -1);
    assert_non_null(strstr(err.msg, "it reaches"));
    assert_int_equal(access(path, F_OK), -1);
    session_destroy(s);
}

/* `design ... apply` makes the design the joint's geometry: get and info show it, a saved
 * scene replays it, and the export is that spiral. */
static void design_apply_sets_the_geometry(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run(s, "material nylon");
    fb_error err;
    assert_int_equal(session_execute(s, "design spring 2 for k = 2e-4 Nm/deg apply", NULL, &err),
                     -1);
    assert_non_null(strstr(err.msg, "not applied"));
    assert_int_equal(session_execute(s, "stiffness 1 paper r0 3mm", NULL, &err), -1);
    assert_non_null(strstr(err.msg, "`geometry` only"));
    run(s, "design spring 1 for k = 1e-4 Nm/deg apply");
    assert_non_null(strstr(out.text, "applied: stiffness 1 geometry r0"));
    const fb_config *cfg = session_config(s);
    assert_int_equal(cfg->stiffness_source[0], FB_STIFFNESS_GEOMETRY);
    assert_int_equal(cfg->stiffness_source[1], FB_STIFFNESS_PAPER);
    assert_near(joint_k(s), 1e-4 * 180.0 / M_PI, 1e-6 * 1e-4 * 180.0 / M_PI);
    run(s, "get k1");
    assert_non_null(strstr(out.text, "joint 1's spiral: r0"));
    run(s, "info");
    assert_non_null(strstr(out.text, "spiral r0"));
    assert_export_matches(s, "applied");
    run(s, "design spring 2 for k = 2e-4 Nm/deg force apply");
    assert_int_equal(session_config(s)->stiffness_source[1], FB_STIFFNESS_GEOMETRY);

    char scene[256];
    snprintf(scene, sizeof scene, "/tmp/fingerbench-test-%d-design.scene", (int)getpid());
    char line[300];
    snprintf(line, sizeof line, "save! %s", scene);
    run(s, line);
    fb_spiral kept = session_config(s)->spiral[0];
    session_destroy(s);
    s = new_session(&out);
    snprintf(line, sizeof line, "load %s", scene);
    run(s, line);
    assert_near(session_config(s)->spiral[0].turns, kept.turns, 1e-8 * kept.turns);
    assert_near(joint_k(s), 1e-4 * 180.0 / M_PI, 1e-6 * 1e-4 * 180.0 / M_PI);
    session_destroy(s);
    unlink(scene);
}

/* The message, the STL's header and `help export` give k in the panel's unit, N m/deg, and
 * name the convention that set the simulated k. */
static void k_is_shown_in_n_m_per_deg_with_its_convention(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run(s, "material nylon");
    char path[512];
    export_as(s, "export spring", "unit.stl", path, sizeof path);
    assert_non_null(strstr(out.text, "simulated k 8.459e-05 N m/deg [paper]"));
    char binary[81] = "";
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    assert_int_equal(fread(binary, 1, 80, f), 80);
    fclose(f);
    assert_non_null(strstr(binary, "k = 8.459e-05 N m/deg [paper]"));
    unlink(path);
    export_as(s, "export spring 1 ascii", "unit.stl", path, sizeof path);
    f = fopen(path, "r");
    assert_non_null(f);
    char head[2048] = "";
    assert_non_null(fgets(head, sizeof head, f));
    fclose(f);
    assert_non_null(strstr(head, "k = E h t^3 / (12 L) = 8.459e-05 N m/deg"));
    assert_non_null(strstr(head, "[paper]"));
    assert_non_null(strstr(head, "checks: all pass"));
    run(s, "help export");
    assert_non_null(strstr(out.text, "(N m/deg, the panel's"));
    unlink(path);
    session_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(default_spring_is_a_closed_solid_of_the_right_size),
        cmocka_unit_test(other_springs_too),
        cmocka_unit_test(binary_stl_is_the_ascii_one),
        cmocka_unit_test(header_gives_parameters_and_stiffness),
        cmocka_unit_test(scad_renders_in_openscad),
        cmocka_unit_test(unprintable_springs_are_refused),
        cmocka_unit_test(exported_springs_have_the_simulated_k),
        cmocka_unit_test(refused_exports_leave_no_file),
        cmocka_unit_test(design_apply_sets_the_geometry),
        cmocka_unit_test(k_is_shown_in_n_m_per_deg_with_its_convention),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
