/* The command language through the session: messages of bad lines (with their columns), units,
 * `at` ordering and ties, includes, save and replay, sweep against direct runs. */
#include "helpers.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/words/columns.h"
#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/outputs/csv.h"
#include "fingerbench/lang/interpreter/grammar.h"
#include "fingerbench/lang/verbs/help.h"
#include "fingerbench/lang/interpreter/input_forms.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/words/params.h"
#include "fingerbench/lang/outputs/plot_modes.h"
#include "fingerbench/lang/studies/rerun.h"
#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/lang/outputs/trace_file.h"
#include "fingerbench/model/config.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const fb_source CMD = {"command line", 0, NULL, false, NULL};
static const fb_source SCENE = {"x.scene", 12, NULL, false, NULL};

/* Runs a line that must fail, and checks the message holds `want`. */
static void refused(fb_session *s, const char *line, const char *want)
{
    assert_refused(s, &SCENE, line, want);
}

static void bad_lines_say_where_and_what(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    refused(s, "thicknes 0.6mm",
            "x.scene:12:1: unknown command 'thicknes' (did you mean 'thickness'?");
    refused(s, "set thickness 3N",
            "x.scene:12:15: thickness: 'N' is not a unit for this value (use mm");
    refused(s, "thickness 9mm",
            "x.scene:12:11: thickness = 9 mm is out of range (valid: 0.05 .. 5 mm)");
    refused(s, "set dampin 1e-3",
            "x.scene:12:5: set: unexpected 'dampin' (did you mean 'damping'?");
    refused(s, "set damping", "set: a word is missing at the end (usage: set NAME VALUE)");
    refused(s, "set damping 1e-3 now",
            "x.scene:12:18: set: unexpected 'now' (usage: set NAME VALUE)");
    refused(s, "set rtol nan", "'nan' is not a number");
    refused(s, "set rtol 0x10", "hexadecimal");
    refused(s, "set l1 1e999", "out of the range of numbers");
    refused(s, "set l1 1e-400", "out of the range of numbers");
    refused(s, "echo \"open", "x.scene:12:6: the quote opened here is not closed");
    refused(s, "expect q1 == 3deg", "needs a tolerance");
    refused(s, "expect q1 ~ 3deg",
            "x.scene:12:11: expect: unexpected '~' (usage: expect [p5|p50|p95] WHAT <|<=|>|>=|== "
            "VALUE");
    refused(s, "material wood", "no material 'wood' (known: abs, nylon, pla, petg, tpu");
    refused(s, "model fast", "x.scene:12:7: model: unexpected 'fast' (usage: model full|paper)");
    refused(s, "power -1", "out of range (valid: 0 W/cm .. 50 W/cm)");
    refused(s, "power sine 1 2 0.1Hz", "below 0");
    refused(s, "run -1s", "a duration must be >= 0 s");
    refused(s, "run 1e6s", "longer than the 100000 s allowed");
    refused(s, "at -1s echo x", "outside 0 .. 100000 s");
    refused(s, "at 1s run 2s", "'run' cannot be scheduled");
    refused(s, "stiffness -2Nm/rad", "out of range");
    session_destroy(s);
}

static void units_convert_to_si(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    const fb_config *cfg = session_config(s);
    run(s, "thickness 0.6 mm");
    assert_near(cfg->thickness_m[0], 0.6e-3, 0.6e-3 * 1e-15);
    run(s, "set phi0 30deg");
    assert_near(cfg->phi0_rad, M_PI / 6, 1e-15);
    run(s, "set m1 0.585g");
    assert_near(cfg->mass_kg[0], 0.585e-3, 0.585e-3 * 1e-15);
    run(s, "set l2 9mm");
    assert_near(cfg->length_m[1], 9e-3, 9e-3 * 1e-15);
    run(s, "set k1 6.12e-4Nm/deg");
    assert_near(cfg->stiffness_fixed[0], 6.12e-4 * 180.0 / M_PI, 1e-15);
    run(s, "set rate 0.2kHz");
    assert_near(cfg->sample_hz, 200.0, 0.0);
    run(s, "set alpha 40%");
    assert_near(cfg->share[0], 0.4, 1e-15);
    run(s, "set hfixed 500us");
    assert_near(cfg->fixed_step_s, 5e-4, 5e-4 * 1e-15);
    run(s, "set hfixed 0");
    run(s, "set phi0 -0");
    assert_near(cfg->phi0_rad, 0.0, 0.0);
    run(s, "material define mine E=1.2GPa rho=1.1g/cm3");
    run(s, "material mine");
    assert_near(cfg->material.youngs_pa, 1.2e9, 0.0);
    session_destroy(s);
}

static void nothing_is_half_applied(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    fb_config before = *session_config(s);
    refused(s, "thickness 2 9mm", "out of range");
    refused(s, "initial q1 30deg q2 900deg", "out of range");
    refused(s, "set lc1 20mm", "centre of mass");
    assert_memory_equal(session_config(s), &before, sizeof before);
    run(s, "power 3.4");
    refused(s, "power pwm 3 period 2s duty 150%", "out of range");
    assert_int_equal(sim_input(session_sim(s))->kind, FB_SCHEDULE_CONSTANT);
    assert_near(sim_input(session_sim(s))->level, 3.4, 0.0);
    session_destroy(s);
}

static void at_runs_in_time_order_and_ties_in_given_order(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run(s, "at 5s echo b");
    run(s, "at 2s echo a");
    run(s, "at 5s echo c");
    run(s, "at +1s echo first");
    run(s, "run 4s");
    assert_string_equal(out.text, "first\na\n");
    run(s, "run 2s");
    assert_string_equal(out.text, "first\na\nb\nc\n");
    refused(s, "at 3s echo late", "in the past");
    run(s, "at 6s power 1"); /* due now: runs at the end of the next run */
    run(s, "run 0s");
    fb_sample now;
    sim_sample_now(session_sim(s), &now);
    assert_near(now.power, 1.0, 0.0);
    session_destroy(s);
}

