#include "fingerbench/lang/interpreter/script.h"

#include "fingerbench/base/array.h"

#include "fingerbench/base/textfile.h"
#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/words/scene_path.h"

#include <errno.h>
#include <libgen.h>
#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { INCLUDE_DEPTH = 8 };

/* A file read once per expansion, however often it is included; its text is the script's. */
typedef struct loaded_file {
    const char *path, *dir; /* kept in the script's names, once */
    dev_t dev;
    ino_t ino;
    fb_text *text;
} loaded_file;

typedef struct include_chain {
    dev_t dev[INCLUDE_DEPTH + 1];
    ino_t ino[INCLUDE_DEPTH + 1];
    int depth;
    loaded_file **loaded;
    int loaded_count, loaded_cap;
} include_chain;

static const char *keep_name(fb_script *sc, const char *name)
{
    if (array_reserve((void **)&sc->names, &sc->name_cap, sc->name_count, sizeof *sc->names, 8))
        return NULL;
    char *copy = strdup(name);
    if (copy)
        sc->names[sc->name_count++] = copy;
    return copy;
}

/* The script's lines point into the texts it keeps, so a line included a million times costs
 * its place in the list, not a copy. */
static fb_text *keep_text(fb_script *sc)
{
    fb_text *t = calloc(1, sizeof *t);
    if (!t ||
        array_reserve((void **)&sc->texts, &sc->text_cap, sc->text_count, sizeof *sc->texts, 8)) {
        free(t);
        return NULL;
    }
    return sc->texts[sc->text_count++] = t;
}

static const loaded_file *load_once(fb_script *sc, include_chain *chain, const char *path,
                                    fb_error *err)
{
    for (int i = 0; i < chain->loaded_count; i++)
        if (strcmp(chain->loaded[i]->path, path) == 0)
            return chain->loaded[i];
    struct stat st;
    if (stat(path, &st) != 0) {
        fb_fail(err, "%s: %s", path, strerror(errno));
        return NULL;
    }
    if (S_ISREG(st.st_mode) && (sc->bytes_read += st.st_size) > FB_TEXT_MAX_BYTES) {
        fb_fail(err, "%s: the scene and its includes pass %d MB", path, FB_TEXT_MAX_BYTES >> 20);
        return NULL;
    }
    loaded_file *f = calloc(1, sizeof *f);
    char dir_copy[PATH_MAX];
    snprintf(dir_copy, sizeof dir_copy, "%s", path);
    bool ready =
        f &&
        !array_reserve((void **)&chain->loaded, &chain->loaded_cap, chain->loaded_count,
                       sizeof *chain->loaded, 8) &&
        !array_reserve((void **)&sc->files, &sc->file_cap, sc->file_count, sizeof *sc->files, 8) &&
        (f->text = keep_text(sc)) && (f->path = keep_name(sc, path)) &&
        (f->dir = keep_name(sc, dirname(dir_copy)));
    if (!ready)
        fb_fail(err, "out of memory");
    if (!ready || text_load(path, FB_MAX_LINE, f->text, err)) {
        free(f);
        return NULL;
    }
    f->dev = st.st_dev;
    f->ino = st.st_ino;
    sc->files[sc->file_count++] = (fb_file_id){st.st_dev, st.st_ino};
    return chain->loaded[chain->loaded_count++] = f;
}

static void chain_free(include_chain *chain)
{
    for (int i = 0; i < chain->loaded_count; i++)
        free(chain->loaded[i]);
    free(chain->loaded);
}

void script_init(fb_script *sc)
{
    memset(sc, 0, sizeof *sc);
}

void script_free(fb_script *sc)
{
    for (int i = 0; i < sc->text_count; i++) {
        text_free(sc->texts[i]);
        free(sc->texts[i]);
    }
    for (int i = 0; i < sc->name_count; i++)
        free(sc->names[i]);
    free(sc->texts);
    free(sc->lines);
    free(sc->names);
    free(sc->files);
    script_init(sc);
}

static int push_line(fb_script *sc, const char *text, const char *file, const char *dir,
                     const char *root, int line)
{
    if (array_reserve((void **)&sc->lines, &sc->cap, sc->count, sizeof *sc->lines, 64))
        return -1;
    sc->lines[sc->count++] = (fb_script_line){text, file, dir, line, root};
    return 0;
}

static int add_file(fb_script *sc, const char *path, const char *root, include_chain *chain,
                    fb_error *err);

/* An `include PATH` line: its path word ("" when its grammar does not take the line), or NULL
 * if the line is anything else. */
