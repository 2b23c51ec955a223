/* The spread of printed parts: with many cases the p50 is the nominal run and the p5..p95 width
 * is what the nominal run's sensitivity to each joint's spring predicts; the same seed draws the
 * same sweep whatever the threads or shards; solve says the spread at its answer; export plot draws
 * the p5..p95 band; bad spreads are refused with what is wrong. */
#include "helpers.h"

#include "fingerbench/lang/interpreter/session.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char SCENE[] = "power 3.4W/cm; at 10s power off";
static const double SIGMA = 0.05; /* of E */

/* Peak fingertip deflection (mm) of a 15 s run of the scene with joint j's k scaled (j < 0:
 * none): in the paper convention k is proportional to E, so this is that joint's E scaled. */
static double peak_defl(int j, double scale)
{
    output out;
    fb_session *s = new_session(&out);
    run_lines(s, SCENE);
    if (j >= 0) {
        char line[96];
        fb_error err = {{0}, 0};
        double k = 0.0;
        assert_int_equal(config_joint_stiffness(session_config(s), j, &k, &err), 0);
        snprintf(line, sizeof line, "set k%d %.17gNm/rad", j + 1, k * scale);
        run(s, line);
    }
    run(s, "run 15s");
    fb_summary sum;
    assert_int_equal(session_summary(s, &sum), 0);
    double d = sum.defl_peak;
    summary_free(&sum);
    session_destroy(s);
    return d;
}

