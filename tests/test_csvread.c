/* The one CSV reader and the paths that use it (ghost and expect trace, fit, power file, the
 * shard merge): every refusal says PATH:LINE and what; a BOM and CRLF line ends read as the plain
 * file does; and what the program writes reads back: the trace, the data of `export gnuplot`
 * (as a ghost), shards merged. */
#include "helpers.h"

#include "fingerbench/base/csvread.h"
#include "fingerbench/lang/outputs/csv.h"
#include "fingerbench/lang/outputs/samples_file.h"
#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/lang/outputs/shard.h"
#include "fingerbench/lang/outputs/trace_file.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[] = "/tmp/fb-csvread-XXXXXX";

/* DIR/name, holding len bytes of text. */
static const char *file_of(const char *name, const char *text, size_t len)
{
    static char path[4][256];
    static int next;
    char *p = path[next++ % 4];
    snprintf(p, sizeof path[0], "%s/%s", dir, name);
    FILE *f = fopen(p, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, len, f), len);
    fclose(f);
    return p;
}

static const char *text_file(const char *name, const char *text)
{
    return file_of(name, text, strlen(text));
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    static char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strdup(buf);
}

/* A user of the reader: 0 and nothing kept, or -1 and a message. */
typedef int (*reader_fn)(const char *path, fb_error *err);

static int read_trace(const char *path, fb_error *err)
{
    fb_trace t;
    int rc = trace_file_read(path, NULL, &t, err);
    if (rc == 0)
        trace_free(&t);
    return rc;
}

static int read_samples(const char *path, fb_error *err)
{
    fb_schedule s;
    int rc = samples_file_read(path, NULL, &s, err);
    if (rc == 0)
        schedule_free(&s);
    return rc;
}

/* The reader must refuse the text in file `name` with a message holding `says` ("NAME:3: ..."). */
static void refused(reader_fn read, const char *name, const char *text, size_t len,
                    const char *says)
{
    fb_error err = {{0}, 0};
    if (read(file_of(name, text, len), &err) == 0)
        fail_msg("accepted: %s", text);
    if (!strstr(err.msg, says))
        fail_msg("%s: said '%s', not '%s'", text, err.msg, says);
}

