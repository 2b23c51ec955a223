/* Commands that read or write files: include, save (save! replaces an existing file) and
 * export. */
#include "cmd_files.h"

#include "figure_export.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/scene_path.h"
#include "fingerbench/lang/spring_export.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int cmd_include(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a scene file", err) || call_end(c, 2, err))
        return -1;
    char path[PATH_MAX];
    scene_find(c->words->word[1], c->dir, path, sizeof path);
    c->bad_word = 1;
    return session_run_file(s, path, err);
}

/* Headless, `load` plays the scene at once; the workbench plays it live (its own handling). */
int cmd_load(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a scene file", err) || call_end(c, 2, err))
        return -1;
    char path[PATH_MAX];
    scene_find(c->words->word[1], c->dir, path, sizeof path);
    c->bad_word = 1;
    if (session_restart(s, err))
        return -1;
    return session_run_file(s, path, err);
}

int cmd_restore(fb_session *s, fb_call *c, fb_error *err)
{
    (void)s;
    return fb_fail(err,
                   "%s: autosaves belong to the workbench; headless, `load FILE` replays "
                   "a scene",
                   c->words->word[0]);
}

/* The workbench carries out `replay` and `rerun` itself: it knows which scene it loaded. */
int cmd_replay(fb_session *s, fb_call *c, fb_error *err)
{
    (void)s;
    if (call_end(c, 1, err))
        return -1;
    return fb_fail(err, "%s: the workbench's (R and r there); headless, `load FILE` plays a scene",
                   c->words->word[0]);
}

typedef struct scene_printer {
    fb_session *session;
    char dir[PATH_MAX]; /* the folder whose heading was printed last */
} scene_printer;

/* One line a scene, under a heading per folder; NAME.scene is shown as the NAME that finds it. */
static void print_scene(void *user, const char *dir, const char *what, const char *file,
                        const char *title)
{
    scene_printer *p = user;
    if (strcmp(p->dir, dir) != 0) {
        snprintf(p->dir, sizeof p->dir, "%s", dir);
        session_printf(p->session, "%s (%s):", what, dir);
    }
    static const char SCENE[] = ".scene";
    size_t n = strlen(file), k = sizeof SCENE - 1;
    int shown = n > k && strcmp(file + n - k, SCENE) == 0 ? (int)(n - k) : (int)n;
    enum { TITLE_WIDTH = 80 - 4 - 22 - 1 };
    int cut = (int)strlen(title);
    if (cut > TITLE_WIDTH) {
        cut = TITLE_WIDTH - 3;
        while (cut > 0 && title[cut] != ' ')
            cut--;
    }
    session_printf(p->session, "    %-22.*s %.*s%s", shown, file, cut, title,
                   title[cut] ? "..." : "");
}

int cmd_help_scenes(fb_session *s, fb_error *err)
{
    fb_scene_dirs dirs;
    scene_dirs(&dirs);
    session_printf(s, "a scene named without its folder (fingerbench NAME, include NAME) is");
    session_printf(s, "looked for in the including scene's folder, then in:");
    for (int i = 0; i < dirs.count; i++)
        session_printf(s, "  %-15s %s", dirs.what[i], dirs.dir[i]);
    if (dirs.count == 1)
        session_printf(s, "(no scene folder is installed: `meson install` puts the shipped scenes "
                          "in one)");
    scene_printer p = {s, ""};
    return scene_list(print_scene, &p, err) < 0 ? -1 : 0;
}

int cmd_save(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a file name", err) || call_end(c, 2, err))
        return -1;
    c->bad_word = 1;
    bool overwrite = strcmp(c->words->word[0], "save!") == 0;
    fb_outpath path;
    int may = session_output_path(s, c, "save", c->words->word[1], &path, err);
    if (may != 0)
        return may < 0 ? -1 : 0;
    if (strcmp(path.path, "-") == 0)
        return fb_fail(err, "save: name a file to write the scene to");
    if (session_save_to(s, &path, overwrite, err))
        return -1;
    session_printf(s, "saved %s", c->words->word[1]);
    return 0;
}

