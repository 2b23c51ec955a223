/* fingerbench: picks a front end, the workbench (default) or the headless runner. */
#include "fingerbench/lang/shard.h"
#include "headless.h"
#include "options.h"
#include "revision.h"
#include "tui/keys.h"
#include "tui/theme_choice.h"
#include "tui/tui.h"

#include <stdbool.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef FB_VERSION
#define FB_VERSION "unknown"
#endif

static void usage(FILE *out)
{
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
            "  --max-lines N   most lines a scene may expand to with its includes (1000000)\n"
            "  --csv-max BYTES refuse a run whose CSV would grow past this (1e9), and stop\n"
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
            "  --theme NAME    dark, light (nothing drawn in white) or mono; the default\n"
            "                  follows COLORFGBG, and is mono under NO_COLOR\n"
            "on its own:\n"
            "  --help          this text\n"
            "  --version       the version and the git revision it was built from\n"
            "  --keys          the workbench's keys, as a Markdown table (the README's)\n"
            "\n"
            "Inside, `help` lists the commands; scenes are files of the same commands.\n");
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

static bool is_safety_option(const char *a)
{
    return strcmp(a, "--allow-write") == 0 || strcmp(a, "--max-lines") == 0 ||
           strcmp(a, "--csv-max") == 0;
}

/* --allow-write DIR (repeatable), --max-lines N and --csv-max BYTES. */
static int safety_option(fb_options *o, const char *name, const char *value)
{
    if (strcmp(name, "--allow-write") != 0) {
        bool lines = strcmp(name, "--max-lines") == 0;
        char *end = NULL;
        double n = strtod(value, &end);
        if (end == value || *end || !(n >= 1 && n <= (lines ? 1e9 : 1e15))) {
            fprintf(stderr, "fingerbench: %s takes a number, 1 to %s\n", name,
                    lines ? "1e9 lines" : "1e15 bytes");
            return -1;
        }
        if (lines)
            o->max_lines = (long)n;
        else
            o->csv_max = n;
        return 0;
    }
    int n = 0;
    while (o->allow_write[n])
        n++;
    if (n == FB_MAX_ALLOW_WRITE) {
        fprintf(stderr, "fingerbench: at most %d --allow-write folders\n", FB_MAX_ALLOW_WRITE);
        return -1;
    }
    o->allow_write[n] = value;
    return 0;
}

/* -c takes several commands on one line, separated by ';' outside quotes: made into lines
 * here, once, so that both front ends read the same scene text. argv is ours to change. */
static void commands_to_lines(char *text)
{
    bool quoted = false;
    for (char *p = text; *p; p++) {
        if (quoted && *p == '\\' && p[1]) /* \" stays inside the quotes */
            p++;
        else if (*p == '"')
            quoted = !quoted;
        else if (*p == ';' && !quoted)
            *p = '\n';
    }
}

/* Returns -1 to exit with status 2, 1 to exit 0 (help, version), 0 to go on. */
static int parse_options(int argc, char **argv, fb_options *o)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 1;
        }
        if (strcmp(a, "--keys") == 0) {
            keys_print_markdown(stdout);
            return 1;
        }
        if (strcmp(a, "--version") == 0) {
            printf("fingerbench %s (git %s)\n", FB_VERSION, FB_REVISION);
            return 1;
        }
        if (strcmp(a, "--headless") == 0)
            o->headless = true;
        else if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0)
            o->quiet = true;
        else if (strcmp(a, "--no-color") == 0)
            o->no_color = true;
        else if (strcmp(a, "--ascii") == 0)
            o->ascii = true;
        else if (strcmp(a, "--restore") == 0)
            o->restore = true;
        else if ((strcmp(a, "--csv") == 0 || strcmp(a, "-c") == 0 || strcmp(a, "--theme") == 0 ||
                  is_safety_option(a) || strcmp(a, "--shard") == 0 || strcmp(a, "--merge") == 0) &&
                 i + 1 >= argc) {
            fprintf(stderr, "fingerbench: %s needs a value\n", a);
            return -1;
        } else if (strcmp(a, "--csv") == 0)
            o->csv_path = argv[++i];
        else if (strcmp(a, "--theme") == 0) {
            o->theme = argv[++i];
            if (theme_by_name(o->theme) < 0) {
                fprintf(stderr, "fingerbench: --theme '%s': the themes are dark, light, mono\n",
                        o->theme);
                return -1;
            }
        } else if (is_safety_option(a)) {
            if (safety_option(o, a, argv[++i]))
                return -1;
        } else if (strcmp(a, "--shard") == 0) {
            fb_error err;
            if (shard_parse(argv[++i], &o->shard_k, &o->shard_n, &err)) {
                fprintf(stderr, "fingerbench: %s\n", err.msg);
                return -1;
            }
        } else if (strcmp(a, "--merge") == 0) {
            o->merge_out = argv[i + 1];
            o->merge_paths = (const char *const *)argv + i + 2;
            o->merge_count = argc - i - 2;
            return 0;
        } else if (strcmp(a, "-c") == 0) {
            commands_to_lines(argv[++i]);
            if (add_input(o, argv[i], true))
                return -1;
        } else if (a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "fingerbench: unknown option '%s' (see --help)\n", a);
            return -1;
        } else if (add_input(o, a, false))
            return -1;
    }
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
    fb_options opts;
    memset(&opts, 0, sizeof opts);
    int rc = parse_options(argc, argv, &opts);
    if (rc)
        return rc > 0 ? 0 : 2;
    if (opts.merge_out)
        return headless_merge(&opts);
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