static char *write_file(const char *dir, const char *name, const char *body)
{
    static char path[8][1024];
    static int next;
    char *p = path[next++ % 8];
    snprintf(p, 1024, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    fputs(body, f);
    fclose(f);
    return p;
}

/* An `at` line is checked on a probe that replays the settings so far: a setting that no longer
 * replays (the file it read is gone) fails the check with its reason, not silently. */
static void a_probe_that_cannot_replay_the_settings_says_why(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-lang-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char *csv = write_file(dir, "gone.csv", "0, 1\n1, 2\n");
    output out;
    fb_session *s = new_session(&out);
    char line[1200];
    snprintf(line, sizeof line, "power file %s", csv);
    run(s, line);
    assert_int_equal(unlink(csv), 0);
    refused(s, "at 1s echo x", "gone.csv' no longer runs (the settings so far: ");
    write_file(dir, "gone.csv", "0, 1\n1, 2\n"); /* back: the next check replays on a new probe */
    run(s, "at 1s echo x");
    assert_int_equal(unlink(csv), 0);
    session_destroy(s);
    rmdir(dir);
}

static void includes_resolve_nest_and_refuse_cycles(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-lang-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char sub[600];
    snprintf(sub, sizeof sub, "%s/sub", dir);
    mkdir(sub, 0700);
    write_file(sub, "inner.scene", "echo inner\n");
    char *outer = write_file(dir, "outer.scene", "include sub/inner.scene\necho outer\n");
    output out;
    fb_session *s = new_session(&out);
    fb_error err = {{0}, 0};
    assert_int_equal(session_run_file(s, outer, &err), 0);
    assert_string_equal(out.text, "inner\nouter\n");
    char *loop = write_file(dir, "a.scene", "include b.scene\n");
    write_file(dir, "b.scene", "include a.scene\n");
    assert_int_equal(session_run_file(s, loop, &err), -1);
    assert_non_null(strstr(err.msg, "include cycle"));
    /* A chain of 10 files nests deeper than the 8 allowed. */
    for (int i = 0; i < 10; i++) {
        char name[32], body[64];
        snprintf(name, sizeof name, "d%d.scene", i);
        snprintf(body, sizeof body, i < 9 ? "include d%d.scene\n" : "echo deep\n", i + 1);
        write_file(dir, name, body);
    }
    char d0[600];
    snprintf(d0, sizeof d0, "%s/d0.scene", dir);
    assert_int_equal(session_run_file(s, d0, &err), -1);
    assert_non_null(strstr(err.msg, "deeper than 8"));
    char d2[600];
    snprintf(d2, sizeof d2, "%s/d2.scene", dir);
    memset(out.text, 0, sizeof out.text);
    assert_int_equal(session_run_file(s, d2, &err), 0); /* 7 deep is fine */
    assert_string_equal(out.text, "deep\n");
    char *bad = write_file(dir, "bad.scene", "echo one\nset l1 -3mm\necho never\n");
    memset(out.text, 0, sizeof out.text);
    assert_int_equal(session_run_file(s, bad, &err), -1);
    assert_non_null(strstr(err.msg, "bad.scene:2:8:"));
    assert_string_equal(out.text, "one\n"); /* the scene stops at its error */
    session_destroy(s);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    assert_int_equal(system(cmd), 0);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    static char buf[2][4 << 20];
    static int which;
    char *b = buf[which++ % 2];
    size_t n = fread(b, 1, (4 << 20) - 1, f);
    b[n] = '\0';
    fclose(f);
    return b;
}

static void save_then_replay_gives_identical_csv(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-save-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char a_csv[600], b_csv[600], scene[600];
    snprintf(a_csv, sizeof a_csv, "%s/a.csv", dir);
    snprintf(b_csv, sizeof b_csv, "%s/b.csv", dir);
    snprintf(scene, sizeof scene, "%s/run.scene", dir);
    output out;
    fb_session *s = new_session(&out);
    fb_error err = {{0}, 0};
    assert_int_equal(session_open_csv(s, a_csv, &err), 0);
    const char *lines[] = {"material nylon",   "power ramp 0 3.4 over 4s",
                           "at 15s power off", "run 3.333s",
                           "thickness 0.5mm",  "run 4s",
                           "force 2N",         "at +2.5s stiffness 2 measured",
                           "run 10s",          "model paper",
                           "run 5.5s"};
    for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++)
        run(s, lines[i]);
    assert_int_equal(session_save(s, scene, false, &err), 0);
    assert_int_equal(session_finish(s, &err), 0);
    session_destroy(s);
    fb_session *r = new_session(&out);
    assert_int_equal(session_open_csv(r, b_csv, &err), 0);
    assert_int_equal(session_run_file(r, scene, &err), 0);
    assert_int_equal(session_finish(r, &err), 0);
    session_destroy(r);
    char *a = strdup(slurp(a_csv)), *b = slurp(b_csv);
    assert_true(strlen(a) > 100000);
    assert_string_equal(a, b);
    free(a);
    const char *saved = slurp(scene);
    assert_non_null(strstr(saved, "at 3.333s thickness 0.5mm"));
    assert_non_null(strstr(saved, "at 15s power off"));
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    assert_int_equal(system(cmd), 0);
}

static void save_is_atomic_and_keeps_what_exists(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-atomic-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char *existing = write_file(dir, "keep.scene", "echo precious\n");
    output out;
    fb_session *s = new_session(&out);
    fb_error err = {{0}, 0};
    run(s, "thickness 0.5mm");
    assert_int_equal(session_save(s, existing, false, &err), -1);
    assert_non_null(strstr(err.msg, "save!"));
    assert_string_equal(slurp(existing), "echo precious\n");
    assert_int_equal(session_save(s, dir, true, &err), -1);
    assert_non_null(strstr(err.msg, "folder"));
    char ro[600], inside[700];
    snprintf(ro, sizeof ro, "%s/ro", dir);
    mkdir(ro, 0500);
    snprintf(inside, sizeof inside, "%s/x.scene", ro);
    if (geteuid() != 0) { /* root writes anywhere */
        assert_int_equal(session_save(s, inside, false, &err), -1);
        assert_non_null(strstr(err.msg, "cannot write"));
    }
    assert_int_equal(session_save(s, "/dev/full", true, &err), -1);
    assert_int_equal(session_save(s, existing, true, &err), 0);
    assert_non_null(strstr(slurp(existing), "thickness 0.5mm"));
    session_destroy(s);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "chmod 700 %s && rm -rf %s", ro, dir);
    assert_int_equal(system(cmd), 0);
}

static void sweep_rows_equal_direct_runs(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run(s, "power 3.4");
    run(s, "at 20s power off");
    run(s, "sweep thickness 0.4mm 0.6mm step 0.2mm material abs,nylon run 45s");
    assert_int_equal(out.lines, 5);
    char *table = strdup(out.text);
    session_destroy(s);
    fb_session *d = new_session(&out);
    run(d, "material nylon");
    run(d, "thickness 0.6mm");
    run(d, "power 3.4");
    run(d, "at 20s power off");
    run(d, "run 45s");
    const fb_summary *sum = sim_summary(session_sim(d));
    double k1 = 0.0;
    config_joint_stiffness(session_config(d), 0, &k1, NULL);
    char want[160], k1_s[32];
    snprintf(k1_s, sizeof k1_s, "%.5g", k1 * M_PI / 180.0); /* N m/deg */
    snprintf(want, sizeof want, "%12s %-10s %10s %11.5f %11.5f %11.5f %12.5f", "0.6", "nylon", k1_s,
             sum->q_peak[0], sum->q_peak[1], sum->q_peak[2], sum->defl_peak);
    assert_non_null(strstr(table, want));
    free(table);
    session_destroy(d);
}

