#include "quantity.h"

#include "fingerbench/params.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define DEG (M_PI / 180.0)

typedef struct column {
    const char *name;
    fb_dim dim;
    size_t offset; /* of a double in fb_sample */
    double to_si;
} column;

#define COL(n, d, member, scale)                                                                   \
    {                                                                                              \
        n, d, offsetof(fb_sample, member), scale                                                   \
    }

static const column COLUMNS[] = {
    COL("t", FB_DIM_TIME, t, 1.0),
    COL("power", FB_DIM_POWER, power, 1.0),
    COL("temp", FB_DIM_TEMP, temp, 1.0),
    COL("force", FB_DIM_FORCE, force, 1.0),
    COL("tendon", FB_DIM_FORCE, tendon, 1.0),
    COL("tau1", FB_DIM_TORQUE, tau[0], 1.0),
    COL("tau2", FB_DIM_TORQUE, tau[1], 1.0),
    COL("tau3", FB_DIM_TORQUE, tau[2], 1.0),
    COL("q1", FB_DIM_ANGLE, q_deg[0], DEG),
    COL("q2", FB_DIM_ANGLE, q_deg[1], DEG),
    COL("q3", FB_DIM_ANGLE, q_deg[2], DEG),
    COL("w1", FB_DIM_ANGVEL, w_degs[0], DEG),
    COL("w2", FB_DIM_ANGVEL, w_degs[1], DEG),
    COL("w3", FB_DIM_ANGVEL, w_degs[2], DEG),
    COL("x", FB_DIM_LENGTH, joint_mm[3][0], 1e-3),
    COL("y", FB_DIM_LENGTH, joint_mm[3][1], 1e-3),
    COL("defl", FB_DIM_LENGTH, defl_mm, 1e-3),
};

enum { COLUMN_COUNT = sizeof COLUMNS / sizeof COLUMNS[0] };

static const column *find_column(const char *name)
{
    for (int i = 0; i < COLUMN_COUNT; i++)
        if (strcmp(COLUMNS[i].name, name) == 0)
            return &COLUMNS[i];
    return NULL;
}

static double column_value(const column *col, const fb_sample *s)
{
    return *(const double *)((const char *)s + col->offset) * col->to_si;
}

/* peak / min of q and w, peak of defl, t90 of q: what the summary keeps. */
static int summary_value(const fb_summary *sum, const char *stat, const column *col, double *v)
{
    int joint = col->name[1] - '1';
    int angle = col->name[0] == 'q' && col->name[2] == '\0';
    int speed = col->name[0] == 'w' && col->name[2] == '\0';
    if (sum->count == 0)
        return -1;
    if (strcmp(stat, "t90") == 0 && angle)
        *v = summary_t90(sum, joint);
    else if (strcmp(col->name, "defl") == 0 && strcmp(stat, "peak") == 0)
        *v = sum->defl_peak * 1e-3;
    else if ((angle || speed) && strcmp(stat, "maxabs") == 0) {
        const double *hi = angle ? sum->q_peak : sum->w_peak, *lo = angle ? sum->q_min : sum->w_min;
        *v = fmax(fabs(hi[joint]), fabs(lo[joint])) * DEG;
    } else if (angle || speed) {
        const double *table = strcmp(stat, "peak") == 0 ? (angle ? sum->q_peak : sum->w_peak)
                                                        : (angle ? sum->q_min : sum->w_min);
        *v = table[joint] * DEG;
    } else
        return -1;
    return 0;
}

static int read_param(fb_session *s, fb_call *c, int i, fb_quantity *out, fb_error *err)
{
    const fb_param *p = params_find(c->words->word[i]);
    if (!p || p->kind != FB_PARAM_NUMBER) {
        c->bad_word = i;
        return fb_fail(err,
                       "'%s' is not a sample column (t, power, temp, force, tendon, "
                       "tau1..3, q1..3, w1..3, x, y, defl), a summary (peak, min, final, "
                       "t90 ...) or a number parameter",
                       c->words->word[i]);
    }
    out->value = params_get(session_config(s), p);
    out->dim = p->dim;
    snprintf(out->label, sizeof out->label, "%s", p->name);
    return 0;
}

int quantity_read(fb_session *s, fb_call *c, int *i, fb_quantity *out, fb_error *err)
{
    if (call_need(c, *i, "what to check (q1, peak q1, t90 q2, k1 ...)", err))
        return -1;
    const char *first = c->words->word[*i];
    static const char *const STATS[] = {"peak", "min", "final", "t90", "maxabs"};
    for (int k = 0; k < 5; k++) {
        if (strcmp(first, STATS[k]) != 0)
            continue;
        if (call_need(c, *i + 1, "a column after it", err))
            return -1;
        const column *col = find_column(c->words->word[*i + 1]);
        c->bad_word = *i + 1;
        if (!col)
            return fb_fail(err, "%s: no column '%s'", first, c->words->word[*i + 1]);
        snprintf(out->label, sizeof out->label, "%s %s", first, col->name);
        out->dim = k == 3 ? FB_DIM_TIME : col->dim;
        if (k == 2) {
            fb_sample now;
            sim_sample_now(s->sim, &now);
            out->value = column_value(col, &now);
        } else if (summary_value(sim_summary(s->sim), first, col, &out->value)) {
            return fb_fail(err, "%s %s: no such summary (or nothing has run yet)", first,
                           col->name);
        }
        *i += 2;
        return 0;
    }
    const column *col = find_column(first);
    if (!col) {
        if (read_param(s, c, *i, out, err))
            return -1;
        *i += 1;
        return 0;
    }
    fb_sample now;
    sim_sample_now(s->sim, &now);
    out->value = column_value(col, &now);
    out->dim = col->dim;
    snprintf(out->label, sizeof out->label, "%s", col->name);
    *i += 1;
    return 0;
}