/* `export spring [JOINT] [ascii] FILE`: the file is made in memory, then written atomically. */
static int export_spring_to(fb_session *s, const fb_call *c, int joint, bool ascii,
                            const char *path, const char *exists_hint, fb_error *err)
{
    fb_spring_format format;
    if (spring_format_of(path, ascii, &format, err))
        return -1;
    const fb_config *cfg = session_config(s);
    fb_spring_print print;
    spring_print_from_config(cfg, joint, &print);
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (!mem)
        return fb_fail(err, "export %s: out of memory", path);
    double k = 0.0;
    int rc =
        spring_write(mem, format, &print, cfg->material.name, cfg->material.youngs_pa, &k, err);
    if (fclose(mem) != 0 && !rc)
        rc = fb_fail(err, "export %s: out of memory", path);
    fb_outpath resolved;
    int may = rc ? -1 : session_output_path(s, c, "export", path, &resolved, err);
    if (may == 0 && strcmp(resolved.path, "-") == 0)
        may = fb_fail(err, "export: name a file");
    if (may == 0)
        rc = session_write_bytes_atomically("export", &resolved, text, len, exists_hint, err);
    else
        rc = may < 0 ? -1 : 0;
    free(text);
    if (!rc)
        session_printf(s,
                       "exported joint %d's spring to %s: k = %.4g N m/rad (geometry, t = %.3g mm)",
                       joint + 1, path, k, print.thickness_m * 1e3);
    return rc;
}

int cmd_export(fb_session *s, fb_call *c, fb_error *err)
{
    const fb_words *w = c->words;
    if (call_need(c, 1, "what to export (spring)", err))
        return -1;
    c->bad_word = 1;
    if (strcmp(w->word[1], "plot") == 0 || strcmp(w->word[1], "finger") == 0 ||
        strcmp(w->word[1], "gnuplot") == 0)
        return export_figure(s, c, err);
    if (strcmp(w->word[1], "spring") != 0)
        return fb_fail(err, "export: spring, plot, finger or gnuplot (see `help export`)");
    int joint = 0, at = 2;
    if (w->count > at + 1 && strcmp(w->word[at], "ascii") != 0) {
        c->bad_word = at;
        if (strlen(w->word[at]) != 1 || w->word[at][0] < '1' || w->word[at][0] > '3')
            return fb_fail(err, "export spring: the joint is 1, 2 or 3");
        joint = w->word[at++][0] - '1';
    }
    bool ascii = w->count > at + 1 && strcmp(w->word[at], "ascii") == 0;
    at += ascii;
    if (call_need(c, at, "a file name (.stl or .scad)", err) || call_end(c, at + 1, err))
        return -1;
    c->bad_word = at;
    return export_spring_to(s, c, joint, ascii, w->word[at], export_hint(c), err);
}

void session_set_ghost_sink(fb_session *s, fb_ghost_fn sink, void *user)
{
    s->ghost_sink = sink;
    s->ghost_user = user;
}

/* The label: the one given, checked, else the file's name without its folder and ".csv", shown
 * escaped where it is not printable (a legend and an SVG need valid UTF-8). */
static int ghost_label(fb_call *c, char *out, size_t len, fb_error *err)
{
    if (c->words->count > 2) {
        if (call_label(c, 2, len, err))
            return -1;
        snprintf(out, len, "%s", c->words->word[2]);
        return 0;
    }
    const char *name = strrchr(c->words->word[1], '/');
    name = name ? name + 1 : c->words->word[1];
    char stem[PATH_MAX];
    size_t n = strlen(name);
    snprintf(stem, sizeof stem, "%.*s",
             (int)(n > 4 && strcmp(name + n - 4, ".csv") == 0 ? n - 4 : n), name);
    str_printable(stem, out, len);
    return 0;
}

int cmd_ghost(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a trace file (FILE.csv)", err) || call_end(c, 3, err))
        return -1;
    char path[PATH_MAX], label[FB_LABEL_LEN];
    if (ghost_label(c, label, sizeof label, err))
        return -1;
    session_resolve_path(c, c->words->word[1], path, sizeof path);
    c->bad_word = 1;
    fb_trace trace;
    if (trace_file_read(path, s->cancel, &trace, err)) {
        fb_error_prefix(err, "ghost ");
        return -1;
    }
    session_note_read(s, path);
    session_printf(s, "ghost %s: %ld samples, %g .. %g s%s", label, trace.count, trace.samples[0].t,
                   trace.samples[trace.count - 1].t,
                   s->ghost_sink ? " (P drops it)" : " (shown in the workbench)");
    if (s->ghost_sink)
        s->ghost_sink(s->ghost_user, label, &trace);
    else
        trace_free(&trace);
    return 0;
}
