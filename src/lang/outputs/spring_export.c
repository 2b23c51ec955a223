/* Writers of the printable spring: STL (binary, or ASCII on request) from the library's mesh,
 * and OpenSCAD source that rebuilds the same outline from named variables. */
#include "fingerbench/lang/outputs/spring_export.h"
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
    out->spiral = cfg->spiral[joint];
    out->thickness_m = cfg->thickness_m[joint];
    out->bore_diameter_m = cfg->hub_bore_m;
    out->ring_width_m = cfg->ring_width_m;
    out->nozzle_m = cfg->nozzle_m;
    out->segments_per_turn = FB_SPRING_SEGMENTS_PER_TURN;
}

int spring_request_for_joint(const fb_config *cfg, int joint, fb_spring_request *rq, fb_error *err)
{
    spring_request_defaults(rq);
    if (config_joint_stiffness(cfg, joint, &rq->k_nm_per_rad, err))
        return -1;
    rq->youngs_pa = cfg->material.youngs_pa;
    rq->yield_pa = cfg->material.yield_pa;
    rq->thickness_m = cfg->thickness_m[joint];
    rq->upper_stop_rad = cfg->q_max_rad[joint];
    rq->bore_m = cfg->hub_bore_m;
    rq->ring_m = cfg->ring_width_m;
    rq->nozzle_m = cfg->nozzle_m;
    return 0;
}

int spring_print_for_joint(const fb_config *cfg, int joint, fb_spring_print *out,
                           fb_spring_checks *checks, fb_error *err)
{
    fb_spring_request rq;
    if (spring_request_for_joint(cfg, joint, &rq, err))
        return -1;
    if (cfg->stiffness_source[joint] != FB_STIFFNESS_GEOMETRY)
        return spring_design(&rq, out, checks, err);
    spring_print_from_config(cfg, joint, out);
    return spring_checks_run(out, &rq, checks, err);
}

const char *spring_convention_of(const fb_config *cfg, int joint)
{
    fb_stiffness_source src = cfg->stiffness_source[joint];
    return src == FB_STIFFNESS_FIXED ? cfg->stiffness_label[joint] : spring_source_name(src);
}

void spring_describe_geometry(const fb_config *cfg, int joint, char *out, size_t len)
{
    const fb_spiral *sp = &cfg->spiral[joint];
    double length = NAN;
    spiral_length_quadrature(sp, &length, NULL);
    snprintf(out, len,
             "r0 %.4g mm, rout %.4g mm, %.4g turns, pitch %.4g mm, width h %.4g mm, t %.3g mm, "
             "L %.4g mm",
             sp->inner_radius_m * 1e3, sp->outer_radius_m * 1e3, sp->turns, spiral_pitch(sp) * 1e3,
             sp->width_m * 1e3, cfg->thickness_m[joint] * 1e3, length * 1e3);
}

