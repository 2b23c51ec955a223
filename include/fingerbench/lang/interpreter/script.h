/* script.h - a scene loaded as a flat list of lines, includes expanded (depth 8, no cycles),
 * each line knowing its file, line number and folder; front ends step through it. */
#ifndef FINGERBENCH_SCRIPT_H
#define FINGERBENCH_SCRIPT_H

#include "fingerbench/base/cancel.h"
#include "fingerbench/base/error.h"
#include "fingerbench/base/textfile.h"

#include <sys/types.h>

typedef struct fb_script_line {
    const char *text; /* in one of the script's texts */
    const char *file; /* owned by the script's name list */
    const char *dir;  /* folder for relative paths in this line */
    int line;
    const char *write_root; /* see fb_source: the top scene file's folder; NULL for -c text */
} fb_script_line;

/* A file by identity, not name: a link or a second path to it is the same file. */
typedef struct fb_file_id {
    dev_t dev;
    ino_t ino;
} fb_file_id;

typedef struct fb_script {
    fb_script_line *lines;
    int count, cap;
    char **names; /* file and folder names, freed with the script */
    int name_count, name_cap;
    fb_text **texts; /* each file read, once, and each text added: the lines point into them */
    int text_count, text_cap;
    long long bytes_read; /* of the files: at most FB_TEXT_MAX_BYTES in all */
    fb_file_id *files;    /* every file read into it (the scene, its includes), once each */
    int file_count, file_cap;
    int next; /* the first line not yet run */
    /* Expansion stops when this is raised (NULL: never), or after max_lines lines read,
     * includes counted (0: FB_SCRIPT_MAX_LINES): nine small files can ask for 10^8. */
    fb_cancel_flag *cancel;
    long max_lines, lines_read;
} fb_script;

enum { FB_SCRIPT_MAX_LINES = 1000000 };

/* The write root of lines that may write no file: an autosave's (one in the state folder, or
 * restored), which replays what a mailed scene scheduled, never with the state folder's rights. */
#define FB_WRITES_NONE ""

void script_init(fb_script *sc);
void script_free(fb_script *sc);

/* Appends a scene file, expanding `include` lines; errors give file and line. The file and
 * what it includes are found by name as scene_find() says. A file in the state folder (an
 * autosave) writes nothing. */
int script_add_file(fb_script *sc, const char *path, fb_error *err);

/* Takes every write away from the lines loaded so far (a restored autosave): theirs are skipped
 * with a message. */
void script_forbid_writes(fb_script *sc);

/* Appends text held in memory (the embedded default scene, -c), named `name`; includes in it
 * resolve against `dir`. */
int script_add_text(fb_script *sc, const char *text, const char *name, const char *dir,
                    fb_error *err);

#endif