static void traces_refuse_what_cannot_be_trusted(void **state)
{
    (void)state;
    static const struct {
        const char *text, *says;
    } CASES[] = {
        {"t_s,q1_deg\n0,1\n1\n", "bad.csv:3: 1 field where the header has 2"},
        {"t_s,q1_deg\n0,1\n1,2,3\n", "bad.csv:3: 3 fields where the header has 2"},
        {"t_s,,q1_deg\n0,5,1\n1,6,2\n", "bad.csv:1: field 2 is empty"},
        {"t_s,q1_deg,q2_deg\n0,,1\n1,2,3\n", "bad.csv:2: field 2 is empty"},
        {"t_s,q1_deg\n0,1,\n1,2\n", "bad.csv:2: field 3 is empty"},
        {"t_s,q1_deg,q1_deg\n0,1,2\n1,2,3\n", "bad.csv:1: fields 2 and 3 are both named 'q1_deg'"},
        {"t_s,q1,q1_deg\n0,1,2\n1,2,3\n", "bad.csv:1: q1 and q1_deg are the same column"},
        {"t_s,q1_deg\n0,1\n0,2\n", "bad.csv:3: field 1 (t_s): time 0 s is not after the previous"},
        {"t_s,q1_deg\n1,1\n0.5,2\n", "bad.csv:3: field 1 (t_s): time 0.5 s is not after"},
        {"t_s,q1_deg\n0,1\n200000,2\n", "bad.csv:3: field 1 (t_s): time 200000 s is beyond"},
        {"t_s,q1_deg\n0,1\n1,1e999\n", "bad.csv:3: field 2 (q1_deg): 1e999 is beyond the largest"},
        {"t_s,q1_deg\n0,1\n1,nan\n", "bad.csv:3: field 2 (q1_deg): 'nan' is not a plain decimal"},
        {"t_s,q1_deg\n0,inf\n1,1\n", "bad.csv:2: field 2 (q1_deg): 'inf' is not a plain decimal"},
        {"t_s,q1_deg\n0,1\n1,-infinity\n", "bad.csv:3: field 2 (q1_deg): '-infinity' is not"},
        {"t_s,q1_deg\n0,0x10\n1,1\n", "bad.csv:2: field 2 (q1_deg): '0x10' is not a plain"},
        {"t_s,q1_deg\n0x0,1\n1,1\n", "bad.csv:2: field 1 (t_s): '0x0' is not a plain decimal"},
        {"t_s,q1_deg\n0,0x1p3\n1,1\n", "bad.csv:2: field 2 (q1_deg): '0x1p3' is not"},
        {"t_s,q1_deg\n0,1e\n1,1\n", "bad.csv:2: field 2 (q1_deg): '1e' is not"},
        {"t_s,q1_deg\n0,1.2.3\n1,1\n", "bad.csv:2: field 2 (q1_deg): '1.2.3' is not"},
        {"t_s,q1_deg\n0,.\n1,1\n", "bad.csv:2: field 2 (q1_deg): '.' is not"},
        {"t_s,q1_deg\n0,1 2\n1,1\n", "bad.csv:2: field 2 (q1_deg): '1 2' is not"},
        {"t_s,q1_deg\n0,1e308\n1,-1e308\n", "bad.csv:2: q1_deg: 1e+308 is beyond +-1e+15"},
        {"t_s,q1_deg\n0,1\x1b\n1,1\n", "bad.csv:2: field 2 holds the byte 0x1B"},
        {"t_s,q1_deg\r0,1\r1,2\r", "bad.csv:1: field 2 holds the byte 0x0D"},
        {"t_s,q1_deg\n0,1\n1,\xff\n", "bad.csv:3: field 2 holds the byte 0xFF"},
        {"t_s,\"q1,deg\"\n0,1,2\n", "bad.csv:1: field 2 holds a quote"},
        {"q1_deg\n1\n2\n", "bad.csv:1: no t_s column"},
        {"t_s,speed\n0,1\n1,2\n", "bad.csv:1: no column of a trace besides t_s"},
        {"t_s,q1_deg\n0,1\n", "bad.csv: fewer than two rows of data"},
        {"# only a comment\n\n", "bad.csv: no header line"},
    };
    for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++)
        refused(read_trace, "bad.csv", CASES[i].text, strlen(CASES[i].text), CASES[i].says);
    static const char NUL[] = "t_s,q1_deg\n0,1\n1,\0"
                              "2\n";
    refused(read_trace, "bad.csv", NUL, sizeof NUL - 1, "bad.csv:3: line 3 holds a NUL byte");
}

/* What the file holds and the reader read: the same rows, formatted again. */
static void assert_reads_as(const char *path, const fb_trace *want)
{
    fb_trace got;
    fb_error err = {{0}, 0};
    if (trace_file_read(path, NULL, &got, &err))
        fail_msg("%s", err.msg);
    assert_int_equal(got.count, want->count);
    assert_int_equal(got.present, want->present);
    assert_memory_equal(got.samples, want->samples, sizeof got.samples[0] * (size_t)got.count);
    trace_free(&got);
}

/* The session's lines, run as a scene; fails the test on an error. */
static void run_scene(const char *text)
{
    fb_error err = {{0}, 0};
    fb_session *s = session_create(&err);
    assert_non_null(s);
    if (session_run_text(s, text, "scene", &err) || session_finish(s, &err))
        fail_msg("%s", err.msg);
    session_destroy(s);
}

