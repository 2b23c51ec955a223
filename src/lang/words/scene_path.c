/* The installed folder's place comes from meson (src/meson.build): absolute at the configured
 * prefix, and relative to the program's own folder, which is tried first so that a copy
 * installed with --destdir or moved elsewhere reads its own scenes, not another version's. */
#include "fingerbench/lang/words/scene_path.h"

#include "fingerbench/base/strutil.h"

#include <dirent.h>
#include <errno.h>
#include <libgen.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#if !defined(FB_SCENE_DIR) || !defined(FB_SCENE_DIR_FROM_BIN)
#error "src/meson.build defines the installed scene folder"
#endif

static bool is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* snprintf that says whether the whole path fitted. */
static bool join(char *out, size_t size, const char *dir, const char *name, const char *suffix)
{
    int n = dir ? snprintf(out, size, "%s/%s%s", dir, name, suffix)
                : snprintf(out, size, "%s%s", name, suffix);
    return n >= 0 && (size_t)n < size;
}

static void add_dir(fb_scene_dirs *d, const char *path, const char *what)
{
    if (d->count == FB_SCENE_DIRS || !is_dir(path))
        return;
    for (int i = 0; i < d->count; i++)
        if (strcmp(d->dir[i], path) == 0)
            return;
    snprintf(d->dir[d->count], sizeof d->dir[0], "%s", path);
    d->what[d->count++] = what;
}

static void add_user_dir(fb_scene_dirs *d)
{
    char path[PATH_MAX];
    const char *xdg = getenv("XDG_DATA_HOME"), *home = getenv("HOME");
    if (xdg && xdg[0] == '/') {
        if (join(path, sizeof path, xdg, "fingerbench/scenes", ""))
            add_dir(d, path, "your scenes");
    } else if (home && home[0] &&
               join(path, sizeof path, home, ".local/share/fingerbench/scenes", ""))
        add_dir(d, path, "your scenes");
}

/* The installed folder beside this program (Linux's /proc/self/exe), if meson could say
 * where that is (FROM_BIN is empty when bindir or datadir is absolute). */
static void add_dir_beside_program(fb_scene_dirs *d, const char *from_bin)
{
    char exe[PATH_MAX], path[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0 || !from_bin[0])
        return;
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (!slash)
        return;
    *slash = '\0';
    char *real = join(path, sizeof path, exe, from_bin, "") ? realpath(path, NULL) : NULL;
    if (real)
        add_dir(d, real, "installed");
    free(real);
}

void scene_dirs(fb_scene_dirs *out)
{
    out->count = 0;
    snprintf(out->dir[0], sizeof out->dir[0], ".");
    out->what[out->count++] = "current folder";
    add_user_dir(out);
    add_dir_beside_program(out, FB_SCENE_DIR_FROM_BIN);
    add_dir(out, FB_SCENE_DIR, "installed");
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcmp(s + n - k, suffix) == 0;
}

/* `name` in `dir` as given, then with ".scene" added. */
static bool found_in(const char *dir, const char *name, char *out, size_t size)
{
    if (join(out, size, dir, name, "") && exists(out))
        return true;
    return !ends_with(name, ".scene") && join(out, size, dir, name, ".scene") && exists(out);
}

/* Whether the file at `path` lies in the folder `dir` (both real). */
static bool in_dir(const char *path, const char *dir)
{
    char copy[PATH_MAX], folder[PATH_MAX], real[PATH_MAX];
    snprintf(copy, sizeof copy, "%s", path);
    return realpath(dirname(copy), folder) && realpath(dir, real) && strcmp(folder, real) == 0;
}

bool scene_in_shared_dir(const char *path)
{
    fb_scene_dirs dirs;
    scene_dirs(&dirs);
    for (int i = 1; i < dirs.count; i++)
        if (in_dir(path, dirs.dir[i]))
            return true;
    return false;
}

int state_dir(char *out, size_t size)
{
    const char *xdg = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
    if (xdg && *xdg)
        return join(out, size, xdg, "fingerbench", "") ? 0 : -1;
    if (home && *home)
        return join(out, size, home, ".local/state/fingerbench", "") ? 0 : -1;
    return -1;
}

bool scene_in_state_dir(const char *path)
{
    char dir[PATH_MAX];
    return state_dir(dir, sizeof dir) == 0 && in_dir(path, dir);
}

int scene_find(const char *name, const char *own_dir, char *out, size_t out_size)
{
    const char *own = own_dir && strcmp(own_dir, ".") != 0 ? own_dir : NULL;
    if (name[0] == '/' || !name[0]) {
        snprintf(out, out_size, "%s", name);
        return exists(out) ? 0 : -1;
    }
    if (found_in(own, name, out, out_size))
        return 0;
    fb_scene_dirs dirs;
    scene_dirs(&dirs);
    for (int i = 0; i < dirs.count; i++) {
        const char *dir = strcmp(dirs.dir[i], ".") == 0 ? NULL : dirs.dir[i];
        if ((own || dir) && found_in(dir, name, out, out_size))
            return 0;
    }
    join(out, out_size, own, name, "");
    return -1;
}

/* The first comment line, without its '#' and leading spaces, shown escaped. */
static void first_comment(const char *path, char *out, size_t size)
{
    out[0] = '\0';
    FILE *f = fopen(path, "re");
    char line[256];
    while (f && fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = '\0';
        if (line[0] != '#')
            continue;
        const char *text = line + strspn(line, "# \t");
        str_printable(text, out, size);
        break;
    }
    if (f)
        fclose(f);
}

static int scene_file(const struct dirent *e)
{
    return e->d_name[0] != '.' && (ends_with(e->d_name, ".scene") || ends_with(e->d_name, ".inc"));
}

int scene_list(fb_scene_visit *each, void *user, fb_error *err)
{
    fb_scene_dirs dirs;
    scene_dirs(&dirs);
    int seen = 0;
    for (int i = 1; i < dirs.count; i++) {
        struct dirent **names = NULL;
        int n = scandir(dirs.dir[i], &names, scene_file, alphasort);
        if (n < 0)
            return fb_fail(err, "%s: %s", dirs.dir[i], strerror(errno));
        for (int k = 0; k < n; k++) {
            char path[PATH_MAX], title[256];
            if (join(path, sizeof path, dirs.dir[i], names[k]->d_name, ""))
                first_comment(path, title, sizeof title);
            else
                title[0] = '\0';
            each(user, dirs.dir[i], dirs.what[i], names[k]->d_name, title);
            free(names[k]);
        }
        free(names);
        seen += n;
    }
    return seen;
}