static void expectations_count_failures(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run(s, "force 3N");
    run(s, "run 10s");
    run(s, "expect q1 > 10deg");
    run(s, "expect q1 < 10deg");
    run(s, "keep here q1");
    run(s, "expect q1 == $here tol 0deg");
    run(s, "expect peak defl > 1mm");
    run(s, "expect t90 q1 < 2s");
    run(s, "expect k1 == 1.714e-4Nm/deg tol 0.1%");
    assert_int_equal(session_expect_failures(s), 1);
    assert_non_null(strstr(out.text, "expect failed: q1 = "));
    assert_non_null(strstr(out.text, "expected < 10 deg"));
    refused(s, "expect q1 > $nothing", "nothing was kept as 'nothing'");
    session_destroy(s);
}

/* Fills the line for one form from its own usage: each symbol becomes a sample in its role
 * (levels 2, then 1; times 3 s; 0.5 Hz; a duty of 0.25), PATH the given file, ".." and
 * options nothing. */
static void line_from_usage(const char *command, const fb_schedule_class *k, const char *path,
                            char *line, size_t len)
{
    char usage[128], *save = NULL;
    input_form_usage(k, usage, sizeof usage);
    int levels = 0;
    snprintf(line, len, "%s", command);
    for (char *w = strtok_r(usage, " ", &save); w; w = strtok_r(NULL, " ", &save)) {
        const char *put = w;
        for (int i = 0; i < k->param_count; i++)
            if (strcmp(w, k->params[i].symbol) == 0) {
                static const char *const BY_ROLE[] = {
                    [FB_ROLE_TIME] = "3", [FB_ROLE_FREQ] = "0.5", [FB_ROLE_RATIO] = "0.25"};
                fb_schedule_role role = k->params[i].role;
                put = role == FB_ROLE_LEVEL ? (levels++ ? "1" : "2") : BY_ROLE[role];
            }
        if (strcmp(w, "PATH") == 0)
            put = path;
        if (strcmp(w, "..") != 0 && *w != '[') /* options are left at their defaults */
            snprintf(line + strlen(line), len - strlen(line), " %s", put);
    }
}

/* Every form of the schedule table parses back from its own usage and gives the schedule the
 * commands gave before the table (the lines and the schedules below are those of that code). */
static void every_input_form_parses_from_its_usage(void **state)
{
    (void)state;
    char usage[512];
    input_forms_usage(usage, sizeof usage);
    assert_string_equal(usage, "VALUE | off | pwm L period T duty D | sine O A F | ramp A B over "
                               "T | steps T V .. | file PATH [linear]");
    char path[] = "/tmp/fb-forms-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, "0 2\n3 1\n", 8), 8);
    close(fd);
    const double T[] = {0.0, 3.0}, V[] = {2.0, 1.0}, STEP_T[] = {3.0}, STEP_V[] = {2.0};
    fb_schedule old[FB_SCHEDULE_KIND_COUNT] = {
        [FB_SCHEDULE_CONSTANT] = schedule_constant(2.0),
        [FB_SCHEDULE_PWM] = schedule_pwm(0.0, 2.0, 3.0, 0.25),
        [FB_SCHEDULE_SINE] = schedule_sine(0.0, 2.0, 1.0, 0.5),
        [FB_SCHEDULE_RAMP] = schedule_ramp(0.0, 2.0, 1.0, 3.0)};
    fb_error err;
    assert_int_equal(schedule_steps(&old[FB_SCHEDULE_STEPS], STEP_T, STEP_V, 1, &err), 0);
    assert_int_equal(schedule_samples(&old[FB_SCHEDULE_SAMPLES], T, V, 2, &err), 0);
    char file_line[64];
    snprintf(file_line, sizeof file_line, "power file %s", path);
    const char *const OLD_LINES[FB_SCHEDULE_KIND_COUNT] = {"power 2",
                                                           "power pwm 2 period 3 duty 0.25",
                                                           "power sine 2 1 0.5",
                                                           "power ramp 2 1 over 3",
                                                           "power steps 3 2",
                                                           file_line};
    int count = 0;
    const fb_schedule_class *kinds = schedule_kinds(&count);
    for (int k = 0; k < count; k++) {
        char line[256];
        line_from_usage("power", &kinds[k], path, line, sizeof line);
        assert_string_equal(line, OLD_LINES[k]);
        output out;
        fb_session *s = new_session(&out);
        run(s, line);
        const fb_schedule *got = sim_input(session_sim(s));
        assert_int_equal(got->kind, k);
        for (double t = 0.0; t < 8.0; t += 0.125)
            assert_near(schedule_value(got, t), schedule_value(&old[k], t), 0.0);
        if (kinds[k].shape != FB_SHAPE_FILE) { /* the same forms, in deg, as a control target */
            line_from_usage(k ? "control q1 pid" : "control q1 pid target", &kinds[k], path, line,
                            sizeof line);
            run(s, line);
            const fb_schedule *target = &sim_control(session_sim(s))->target;
            assert_int_equal(target->kind, k);
            for (double t = 0.0; t < 8.0; t += 0.125)
                assert_near(schedule_value(target, t), schedule_value(&old[k], t) * M_PI / 180.0,
                            1e-15);
            char usage[1024], one[128];
            commands_usage(commands_find("control"), usage, sizeof usage);
            input_form_usage(&kinds[k], one, sizeof one);
            assert_non_null(strstr(usage, one));
        }
        session_destroy(s);
        schedule_free(&old[k]);
    }
    unlink(path);
}

/* The candidates for the word after `line` (all of whose words are typed). */
static fb_candidates *candidates_after(const char *line)
{
    static fb_words w;
    static fb_candidates c;
    int bad = 0;
    assert_int_equal(lexer_split(line, &w, &bad, NULL), 0);
    grammar_candidates(commands_book(), &w, w.count, "abs, nylon, pla, petg, tpu, soft", &c);
    return &c;
}

static bool has(const fb_candidates *c, const char *word)
{
    for (int i = 0; i < c->count; i++)
        if (strcmp(c->word[i], word) == 0)
            return true;
    return false;
}