static void a_trace_reads_back_as_written_with_a_bom_or_crlf(void **state)
{
    (void)state;
    char scene[512];
    snprintf(scene, sizeof scene, "csv! %s/trace.csv\npower 3.4W/cm\nrun 0.5s", dir);
    run_scene(scene);
    char path[256];
    snprintf(path, sizeof path, "%s/trace.csv", dir);
    char *text = slurp(path);
    fb_trace t;
    fb_error err = {{0}, 0};
    assert_int_equal(trace_file_read(path, NULL, &t, &err), 0);
    assert_int_equal(t.count, 51);
    /* every row formats again to its own bytes: nothing lost or shifted on the way */
    char *line = strchr(text, '\n') + 1, row[1024];
    for (long k = 0; k < t.count; k++) {
        int n = csv_format_row(&t.samples[k], row, (int)sizeof row);
        assert_memory_equal(line, row, (size_t)n);
        assert_int_equal(line[n], '\n');
        line += n + 1;
    }
    assert_int_equal(*line, '\0');
    size_t len = strlen(text);
    char *bom = malloc(len + 4), *crlf = malloc(2 * len + 1), *c = crlf;
    snprintf(bom, len + 4, "\xEF\xBB\xBF%s", text);
    for (const char *p = text; *p; p++) {
        if (*p == '\n')
            *c++ = '\r';
        *c++ = *p;
    }
    assert_reads_as(file_of("bom.csv", bom, len + 3), &t);
    assert_reads_as(file_of("crlf.csv", crlf, (size_t)(c - crlf)), &t);
    trace_free(&t);
    free(bom);
    free(crlf);
    free(text);
}

static void the_gnuplot_data_loads_as_a_ghost(void **state)
{
    (void)state;
    char scene[512], path[256];
    snprintf(scene, sizeof scene,
             "csv! %s/run.csv\npower 3.4W/cm\nrun 1s\nexport! gnuplot %s/fig.gp\nexport! gnuplot "
             "%s/forces.gp forces",
             dir, dir, dir);
    run_scene(scene);
    fb_trace whole, fig, forces;
    fb_error err = {{0}, 0};
    snprintf(path, sizeof path, "%s/run.csv", dir);
    assert_int_equal(trace_file_read(path, NULL, &whole, &err), 0);
    snprintf(path, sizeof path, "%s/fig.csv", dir);
    if (trace_file_read(path, NULL, &fig, &err))
        fail_msg("%s", err.msg);
    snprintf(path, sizeof path, "%s/forces.csv", dir);
    if (trace_file_read(path, NULL, &forces, &err))
        fail_msg("%s", err.msg);
    assert_true(trace_has(&fig, "q1_deg") && trace_has(&fig, "q3_deg"));
    assert_true(trace_has(&forces, "force_N") && trace_has(&forces, "tendon_N"));
    assert_int_equal(fig.count, whole.count);
    assert_int_equal(forces.count, whole.count);
    for (long k = 0; k < whole.count; k++) {
        const fb_sample *a = &whole.samples[k], *b = &fig.samples[k], *f = &forces.samples[k];
        assert_true(a->t == b->t && a->t == f->t);
        for (int j = 0; j < 3; j++)
            assert_true(a->q_deg[j] == b->q_deg[j]);
        assert_true(a->force == f->force && a->tendon == f->tendon);
    }
    trace_free(&whole);
    trace_free(&fig);
    trace_free(&forces);
    output out;
    fb_session *s = new_session(&out);
    snprintf(scene, sizeof scene, "ghost %s/fig.csv", dir);
    run(s, scene);
    assert_non_null(strstr(out.text, "ghost fig: 101 samples, 0 .. 1 s"));
    session_destroy(s);
}

