#include "fingerbench/csv.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char HEADER[] =
    "t_s,power_Wcm,temp_K,force_N,tendon_N,tau1_Nm,tau2_Nm,tau3_Nm,"
    "q1_deg,q2_deg,q3_deg,w1_degs,w2_degs,w3_degs,tip_x_mm,tip_y_mm,defl_mm,"
    "pip_x_mm,pip_y_mm,dip_x_mm,dip_y_mm,stop1,stop2,stop3";

struct fb_csv {
    FILE *out;
    int own;
    int write_errno;
    char path[512];
};

const char *csv_header(void)
{
    return HEADER;
}

fb_csv *csv_open(const char *path, fb_error *err)
{
    fb_csv *csv = calloc(1, sizeof *csv);
    if (!csv) {
        fb_fail(err, "out of memory");
        return NULL;
    }
    snprintf(csv->path, sizeof csv->path, "%s", path);
    if (strcmp(path, "-") == 0) {
        csv->out = stdout;
    } else {
        csv->out = fopen(path, "we");
        csv->own = 1;
    }
    if (!csv->out) {
        fb_fail(err, "csv %s: %s", path, strerror(errno));
        free(csv);
        return NULL;
    }
    if (fprintf(csv->out, "%s\n", HEADER) < 0)
        csv->write_errno = errno;
    return csv;
}

int csv_format_row(const fb_sample *s, char *out, int outlen)
{
    return snprintf(out, (size_t)outlen,
                    "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                    "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%d,%d",
                    s->t, s->power, s->temp, s->force, s->tendon, s->tau[0], s->tau[1],
                    s->tau[2], s->q_deg[0], s->q_deg[1], s->q_deg[2], s->w_degs[0], s->w_degs[1],
                    s->w_degs[2], s->joint_mm[3][0], s->joint_mm[3][1], s->defl_mm,
                    s->joint_mm[1][0], s->joint_mm[1][1], s->joint_mm[2][0], s->joint_mm[2][1],
                    s->on_stop[0], s->on_stop[1], s->on_stop[2]);
}

void csv_write(fb_csv *csv, const fb_sample *s)
{
    char row[1024];
    int n = csv_format_row(s, row, (int)sizeof row - 1);
    row[n++] = '\n';
    if (csv->write_errno == 0 && fwrite(row, 1, (size_t)n, csv->out) != (size_t)n)
        csv->write_errno = errno ? errno : EIO;
}

int csv_close(fb_csv *csv, fb_error *err)
{
    if (!csv)
        return 0;
    int e = csv->write_errno;
    if (fflush(csv->out) != 0 && e == 0)
        e = errno;
    if (csv->own && fclose(csv->out) != 0 && e == 0)
        e = errno;
    char path[512];
    snprintf(path, sizeof path, "%s", csv->path);
    free(csv);
    if (e)
        return fb_fail(err, "csv %s: %s: the trace is incomplete", path, strerror(e));
    return 0;
}