static void offers(const char *line, const char *const *words)
{
    const fb_candidates *c = candidates_after(line);
    for (int i = 0; words[i]; i++)
        if (!has(c, words[i]))
            fail_msg("'%s' does not offer '%s' next (%d candidates)", line, words[i], c->count);
}

static void offers_none_of(const char *line, const char *const *words)
{
    const fb_candidates *c = candidates_after(line);
    for (int i = 0; words[i]; i++)
        if (has(c, words[i]))
            fail_msg("'%s' offers '%s' next", line, words[i]);
}

/* `material define NAME E=VALUE rho=VALUE`: KEY=VALUE slots of the grammar, in SI with their
 * unit checked, in either order, the key in any case, offered by completion. */
static void key_value_slots_read_in_si(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    const fb_config *cfg = session_config(s);
    run(s, "material define mine rho=1.1 e=0.5GPa");
    run(s, "material mine");
    assert_near(cfg->material.youngs_pa, 0.5e9, 0.0);
    assert_near(cfg->material.density_kgm3, 1100.0, 1e-9);
    run(s, "material define soft2 E=700MPa RHO=1.2g/cm3");
    run(s, "material soft2");
    assert_near(cfg->material.youngs_pa, 0.7e9, 0.0);
    assert_near(cfg->material.density_kgm3, 1200.0, 1e-9);
    refused(s, "material define x E=2mm rho=1",
            "x.scene:12:19: material: 'mm' is not a unit for this value (use GPa, MPa, kPa, Pa) "
            "(usage: material NAME | list | define NAME E=VALUE rho=VALUE [yield=VALUE])");
    refused(s, "material define x E=2GPa", "a word is missing at the end");
    refused(s, "material define x E=2GPa E=3GPa", "unexpected 'E=3GPa'");
    refused(s, "material define x E= rho=1", "unexpected 'E='");
    offers("material define x ", (const char *const[]){"E=", "rho=", NULL});
    offers("material define x rho=1 ", (const char *const[]){"E=", NULL});
    offers_none_of("material define x rho=1 ", (const char *const[]){"rho=", NULL});
    session_destroy(s);
}

/* A book of one command, "define", for a grammar the table has not. */
static bool define_grammar(const char *name, char *out, size_t len)
{
    if (out)
        snprintf(out, len, "NAME:word E=VALUE:modulus rho=VALUE:density [yield=VALUE:modulus]");
    return strcmp(name, "define") == 0;
}

static const char *define_at(int i)
{
    return i == 0 ? "define" : NULL;
}

static void no_words(char *out, size_t len)
{
    snprintf(out, len, "%s", "");
}

static bool no_column(const char *word)
{
    (void)word;
    return false;
}

static int parse_define(const char *line, fb_args *a, fb_error *err)
{
    static const fb_grammar_book book = {define_grammar, define_at, no_words, no_column};
    static fb_words w;
    int bad = 0;
    assert_int_equal(lexer_split(line, &w, &bad, NULL), 0);
    return grammar_parse(&book, &w, a, &bad, err);
}

/* An optional KEY=VALUE slot joins the run of them: any order, at most once. */
static void an_optional_key_value_slot_comes_in_any_order(void **state)
{
    (void)state;
    static fb_args a;
    fb_error err = {{0}, 0};
    double yield = 0.0, youngs = 0.0;
    assert_int_equal(parse_define("define x yield=40MPa rho=1.1 E=2GPa", &a, &err), 0);
    assert_true(args_number(&a, "yield", &yield) && args_number(&a, "E", &youngs));
    assert_near(yield, 40e6, 1e-6);
    assert_near(youngs, 2e9, 1e-3);
    assert_int_equal(parse_define("define x rho=1.1 E=2GPa", &a, &err), 0);
    assert_false(args_has(&a, "yield"));
    assert_int_equal(parse_define("define x E=2 yield=1MPa yield=2MPa rho=1", &a, &err), -1);
    assert_int_equal(parse_define("define x yield=1MPa rho=1", &a, &err), -1);
    assert_int_equal(parse_define("define x E=2 rho=1 yield=1s", &a, &err), -1);
    assert_non_null(strstr(err.msg, "'s' is not a unit"));
}

/* Completion reads each command's grammar and the tables its words come from. */
static void completion_comes_from_the_command_table(void **state)
{
    (void)state;
    int n = 0;
    const fb_command *table = commands_table(&n);
    for (int i = 0; i < n; i++) {
        fb_error err = {{0}, 0};
        char grammar[FB_GRAMMAR_LEN];
        commands_grammar(&table[i], grammar, sizeof grammar);
        if (grammar_check(grammar, &err))
            fail_msg("%s: %s", table[i].name, err.msg);
    }
    /* a label names one slot of a reading: the exec reads it by that label */
    fb_error err = {{0}, 0};
    assert_int_equal(grammar_check("[kp K:number] [ki K:number]", &err), -1);
    assert_non_null(strstr(err.msg, "column 19: a label two slots of one reading share"));
    assert_int_equal(grammar_check("N:number | remove N:number", &err), 0);
    assert_int_equal(candidates_after("")->count, n);
    offers("", (const char *const[]){"set", "material", "help", NULL});
    const fb_param *params = params_table(&n);
    const fb_candidates *c = candidates_after("set ");
    assert_int_equal(c->count, n);
    for (int i = 0; i < n; i++)
        assert_string_equal(c->word[i], params[i].name);
    offers("set material ", (const char *const[]){"abs", "nylon", "soft", NULL});
    offers("set stepper ", config_stepper_names);
    offers("set model ", config_variant_names);
    offers("set gravity ", (const char *const[]){"on", "off", NULL});
    offers("material ", (const char *const[]){"list", "define", "abs", "soft", NULL});
    /* exactly the forms of the schedule table, in its order (a bare value has no word) */
    const char *const forms[] = {"off", "pwm", "sine", "ramp", "steps", "file", NULL};
    c = candidates_after("power ");
    assert_int_equal(c->count, 6);
    for (int i = 0; forms[i]; i++)
        assert_string_equal(c->word[i], forms[i]);
    offers("force ", forms);
    offers("at 5s power ", forms);
    offers("power pwm 4 ", (const char *const[]){"period", NULL});
    offers("power pwm 4 W/cm period 2 s ", (const char *const[]){"duty", NULL});
    offers("preset ", config_preset_names);
    offers("model ", config_variant_names);
    const char *const sources[] = {"paper", "geometry", "measured", "theoretical", NULL};
    offers("stiffness ", sources);
    offers("stiffness 2 ", sources);
    offers("control q1 pid kp 0.5 ", (const char *const[]){"ki", "kd", "target", "steps", NULL});
    offers("help ", (const char *const[]){"power", "damping", "keys", "units", "scenes", NULL});
    offers("sweep thickness 0.4mm 0.8mm step 0.2mm material ",
           (const char *const[]){"abs", "nylon", NULL});
    offers("summary ", (const char *const[]){"clear", NULL});
    offers("export plot a.svg ", (const char *const[]){"angles", "deflection", NULL});
    offers("expect trace ref.csv within 0.1deg columns ",
           (const char *const[]){"q1", "defl", NULL});
    offers_none_of("thickness 0.4mm ", sources);
    /* a bare number is followed by the units of its dimension */
    offers("thickness 0.4 ", (const char *const[]){"mm", "um", "m", NULL});
    offers("set damping 2e-3 ", (const char *const[]){"Nms/rad", NULL});
    offers("power pwm 4 W/cm period 2 ", (const char *const[]){"s", "ms", NULL});
    offers_none_of("thickness 0.4mm ", (const char *const[]){"mm", NULL});
    offers_none_of("power 3 ", forms);
    assert_true(candidates_after("include ")->paths);
    assert_true(candidates_after("power file ")->paths);
    assert_false(candidates_after("power ")->paths);
    assert_int_equal(candidates_after("bogus ")->count, 0);
}

