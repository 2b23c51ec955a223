/* spread: the sigmas of E, t and h of printed parts, checked against the parts they would
 * draw; the figures of a run's spread, and the percentiles of a row of drawn cases. */
#include "cmd_spread.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The summary's figures, then the stiffness the parts give. */
static const char *const FIGURE_NAMES[SPREAD_FIGURES] = {
    "peak_q1",   "min_q1",     "t90_q1", "final_q1", "peak_q2",  "min_q2",  "t90_q2",
    "final_q2",  "peak_q3",    "min_q3", "t90_q3",   "final_q3", "peak_w1", "min_w1",
    "final_w1",  "peak_w2",    "min_w2", "final_w2", "peak_w3",  "min_w3",  "final_w3",
    "peak_defl", "final_defl", "k1",     "k2",       "k3"};

const char *const spread_percentile_words[3] = {"p5", "p50", "p95"};

int spread_figures(fb_measure *out)
{
    for (int k = 0; k < SPREAD_FIGURES; k++)
        if (measure_parse_name(FIGURE_NAMES[k], &out[k], NULL))
            return -1;
    return 0;
}

/* A sigma: `10%` is a fraction of the value, anything else an amount in `dim`. */
static int read_sigma(fb_call *c, const char *label, fb_dim dim, const char *what, fb_sigma *out,
                      fb_error *err)
{
    const fb_arg *arg = call_arg(c, label);
    if (!arg)
        return 0;
    if (args_count(&c->args, label) > 1) {
        c->bad_word = args_at(&c->args, label, 1)->at;
        return fb_fail(err, "spread: %s is given twice", what);
    }
    out->relative = strchr(arg->word, '%') || (arg->next && strcmp(arg->next, "%") == 0);
    if (arg_value(arg, out->relative ? FB_DIM_RATIO : dim, &out->value, err))
        return -1;
    if (out->relative && !(out->value >= 0.0 && out->value < 1.0 / 3.0))
        return fb_fail(err, "spread: %s must be 0 .. 33.3 %% (3 sigma below all of it), not %g %%",
                       what, out->value * 100.0);
    if (!out->relative && !(out->value >= 0.0 && isfinite(out->value))) {
        char value[48];
        unit_format(out->value, dim, value, sizeof value);
        return fb_fail(err, "spread: %s must be >= 0, not %s", what, value);
    }
    return 0;
}

/* Parts 3 sigma off must still have E, t and h above 0 at every joint. */
static int check_reach(fb_call *c, const fb_config *cfg, const fb_spread *sp, fb_error *err)
{
    static const char *const WHAT[] = {"E", "thickness", "width"}, *const LABEL[] = {"DE", "DT",
                                                                                     "DW"};
    static const fb_dim DIM[] = {FB_DIM_MODULUS, FB_DIM_LENGTH, FB_DIM_LENGTH};
    const fb_sigma *sigma[] = {&sp->youngs, &sp->thickness, &sp->width};
    for (int j = 0; j < 3; j++) {
        double nominal[] = {cfg->material.youngs_pa, cfg->thickness_m[j], cfg->spiral[j].width_m};
        for (int p = 0; p < 3; p++) {
            double reach = 3.0 * sigma[p]->value * (sigma[p]->relative ? nominal[p] : 1.0);
            if (reach < nominal[p])
                continue;
            char has[48], off[48];
            unit_format(nominal[p], DIM[p], has, sizeof has);
            unit_format(reach, DIM[p], off, sizeof off);
            call_arg(c, LABEL[p]);
            return fb_fail(err,
                           "spread: 3 sigma of %s (%s) reaches 0 at joint %d, whose %s is %s; "
                           "give a smaller spread",
                           WHAT[p], off, j + 1, WHAT[p], has);
        }
    }
    return 0;
}

static int read_count(fb_call *c, const char *label, double lo, double hi, const char *what,
                      double *out, fb_error *err)
{
    if (!call_arg(c, label))
        return 0;
    if (call_number_in(c, label, FB_DIM_NONE, lo, hi, what, out, err))
        return -1;
    if (*out != floor(*out))
        return fb_fail(err, "spread: %s must be a whole number", what);
    return 0;
}

static void describe_sigma(const char *name, const fb_sigma *s, fb_dim dim, char *out, size_t len)
{
    char value[48];
    if (s->relative)
        snprintf(value, sizeof value, "%g %%", s->value * 100.0);
    else
        unit_format(s->value, dim, value, sizeof value);
    size_t used = strlen(out);
    if (s->value > 0.0)
        snprintf(out + used, len - used, "%s%s %s", used ? ", " : "", name, value);
}

static void describe(const fb_spread *sp, char *out, size_t len)
{
    out[0] = '\0';
    describe_sigma("E", &sp->youngs, FB_DIM_MODULUS, out, len);
    describe_sigma("thickness", &sp->thickness, FB_DIM_LENGTH, out, len);
    describe_sigma("width", &sp->width, FB_DIM_LENGTH, out, len);
    size_t used = strlen(out);
    snprintf(out + used, len - used, "; %ld cases, seed %llu", sp->n, (unsigned long long)sp->seed);
}

