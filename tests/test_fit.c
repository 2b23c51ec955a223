/* fit: traces the program makes with known parameters are fitted back from other starts:
 * exactly (1e-6 relative) without noise, within two standard errors with seeded noise; the
 * muscle's seven coefficients likewise; and the errors (columns, ranges, singular sets). */
#include "fingerbench/base/strutil.h"
#include "helpers.h"

#include "fingerbench/lang/words/params.h"
#include "fingerbench/lang/interpreter/session.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct lines {
    char text[32][512];
    int count;
} lines;

static void keep_line(void *user, fb_output_kind kind, const char *line)
{
    (void)kind;
    lines *l = user;
    if (l->count < 32)
        snprintf(l->text[l->count++], sizeof l->text[0], "%s", line);
}

static char *temp_path(const char *what)
{
    static char paths[4][256];
    static int next;
    char *p = paths[next++ % 4];
    snprintf(p, 256, "/tmp/fingerbench-fit-%d-%s", (int)getpid(), what);
    return p;
}

/* Writes the trace of `scene` (run headless through a session) as CSV at path. */
static void make_trace(const char *scene, const char *path)
{
    fb_error err;
    fb_session *s = session_create(&err);
    char text[1024];
    snprintf(text, sizeof text, "csv! %s\n%s", path, scene);
    if (session_run_text(s, text, "trace", &err) || session_finish(s, &err))
        fail_msg("%s", err.msg);
    session_destroy(s);
}

/* Adds N(0, sigma) to the named columns of a CSV, seeded: the measured trace. */
static void add_noise(const char *in, const char *out, const char *const *cols, const double *sigma,
                      int ncols, unsigned long seed)
{
    FILE *f = fopen(in, "r"), *g = fopen(out, "w");
    assert_true(f && g);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    char line[4096];
    int which[64];
    int n = 0;
    assert_non_null(fgets(line, sizeof line, f));
    fputs(line, g);
    for (char *save = NULL, *tok = strtok_r(line, ",\n", &save); tok;
         tok = strtok_r(NULL, ",\n", &save), n++) {
        which[n] = -1;
        for (int k = 0; k < ncols; k++)
            if (strncmp(tok, cols[k], strlen(cols[k])) == 0 && tok[strlen(cols[k])] == '_')
                which[n] = k;
    }
    while (fgets(line, sizeof line, f)) {
        char *p = line;
        for (int c = 0; c < n; c++) {
            double v = strtod(p, &p);
            if (which[c] >= 0)
                v += gsl_ran_gaussian(rng, sigma[which[c]]);
            fprintf(g, "%s%.12g", c ? "," : "", v);
            p += *p == ',';
        }
        fputc('\n', g);
    }
    gsl_rng_free(rng);
    fclose(f);
    fclose(g);
}

typedef struct estimate {
    char name[16];
    double value, se; /* display units, as printed */
} estimate;

/* Runs the fit line in a session set up by `setup`; returns the printed estimates. */
static int run_fit(const char *setup, const char *fit, estimate *est, int max, fb_error *err)
{
    fb_error e2;
    fb_session *s = session_create(&e2);
    lines out = {.count = 0};
    session_set_output(s, keep_line, &out);
    if (session_run_text(s, setup, "setup", &e2))
        fail_msg("%s", e2.msg);
    int rc = session_execute(s, fit, NULL, err);
    int n = 0;
    for (int i = 0; i < out.count && n < max; i++)
        if (sscanf(out.text[i], " %15s = %lf +- %lf", est[n].name, &est[n].value, &est[n].se) == 3)
            n++;
    session_destroy(s);
    return rc ? -1 : n;
}

/* run_fit that must succeed: how many estimates it gave. */
static int fit_ok(const char *setup, const char *fit, estimate *est, int max)
{
    fb_error err;
    int n = run_fit(setup, fit, est, max, &err);
    if (n < 0)
        fail_msg("%s", err.msg);
    return n;
}

static const char *const SCENE = "power 3.4W/cm\nset damping 1.5e-3\nset alpha 0.27\nrun 10s";

static void noise_free_trace_is_fitted_exactly(void **state)
{
    (void)state;
    char *path = temp_path("exact.csv"), line[512];
    make_trace(SCENE, path);
    snprintf(line, sizeof line, "fit damping,alpha to %s", path);
    estimate est[4];
    assert_int_equal(fit_ok("power 3.4W/cm", line, est, 4), 2);
    assert_string_equal(est[0].name, "damping");
    assert_near(est[0].value, 1.5e-3, 1e-6 * 1.5e-3);
    assert_near(est[1].value, 0.27, 1e-6 * 0.27);
    unlink(path);
}

static void noisy_trace_is_fitted_within_two_standard_errors(void **state)
{
    (void)state;
    char *clean = temp_path("clean.csv"), *noisy = temp_path("noisy.csv"), line[512];
    make_trace(SCENE, clean);
    const char *cols[] = {"q1", "q2", "q3"};
    const double sigma[] = {0.05, 0.05, 0.05};
    add_noise(clean, noisy, cols, sigma, 3, 42);
    snprintf(line, sizeof line, "fit damping,alpha to %s columns q1,q2,q3 from 0.5s", noisy);
    estimate est[4];
    assert_int_equal(fit_ok("power 3.4W/cm", line, est, 4), 2);
    const double truth[] = {1.5e-3, 0.27};
    for (int k = 0; k < 2; k++) {
        print_message("%s = %.8g +- %.3g (true %g)\n", est[k].name, est[k].value, est[k].se,
                      truth[k]);
        assert_true(est[k].se > 0.0 && est[k].se < 0.05 * truth[k]);
        assert_true(fabs(est[k].value - truth[k]) < 2.0 * est[k].se);
    }
    unlink(clean);
    unlink(noisy);
}