/* `help CMD` shows the usage built from the entry's grammar; a list type shows its words. */
static void help_usage_comes_from_the_grammar(void **state)
{
    (void)state;
    char usage[512];
    commands_usage(commands_find("stiffness"), usage, sizeof usage);
    assert_string_equal(usage,
                        "stiffness [JOINT] paper|geometry|measured|theoretical|VALUE [r0 R0] "
                        "[rout ROUT] [turns N] [width W] [thickness T]");
    commands_usage(commands_find("power"), usage, sizeof usage);
    assert_string_equal(usage, "power VALUE | off | pwm L period T duty D | sine O A F | ramp A B "
                               "over T | steps T V .. | file PATH [linear]");
    output out;
    fb_session *s = new_session(&out);
    run(s, "help preset");
    assert_non_null(strstr(out.text, "usage: preset default|paper|physical\n"));
    run(s, "help thickness");
    assert_non_null(strstr(out.text, "usage: thickness [JOINT] VALUE\n"));
    run(s, "help");
    assert_non_null(strstr(out.text, "  model full|paper "));
    int n = 0;
    const fb_command *table = commands_table(&n);
    for (int i = 0; i < n; i++)
        if (!help_for_command(table[i].name))
            fail_msg("`help %s` has no arguments and example", table[i].name);
    session_destroy(s);
}

/* A refused word close to one the grammar takes there is named. */
static void did_you_mean_comes_from_the_grammar(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    refused(s, "preset physcal", "(did you mean 'physical'?");
    refused(s, "stiffness 2 geomtry", "(did you mean 'geometry'?");
    refused(s, "model ful", "(did you mean 'full'?");
    refused(s, "power pwm 4 perod 2 duty 0.5", "(did you mean 'period'?");
    refused(s, "set stepper rodas", "(did you mean 'rodas4'?");
    refused(s, "at 5s preset phsical", "(did you mean 'physical'?");
    refused(s, "thickness 9mm", "0.05 .. 5 mm");
    /* the lists in messages are the model's */
    refused(s, "preset",
            "x.scene:12:1: preset: a word is missing at the end (usage: preset "
            "default|paper|physical)");
    refused(s, "preset soft",
            "x.scene:12:8: preset: unexpected 'soft' (usage: preset default|paper|physical)");
    refused(s, "stiffness",
            "(usage: stiffness [JOINT] paper|geometry|measured|theoretical|VALUE [r0 R0] [rout "
            "ROUT] [turns N] [width W] [thickness T])");
    refused(s, "set model x", "model takes one of full, paper, not 'x'");
    fb_error err = {{0}, 0};
    session_execute(s, "thickness 9mm", &CMD, &err);
    assert_null(strstr(err.msg, "did you mean"));
    session_destroy(s);
}

/* A sample whose every field of the column table holds its own value: column i holds i + 0.25
 * (ints: i % 3 - 1). */
static fb_sample sample_of_distinct_values(void)
{
    fb_sample x;
    memset(&x, 0, sizeof x);
    int count = 0;
    const fb_column *cols = columns_table(&count);
    for (int i = 0; i < count; i++)
        column_store(&cols[i], &x, cols[i].type == FB_COLUMN_INT ? i % 3 - 1 : i + 0.25);
    return x;
}

/* The trace's header and each row come from the column table: the fixed columns of README,
 * The model: Outputs first, each header the column's name and unit (a name that ends in its
 * unit is its own header: temp_C), each cell its accessor's value; a column on request is in
 * a trace only when asked for; the trace reader and `keep`/`expect` know every column by the
 * same table. */