static void power_files_refuse_what_cannot_be_trusted(void **state)
{
    (void)state;
    static const struct {
        const char *text, *says;
    } CASES[] = {
        {"0 1\n1 0x10\n", "p.txt:2: field 2: '0x10' is not a plain decimal number"},
        {"0 1\n1 nan\n", "p.txt:2: field 2: 'nan' is not a plain decimal number"},
        {"0 1\n1 1e999\n", "p.txt:2: field 2: 1e999 is beyond the largest number"},
        {"0 1\n200000 1\n", "p.txt:2: field 1: time 200000 s is beyond +-100000 s"},
        {"0 1\n2 3\n1 2\n", "p.txt:3: field 1: time 1 s is not after the previous 2 s"},
        {"0 1\n1\n", "p.txt:2: 1 field where each row has 2"},
        {"0,,1\n1,2\n", "p.txt:1: field 2 is empty"},
        {"time,time\n0,1\n1,2\n", "p.txt:1: fields 1 and 2 are both named 'time'"},
        {"t,v\nx,y\n1,2\n", "p.txt:2: field 1 (t): 'x' is not a plain decimal number"},
    };
    for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++)
        refused(read_samples, "p.txt", CASES[i].text, strlen(CASES[i].text), CASES[i].says);
    static const char *const GOOD[] = {"0 1\n1 2 # a note\n2\t3\n", "time,power\n0,1\n1 , 2\n2,3\n",
                                       "\xEF\xBB\xBF# made by hand\r\n0 1\r\n1 2\r\n2 3\r\n"};
    for (size_t i = 0; i < sizeof GOOD / sizeof GOOD[0]; i++) {
        fb_schedule s;
        fb_error err = {{0}, 0};
        if (samples_file_read(text_file("p.txt", GOOD[i]), NULL, &s, &err))
            fail_msg("%s: %s", GOOD[i], err.msg);
        assert_int_equal(s.count, 3);
        assert_true(s.times[2] == 2.0 && s.values[1] == 2.0);
        schedule_free(&s);
    }
}

static void big_files_and_devices_are_refused_before_reading(void **state)
{
    (void)state;
    char path[256];
    snprintf(path, sizeof path, "%s/huge.csv", dir);
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    assert_true(fd >= 0);
    assert_int_equal(ftruncate(fd, (off_t)FB_TEXT_MAX_BYTES + 1), 0);
    close(fd);
    fb_trace t;
    fb_schedule s;
    fb_error err = {{0}, 0};
    assert_int_equal(trace_file_read(path, NULL, &t, &err), -1);
    assert_non_null(strstr(err.msg, "huge.csv: larger than 64 MB"));
    assert_int_equal(samples_file_read(path, NULL, &s, &err), -1);
    assert_non_null(strstr(err.msg, "huge.csv: larger than 64 MB"));
    snprintf(path, sizeof path, "%s/fifo.csv", dir);
    assert_int_equal(mkfifo(path, 0600), 0);
    assert_int_equal(trace_file_read(path, NULL, &t, &err), -1);
    assert_non_null(strstr(err.msg, "fifo.csv: not a regular file"));
    const char *shards[] = {path};
    char out[256];
    snprintf(out, sizeof out, "%s/merged-fifo.csv", dir);
    assert_int_equal(shard_merge(out, shards, 1, &err), -1);
    assert_non_null(strstr(err.msg, "--merge "));
    assert_non_null(strstr(err.msg, "fifo.csv: not a regular file"));
}

