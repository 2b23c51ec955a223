/* The sample columns, once: the CSV writer and reader, `expect`, sweep and fit columns and the
 * plots all read this table, so a new column is one row (and its field in fb_sample). */
#include "fingerbench/lang/words/columns.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define D(name, header, unit, dim, member)                                                         \
    {                                                                                              \
        name, header, unit, dim, FB_COLUMN_DOUBLE, offsetof(fb_sample, member), FB_COLUMN_ALWAYS   \
    }
/* A column a trace has only when asked for. */
#define R(name, header, unit, dim, member)                                                         \
    {                                                                                              \
        name, header, unit, dim, FB_COLUMN_DOUBLE, offsetof(fb_sample, member),                    \
            FB_COLUMN_ON_REQUEST                                                                   \
    }
#define I(name, member)                                                                            \
    {                                                                                              \
        name, name, "", FB_DIM_NONE, FB_COLUMN_INT, offsetof(fb_sample, member), FB_COLUMN_ALWAYS  \
    }
/* An object's force: a trace has it only when objects are set. */
#define F(name, header, member)                                                                    \
    {                                                                                              \
        name, header, "N", FB_DIM_FORCE, FB_COLUMN_DOUBLE, offsetof(fb_sample, member),            \
            FB_COLUMN_WITH_OBJECTS                                                                 \
    }

/* The first 17 are the trace's fixed columns; more may only follow them. */
/* clang-format off */
static const fb_column COLUMNS[FB_COLUMN_COUNT] = {
    [FB_COL_T] = D("t", "t_s", "s", FB_DIM_TIME, t),
    [FB_COL_POWER] = D("power", "power_Wcm", "W/cm", FB_DIM_POWER, power),
    [FB_COL_TEMP] = D("temp", "temp_K", "K", FB_DIM_TEMP, temp),
    [FB_COL_FORCE] = D("force", "force_N", "N", FB_DIM_FORCE, force),
    [FB_COL_TENDON] = D("tendon", "tendon_N", "N", FB_DIM_FORCE, tendon),
    [FB_COL_TAU1] = D("tau1", "tau1_Nm", "N m", FB_DIM_TORQUE, tau[0]),
    [FB_COL_TAU2] = D("tau2", "tau2_Nm", "N m", FB_DIM_TORQUE, tau[1]),
    [FB_COL_TAU3] = D("tau3", "tau3_Nm", "N m", FB_DIM_TORQUE, tau[2]),
    [FB_COL_Q1] = D("q1", "q1_deg", "deg", FB_DIM_ANGLE, q_deg[0]),
    [FB_COL_Q2] = D("q2", "q2_deg", "deg", FB_DIM_ANGLE, q_deg[1]),
    [FB_COL_Q3] = D("q3", "q3_deg", "deg", FB_DIM_ANGLE, q_deg[2]),
    [FB_COL_W1] = D("w1", "w1_degs", "deg/s", FB_DIM_ANGVEL, w_degs[0]),
    [FB_COL_W2] = D("w2", "w2_degs", "deg/s", FB_DIM_ANGVEL, w_degs[1]),
    [FB_COL_W3] = D("w3", "w3_degs", "deg/s", FB_DIM_ANGVEL, w_degs[2]),
    [FB_COL_TIP_X] = D("x", "tip_x_mm", "mm", FB_DIM_LENGTH, joint_mm[3][0]),
    [FB_COL_TIP_Y] = D("y", "tip_y_mm", "mm", FB_DIM_LENGTH, joint_mm[3][1]),
    [FB_COL_DEFL] = D("defl", "defl_mm", "mm", FB_DIM_LENGTH, defl_mm),
    [FB_COL_PIP_X] = D("pip_x", "pip_x_mm", "mm", FB_DIM_LENGTH, joint_mm[1][0]),
    [FB_COL_PIP_Y] = D("pip_y", "pip_y_mm", "mm", FB_DIM_LENGTH, joint_mm[1][1]),
    [FB_COL_DIP_X] = D("dip_x", "dip_x_mm", "mm", FB_DIM_LENGTH, joint_mm[2][0]),
    [FB_COL_DIP_Y] = D("dip_y", "dip_y_mm", "mm", FB_DIM_LENGTH, joint_mm[2][1]),
    [FB_COL_STOP1] = I("stop1", on_stop[0]),
    [FB_COL_STOP2] = I("stop2", on_stop[1]),
    [FB_COL_STOP3] = I("stop3", on_stop[2]),
    [FB_COL_CONTACT] = F("contact", "contact_N", contact_n),
    [FB_COL_CONTACT1] = F("contact1", "contact1_N", contact_link_n[0]),
    [FB_COL_CONTACT2] = F("contact2", "contact2_N", contact_link_n[1]),
    [FB_COL_CONTACT3] = F("contact3", "contact3_N", contact_link_n[2]),
    [FB_COL_TEMP_C] = R("temp_C", "temp_C", "C", FB_DIM_CELSIUS, temp_c),
};
/* clang-format on */

#undef D
#undef R
#undef I
#undef F

enum { COLUMN_COUNT = FB_COLUMN_COUNT };

const fb_column *columns_table(int *count)
{
    *count = COLUMN_COUNT;
    return COLUMNS;
}

const fb_column *column_of(fb_column_id id)
{
    return &COLUMNS[id];
}

int column_find(const char *name)
{
    for (int i = 0; i < COLUMN_COUNT; i++)
        if (strcmp(COLUMNS[i].name, name) == 0)
            return i;
    return -1;
}

int column_find_header(const char *header)
{
    for (int i = 0; i < COLUMN_COUNT; i++)
        if (strcmp(COLUMNS[i].header, header) == 0)
            return i;
    return -1;
}

int column_find_file(const char *name)
{
    int k = column_find_header(name);
    return k >= 0 ? k : column_find(name);
}

double column_value_si(const fb_column *c, const fb_sample *s)
{
    return column_value(c, s) * unit_display_scale(c->dim);
}

void column_store(const fb_column *c, fb_sample *s, double v)
{
    char *at = (char *)s + c->offset;
    if (c->type == FB_COLUMN_INT)
        *(int *)at = (int)lround(v);
    else
        *(double *)at = v;
}

static bool column_always_in(const fb_column *c, const fb_sample *first)
{
    return c->when == FB_COLUMN_ALWAYS ||
           (c->when == FB_COLUMN_WITH_OBJECTS && first && first->objects);
}

int columns_of_trace(const fb_sample *first, const fb_column_id *extra, int extra_count,
                     fb_column_id *ids)
{
    bool in[COLUMN_COUNT] = {false};
    int n = 0;
    for (int i = 0; i < COLUMN_COUNT; i++)
        if (column_always_in(&COLUMNS[i], first)) {
            in[i] = true;
            ids[n++] = (fb_column_id)i;
        }
    for (int k = 0; k < extra_count; k++)
        if (!in[extra[k]]) {
            in[extra[k]] = true;
            ids[n++] = extra[k];
        }
    return n;
}

void columns_list(char *out, size_t outlen)
{
    size_t used = 0;
    *out = '\0';
    for (int i = 0; i < COLUMN_COUNT && used + 1 < outlen; i++) {
        int n = snprintf(out + used, outlen - used, "%s%s", i ? ", " : "", COLUMNS[i].name);
        used += n > 0 ? (size_t)n : 0;
    }
}