int cmd_spread(fb_session *s, fb_call *c, fb_error *err)
{
    char text[256];
    if (args_has(&c->args, "off")) {
        s->spread.on = false;
        session_drop_spread(s);
        return 0;
    }
    if (c->args.count == 0) {
        c->no_record = true;
        if (!s->spread.on)
            session_printf(s, "spread: off (`spread E 10%% thickness 0.03mm` sets one)");
        describe(&s->spread, text, sizeof text);
        if (s->spread.on)
            session_printf(s, "spread: %s", text);
        return 0;
    }
    fb_spread sp = {true, {0.0, false}, {0.0, false}, {0.0, false}, 100, 1};
    double n = (double)sp.n, seed = 1.0;
    if (read_sigma(c, "DE", FB_DIM_MODULUS, "the spread of E", &sp.youngs, err) ||
        read_sigma(c, "DT", FB_DIM_LENGTH, "the spread of thickness", &sp.thickness, err) ||
        read_sigma(c, "DW", FB_DIM_LENGTH, "the spread of width", &sp.width, err) ||
        read_count(c, "N", 1, FB_SPREAD_MAX_N, "the number of cases n", &n, err) ||
        read_count(c, "SEED", 0, 9007199254740992.0, "the seed", &seed, err))
        return -1;
    c->bad_word = 1;
    if (!(sp.youngs.value > 0.0 || sp.thickness.value > 0.0 || sp.width.value > 0.0))
        return fb_fail(err, "spread: give E, thickness or width a spread above 0 (or `spread "
                            "off`)");
    if (check_reach(c, session_config(s), &sp, err))
        return -1;
    sp.n = (long)n;
    sp.seed = (uint64_t)seed;
    s->spread = sp;
    session_drop_spread(s);
    return 0;
}

int spread_value(const fb_session *s, const fb_measure *m, const char *which, double *si,
                 fb_error *err)
{
    const fb_spread_result *r = s->spread_result;
    if (!r)
        return fb_fail(err, "%s %s: no spread has run (`spread E 10%% ...`, then run)", which,
                       m->label);
    int p = 0;
    while (p < 2 && strcmp(which, spread_percentile_words[p]) != 0)
        p++;
    for (int k = 0; k < r->count; k++)
        if (r->figure[k].stat == m->stat && r->figure[k].column == m->column &&
            r->figure[k].param == m->param) {
            *si = r->value[k][1 + p];
            return 0;
        }
    return fb_fail(err,
                   "%s %s: the spread keeps the summary's figures (peak, min, t90, final of "
                   "q1..3, of w1..3, peak and final defl) and k1..k3",
                   which, m->label);
}

void spread_print(fb_session *s)
{
    const fb_spread_result *r = s->spread_result;
    if (!r)
        return;
    char text[256];
    describe(&r->spread, text, sizeof text);
    session_printf(s, "spread of printed parts: %s (each case from t = 0)", text);
    session_printf(s, "%-22s %12s %12s %12s %12s", "", "nominal", "p5", "p50", "p95");
    for (int k = 0; k < r->count; k++) {
        const fb_measure *m = &r->figure[k];
        char name[64], cells[4][16];
        snprintf(name, sizeof name, "%s %s", m->label, unit_display(m->dim));
        for (int v = 0; v < 4; v++)
            snprintf(cells[v], sizeof cells[v], "%12.5g",
                     r->value[k][v] / unit_display_scale(m->dim));
        session_printf(s, "%-22s %s %s %s %s", name, cells[0], cells[1], cells[2], cells[3]);
    }
}

int spread_acc_init(spread_acc *a, long n, int columns)
{
    a->n = n;
    a->columns = columns;
    a->values = calloc((size_t)columns * (size_t)(n + 1), sizeof *a->values);
    a->scratch = calloc((size_t)n, sizeof *a->scratch);
    if (a->values && a->scratch)
        return 0;
    spread_acc_free(a);
    return -1;
}

void spread_acc_free(spread_acc *a)
{
    free(a->values);
    free(a->scratch);
    a->values = a->scratch = NULL;
}

bool spread_acc_take(spread_acc *a, long d, const double *values)
{
    for (int k = 0; k < a->columns; k++)
        a->values[(size_t)k * (size_t)(a->n + 1) + (size_t)d] = values[k];
    return d == a->n;
}

void spread_acc_figures(spread_acc *a, int k, double out[4])
{
    const double *column = a->values + (size_t)k * (size_t)(a->n + 1);
    out[0] = column[0];
    memcpy(a->scratch, column + 1, (size_t)a->n * sizeof *a->scratch);
    for (int p = 0; p < 3; p++) /* the first sorts; the others find it sorted */
        out[1 + p] = spread_percentile(a->scratch, (size_t)a->n, spread_percentiles[p]);
}