static const char *include_target(const char *line, fb_words *w)
{
    int bad = 0;
    if (lexer_split(line, w, &bad, NULL) || w->count < 1)
        return NULL;
    const fb_command *cmd = commands_find(w->word[0]);
    if (!cmd || !(cmd->flags & FB_CMD_PLAYS_SCENE))
        return NULL;
    fb_args *a = malloc(sizeof *a);
    fb_error err;
    const char *path = a && commands_parse(w, a, &bad, &err) == 0 ? args_word(a, "PATH") : NULL;
    free(a);
    return path ? path : "";
}

static int add_lines(fb_script *sc, const fb_text *text, const char *file, const char *dir,
                     const char *root, include_chain *chain, fb_error *err)
{
    fb_words *w = malloc(sizeof *w);
    if (!w)
        return fb_fail(err, "out of memory");
    int rc = 0;
    long budget = sc->max_lines > 0 ? sc->max_lines : FB_SCRIPT_MAX_LINES;
    for (int i = 0; rc == 0 && i < text->count; i++) {
        if (cancel_raised(sc->cancel) || ++sc->lines_read > budget) {
            rc = cancel_raised(sc->cancel)
                     ? fb_fail(err, "%s:%d:1: reading the scene was cancelled", file, i + 1)
                     : fb_fail(err,
                               "%s:%d:1: the scene expands to more than %ld lines with its "
                               "includes (--max-lines sets the budget)",
                               file, i + 1, budget);
            if (err)
                err->located = 1; /* the outer include lines would only bury the place */
            break;
        }
        const char *target = include_target(text->lines[i], w);
        if (!target) {
            if (push_line(sc, text->lines[i], file, dir, root, i + 1))
                rc = fb_fail(err, "out of memory");
            continue;
        }
        if (!target[0]) {
            rc = fb_fail(err, "%s:%d:1: include takes one file name", file, i + 1);
            break;
        }
        char path[PATH_MAX];
        scene_find(target, dir, path, sizeof path);
        const char *top = root || !scene_in_shared_dir(path) ? root : ".";
        if (add_file(sc, path, top, chain, err)) {
            if (!err || !err->located)
                fb_error_prefix(err, "%s:%d:9: ", file, i + 1);
            if (err)
                err->located = 1;
            rc = -1;
        }
    }
    free(w);
    return rc;
}

/* `root`: the folder writes are confined to, the top scene file's ("." for a shared scene:
 * scene_path.h; FB_WRITES_NONE for an autosave); NULL makes this file top. */
static int add_file(fb_script *sc, const char *path, const char *root, include_chain *chain,
                    fb_error *err)
{
    const loaded_file *f = load_once(sc, chain, path, err);
    if (!f)
        return -1;
    for (int i = 0; i < chain->depth; i++)
        if (chain->dev[i] == f->dev && chain->ino[i] == f->ino)
            return fb_fail(err, "%s includes itself (an include cycle)", path);
    if (chain->depth > INCLUDE_DEPTH)
        return fb_fail(err, "%s: includes nest deeper than %d", path, INCLUDE_DEPTH);
    chain->dev[chain->depth] = f->dev;
    chain->ino[chain->depth++] = f->ino;
    int rc = add_lines(sc, f->text, f->path, f->dir, root ? root : f->dir, chain, err);
    chain->depth--;
    return rc;
}

int script_add_file(fb_script *sc, const char *path, fb_error *err)
{
    include_chain chain = {.depth = 0};
    char found[PATH_MAX];
    scene_find(path, NULL, found, sizeof found);
    const char *root = scene_in_state_dir(found)    ? FB_WRITES_NONE
                       : scene_in_shared_dir(found) ? "."
                                                    : NULL;
    int rc = add_file(sc, found, root, &chain, err);
    chain_free(&chain);
    return rc;
}

void script_forbid_writes(fb_script *sc)
{
    for (int i = 0; i < sc->count; i++)
        sc->lines[i].write_root = FB_WRITES_NONE;
}

int script_add_text(fb_script *sc, const char *body, const char *name, const char *dir,
                    fb_error *err)
{
    fb_text *text = keep_text(sc);
    if (!text)
        return fb_fail(err, "out of memory");
    if (text_from_string(body, FB_MAX_LINE, text, err)) {
        fb_error_prefix(err, "%s:", name);
        return -1;
    }
    const char *file = keep_name(sc, name), *kept_dir = keep_name(sc, dir);
    include_chain chain = {.depth = 0};
    int rc = file && kept_dir ? add_lines(sc, text, file, kept_dir, NULL, &chain, err)
                              : fb_fail(err, "out of memory");
    chain_free(&chain);
    return rc;
}