static const char *const MUSCLE_SCENE = "set rtol 1e-12\nset atol 1e-14\npower 3.4W/cm\nrun 30s";
static const char *const MUSCLE_START = "set tf1_n0 6\nset tf1_d0 0.14\nset tf2_n1 0.025\n"
                                        "set tf2_d0 0.25\nset tf1_n1 -2.3";
static const double MUSCLE_TRUTH[] = {-2.072, 6.622, 2.112, 0.1259, 0.02032, 0.003318, 0.2947};

static void muscle_is_identified(void **state)
{
    (void)state;
    char *clean = temp_path("muscle.csv"), *noisy = temp_path("muscle-noisy.csv"), line[512];
    make_trace(MUSCLE_SCENE, clean);
    estimate est[8];
    snprintf(line, sizeof line, "fit muscle to %s", clean);
    assert_int_equal(fit_ok(MUSCLE_START, line, est, 8), 7);
    for (int k = 0; k < 7; k++)
        assert_near(est[k].value, MUSCLE_TRUTH[k], 1e-6 * fabs(MUSCLE_TRUTH[k]));
    const char *cols[] = {"temp", "force"};
    const double sigma[] = {0.5, 0.005};
    add_noise(clean, noisy, cols, sigma, 2, 7);
    snprintf(line, sizeof line, "fit muscle to %s", noisy);
    fit_ok(MUSCLE_START, line, est, 8);
    for (int k = 0; k < 7; k++) {
        print_message("%s = %.8g +- %.3g (true %g)\n", est[k].name, est[k].value, est[k].se,
                      MUSCLE_TRUTH[k]);
        assert_true(fabs(est[k].value - MUSCLE_TRUTH[k]) < 2.0 * est[k].se);
    }
    unlink(clean);
    unlink(noisy);
}

static void apply_sets_the_estimates(void **state)
{
    (void)state;
    char *path = temp_path("apply.csv"), line[512];
    make_trace(SCENE, path);
    fb_error err;
    fb_session *s = session_create(&err);
    snprintf(line, sizeof line, "fit damping,alpha to %s apply", path);
    assert_int_equal(session_run_text(s, "power 3.4W/cm", "x", &err), 0);
    if (session_execute(s, line, NULL, &err))
        fail_msg("%s", err.msg);
    assert_near(session_config(s)->damping, 1.5e-3, 1e-9);
    assert_near(session_config(s)->share[0], 0.27, 1e-6);
    session_destroy(s);
    unlink(path);
}

static void bad_fits_say_why(void **state)
{
    (void)state;
    char *path = temp_path("bad.csv"), line[512];
    make_trace("power 3.4W/cm\nset alpha 1\nset e 9mm\nrun 5s", path);
    estimate est[4];
    fb_error err;
    struct {
        const char *fit, *says;
    } cases[] = {
        {"fit damping to %s columns q9", "not a trace column"},
        {"fit damping to %s columns temp,stop9", "not a trace column"},
        {"fit bore to %s", "not identifiable"},
        {"fit alpha to %s columns q1", "left its range"},
        {"fit damping to %s.missing", "No such file"},
        {"fit nosuch to %s", "not a number parameter"},
        {"fit damping to %s weights 1,2", "2 weights for 3 columns"},
        {"fit damping to %s from 9s to 20s", "fewer than two rows"},
        {"fit damping,damping to %s", "named twice"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(line, sizeof line, cases[i].fit, path);
        memset(&err, 0, sizeof err);
        if (run_fit("power 3.4W/cm", line, est, 4, &err) >= 0)
            fail_msg("accepted: %s", line);
        if (!strstr(err.msg, cases[i].says))
            fail_msg("%s: said '%s'", line, err.msg);
    }
    unlink(path);
}

static void estimates_are_printed_to_the_digits_their_error_supports(void **state)
{
    (void)state;
    char text[96];
    format_estimate(3.09312e-4, 8.04e-7, text, sizeof text);
    assert_string_equal(text, "3.0931e-04 +- 8.0e-07");
    format_estimate(0.270113, 0.000104, text, sizeof text);
    assert_string_equal(text, "0.27011 +- 1.0e-04");
    format_estimate(1234.6, 56.2, text, sizeof text);
    assert_string_equal(text, "1235 +- 56");
    format_estimate(-2.0871, 0.0503, text, sizeof text);
    assert_string_equal(text, "-2.087 +- 0.050");
    format_estimate(0.5, NAN, text, sizeof text);
    assert_string_equal(text, "0.5 +- nan");
    format_to_tolerance(0.474712, 1e-4, text, sizeof text);
    assert_string_equal(text, "0.4747 (+- 1e-04)");
    format_to_tolerance(0.4747123, 2.3e-6, text, sizeof text);
    assert_string_equal(text, "0.474712 (+- 3e-06)");
    format_to_tolerance(3.7468, 0.2, text, sizeof text);
    assert_string_equal(text, "3.747 (+- 0.2)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(noise_free_trace_is_fitted_exactly),
        cmocka_unit_test(noisy_trace_is_fitted_within_two_standard_errors),
        cmocka_unit_test(muscle_is_identified),
        cmocka_unit_test(apply_sets_the_estimates),
        cmocka_unit_test(bad_fits_say_why),
        cmocka_unit_test(estimates_are_printed_to_the_digits_their_error_supports),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
