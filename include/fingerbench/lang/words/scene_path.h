/* scene_path.h - finds a scene or an included file given by name: in the including scene's
 * folder, the current one, the user's scene folder, then the installed one; lists them; says
 * which folders are shared or the workbench's own state. */
#ifndef FINGERBENCH_SCENE_PATH_H
#define FINGERBENCH_SCENE_PATH_H

#include "fingerbench/base/error.h"

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>

enum { FB_SCENE_DIRS = 4 };

/* The folders searched after a scene's own, in order: the current folder,
 * $XDG_DATA_HOME/fingerbench/scenes (~/.local/share/... when unset), and the installed folder,
 * found beside the program (so a staged or moved install finds its own) or at the configured
 * prefix. A folder that does not exist is left out, "." never. */
typedef struct fb_scene_dirs {
    char dir[FB_SCENE_DIRS][PATH_MAX];
    const char *what[FB_SCENE_DIRS]; /* "current folder", "your scenes", "installed" */
    int count;
} fb_scene_dirs;

void scene_dirs(fb_scene_dirs *out);

/* Where `name` is. An absolute name is taken as it is; any other is looked for under
 * `own_dir` (NULL: the current folder) and then the folders above, each time as given and
 * then with ".scene" added. Returns 0 with the path found in `out`, or -1 with `out` holding
 * the name under `own_dir`, for the error message to name what was meant. */
int scene_find(const char *name, const char *own_dir, char *out, size_t out_size);

/* Whether the file lies in the user's or the installed folder: a shared scene, whose writes
 * go to the current folder. */
bool scene_in_shared_dir(const char *path);

/* The workbench's state folder (its autosaves and history): $XDG_STATE_HOME/fingerbench, or
 * ~/.local/state/fingerbench. -1 when neither variable is set. */
int state_dir(char *out, size_t size);

/* Whether the file lies in the state folder: an autosave, whose lines write no file. */
bool scene_in_state_dir(const char *path);

/* Calls `each` for every *.scene and *.inc file in the user's and the installed folders,
 * sorted by name within a folder, with the folder, the file name and the scene's first
 * comment line ("" if it has none). Returns how many files it saw. */
typedef void fb_scene_visit(void *user, const char *dir, const char *what, const char *file,
                            const char *title);
int scene_list(fb_scene_visit *each, void *user, fb_error *err);

#endif
