/* Writers of the printable spring: STL (binary, or ASCII on request) from the library's mesh,
 * and OpenSCAD source that rebuilds the same outline from named variables. */
#include "fingerbench/lang/spring_export.h"
#include "fingerbench/base/angle.h"

#include "fingerbench/base/numfmt.h"
#include "fingerbench/base/quote.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>
#include <strings.h>

void spring_print_from_config(const fb_config *cfg, int joint, fb_spring_print *out)
{
    out->spiral = cfg->spiral;
    out->thickness_m = cfg->thickness_m[joint];
    out->bore_diameter_m = cfg->hub_bore_m;
    out->ring_width_m = cfg->ring_width_m;
    out->segments_per_turn = FB_SPRING_SEGMENTS_PER_TURN;
}

static int ends_with(const char *s, const char *end)
{
    size_t n = strlen(s), m = strlen(end);
    return n > m && strcasecmp(s + n - m, end) == 0;
}

int spring_format_of(const char *path, bool ascii, fb_spring_format *out, fb_error *err)
{
    if (ends_with(path, ".stl"))
        *out = ascii ? FB_SPRING_STL_ASCII : FB_SPRING_STL;
    else if (ends_with(path, ".scad") && !ascii)
        *out = FB_SPRING_SCAD;
    else if (ascii)
        return fb_fail(err, "export spring: ascii is for an .stl file");
    else
        return fb_fail(err, "export spring: the file must end in .stl or .scad");
    return 0;
}

/* The header's lines, each written after `lead` and ended by `sep`. */
static void write_header(FILE *out, const char *lead, const char *sep, const fb_spring_print *p,
                         const char *material, double youngs_pa, double length_m, double k)
{
    const fb_spiral *s = &p->spiral;
    fprintf(out, "%sfingerbench printable spiral spring (geometry convention), units mm%s", lead,
            sep);
    fprintf(out, "%sr0 = %.6g mm, rout = %.6g mm, turns = %.6g, pitch = %.6g mm%s", lead,
            s->inner_radius_m * 1e3, s->outer_radius_m * 1e3, s->turns, spiral_pitch(s) * 1e3, sep);
    fprintf(out, "%sthickness t = %.6g mm, width h = %.6g mm, hub bore = %.6g mm, ring = %.6g mm%s",
            lead, p->thickness_m * 1e3, s->width_m * 1e3, p->bore_diameter_m * 1e3,
            p->ring_width_m * 1e3, sep);
    fprintf(out, "%smaterial %s, E = %.6g GPa, strip length L = %.6g mm (Eq. 2)%s", lead, material,
            youngs_pa * 1e-9, length_m * 1e3, sep);
    fprintf(out, "%spredicted stiffness k = E h t^3 / (12 L) = %.6g N m/rad = %.6g N m/deg%s", lead,
            k, k * FB_RAD_PER_DEG, sep);
}

static char *put_triple(char *p, const char *lead, const double v[3], double scale, bool sci)
{
    size_t n = strlen(lead);
    memcpy(p, lead, n);
    p += n;
    for (int k = 0; k < 3; k++) {
        *p++ = ' ';
        p = sci ? numfmt_sci(p, v[k] * scale, 6) : numfmt_fixed(p, v[k] * scale, 6);
    }
    *p++ = '\n';
    return p;
}

/* The numbers as printf's %.6e (normals) and %.6f (vertices, mm) would give them. */
static void write_stl_facets(FILE *out, const fb_mesh *m)
{
    char text[4 * (3 * NUMFMT_ROOM + 32)];
    for (int i = 0; i < m->triangle_count; i++) {
        double n[3];
        mesh_triangle_normal(m, i, n);
        char *p = put_triple(text, "  facet normal", n, 1.0, true);
        p += sprintf(p, "    outer loop\n");
        for (int j = 0; j < 3; j++)
            p = put_triple(p, "      vertex", m->vertex[m->triangle[i][j]], 1e3, false);
        p += sprintf(p, "    endloop\n  endfacet\n");
        fwrite(text, 1, (size_t)(p - text), out);
    }
}

static char *put_float_le(char *p, double v)
{
    float f = (float)v;
    uint32_t bits;
    memcpy(&bits, &f, sizeof bits);
    for (int b = 0; b < 4; b++)
        *p++ = (char)(bits >> (8 * b) & 0xff);
    return p;
}

/* Binary STL: an 80-byte header (not starting "solid", which readers take for ASCII), the
 * facet count, then per facet the normal and three vertices as little-endian floats (mm) and
 * two bytes of attributes. A sixth of the ASCII size, and no number formatting. */
