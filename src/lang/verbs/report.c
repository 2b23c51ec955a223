/* The two longer reports: the run summary and `info`, the settings with units and sources. */
#include "cmd_output.h"
#include "../studies/cmd_spread.h"
#include "fingerbench/base/angle.h"

#include "fingerbench/lang/words/columns.h"
#include "fingerbench/lang/words/params.h"
#include "fingerbench/lang/outputs/spring_export.h"
#include "../interpreter/quantity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* One line per step: the figures, or why they are undefined. */
static void print_control_step(fb_session *s, const fb_control_step *c)
{
    const char *unit = c->measure == FB_CONTROL_DEFL ? "mm" : "deg";
    char figures[224], why[96];
    control_step_why(c, why, sizeof why);
    fb_step_status st = control_step_status(c);
    if (st == FB_STEP_SETTLED || st == FB_STEP_UNSETTLED) {
        char settle[120];
        if (st == FB_STEP_SETTLED)
            snprintf(settle, sizeof settle, "%.3f s", control_step_settle(c));
        else
            snprintf(settle, sizeof settle, "- (%s)", why);
        snprintf(figures, sizeof figures, "rise %.3f s, overshoot %.2f %%, settle (2 %%) %s",
                 control_step_rise(c), 100.0 * control_step_overshoot(c), settle);
    } else {
        snprintf(figures, sizeof figures, "%s", why);
    }
    session_printf(s,
                   "control: step %.5g -> %.5g %s at %g s: %s; sserr %.5f %s, saturated %.1f %% "
                   "of the step",
                   c->start_value, c->target, unit, c->start_t, figures, control_step_error(c),
                   unit, 100.0 * (double)c->saturated_samples / (double)c->samples);
}

static void print_control_summary(fb_session *s, const fb_summary *sum)
{
    int kept = summary_control_kept_count(sum);
    if (!kept)
        return;
    if (sum->control.steps > kept)
        session_printf(s, "control: %ld earlier steps not kept", sum->control.steps - kept);
    for (int k = 0; k < kept; k++)
        print_control_step(s, summary_control_kept(sum, k));
}

/* The objects' forces, when the trace has them: their summaries are those of every column. */
static void print_contact_summary(fb_session *s, const fb_summary *sum, const fb_sample *now)
{
    if (!now->objects)
        return;
    for (fb_column_id id = FB_COL_CONTACT; id <= FB_COL_CONTACT3; id++) {
        const fb_column *c = column_of(id);
        char label[24];
        snprintf(label, sizeof label, "%s %s", c->name, c->unit);
        session_printf(s, "%-9s%10.5f %10.5f %10s %10.5f", label,
                       summary_peak_at(sum, c->offset, false),
                       summary_min_at(sum, c->offset, false), "", column_value(c, now));
    }
}

/* The muscle's temperature: what a summary without a sink (a rerun's) has not, it leaves out. */
static void print_heat_summary(fb_session *s, const fb_summary *sum, const fb_sample *now)
{
    double peak = summary_peak_at(sum, offsetof(fb_sample, temp_c), false);
    if (isnan(peak) || sim_input_mode(s->sim) != FB_INPUT_POWER)
        return;
    session_printf(s, "muscle peak %.2f C (rise %.2f K); final %.2f C; tmax %g C%s", peak,
                   summary_peak_at(sum, offsetof(fb_sample, temp), false), now->temp_c,
                   session_config(s)->heat.tmax_c, isnan(sum->hot_t) ? "" : ", passed");
}

void session_warn_hot(fb_session *s)
{
    fb_summary view;
    if (session_summary(s, &view))
        return;
    if (view.count > 0 && !isnan(view.hot_t))
        session_print_warning(s, "warning: the muscle passed tmax %g C at t = %g s (peak %.2f C)",
                              session_config(s)->heat.tmax_c, view.hot_t,
                              summary_peak_at(&view, offsetof(fb_sample, temp_c), false));
    summary_free(&view);
}

void session_print_summary(fb_session *s)
{
    fb_summary view;
    if (session_summary(s, &view)) {
        session_printf(s, "summary: out of memory");
        return;
    }
    const fb_summary *sum = &view;
    fb_sample now;
    sim_sample_now(s->sim, &now);
    session_printf(s, "summary: t = %g s, %ld samples", now.t, sum->count);
    if (sum->count == 0) {
        summary_free(&view);
        return;
    }
    session_printf(s, "            peak        min      t90 s      final");
    for (int i = 0; i < 3; i++) {
        double t90 = summary_t90(sum, i);
        char t90_s[16] = "         -";
        if (!isnan(t90))
            snprintf(t90_s, sizeof t90_s, "%10.3f", t90);
        session_printf(s, "q%d deg   %10.5f %10.5f %s %10.5f", i + 1, sum->q_peak[i], sum->q_min[i],
                       t90_s, now.q_deg[i]);
    }
    for (int i = 0; i < 3; i++)
        session_printf(s, "w%d deg/s %10.5f %10.5f %10s %10.5f", i + 1, sum->w_peak[i],
                       sum->w_min[i], "", now.w_degs[i]);
    print_contact_summary(s, sum, &now);
    session_printf(s, "peak fingertip deflection %.5f mm at %g s; final %.5f mm", sum->defl_peak,
                   sum->defl_peak_t, now.defl_mm);
    print_heat_summary(s, sum, &now);
    print_control_summary(s, sum);
    summary_free(&view);
    spread_print(s);
}