/* The summary's spread line of `name`: nominal, p5, p50, p95 in display units. */
static void spread_line(const char *text, const char *name, double v[4])
{
    const char *at = strstr(text, name);
    assert_non_null(at);
    assert_int_equal(sscanf(at + strlen(name), "%lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3]), 4);
}

static void p50_is_nominal_and_width_is_the_sensitivity(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run_lines(s, SCENE);
    run(s, "spread E 5% n 2000 seed 11");
    run(s, "run 15s");
    out.text[0] = '\0';
    run(s, "summary");
    double defl[4], k1[4];
    spread_line(out.text, "peak defl mm", defl);
    spread_line(out.text, "k1 N m/deg", k1);
    double nominal = peak_defl(-1, 1.0);
    assert_near(defl[0], nominal, 1e-4); /* the nominal case is the direct run */
    assert_near(defl[2], nominal, 0.01 * nominal);
    /* Each joint's E is drawn on its own: the widths add in quadrature. */
    double z = 1.645 * SIGMA, sum2 = 0.0;
    for (int j = 0; j < 3; j++) {
        double w = peak_defl(j, 1.0 - z) - peak_defl(j, 1.0 + z);
        sum2 += w * w;
    }
    double want = sqrt(sum2), got = defl[3] - defl[1];
    printf("# peak defl %g mm: p5..p95 %g mm, from the sensitivity %g mm\n", nominal, got, want);
    assert_near(got, want, 0.10 * want);
    assert_near(k1[3] - k1[1], 2.0 * z * k1[0], 0.10 * 2.0 * z * k1[0]);
    /* expect reads the same percentiles */
    char line[128];
    snprintf(line, sizeof line, "expect p95 peak defl < %.6fmm", defl[3] + 1e-4);
    run(s, line);
    snprintf(line, sizeof line, "expect p5 peak defl > %.6fmm", defl[1] + 1e-4);
    run(s, line);
    assert_int_equal(session_expect_count(s), 2);
    assert_int_equal(session_expect_failures(s), 1);
    session_destroy(s);
}

/* The spread sweep of the test, whole (k < 0) or shard k of n, on `threads` threads. */
static void spread_sweep(const char *dir, int k, int n, int threads)
{
    output out;
    fb_session *s = new_sweep_session(&out, k, n, threads);
    char line[512];
    run_lines(s, "force 2N; at 3s force off; spread E 10% thickness 0.02mm width 5% n 30 seed 5");
    snprintf(line, sizeof line,
             "sweep thickness 0.3mm 0.6mm step 0.1mm material abs,nylon run 4s columns "
             "peak_q1,peak_defl csv! %s/s.csv",
             dir);
    run(s, line);
    session_destroy(s);
}

static void same_seed_same_sweep_on_any_threads_and_shards(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-spread-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char whole[128], merged[128], shards[3][128];
    snprintf(whole, sizeof whole, "%s/s.csv", dir);
    snprintf(merged, sizeof merged, "%s/m.csv", dir);
    spread_sweep(dir, -1, 0, 1);
    char *want = file_text(whole);
    assert_non_null(strstr(want, "peak_q1_deg,peak_q1_p5_deg,peak_q1_p50_deg,peak_q1_p95_deg,"));
    spread_sweep(dir, -1, 0, 2);
    char *threaded = file_text(whole);
    assert_string_equal(threaded, want);
    const char *paths[3];
    for (int k = 0; k < 3; k++) {
        spread_sweep(dir, k, 3, 2);
        snprintf(shards[k], sizeof shards[k], "%s/s.csv.%d-of-3", dir, 2 - k);
        paths[k] = shards[k];
    }
    fb_error err = {{0}, 0};
    assert_int_equal(shard_merge(merged, paths, 3, &err), 0);
    char *got = file_text(merged);
    assert_string_equal(got, want);
    free(want);
    free(threaded);
    free(got);
    remove_tree(dir);
}

/* solve says WHAT at its answer over the drawn parts: around the target, p5 below, p95 above. */
static void solve_says_the_spread_at_its_answer(void **state)
{
    (void)state;
    output out;
    fb_session *s = new_session(&out);
    run_lines(s, "material nylon; power 3.4W/cm; at 10s power off; spread E 5% n 400 seed 2");
    run(s, "solve thickness for peak q1 = 20deg in 0.2mm 1.2mm run 15s");
    const char *said = strstr(out.text, "solve: with the spread of printed parts (400 cases) peak "
                                        "q1 is p5 ");
    assert_non_null(said);
    double p5 = 0, p50 = 0, p95 = 0;
    assert_int_equal(
        sscanf(strstr(said, "p5 "), "p5 %lf deg, p50 %lf deg, p95 %lf deg", &p5, &p50, &p95), 3);
    assert_true(p5 < 20.0 && 20.0 < p95);
    assert_near(p50, 20.0, 0.02 * 20.0);
    session_destroy(s);
}

/* export plot draws each series' p5..p95 band over the drawn parts: its two edges, one named in
 * the legend; without a spread, none. */
static void export_plot_draws_the_band(void **state)
{
    (void)state;
    char dir[] = "/tmp/fb-band-XXXXXX", line[160], path[128];
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/f.svg", dir);
    output out;
    fb_session *s = new_session(&out);
    run_lines(s, "power 3.4W/cm; at 5s power off; run 8s");
    snprintf(line, sizeof line, "export plot %s", path);
    run(s, line);
    char *plain = file_text(path);
    assert_null(strstr(plain, "_p5"));
    run_lines(s, "spread thickness 5% n 20; reset; run 8s");
    snprintf(line, sizeof line, "export! plot %s", path);
    run(s, line);
    char *band = file_text(path);
    static const char *const WANT[] = {"id=\"q1_p5\"", "id=\"q1_p95\"", "id=\"q3_p5\"",
                                       "id=\"q3_p95\"", ">q2 p5..p95 (20 parts)</text>"};
    for (size_t i = 0; i < sizeof WANT / sizeof WANT[0]; i++)
        if (!strstr(band, WANT[i]))
            fail_msg("the figure has no %s", WANT[i]);
    free(plain);
    free(band);
    session_destroy(s);
    remove_tree(dir);
}

static void bad_spreads_are_refused(void **state)
{
    (void)state;
    static const char *const BAD[][2] = {
        {"spread E -10%", "spread: the spread of E must be 0 .. 33.3 % (3 sigma below all of it), "
                          "not -10 %"},
        {"spread thickness -0.01mm", "spread: the spread of thickness must be >= 0, not -0.01 mm"},
        {"spread E 10% n 0", "the number of cases n 0 is out of range (valid: 1 .. 100000)"},
        {"spread E 10% n 2.5", "n must be a whole number"},
        {"spread E nan", "'nan' is not a number"},
        {"spread thickness nan mm", "'nan' is not a number"},
        {"spread E 40%", "the spread of E must be 0 .. 33.3 %"},
        {"spread thickness 0.2mm",
         "3 sigma of thickness (0.6 mm) reaches 0 at joint 1, whose thickness is 0.4 mm"},
        {"spread E 10GPa", "3 sigma of E (30 GPa) reaches 0"},
        {"spread n 50", "give E, thickness or width a spread above 0"},
        {"spread E 10% E 5%", "the spread of E is given twice"},
        {"expect p95 peak defl < 12mm", "no spread has run"},
    };
    output out;
    fb_session *s = new_session(&out);
    for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; i++)
        assert_refused(s, NULL, BAD[i][0], BAD[i][1]);
    run(s, "spread E 10% n 3");
    run(s, "run 1s");
    assert_refused(s, NULL, "expect p95 q1 < 12deg", "the spread keeps the summary's figures");
    run(s, "spread off");
    assert_refused(s, NULL, "expect p50 peak q1 < 12deg", "no spread has run");
    /* a thinner strip after the spread was set: a part drawn through 0 fails its case */
    run(s, "spread thickness 0.1mm n 50");
    run(s, "thickness 0.2mm");
    assert_refused(s, NULL, "run 1s", "the printed part drawn has E, t or h <= 0");
    session_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(p50_is_nominal_and_width_is_the_sensitivity),
        cmocka_unit_test(same_seed_same_sweep_on_any_threads_and_shards),
        cmocka_unit_test(solve_says_the_spread_at_its_answer),
        cmocka_unit_test(export_plot_draws_the_band),
        cmocka_unit_test(bad_spreads_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