static int write_stl_binary(FILE *out, const fb_spring_print *p, const char *material, double k,
                            fb_error *err)
{
    fb_mesh m;
    if (spring_mesh_build(p, &m, err))
        return -1;
    char header[80] = {0}, line[256];
    snprintf(line, sizeof line,
             "fingerbench spring, mm: t = %.6g, material %s, k = %.6g N m/rad (geometry)",
             p->thickness_m * 1e3, material, k);
    memcpy(header, line, strlen(line) < sizeof header ? strlen(line) : sizeof header);
    fwrite(header, 1, sizeof header, out);
    uint32_t count = (uint32_t)m.triangle_count;
    char facet[50] = {0};
    for (int b = 0; b < 4; b++)
        facet[b] = (char)(count >> (8 * b) & 0xff);
    fwrite(facet, 1, 4, out);
    for (int i = 0; i < m.triangle_count; i++) {
        double n[3];
        mesh_triangle_normal(&m, i, n);
        char *q = facet;
        for (int c = 0; c < 3; c++)
            q = put_float_le(q, n[c]);
        for (int j = 0; j < 3; j++)
            for (int c = 0; c < 3; c++)
                q = put_float_le(q, m.vertex[m.triangle[i][j]][c] * 1e3);
        q[0] = q[1] = 0;
        fwrite(facet, 1, sizeof facet, out);
    }
    mesh_free(&m);
    return 0;
}

/* STL has no comment syntax: the header goes on the `solid` line, which readers take as a name. */
static int write_stl(FILE *out, const fb_spring_print *p, const char *material, double youngs_pa,
                     double length_m, double k, fb_error *err)
{
    fb_mesh m;
    if (spring_mesh_build(p, &m, err))
        return -1;
    fprintf(out, "solid fingerbench_spring ");
    write_header(out, "", "; ", p, material, youngs_pa, length_m, k);
    fprintf(out, "\n");
    write_stl_facets(out, &m);
    fprintf(out, "endsolid fingerbench_spring\n");
    mesh_free(&m);
    return 0;
}

static const char SCAD_BODY[] =
    "b = (rout - r0) / turns / (2 * PI); // radial growth per radian\n"
    "n = ceil(turns * segments_per_turn);\n"
    "function rc(a) = r0 + b * a; // centre line, a in radians\n"
    "// radial half-width that makes the thickness t normal to the curve\n"
    "function w(a) = t / 2 * sqrt(1 + pow(b / rc(a), 2));\n"
    "function at(a, r) = [r * cos(a * 180 / PI), r * sin(a * 180 / PI)];\n"
    "function ang(i) = 2 * PI * turns * i / n;\n"
    "strip = concat([for (i = [0:n]) at(ang(i), rc(ang(i)) + w(ang(i)))],\n"
    "               [for (i = [n:-1:0]) at(ang(i), rc(ang(i)) - w(ang(i)))]);\n"
    "linear_extrude(height = h) union() {\n"
    "    polygon(strip);\n"
    "    difference() { circle(r = r0, $fn = segments_per_turn);\n"
    "                   circle(d = bore, $fn = segments_per_turn); }\n"
    "    difference() { circle(r = rout + ring, $fn = segments_per_turn);\n"
    "                   circle(r = rout, $fn = segments_per_turn); }\n"
    "}\n";

static int write_scad(FILE *out, const fb_spring_print *p, const char *material, double youngs_pa,
                      double length_m, double k, fb_error *err)
{
    if (spring_print_check(p, err))
        return -1;
    const fb_spiral *s = &p->spiral;
    write_header(out, "// ", "\n", p, material, youngs_pa, length_m, k);
    fprintf(out, "r0 = %.9g;    // hub radius = spiral start, mm\n", s->inner_radius_m * 1e3);
    fprintf(out, "rout = %.9g;  // spiral end = ring inner radius, mm\n", s->outer_radius_m * 1e3);
    fprintf(out, "turns = %.9g;\n", s->turns);
    fprintf(out, "t = %.9g;     // strip thickness, mm\n", p->thickness_m * 1e3);
    fprintf(out, "h = %.9g;     // strip width = extrusion height, mm\n", s->width_m * 1e3);
    fprintf(out, "bore = %.9g;  // hub hole diameter, mm\n", p->bore_diameter_m * 1e3);
    fprintf(out, "ring = %.9g;  // ring radial width, mm\n", p->ring_width_m * 1e3);
    fprintf(out, "segments_per_turn = %d;\n", p->segments_per_turn);
    fputs(SCAD_BODY, out);
    return 0;
}

int spring_write(FILE *out, fb_spring_format format, const fb_spring_print *p, const char *material,
                 double youngs_pa, double *stiffness, fb_error *err)
{
    double length_m = 0.0;
    /* The material's name goes into a comment (STL's name line): one that could end it is
     * refused, though material names are already plain words. */
    if (quote_check_comment(material, err) || spring_print_check(p, err) ||
        spiral_length_quadrature(&p->spiral, &length_m, err))
        return -1;
    *stiffness = spring_stiffness_strip(youngs_pa, p->spiral.width_m, p->thickness_m, length_m);
    if (format == FB_SPRING_STL)
        return write_stl_binary(out, p, material, *stiffness, err);
    if (format == FB_SPRING_STL_ASCII)
        return write_stl(out, p, material, youngs_pa, length_m, *stiffness, err);
    return write_scad(out, p, material, youngs_pa, length_m, *stiffness, err);
}