static void csv_columns_come_from_the_table(void **state)
{
    (void)state;
    int count = 0;
    const fb_column *cols = columns_table(&count);
    char header[1024] = "";
    for (int i = 0; i < count; i++) {
        const fb_column *c = &cols[i];
        assert_string_equal(c->unit, unit_display(c->dim));
        char suffix[32] = "";
        for (const char *u = c->unit, *first = u; *u; u++)
            if (isalnum((unsigned char)*u))
                snprintf(suffix + strlen(suffix), sizeof suffix - strlen(suffix), "%s%c",
                         u == first ? "_" : "", *u);
        size_t hl = strlen(c->header), sl = strlen(suffix), nl = strlen(c->name);
        bool own = nl >= sl && strcmp(c->name + nl - sl, suffix) == 0;
        assert_true(own ? strcmp(c->header, c->name) == 0 : hl >= sl + nl);
        assert_string_equal(c->header + hl - sl, suffix);
        if (!own)
            assert_memory_equal(c->header + hl - sl - nl, c->name, nl);
        assert_int_equal(column_find(c->name), i);
        assert_int_equal(column_find_header(c->header), i);
        if (c->when != FB_COLUMN_ON_REQUEST)
            snprintf(header + strlen(header), sizeof header - strlen(header), "%s%s", i ? "," : "",
                     c->header);
    }
    const char FIXED[] = "t_s,power_Wcm,temp_K,force_N,tendon_N,tau1_Nm,tau2_Nm,tau3_Nm,"
                         "q1_deg,q2_deg,q3_deg,w1_degs,w2_degs,w3_degs,tip_x_mm,tip_y_mm,defl_mm,";
    assert_memory_equal(header, FIXED, strlen(FIXED));

    char path[] = "/tmp/fb-columns-XXXXXX";
    close(mkstemp(path));
    fb_error err = {{0}, 0};
    fb_csv *csv = csv_open(path, true, &err);
    assert_non_null(csv);
    fb_sample x = sample_of_distinct_values();
    x.objects = 1; /* a finger with objects: its trace has every column of the table */
    fb_sample later = x;
    later.t += 1.0;
    csv_write(csv, &x);
    csv_write(csv, &later);
    assert_int_equal(csv_close(csv, &err), 0);
    FILE *in = fopen(path, "r");
    char line[2048];
    assert_non_null(fgets(line, sizeof line, in));
    line[strcspn(line, "\n")] = '\0';
    assert_string_equal(line, header);
    assert_non_null(fgets(line, sizeof line, in));
    fclose(in);
    char *save = NULL, *cell = strtok_r(line, ",\n", &save);
    for (int i = 0; i < count; i++) {
        if ((cols[i].when == FB_COLUMN_ON_REQUEST))
            continue;
        assert_non_null(cell);
        assert_near(strtod(cell, NULL), column_value(&cols[i], &x), 0.0);
        cell = strtok_r(NULL, ",\n", &save);
    }
    assert_null(cell);

    fb_trace back;
    assert_int_equal(trace_file_read(path, NULL, &back, &err), 0);
    assert_int_equal(back.count, 2);
    for (int i = 0; i < count; i++) {
        assert_true(trace_has(&back, cols[i].header) != (cols[i].when == FB_COLUMN_ON_REQUEST));
        if (!(cols[i].when == FB_COLUMN_ON_REQUEST))
            assert_near(column_value(&cols[i], &back.samples[0]), column_value(&cols[i], &x), 0.0);
    }
    trace_free(&back);
    unlink(path);

    output out;
    fb_session *s = new_session(&out);
    for (int i = 0; i < count; i++) {
        char keep[64];
        snprintf(keep, sizeof keep, "keep v%d %s", i, cols[i].name);
        run(s, keep);
    }
    session_destroy(s);
}

/* What the session knows of a command comes from its entry's flags: `set` is kept once per
 * parameter, `initial` as the start state, `help set` lists the parameters. */
static void entry_flags_drive_the_record_and_help(void **state)
{
    (void)state;
    assert_true(commands_find("set")->flags & FB_CMD_KEYED_BY_ARG);
    assert_true(commands_find("set")->flags & FB_CMD_HELP_PARAMS);
    assert_true(commands_find("initial")->flags & FB_CMD_INITIAL_STATE);
    assert_true(commands_find("include")->flags & FB_CMD_PLAYS_SCENE);
    assert_null(commands_of_line("  # a comment"));
    assert_ptr_equal(commands_of_line("  include \"a b.scene\""), commands_find("include"));
    char dir[] = "/tmp/fb-flags-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[600];
    snprintf(path, sizeof path, "%s/s.scene", dir);
    output out;
    fb_session *s = new_session(&out);
    fb_error err = {{0}, 0};
    run(s, "set damping 2e-3"); /* replaced by the next line of its key, "set damping" */
    run(s, "set damping 3e-3");
    run(s, "set g 9"); /* another key: kept beside it */
    run(s, "initial q1 10deg");
    assert_int_equal(session_save(s, path, false, &err), 0);
    const char *text = slurp(path);
    assert_non_null(strstr(text, "set damping 3e-3\n"));
    assert_null(strstr(text, "2e-3"));
    assert_non_null(strstr(text, "set g 9\n"));
    assert_non_null(strstr(text, "initial q1 10deg\n"));
    run(s, "help set");
    assert_non_null(strstr(out.text, "stepper "));
    session_destroy(s);
    unlink(path);
    rmdir(dir);
}

/* A knob's range is checked by knob_in_range: sweep and solve refuse alike at its ends. */
static void knob_ranges_are_checked_in_one_place(void **state)
{
    (void)state;
    fb_knob thickness, power;
    fb_error err = {{0}, 0};
    assert_int_equal(knob_find("thickness", &thickness, &err), 0);
    assert_int_equal(knob_find("power", &power, &err), 0);
    assert_true(knob_in_range(&thickness, 0.05e-3) && knob_in_range(&thickness, 5e-3));
    assert_false(knob_in_range(&thickness, 0.04e-3) || knob_in_range(&thickness, 5.1e-3));
    assert_true(knob_in_range(&power, 0.0) && knob_in_range(&power, FB_INPUT_MAX));
    assert_false(knob_in_range(&power, -0.1) || knob_in_range(&power, FB_INPUT_MAX + 0.1));
    output out;
    fb_session *s = new_session(&out);
    refused(s, "sweep thickness 0.01mm 0.8mm step 0.1mm",
            "from 0.01 mm is out of range (valid: 0.05 mm .. 5 mm)");
    refused(s, "sweep power 1 60 step 10", "to 60 W/cm is out of range (valid: 0 W/cm .. 50 W/cm)");
    refused(s, "solve thickness for peak q1 = 20deg in 0.01mm 1mm",
            "the low end 0.01 mm is out of range (valid: 0.05 mm .. 5 mm)");
    refused(s, "solve power for peak q1 = 20deg in 1 60",
            "the high end 60 W/cm is out of range (valid: 0 W/cm .. 50 W/cm)");
    session_destroy(s);
}

/* Each pair: a line that must fail, and what its message holds. */
typedef struct refusal {
    const char *line, *want;
} refusal;

static void refused_all(fb_session *s, const refusal *cases)
{
    for (int i = 0; cases[i].line; i++)
        refused(s, cases[i].line, cases[i].want);
}

/* "Did you mean" chooses among the words the grammar takes in that slot, the closest by edit
 * distance (of those as close, the one made of the typed word's own characters), all of them
 * when several are as close; words people type to leave say how, by front end. */
