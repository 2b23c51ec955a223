#include "fingerbench/lang/outputs/sweep_result.h"

#include "fingerbench/lang/outputs/plot_modes.h"

#include "fingerbench/lang/words/units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long stride(const fb_sweep_result *r)
{
    return 3 + r->column_count;
}

void sweep_result_free(fb_sweep_result *r)
{
    if (r)
        free(r->row);
    free(r);
}

fb_sweep_result *sweep_result_copy(const fb_sweep_result *r)
{
    fb_sweep_result *copy = malloc(sizeof *copy);
    if (!copy)
        return NULL;
    *copy = *r;
    copy->cap = r->count;
    copy->row = malloc(sizeof *copy->row * (size_t)(r->count * stride(r) + 1));
    if (!copy->row) {
        free(copy);
        return NULL;
    }
    memcpy(copy->row, r->row, sizeof *copy->row * (size_t)(r->count * stride(r)));
    return copy;
}

int sweep_result_add(fb_sweep_result *r, const double param[2], int material, const double *cells)
{
    if (r->count >= SWEEP_KEPT_ROWS)
        return 0;
    if (r->count == r->cap) {
        long cap = r->cap ? r->cap * 2 : 64;
        double *grown = realloc(r->row, sizeof *grown * (size_t)(cap * stride(r)));
        if (!grown)
            return -1;
        r->row = grown;
        r->cap = cap;
    }
    double *row = r->row + r->count++ * stride(r);
    row[0] = param[0];
    row[1] = r->axis_count > 1 ? param[1] : NAN;
    row[2] = material;
    memcpy(row + 3, cells, sizeof *cells * (size_t)r->column_count);
    return 0;
}

int sweep_result_column(const fb_sweep_result *r, const char *name)
{
    for (int k = 0; k < r->column_count; k++) {
        char header[80];
        unit_header(r->column_name[k], r->column_dim[k], header, sizeof header);
        if (strcmp(name, r->column_name[k]) == 0 || strcmp(name, header) == 0)
            return k;
    }
    return -1;
}

void sweep_result_list_columns(const fb_sweep_result *r, char *out, size_t len)
{
    size_t n = 0;
    out[0] = '\0';
    for (int k = 0; k < r->column_count && n < len; k++)
        n += (size_t)snprintf(out + n, len - n, "%s%s", k ? ", " : "", r->column_name[k]);
}

/* "abs", "t2 = 0.5 mm" or "abs, t2 = 0.5 mm": what tells a line from the others. */
static void line_label(const fb_sweep_result *r, const double *row, char *out, size_t len)
{
    size_t n = 0;
    out[0] = '\0';
    if (r->material_count > 1 || r->axis_count == 1)
        n = (size_t)snprintf(out, len, "%s", r->materials[(int)row[2]]);
    if (r->axis_count > 1 && n < len)
        snprintf(out + n, len - n, "%s%s = %g %s", n ? ", " : "", r->axis_name[1],
                 row[1] / unit_display_scale(r->axis_dim[1]), unit_display(r->axis_dim[1]));
}

/* The row's line, NULL once CHART_INKS lines are taken (*more then says so) or out of memory. */
static fb_chart_series *line_of(fb_chart *c, const fb_sweep_result *r, const double *row,
                                bool *more)
{
    char label[CHART_TEXT];
    line_label(r, row, label, sizeof label);
    for (int i = 0; i < c->count; i++)
        if (strcmp(c->series[i].label, label) == 0)
            return &c->series[i];
    if (c->count == CHART_INKS) {
        *more = true;
        return NULL;
    }
    char id[CHART_TEXT];
    snprintf(id, sizeof id, "line%d", c->count + 1);
    return chart_add_series(c, id, label, 0, c->count, plot_series_style(c->count));
}

static void titles(const fb_sweep_result *r, int column, bool more, fb_chart *out)
{
    char note[CHART_TEXT] = "";
    snprintf(out->xlabel, sizeof out->xlabel, "%s (%s)", r->axis_name[0],
             unit_display(r->axis_dim[0]));
    snprintf(out->ylabel[0], sizeof out->ylabel[0], "%s (%s)", r->column_name[column],
             unit_display(r->column_dim[column]));
    if (r->count < r->total)
        snprintf(note, sizeof note, "%ld of %ld cases", r->count, r->total);
    if (more)
        snprintf(note + strlen(note), sizeof note - strlen(note), "%sthe first %d lines",
                 note[0] ? "; " : "", CHART_INKS);
    snprintf(out->note, sizeof out->note, "%s", note);
    snprintf(out->title, sizeof out->title, "sweep: %s against %s", r->column_name[column],
             r->axis_name[0]);
}

int sweep_result_chart(const fb_sweep_result *r, int column, fb_chart *out, fb_error *err)
{
    if (column < 0 || column >= r->column_count)
        return fb_fail(err, "plot sweep: no such column");
    if (r->count == 0)
        return fb_fail(err, "plot sweep: the sweep has no rows");
    chart_init(out, "", "");
    bool more = false;
    double lo = INFINITY, hi = -INFINITY;
    double xs = unit_display_scale(r->axis_dim[0]), ys = unit_display_scale(r->column_dim[column]);
    for (long i = 0; i < r->count; i++) {
        const double *row = r->row + i * stride(r);
        fb_chart_series *line = line_of(out, r, row, &more);
        if (!line && !more) {
            chart_free(out);
            return fb_fail(err, "plot sweep: out of memory");
        }
        if (line && chart_push(line, row[0] / xs, row[3 + column] / ys)) {
            chart_free(out);
            return fb_fail(err, "plot sweep: out of memory");
        }
        lo = fmin(lo, row[0] / xs);
        hi = fmax(hi, row[0] / xs);
    }
    titles(r, column, more, out);
    axis_fit(lo, hi, 6, &out->x);
    chart_fit_y(out, 6);
    return 0;
}
