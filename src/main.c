/* fingerbench: picks a front end, the workbench (default) or the headless runner. */
#include "fingerbench/base/heap.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/interpreter/script.h"
#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/lang/outputs/shard.h"
#include "headless.h"
#include "key_text.h"
#include "options.h"
#include "revision.h"
#include "tui/theme_choice.h"
#include "tui/tui.h"

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef FB_VERSION
#define FB_VERSION "unknown"
#endif

static void usage(FILE *out)
{
    char themes[THEME_NAMES_LEN];
    theme_names(themes, sizeof themes);
    fprintf(out,
            "usage: fingerbench [SCENE...] [-c 'COMMANDS'] [--csv FILE] [options]\n"
            "       fingerbench --headless [SCENE...] [-c 'COMMANDS'] [--csv FILE|-] [--quiet]\n"
            "                   [--shard K/N]\n"
            "       fingerbench --merge OUT.csv SHARD.csv...\n"
            "\n"
            "A workbench for a TCP-muscle, tendon-driven finger with 3D-printed spiral-spring\n"
            "joints. Without a scene or -c it plays the built-in default scene (the paper's\n"
            "setup). Scenes and -c commands, in the order given, start from the built-in\n"
            "defaults (Table 2 finger, ABS springs 0.4 mm, no input): the same in both front\n"
            "ends; the workbench plays them live.\n"
            "\n"
            "both front ends:\n"
            "  -c COMMANDS     run commands (separated by ';' outside quotes, or newlines)\n"
            "  --csv FILE      write the sampled trace as CSV (headless: - for standard output;\n"
            "                  the workbench records the live trace from t = 0)\n"
            "  --allow-write DIR  let scene files write inside DIR too (by default only in\n"
            "                  their own folder, never through a link or into a dot name,\n"
            "                  and not in the current folder; -c writes in the current one)\n"
            "  --max-lines N   most lines a scene may expand to with its includes (%d)\n"
            "  --csv-max BYTES refuse a run whose CSV would grow past this (%.0e), and stop\n"
            "                  one that gets there all the same at the last row that fits\n"
            "headless only:\n"
            "  --headless      run without a terminal; exit 0 if all is well, 1 if an\n"
            "                  expectation failed, 2 on an error\n"
            "  -               as a SCENE: read the scene from standard input (stdin:LINE)\n"
            "  --quiet         print only results (solve, sweep rows), failed expectations\n"
            "                  and errors\n"
            "  --shard K/N     run only shard K (0-based) of N of every sweep's cases; a\n"
            "                  sweep's `csv PATH` writes PATH.K-of-N\n"
            "  --merge OUT SHARD...  join shard CSVs into the unsharded sweep's CSV\n"
            "workbench only:\n"
            "  --no-color      draw without colour (so does NO_COLOR in the environment)\n"
            "  --ascii         draw with ASCII only, no braille or line drawing\n"
            "  --restore       replay the latest autosave an earlier session left behind\n"
            "  --theme NAME    %s (light draws nothing in white); the default\n"
            "                  follows COLORFGBG, and is mono under NO_COLOR\n"
            "on its own:\n"
            "  --help          this text\n"
            "  --version       the version and the git revision it was built from\n"
            "  --keys          the workbench's keys, as a Markdown table (the README's)\n"
            "\n"
            "Inside, `help` lists the commands; scenes are files of the same commands.\n",
            FB_SCRIPT_MAX_LINES, FB_CSV_BUDGET_BYTES, themes);
}

static int add_input(fb_options *o, const char *text, bool commands)
{
    if (o->input_count == FB_MAX_INPUTS) {
        fprintf(stderr, "fingerbench: at most %d scenes and -c options\n", FB_MAX_INPUTS);
        return -1;
    }
    o->inputs[o->input_count++] = (fb_input_item){text, commands};
    return 0;
}