static void did_you_mean_is_the_slot_s_closest(void **state)
{
    (void)state;
    static const char *const OPS[] = {"<", "<=", ">", ">=", "=="};
    assert_string_equal(str_closest("=", OPS, 5, sizeof OPS[0]), "==");
    const char *best[4];
    static const char *const JOINTS[] = {"q1", "q2", "q3", "defl"};
    assert_int_equal(str_closest_all("q4", JOINTS, 4, sizeof JOINTS[0], best, 4), 3);
    assert_string_equal(best[2], "q3");
    static const char *const SHORT[] = {"t", "x", "y", "q1"};
    assert_null(str_closest("zz", SHORT, 4, sizeof SHORT[0])); /* 2 from each, but unlike */
    offers("expect ", (const char *const[]){"q1", "defl", "peak", "t90", "rise", "k1", NULL});
    offers("expect peak ", (const char *const[]){"q1", "q3", "defl", NULL});
    offers_none_of("expect peak ", (const char *const[]){"peak", "k1", NULL});
    offers("expect peak q1 ", (const char *const[]){"<", "==", NULL});
    output out;
    fb_session *s = new_session(&out);
    static const refusal CASES[] = {
        {"expect peak defl = 12mm", "x.scene:12:18: expect: unexpected '=' (did you mean '=='? "
                                    "usage: expect [p5|p50|p95] WHAT "},
        {"expect peak q4 < 3deg",
         "x.scene:12:13: peak: no column 'q4' (did you mean 'q1', 'q2' or 'q3'?"},
        {"expect peek q1 < 3deg", "x.scene:12:8: expect: unexpected 'peek' (did you mean 'peak'?"},
        {"material nylonn", "(did you mean 'nylon'?"},
        {"thickness 4 0.5", "x.scene:12:11: thickness: the joint must be 1..3 (MCP, PIP, DIP), "
                            "not '4'"},
        {"stiffness 9 paper", "x.scene:12:11: stiffness: the joint must be 1..3"},
        {"thickness 3 m", "thickness = 3000 mm is out of range"}, /* a unit: no joint */
        {"quit", "x.scene:12:1: 'quit' is not a command: a scene ends after its last line "
                 "(Ctrl-C stops it)"},
        {":q", "':q' is not a command: a scene ends"},
        {NULL, NULL}};
    refused_all(s, CASES);
    fb_error err = {{0}, 0};
    static const char *const NO_GUESS[] = {"expect peak zz < 1", "expect q1 ! 3deg", NULL};
    for (int i = 0; NO_GUESS[i]; i++) {
        assert_int_equal(session_execute(s, NO_GUESS[i], &CMD, &err), -1);
        assert_null(strstr(err.msg, "did you mean"));
    }
    run(s, "thickness 3 0.6mm");
    session_set_screen_output(s, true);
    refused(s, "exit", "'exit' is not a command: the key q (or F10) quits the workbench");
    session_destroy(s);
}

/* The workbench's view commands are checked by their grammar in a scene and headless too; the
 * check is the one the workbench makes of a typed line (commands_check_words). */
static void view_commands_are_checked_by_their_grammar(void **state)
{
    (void)state;
    fb_words w;
    int bad = 0;
    fb_error err = {{0}, 0};
    assert_int_equal(lexer_split("theme dark", &w, &bad, NULL), 0);
    assert_int_equal(commands_check_words(&w, &bad, &err), 0);
    assert_int_equal(lexer_split("theme nosuch", &w, &bad, NULL), 0);
    assert_int_equal(commands_check_words(&w, &bad, &err), -1);
    assert_int_equal(bad, 1);
    assert_int_equal(lexer_split("unpin", &w, &bad, NULL), 0);
    assert_int_equal(commands_check_words(&w, &bad, &err), -1);
    assert_int_equal(bad, 0); /* a word missing: the last one is shown */
    assert_int_equal(lexer_split("window 20 s", &w, &bad, NULL), 0);
    assert_int_equal(commands_check_words(&w, &bad, &err), 0);
    assert_int_equal(lexer_split("plot sweep peak_q1", &w, &bad, NULL), 0);
    assert_int_equal(commands_check_words(&w, &bad, &err), 0);
    output out;
    fb_session *s = new_session(&out);
    static const refusal CASES[] = {
        {"theme nosuch", "x.scene:12:7: theme: unexpected 'nosuch' (usage: theme "
                         "[dark|light|mono])"},
        {"theme drak", "(did you mean 'dark'? usage: theme [dark|light|mono])"},
        {"window nan", "x.scene:12:8: window: 'nan' is not a number"},
        {"window -1s", "x.scene:12:8: window: the span -1 s is out of range (valid: 1 s .. "
                       "3600 s)"},
        {"window all now", "x.scene:12:12: window: unexpected 'now'"},
        {"pin a b", "x.scene:12:7: pin: unexpected 'b' (usage: pin [LABEL])"},
        {"unpin", "unpin: a word is missing at the end (usage: unpin LABEL|all)"},
        {NULL, NULL}};
    refused_all(s, CASES);
    out.text[0] = '\0';
    run(s, "window 20 s");
    run(s, "pin \"a b\"");
    assert_non_null(strstr(out.text, "pin: changes only what the workbench shows"));
    session_destroy(s);
}

typedef struct front_calls {
    int count;
    char first[64]; /* the words of the last call, its first two joined */
} front_calls;

static int note_front(void *user, const fb_words *w, fb_error *err)
{
    (void)err;
    front_calls *f = user;
    f->count++;
    snprintf(f->first, sizeof f->first, "%s %s", w->word[0], w->count > 1 ? w->word[1] : "");
    return 0;
}

/* A front end's hook runs the command's front part once the language has checked and done its
 * own: not for a refused line, and then the language does not say "the workbench's". */
static void front_hooks_act_after_the_language(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    front_calls calls = {0};
    const fb_command *theme = commands_find("theme"), *plot = commands_find("plot");
    assert_true(theme->flags & FB_CMD_WORKBENCH);
    assert_true(plot->front != FB_FRONT_NONE && !(plot->flags & FB_CMD_WORKBENCH));
    session_set_front_hook(s, theme->front, note_front, &calls);
    session_set_front_hook(s, plot->front, note_front, &calls);
    out.text[0] = '\0';
    run(s, "theme light");
    run(s, "plot temperature");
    assert_int_equal(calls.count, 2);
    assert_string_equal(calls.first, "plot temperature");
    assert_null(strstr(out.text, "changes only what the workbench shows"));
    assert_null(strstr(out.text, "plot: temperature"));
    fb_error err;
    assert_int_equal(session_execute(s, "plot nosuch", NULL, &err), -1);
    assert_int_equal(session_execute(s, "theme nosuch", NULL, &err), -1);
    assert_int_equal(calls.count, 2);
    run(s, "pin a"); /* no hook for pin: said, as headless */
    assert_non_null(strstr(out.text, "pin: changes only what the workbench shows"));
    session_destroy(s);
}

/* What makes no sense is refused: one parameter on both axes, a list naming nothing, a setting
 * of how runs are computed where the model is varied (the parameter table's flag), a negative
 * gain. */