void spring_describe_stiffness(const fb_spring_print *p, const fb_spring_label *label, char *out,
                               size_t len)
{
    double k = label->checks->stiffness_nm_per_rad, sim = label->simulated_nm_per_rad;
    snprintf(out, len,
             "k = E h t^3 / (12 L) = %.4g N m/deg (%.4g N m/rad); simulated k %.4g N m/deg [%s], "
             "%+.2g %% apart; the lead-ins add %.2g %% compliance",
             k * FB_RAD_PER_DEG, k, sim * FB_RAD_PER_DEG, label->convention,
             100.0 * (k - sim) / sim,
             100.0 * spring_print_lead_in_compliance(p, label->checks->length_m));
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
                         const fb_spring_label *label)
{
    const fb_spiral *s = &p->spiral;
    fb_spring_outline o;
    spring_print_outline(p, &o);
    fprintf(out, "%sfingerbench printable spiral spring, units mm%s", lead, sep);
    fprintf(out, "%sr0 = %.6g mm, rout = %.6g mm, turns = %.6g, pitch = %.6g mm%s", lead,
            s->inner_radius_m * 1e3, s->outer_radius_m * 1e3, s->turns, spiral_pitch(s) * 1e3, sep);
    fprintf(out, "%sthickness t = %.6g mm, width h = %.6g mm, hub bore = %.6g mm, ring = %.6g mm%s",
            lead, p->thickness_m * 1e3, s->width_m * 1e3, p->bore_diameter_m * 1e3,
            p->ring_width_m * 1e3, sep);
    fprintf(out, "%shub radius %.6g mm, ring from %.6g mm, outer diameter %.6g mm, gaps %.6g mm%s",
            lead, o.hub_radius_m * 1e3, o.ring_radius_m * 1e3, spring_print_diameter(p) * 1e3,
            p->nozzle_m * 1e3, sep);
    fprintf(out, "%smaterial %s, E = %.6g GPa, strip length L = %.6g mm (Eq. 2)%s", lead,
            label->material, label->youngs_pa * 1e-9, label->checks->length_m * 1e3, sep);
    char line[400];
    spring_describe_stiffness(p, label, line, sizeof line);
    fprintf(out, "%s%s%s", lead, line, sep);
    char failed[200];
    spring_checks_failed_names(label->checks, failed, sizeof failed);
    fprintf(out, "%schecks: %s%s%s", lead, failed[0] ? "FORCED past " : "all pass", failed, sep);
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
static int write_stl_binary(FILE *out, const fb_spring_print *p, const fb_spring_label *label,
                            fb_error *err)
{
    fb_mesh m;
    if (spring_mesh_build(p, &m, err))
        return -1;
    char header[80] = {0}, line[256];
    snprintf(line, sizeof line, "fingerbench spring, mm: t = %.6g, %s, k = %.4g N m/deg [%s]",
             p->thickness_m * 1e3, label->material,
             label->checks->stiffness_nm_per_rad * FB_RAD_PER_DEG, label->convention);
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
static int write_stl(FILE *out, const fb_spring_print *p, const fb_spring_label *label,
                     fb_error *err)
{
    fb_mesh m;
    if (spring_mesh_build(p, &m, err))
        return -1;
    fprintf(out, "solid fingerbench_spring ");
    write_header(out, "", "; ", p, label);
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
    "step = 2 * PI / segments_per_turn;\n"
    "// a lead-in: the solid sector between radii lo and hi over m steps from angle a0\n"
    "function sector(a0, m, lo, hi) = concat([for (j = [0:m]) at(a0 + step * j, hi)],\n"
    "                                        [for (j = [m:-1:0]) at(a0 + step * j, lo)]);\n"
    "end = 2 * PI * turns;\n"
    "// the lead-ins overlap the strip's ends by this (radians): OpenSCAD's union of polygons\n"
    "// that share a whole edge can drop area\n"
    "nudge = 1e-4;\n"
    "linear_extrude(height = h) union() {\n"
    "    polygon(strip);\n"
    "    polygon(sector(nudge - lead_hub * step, lead_hub, r_hub, r0 + w(0)));\n"
    "    polygon(sector(end - nudge, lead_ring, rout - w(end), r_ring));\n"
    "    difference() { circle(r = r_hub, $fn = segments_per_turn);\n"
    "                   circle(d = bore, $fn = segments_per_turn); }\n"
    "    difference() { circle(r = r_ring + ring, $fn = segments_per_turn);\n"
    "                   circle(r = r_ring, $fn = segments_per_turn); }\n"
    "}\n";

static int write_scad(FILE *out, const fb_spring_print *p, const fb_spring_label *label,
                      fb_error *err)
{
    if (spring_print_check(p, err))
        return -1;
    const fb_spiral *s = &p->spiral;
    write_header(out, "// ", "\n", p, label);
    fb_spring_outline o;
    spring_print_outline(p, &o);
    fprintf(out, "r0 = %.9g;    // spiral start, mm\n", s->inner_radius_m * 1e3);
    fprintf(out, "rout = %.9g;  // spiral end, mm\n", s->outer_radius_m * 1e3);
    fprintf(out, "turns = %.9g;\n", s->turns);
    fprintf(out, "t = %.9g;     // strip thickness, mm\n", p->thickness_m * 1e3);
    fprintf(out, "h = %.9g;     // strip width = extrusion height, mm\n", s->width_m * 1e3);
    fprintf(out, "bore = %.9g;  // hub hole diameter, mm\n", p->bore_diameter_m * 1e3);
    fprintf(out, "ring = %.9g;  // ring radial width, mm\n", p->ring_width_m * 1e3);
    fprintf(out, "r_hub = %.9g; // hub outer radius, a gap below the strip, mm\n",
            o.hub_radius_m * 1e3);
    fprintf(out, "r_ring = %.9g; // ring inner radius, a gap outside the strip, mm\n",
            o.ring_radius_m * 1e3);
    fprintf(out, "lead_hub = %d;  // lead-in spans, in segments\n", o.hub_lead_segments);
    fprintf(out, "lead_ring = %d;\n", o.ring_lead_segments);
    fprintf(out, "segments_per_turn = %d;\n", p->segments_per_turn);
    fputs(SCAD_BODY, out);
    return 0;
}

int spring_write(FILE *out, fb_spring_format format, const fb_spring_print *p,
                 const fb_spring_label *label, fb_error *err)
{
    /* The material's name goes into a comment (STL's name line): one that could end it is
     * refused, though material names are already plain words. */
    if (quote_check_comment(label->material, err) || spring_print_check(p, err))
        return -1;
    if (format == FB_SPRING_STL)
        return write_stl_binary(out, p, label, err);
    if (format == FB_SPRING_STL_ASCII)
        return write_stl(out, p, label, err);
    return write_scad(out, p, label, err);
}
