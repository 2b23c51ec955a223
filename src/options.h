/* options.h - the program's command-line options, parsed once in main and handed to the front
 * end it picks (the headless runner or the workbench). */
#ifndef FINGERBENCH_OPTIONS_H
#define FINGERBENCH_OPTIONS_H

#include <stdbool.h>

enum { FB_MAX_INPUTS = 64, FB_MAX_ALLOW_WRITE = 16 };

/* A scene file or a -c command string, in the order given. */
typedef struct fb_input_item {
    const char *text;
    bool is_commands;
} fb_input_item;

typedef struct fb_options {
    bool headless, quiet, no_color, ascii;
    bool restore; /* the workbench replays the latest autosave left behind */
    const char *csv_path;
    const char *theme; /* dark, light, mono; NULL: from COLORFGBG and NO_COLOR */
    const char *allow_write[FB_MAX_ALLOW_WRITE + 1]; /* NULL-terminated: --allow-write DIR */
    long max_lines;                                  /* --max-lines N; 0: the default */
    double csv_max;                                  /* --csv-max BYTES; 0: the default */
    int shard_k, shard_n;  /* --shard K/N; n = 0 when not given */
    const char *merge_out; /* --merge OUT SHARD...: the rest of the arguments are shards */
    const char **merge_paths;
    int merge_count;
    fb_input_item inputs[FB_MAX_INPUTS];
    int input_count;
} fb_options;

/* The scene every front end starts from when none is given (scenes/default.scene). */
extern const char fb_default_scene[];

#endif