static void what_makes_no_sense_is_refused(void **state)
{
    (void)state;
    int n = 0;
    const fb_param *table = params_table(&n);
    for (int i = 0; i < n; i++) {
        fb_knob k;
        bool number = table[i].kind == FB_PARAM_NUMBER;
        assert_int_equal(knob_find(table[i].name, &k, NULL),
                         number && !table[i].run_setting ? 0 : -1);
    }
    const char *const settings[] = {"rtol", "atol", "rate", "hfixed", "maxsteps", "threads", NULL};
    for (int i = 0; settings[i]; i++)
        assert_true(params_find(settings[i])->run_setting);
    offers("sweep ", (const char *const[]){"k1", "damping", "power", "force", NULL});
    offers_none_of("sweep ", settings);
    offers_none_of("fit ", settings);
    offers_none_of("solve ", settings);
    output out;
    fb_session *s = new_session(&out);
    static const refusal CASES[] = {
        {"sweep k1 1 2 step 1 x k1 1 2 step 1",
         "x.scene:12:23: sweep: k1 is on both axes; `x` takes another parameter"},
        {"sweep power 1 2 step 1 x power 1 2 step 1", "sweep: power is on both axes"},
        {"sweep k1 1 2 step 1 columns ,,,",
         "x.scene:12:29: sweep: ',,,' is not a list of columns (names joined by single commas)"},
        {"sweep k1 1 2 step 1 columns peak_q1,", "is not a list of columns"},
        {"sweep k1 1 2 step 1 material ,abs", "is not a list of materials"},
        {"fit ,k1 to a.csv", "x.scene:12:5: fit: ',k1' is not a list of parameters"},
        {"fit k1 to a.csv columns q1,,q2", "fit: 'q1,,q2' is not a list of columns"},
        {"expect trace a.csv within 1deg columns ,", "expect: ',' is not a list of columns"},
        {"sweep threads 1 2 step 1",
         "x.scene:12:7: sweep: 'threads' is a setting of how runs are computed, not of the "
         "model"},
        {"fit rate to a.csv", "'rate' is a setting of how runs are computed"},
        {"solve rtol for peak q1 = 3deg in 1e-6 1e-3", "'rtol' is a setting of how runs"},
        {"control q1 pid kp -1 target 30deg", "x.scene:12:19: control: kp -1 is below 0"},
        {"control q1 pid kp 1 kd -2 target 30deg", "control: kd -2 is below 0"},
        {NULL, NULL}};
    refused_all(s, CASES);
    run(s, "control q1 pid kp 0.5 ki 0 kd 0 target 30deg");
    session_destroy(s);
}

/* Each plot mode's series is a column of the table: its value, and the mode's unit, are the
 * column's; the column table's ids index it. The sweep's mode has no series of samples. */
static void plot_series_come_from_the_column_table(void **state)
{
    (void)state;
    for (int id = 0; id < FB_COLUMN_COUNT; id++)
        assert_int_equal(column_find(column_of((fb_column_id)id)->name), id);
    fb_sample x = sample_of_distinct_values();
    for (int mode = 0; mode < PLOT_MODE_COUNT; mode++) {
        const fb_plot_mode_info *m = plot_mode_info((fb_plot_mode)mode);
        if (mode == PLOT_SWEEP) { /* draws a sweep's numbers (sweep_result.h), not samples */
            assert_int_equal(m->series, 0);
            continue;
        }
        assert_in_range(m->series, 1, PLOT_MAX_SERIES);
        for (int k = 0; k < m->series; k++) {
            const fb_column *c = column_of(m->columns[k]);
            assert_string_equal(c->unit, m->unit);
            assert_near(plot_series_value((fb_plot_mode)mode, k, &x), column_value(c, &x), 0.0);
        }
    }
}

/* The input limit is FB_INPUT_MAX everywhere: power, force, their forms, a swept or solved knob,
 * the control's pmax. */
static void the_input_limit_is_one_number(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    char line[96], over[32];
    snprintf(over, sizeof over, "%g", FB_INPUT_MAX * 1.001);
    const char *const ACCEPTED[] = {"power %d", "force %dN", "power ramp 0 %d over 1s",
                                    "control q1 pid pmax %d target 1deg"};
    for (int i = 0; i < 4; i++) {
        snprintf(line, sizeof line, ACCEPTED[i], FB_INPUT_MAX);
        run(s, line);
        run(s, "control off");
    }
    const char *const REFUSED[] = {"power %s", "force %sN", "power pwm %s period 1s duty 0.5",
                                   "control q1 pid pmax %s target 1deg"};
    for (int i = 0; i < 4; i++) {
        snprintf(line, sizeof line, REFUSED[i], over);
        refused(s, line, "out of range");
    }
    fb_knob k;
    fb_error err = {{0}, 0};
    assert_int_equal(knob_find("power", &k, &err), 0);
    assert_near(k.max_si, FB_INPUT_MAX, 0.0);
    assert_int_equal(knob_find("force", &k, &err), 0);
    assert_near(k.max_si, FB_INPUT_MAX, 0.0);
    session_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bad_lines_say_where_and_what),
        cmocka_unit_test(units_convert_to_si),
        cmocka_unit_test(key_value_slots_read_in_si),
        cmocka_unit_test(an_optional_key_value_slot_comes_in_any_order),
        cmocka_unit_test(nothing_is_half_applied),
        cmocka_unit_test(at_runs_in_time_order_and_ties_in_given_order),
        cmocka_unit_test(a_probe_that_cannot_replay_the_settings_says_why),
        cmocka_unit_test(includes_resolve_nest_and_refuse_cycles),
        cmocka_unit_test(save_then_replay_gives_identical_csv),
        cmocka_unit_test(save_is_atomic_and_keeps_what_exists),
        cmocka_unit_test(sweep_rows_equal_direct_runs),
        cmocka_unit_test(expectations_count_failures),
        cmocka_unit_test(every_input_form_parses_from_its_usage),
        cmocka_unit_test(completion_comes_from_the_command_table),
        cmocka_unit_test(help_usage_comes_from_the_grammar),
        cmocka_unit_test(did_you_mean_comes_from_the_grammar),
        cmocka_unit_test(csv_columns_come_from_the_table),
        cmocka_unit_test(plot_series_come_from_the_column_table),
        cmocka_unit_test(the_input_limit_is_one_number),
        cmocka_unit_test(knob_ranges_are_checked_in_one_place),
        cmocka_unit_test(entry_flags_drive_the_record_and_help),
        cmocka_unit_test(did_you_mean_is_the_slot_s_closest),
        cmocka_unit_test(view_commands_are_checked_by_their_grammar),
        cmocka_unit_test(front_hooks_act_after_the_language),
        cmocka_unit_test(what_makes_no_sense_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