/* A number of --max-lines or --csv-max, within 1..most. */
static int count_option(const char *name, const char *value, double most, const char *unit,
                        double *out)
{
    char *end = NULL;
    double n = strtod(value, &end);
    if (end == value || *end || !(n >= 1 && n <= most)) {
        fprintf(stderr, "fingerbench: %s takes a number, 1 to %g %s\n", name, most, unit);
        return -1;
    }
    *out = n;
    return 0;
}

static int allow_write(fb_options *o, const char *dir)
{
    int n = 0;
    while (o->allow_write[n])
        n++;
    if (n == FB_MAX_ALLOW_WRITE) {
        fprintf(stderr, "fingerbench: at most %d --allow-write folders\n", FB_MAX_ALLOW_WRITE);
        return -1;
    }
    o->allow_write[n] = dir;
    return 0;
}

/* Long options without a short form. */
enum {
    OPT_HEADLESS = 256,
    OPT_NO_COLOR,
    OPT_ASCII,
    OPT_RESTORE,
    OPT_CSV,
    OPT_THEME,
    OPT_ALLOW_WRITE,
    OPT_MAX_LINES,
    OPT_CSV_MAX,
    OPT_SHARD,
    OPT_MERGE,
    OPT_KEYS,
    OPT_VERSION
};

static const struct option LONG_OPTIONS[] = {
    {"help", no_argument, NULL, 'h'},
    {"quiet", no_argument, NULL, 'q'},
    {"headless", no_argument, NULL, OPT_HEADLESS},
    {"no-color", no_argument, NULL, OPT_NO_COLOR},
    {"ascii", no_argument, NULL, OPT_ASCII},
    {"restore", no_argument, NULL, OPT_RESTORE},
    {"csv", required_argument, NULL, OPT_CSV},
    {"theme", required_argument, NULL, OPT_THEME},
    {"allow-write", required_argument, NULL, OPT_ALLOW_WRITE},
    {"max-lines", required_argument, NULL, OPT_MAX_LINES},
    {"csv-max", required_argument, NULL, OPT_CSV_MAX},
    {"shard", required_argument, NULL, OPT_SHARD},
    {"merge", required_argument, NULL, OPT_MERGE},
    {"keys", no_argument, NULL, OPT_KEYS},
    {"version", no_argument, NULL, OPT_VERSION},
    {NULL, 0, NULL, 0},
};

/* A non-option argument: a scene, or after --merge OUT one of its shards. */
static int add_argument(fb_options *o, const char *arg)
{
    if (!o->merge_out)
        return add_input(o, arg, false);
    o->merge_paths[o->merge_count++] = arg;
    return 0;
}

/* An option that prints and ends the program: 1. */
static int print_option(int opt)
{
    if (opt == 'h')
        usage(stdout);
    else if (opt == OPT_KEYS)
        keys_print_markdown(stdout);
    else
        printf("fingerbench %s (git %s)\n", FB_VERSION, FB_REVISION);
    return 1;
}

/* --merge OUT: every argument after it is a shard, so there are at most argc of them. */
static int merge_option(fb_options *o, const char *out, int argc)
{
    o->merge_out = out;
    o->merge_paths = calloc((size_t)argc, sizeof *o->merge_paths);
    if (o->merge_paths)
        return 0;
    fprintf(stderr, "fingerbench: out of memory\n");
    return -1;
}

/* The switch an option without a value turns on, or NULL. */
static bool *switch_of(fb_options *o, int opt)
{
    switch (opt) {
    case 'q':
        return &o->quiet;
    case OPT_HEADLESS:
        return &o->headless;
    case OPT_NO_COLOR:
        return &o->no_color;
    case OPT_ASCII:
        return &o->ascii;
    case OPT_RESTORE:
        return &o->restore;
    default:
        return NULL;
    }
}