static void info_stiffness(fb_session *s)
{
    const fb_config *cfg = session_config(s);
    for (int i = 0; i < 3; i++) {
        double k = NAN;
        fb_error err;
        if (config_joint_stiffness(cfg, i, &k, &err))
            continue;
        fb_stiffness_source src = cfg->stiffness_source[i];
        const char *how =
            src == FB_STIFFNESS_FIXED ? cfg->stiffness_label[i] : spring_source_description(src);
        session_printf(s, "  joint %d  t = %.4g mm  k = %.4g N m/deg = %.4g N m/rad  [%s: %s]",
                       i + 1, cfg->thickness_m[i] * 1e3, k * FB_RAD_PER_DEG, k,
                       spring_source_name(src), how);
        if (src == FB_STIFFNESS_GEOMETRY) {
            char geometry[200];
            spring_describe_geometry(cfg, i, geometry, sizeof geometry);
            session_printf(s, "           spiral %s", geometry);
        }
    }
}

static void info_input(fb_session *s)
{
    char text[160];
    int power = sim_input_mode(s->sim) == FB_INPUT_POWER;
    schedule_describe(sim_input(s->sim), power ? "W/cm" : "N", text, sizeof text);
    fb_sample now;
    sim_sample_now(s->sim, &now);
    session_printf(s, "input: %s %s; now %g %s", power ? "power" : "force", text,
                   power ? now.power : now.force, power ? "W/cm" : "N");
    const fb_thermal *heat = &session_config(s)->heat;
    session_printf(s, "muscle now %.2f C (rise %.3f K over %g C)%s; tmax %g C, limit %s%s",
                   now.temp_c, now.temp, heat->ambient_c, now.hot ? ", HOT" : "", heat->tmax_c,
                   heat->limit_on ? "on" : "off", now.cut ? " (cutting the power now)" : "");
    for (int i = 0; i < s->agenda.count; i++)
        session_printf(s, "  at %g s: %s", s->agenda.items[i].t, s->agenda.items[i].text);
}

static void info_objects(fb_session *s)
{
    const fb_config *cfg = session_config(s);
    for (int k = 0; k < cfg->object_count; k++) {
        const fb_object *o = &cfg->objects[k];
        session_printf(s,
                       "object %d: circle R %g mm at (%g, %g) mm, stiffness %g N/m, damping %g "
                       "N s/m, pad %g mm",
                       k + 1, o->radius * 1e3, o->x * 1e3, o->y * 1e3, o->stiffness, o->damping,
                       o->pad * 1e3);
    }
}

int cmd_info(fb_session *s, fb_call *c, fb_error *err)
{
    (void)c, (void)err;
    const fb_config *cfg = session_config(s);
    session_printf(s, "model time %g s; model %s; stepper %s, rtol %g, atol %g; %g Hz samples",
                   sim_time(s->sim), config_variant_name(cfg->variant),
                   config_stepper_name(cfg->stepper), cfg->rtol, cfg->atol, cfg->sample_hz);
    session_printf(s, "material %s: E = %g GPa, rho = %g g/cm3 (%s)", cfg->material.name,
                   cfg->material.youngs_pa / 1e9, cfg->material.density_kgm3 / 1e3,
                   cfg->material.source);
    info_stiffness(s);
    info_input(s);
    info_objects(s);
    int n = 0;
    const fb_param *table = params_table(&n);
    for (int i = 0; i < n; i++) {
        const fb_param *p = &table[i];
        if (p->kind == FB_PARAM_MATERIAL || strncmp(p->name, "tf", 2) == 0 ||
            (p->name[0] == 't' && p->name[1] >= '1' && p->name[1] <= '3') ||
            (p->name[0] == 'k' && p->name[1] >= '1' && p->name[1] <= '3'))
            continue; /* shown above, or muscle data shown below */
        char value[64];
        params_format(cfg, p, value, sizeof value);
        session_printf(s, "  %-10s %-18s %s", p->name, value, p->source);
    }
    const fb_muscle_coeffs *m = &cfg->muscle;
    session_printf(s,
                   "muscle: TF1 = (%g s + %g)/(s^2 + %g s + %g), TF2 = (%g s + %g)/(s + %g)"
                   " (paper Eq. 6)",
                   m->tf1_n1, m->tf1_n0, m->tf1_d1, m->tf1_d0, m->tf2_n1, m->tf2_n0, m->tf2_d0);
    return 0;
}