static void a_fit_to_huge_values_is_refused(void **state)
{
    (void)state;
    const char *path =
        text_file("big.csv", "t,q1,q2,q3\n0,1e308,0,0\n0.5,-1e308,0,0\n1,1e308,0,0\n");
    output out;
    fb_session *s = new_session(&out);
    char line[512];
    snprintf(line, sizeof line, "fit damping to %s", path);
    fb_error err = {{0}, 0};
    assert_int_equal(session_execute(s, line, NULL, &err), -1);
    assert_non_null(strstr(err.msg, "big.csv:2: q1: 1e+308 is beyond +-1e+15"));
    assert_null(strstr(out.text, "inf"));
    path = text_file("hex.csv", "t,q1\n0,0\n0x1,1\n2,2\n");
    snprintf(line, sizeof line, "fit damping to %s columns q1", path);
    assert_int_equal(session_execute(s, line, NULL, &err), -1);
    assert_non_null(strstr(err.msg, "hex.csv:3: field 1 (t): '0x1' is not a plain decimal"));
    snprintf(line, sizeof line, "csv! %s/w.csv\npower 3.4W/cm\nrun 0.2s", dir);
    run_scene(line);
    run(s, "power 3.4W/cm");
    snprintf(line, sizeof line, "fit damping to %s/w.csv weights 1e300,1,1", dir);
    assert_int_equal(session_execute(s, line, NULL, &err), -1);
    assert_non_null(strstr(err.msg, "chi^2 overflows"));
    assert_null(strstr(out.text, "inf"));
    session_destroy(s);
}

/* The sweep of the test as shard k of 2 (k = -1: whole), its CSV at DIR/sweep.csv[.k-of-2]. */
static void sweep_shard(int k)
{
    output out;
    fb_session *s = new_session(&out);
    if (k >= 0)
        session_set_shard(s, k, 2);
    char line[512];
    snprintf(line, sizeof line,
             "sweep thickness 0.3mm 0.6mm step 0.1mm material abs,nylon run 0.5s columns "
             "peak_q1 csv! %s/sweep.csv",
             dir);
    run(s, line);
    session_destroy(s);
}

/* Merges the two shards, the second one with `text` for its bytes (NULL: as written). */
static int merge_with(const char *text, size_t len, fb_error *err)
{
    char first[256], second[256], out[256];
    snprintf(first, sizeof first, "%s/sweep.csv.0-of-2", dir);
    snprintf(second, sizeof second, "%s/sweep.csv.1-of-2", dir);
    snprintf(out, sizeof out, "%s/merged.csv", dir);
    unlink(out);
    const char *paths[] = {first, text ? file_of("second.csv", text, len) : second};
    return shard_merge(out, paths, 2, err);
}

static void shards_merge_and_bad_ones_are_refused(void **state)
{
    (void)state;
    sweep_shard(-1);
    sweep_shard(0);
    sweep_shard(1);
    char path[256];
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    char *whole = slurp(path);
    fb_error err = {{0}, 0};
    assert_int_equal(merge_with(NULL, 0, &err), 0);
    snprintf(path, sizeof path, "%s/merged.csv", dir);
    char *merged = slurp(path);
    assert_string_equal(merged, whole);
    free(merged);
    snprintf(path, sizeof path, "%s/sweep.csv.1-of-2", dir);
    char *good = slurp(path);
    size_t len = strlen(good);
    char *bad = malloc(2 * len + 1);
    /* CRLF line ends read as LF ones: the merge is the same bytes */
    char *c = bad;
    for (const char *p = good; *p; p++) {
        if (*p == '\n')
            *c++ = '\r';
        *c++ = *p;
    }
    assert_int_equal(merge_with(bad, (size_t)(c - bad), &err), 0);
    snprintf(path, sizeof path, "%s/merged.csv", dir);
    merged = slurp(path);
    assert_string_equal(merged, whole);
    free(merged);
    /* its last row cut short: the last field gone */
    memcpy(bad, good, len + 1);
    strcpy(strrchr(bad, ','), "\n");
    int lines = 0;
    for (const char *p = bad; *p; p++)
        lines += *p == '\n';
    assert_int_equal(merge_with(bad, strlen(bad), &err), -1);
    char says[128];
    snprintf(says, sizeof says, "--merge %s/second.csv:%d: 3 fields where the header has 4", dir,
             lines);
    if (!strstr(err.msg, says))
        fail_msg("said '%s', not '%s'", err.msg, says);
    /* an empty field, and a NUL byte, on the first row (line 3) */
    memcpy(bad, good, len + 1);
    char *row = strchr(strchr(bad, '\n') + 1, '\n') + 1, *comma = strchr(row, ',');
    memmove(comma + 1, strchr(comma + 1, ','), strlen(strchr(comma + 1, ',')) + 1);
    assert_int_equal(merge_with(bad, strlen(bad), &err), -1);
    snprintf(says, sizeof says, "--merge %s/second.csv:3: field 2 is empty", dir);
    if (!strstr(err.msg, says))
        fail_msg("said '%s', not '%s'", err.msg, says);
    memcpy(bad, good, len + 1);
    row = strchr(strchr(bad, '\n') + 1, '\n') + 1;
    row[1] = '\0';
    assert_int_equal(merge_with(bad, len, &err), -1);
    assert_non_null(strstr(err.msg, "second.csv:3: line 3 holds a NUL byte"));
    free(bad);
    free(good);
    free(whole);
}