/* One option; -1 when its value is refused (the reason printed), 1 when it ends the program. */
static int apply_option(fb_options *o, int opt, char *value, int argc)
{
    fb_error err;
    double n = 0.0;
    bool *on = switch_of(o, opt);
    if (on) {
        *on = true;
        return 0;
    }
    switch (opt) {
    case 'h':
    case OPT_KEYS:
    case OPT_VERSION:
        return print_option(opt);
    case 1:
        return add_argument(o, value);
    case 'c':
        lexer_commands_to_lines(value);
        return add_input(o, value, true);
    case OPT_CSV:
        o->csv_path = value;
        return 0;
    case OPT_THEME:
        o->theme = value;
        if (theme_by_name(value) >= 0)
            return 0;
        char names[THEME_NAMES_LEN];
        theme_names(names, sizeof names);
        fprintf(stderr, "fingerbench: --theme '%s': the themes are %s\n", value, names);
        return -1;
    case OPT_ALLOW_WRITE:
        return allow_write(o, value);
    case OPT_MAX_LINES:
        if (count_option("--max-lines", value, 1e9, "lines", &n))
            return -1;
        o->max_lines = (long)n;
        return 0;
    case OPT_CSV_MAX:
        return count_option("--csv-max", value, 1e15, "bytes", &o->csv_max);
    case OPT_SHARD:
        if (shard_parse(value, &o->shard_k, &o->shard_n, &err) == 0)
            return 0;
        fprintf(stderr, "fingerbench: %s\n", err.msg);
        return -1;
    default:
        return merge_option(o, value, argc);
    }
}

/* Returns -1 to exit with status 2, 1 to exit 0 (help, version), 0 to go on. Options and
 * scenes may mix (getopt_long returns the scenes in place, so scenes and -c keep the order
 * given); `--` ends the options, and --opt=value is --opt value. */
static int parse_options(int argc, char **argv, fb_options *o)
{
    opterr = 0;
    int opt;
    while ((opt = getopt_long(argc, argv, "-:hqc:", LONG_OPTIONS, NULL)) != -1) {
        if (opt == '?' || opt == ':') {
            fprintf(stderr, "fingerbench: %s '%s' (see --help)\n",
                    opt == '?' ? "unknown option" : "a value is needed after", argv[optind - 1]);
            return -1;
        }
        int rc = apply_option(o, opt, optarg, argc);
        if (rc)
            return rc;
    }
    for (; optind < argc; optind++)
        if (add_argument(o, argv[optind]))
            return -1;
    return 0;
}

/* A descriptor 0, 1 or 2 closed by the caller (`>&-`) would be the next file opened, and the
 * help text would land in the CSV: each is held on /dev/null first. */
static void hold_standard_descriptors(void)
{
    for (int fd = 0; fd <= 2; fd++)
        if (fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
            int null = open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
            if (null >= 0 && null != fd) {
                dup2(null, fd);
                close(null);
            }
        }
}

static bool reads_scene_from_stdin(const fb_options *o)
{
    for (int i = 0; i < o->input_count; i++)
        if (!o->inputs[i].is_commands && strcmp(o->inputs[i].text, "-") == 0)
            return true;
    return false;
}

int main(int argc, char **argv)
{
    hold_standard_descriptors();
    heap_keep_freed();
    fb_options opts;
    memset(&opts, 0, sizeof opts);
    int rc = parse_options(argc, argv, &opts);
    if (rc)
        return rc > 0 ? 0 : 2;
    if (opts.merge_out) {
        rc = headless_merge(&opts);
        free(opts.merge_paths);
        return rc;
    }
    if (opts.headless)
        return headless_run(&opts);
    if (opts.shard_n) {
        fprintf(stderr, "fingerbench: --shard is for --headless runs\n");
        return 2;
    }
    if (reads_scene_from_stdin(&opts)) {
        fprintf(stderr, "fingerbench: a scene on standard input (-) is for --headless runs: the "
                        "workbench reads its keys there\n");
        return 2;
    }
    return tui_run(&opts);
}
