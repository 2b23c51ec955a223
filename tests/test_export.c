/* Printable springs: the STL that `export spring` writes (binary, and ASCII with `ascii`) is read
 * back and checked as a solid (closed, manifold, outward), against the geometry (box, volume),
 * the binary against the ASCII, and the .scad is rendered by OpenSCAD where it is installed. */
#include "helpers.h"

#include "fingerbench/lang/session.h"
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

/* `export spring [OPTION] PATH`, PATH in /tmp named after `what`. */
static void export_with(fb_session *s, const char *option, const char *what, char *path, size_t len)
{
    snprintf(path, len, "/tmp/fingerbench-test-%d-%s", (int)getpid(), what);
    char line[600];
    snprintf(line, sizeof line, "export spring %s%s", option, path);
    fb_error err;
    if (session_execute(s, line, NULL, &err))
        fail_msg("%s", err.msg);
}

static void export_to(fb_session *s, const char *what, char *path, size_t len)
{
    export_with(s, "", what, path, len);
}

static void check_case(const spring_case *c)
{
    fb_session *s = session_with(c->setup);
    char path[512];
    export_to(s, "spring.stl", path, sizeof path);
    stl m = stl_read(path);
    assert_true(m.facets > 1000);
    assert_closed_manifold(&m);
    assert_normals_follow_winding(&m);

    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < 3 * m.facets; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m.v[i][k]);
            hi[k] = fmax(hi[k], m.v[i][k]);
        }
    double outer = c->rout + c->ring;
    for (int k = 0; k < 2; k++) {
        assert_near(hi[k], outer, 1e-3 * outer);
        assert_near(lo[k], -outer, 1e-3 * outer);
    }
    assert_near(lo[2], 0.0, 1e-9);
    assert_near(hi[2], c->h, 1e-6);

    fb_spiral sp = {c->r0 * 1e-3, c->rout * 1e-3, c->turns, c->h * 1e-3};
    double strip = spiral_length_closed_form(&sp) * 1e3 * c->t * c->h;
    double hub = M_PI * (c->r0 * c->r0 - 0.25 * c->bore * c->bore) * c->h;
    double ring = M_PI * (outer * outer - c->rout * c->rout) * c->h;
    double expected = strip + hub + ring, vol = stl_volume(&m);
    assert_true(vol > 0.0);
    assert_near(vol, expected, 0.02 * expected);
    /* the strip alone must be there too, not lost in the tolerance */
    assert_true(vol - hub - ring > 0.9 * strip);
    stl_free(&m);
    unlink(path);
    session_destroy(s);
}

static void default_spring_is_a_closed_solid_of_the_right_size(void **state)
{
    (void)state;
    spring_case c = {"echo", 7, 19, 3, 0.4, 5, 3, 2};
    check_case(&c);
}

static void other_springs_too(void **state)
{
    (void)state;
    spring_case nylon = {"material nylon\nthickness 0.8 mm\nset width 3 mm\nset bore 2 mm\n"
                         "set ring 1.5 mm",
                         7,
                         19,
                         3,
                         0.8,
                         3,
                         2,
                         1.5};
    check_case(&nylon);
    spring_case odd = {
        "set r0 4 mm\nset turns 2.5\nset rout 14 mm\nset width 6 mm", 4, 14, 2.5, 0.4, 6, 3, 2};
    check_case(&odd);
}

/* The binary STL is the ASCII one in floats: the same facets, vertices within a float's
 * rounding of the ASCII's 1e-6 mm, and both closed manifolds. */
static void binary_stl_is_the_ascii_one(void **state)
{
    (void)state;
    fb_session *s = session_with("thickness 0.6 mm");
    char bin_path[512], text_path[512];
    export_to(s, "binary.stl", bin_path, sizeof bin_path);
    export_with(s, "1 ascii ", "ascii.stl", text_path, sizeof text_path);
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
    fb_session *s = session_with("thickness 0.6 mm");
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
    char want[64];
    snprintf(want, sizeof want, "k = E h t^3 / (12 L) = %.6g N m/rad", k);
    assert_non_null(strstr(text, want));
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
    fb_session *s = session_with("echo");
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
    fb_session *s = session_with("set pitch 0.3 mm");
    fb_error err;
    assert_int_equal(session_execute(s, "export spring /tmp/x.stl", NULL, &err), -1);
    assert_non_null(strstr(err.msg, "turns would touch"));
    assert_int_equal(session_execute(s, "export spring 4 /tmp/x.stl", NULL, &err), -1);
    assert_int_equal(session_execute(s, "export spring /tmp/x.obj", NULL, &err), -1);
    assert_non_null(strstr(err.msg, ".stl or .scad"));
    assert_int_equal(access("/tmp/x.stl", F_OK), -1);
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
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