/* The reader itself: fields split, blanks and quotes around them dropped, comments skipped,
 * and its messages name a field by the header's name. */
static void the_reader_splits_rows_into_fields(void **state)
{
    (void)state;
    fb_csv_reader r;
    fb_error err = {{0}, 0};
    const char *path = text_file("r.csv", "# a note\n \"a\" , b\n\n1,2\n3,x\n");
    assert_int_equal(csvread_open(&r, path, FB_CSV_COMMAS, &err), 0);
    assert_int_equal(csvread_header(&r, &err), 0);
    assert_int_equal(r.line, 2);
    assert_string_equal(r.name[0], "a");
    assert_string_equal(r.name[1], "b");
    double v = 0.0;
    assert_int_equal(csvread_row(&r, &err), 1);
    assert_int_equal(r.line, 4);
    assert_int_equal(csvread_number(&r, 1, &v, &err), 0);
    assert_true(v == 2.0);
    assert_int_equal(csvread_row(&r, &err), 1);
    assert_int_equal(csvread_number(&r, 1, &v, &err), -1);
    assert_non_null(strstr(err.msg, "r.csv:5: field 2 (b): 'x' is not a plain decimal number"));
    assert_int_equal(csvread_row(&r, &err), 0);
    csvread_close(&r);
    path = text_file("b.txt", "1 2 # three\n4\t5 ,6\n");
    assert_int_equal(csvread_open(&r, path, FB_CSV_BLANKS, &err), 0);
    assert_int_equal(csvread_row(&r, &err), 1);
    assert_int_equal(r.count, 2);
    assert_int_equal(csvread_row(&r, &err), -1);
    assert_non_null(strstr(err.msg, "b.txt:2: 3 fields where each row has 2"));
    csvread_close(&r);
    static const char *const PLAIN[] = {"0", "-1.5", "+2.", ".5", "1e-3", "6.02E+23"};
    static const char *const NOT[] = {"", "-", "e5", "1e+", "0x1", "inf", "nan", "1,5", "1 "};
    for (size_t i = 0; i < sizeof PLAIN / sizeof PLAIN[0]; i++)
        assert_true(csvread_is_number(PLAIN[i]));
    for (size_t i = 0; i < sizeof NOT / sizeof NOT[0]; i++)
        assert_false(csvread_is_number(NOT[i]));
}

int main(void)
{
    if (!mkdtemp(dir))
        return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(traces_refuse_what_cannot_be_trusted),
        cmocka_unit_test(a_trace_reads_back_as_written_with_a_bom_or_crlf),
        cmocka_unit_test(the_gnuplot_data_loads_as_a_ghost),
        cmocka_unit_test(power_files_refuse_what_cannot_be_trusted),
        cmocka_unit_test(big_files_and_devices_are_refused_before_reading),
        cmocka_unit_test(a_fit_to_huge_values_is_refused),
        cmocka_unit_test(shards_merge_and_bad_ones_are_refused),
        cmocka_unit_test(the_reader_splits_rows_into_fields),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    return system(cmd) == 0 ? failed : 1;
}
