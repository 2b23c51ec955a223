/* readline keeps global state and its hooks take no user pointer, so this module keeps the
 * one command line of the process in a file-static struct. All calls come from the UI thread. */
#include "cmdline.h"

#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/interpreter/grammar.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/model/materials.h"

#include <curses.h>
#include <fcntl.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <wchar.h>

enum { LISTING_LEN = 1024, HISTORY_KEPT = 1000 };

static struct {
    WINDOW *window;
    bool active;
    int pending_key;
    bool key_waiting;
    fb_line_fn on_line;
    void *user;
    char history_path[1024];
    char materials[FB_MATERIAL_NAMES_LEN];
    fb_candidates candidates; /* for the word being completed, from the command table */
    int candidate_next;
    char listing[LISTING_LEN];
    char problem[1200]; /* a history write that failed, for the message line */
    bool history_failed;
} cl;

static int read_key(FILE *unused)
{
    (void)unused;
    cl.key_waiting = false;
    return cl.pending_key;
}

static int key_waiting(void)
{
    return cl.key_waiting;
}

static void no_terminal_prep(int meta)
{
    (void)meta;
}

static void no_terminal_deprep(void) {}

/* One pass over the line: the display column of the cursor (rl_point is a byte offset) and the
 * first byte at or past column `shift`. Linear, so a 10 000-byte paste stays cheap. */
typedef struct line_columns {
    int cursor;       /* column of rl_point */
    int shift_byte;   /* first byte whose column is >= shift */
    int shift_column; /* that byte's column */
} line_columns;

static int char_width(const char *s, int left, mbstate_t *st, int *bytes)
{
    wchar_t wc;
    size_t n = mbrtowc(&wc, s, (size_t)left, st);
    if (n == (size_t)-1 || n == (size_t)-2 || n == 0) {
        memset(st, 0, sizeof *st);
        *bytes = 1;
        return 1; /* an invalid byte shows as one column */
    }
    *bytes = (int)n;
    int w = wcwidth(wc);
    return w > 0 ? w : 0;
}

static int text_columns(const char *s)
{
    mbstate_t st;
    memset(&st, 0, sizeof st);
    int cols = 0, len = (int)strlen(s), step = 1;
    for (int i = 0; i < len; i += step)
        cols += char_width(s + i, len - i, &st, &step);
    return cols;
}

static line_columns measure_line(const char *s, int point, int room)
{
    mbstate_t st;
    memset(&st, 0, sizeof st);
    int len = (int)strlen(s), col = 0, step = 1;
    line_columns lc = {0, len, 0};
    for (int i = 0; i < len; i += step) {
        if (i == point)
            lc.cursor = col;
        col += char_width(s + i, len - i, &st, &step);
    }
    if (point >= len)
        lc.cursor = col;
    int shift = lc.cursor > room ? lc.cursor - room : 0;
    memset(&st, 0, sizeof st);
    col = 0;
    for (int i = 0; i <= len; i += step) {
        if (col >= shift || i == len) {
            lc.shift_byte = i;
            lc.shift_column = col;
            break;
        }
        col += char_width(s + i, len - i, &st, &step);
    }
    return lc;
}

static void redisplay(void)
{
    if (!cl.window || !cl.active)
        return;
    int width = getmaxx(cl.window);
    const char *prompt = rl_display_prompt ? rl_display_prompt : "";
    int prompt_cols = text_columns(prompt);
    line_columns lc = measure_line(rl_line_buffer, rl_point, width - prompt_cols - 1);
    werase(cl.window);
    mvwaddstr(cl.window, 0, 0, prompt);
    waddnstr(cl.window, rl_line_buffer + lc.shift_byte, -1);
    wmove(cl.window, 0, prompt_cols + lc.cursor - lc.shift_column);
    wnoutrefresh(cl.window);
}

/* Each line is appended as it is typed, so two workbenches on one account both keep theirs
 * and a killed session loses nothing. A failure is said once. */
static void keep_in_history(const char *line)
{
    add_history(line);
    if (!cl.history_path[0])
        return;
    int rc = append_history(1, cl.history_path);
    if (rc != 0 && !cl.history_failed)
        snprintf(cl.problem, sizeof cl.problem, "history not kept: %s: %s", cl.history_path,
                 strerror(rc));
    cl.history_failed = rc != 0;
}

static void line_done(char *line)
{
    if (line && *line)
        keep_in_history(line);
    cl.active = false;
    curs_set(0);
    if (cl.window) {
        werase(cl.window);
        wnoutrefresh(cl.window);
    }
    if (line && cl.on_line)
        cl.on_line(cl.user, line);
    free(line);
}

static void list_matches(char **matches, int count, int longest)
{
    (void)longest;
    size_t used = 0;
    cl.listing[0] = '\0';
    for (int i = 1; i <= count && used + 2 < LISTING_LEN; i++)
        used += (size_t)snprintf(cl.listing + used, LISTING_LEN - used, "%s%s", i > 1 ? "  " : "",
                                 matches[i]);
    rl_forced_update_display();
}

static char *next_candidate(const char *text, int state)
{
    if (state == 0)
        cl.candidate_next = 0;
    size_t len = strlen(text);
    while (cl.candidate_next < cl.candidates.count) {
        const char *c = cl.candidates.word[cl.candidate_next++];
        if (strncmp(c, text, len) == 0)
            return strdup(c);
    }
    return NULL;
}

static char **complete(const char *text, int start, int end)
{
    (void)end;
    char before[FB_MAX_LINE];
    snprintf(before, sizeof before, "%.*s", start, rl_line_buffer);
    fb_words *w = malloc(sizeof *w);
    int bad = 0;
    cl.candidates.count = 0;
    cl.candidates.paths = false;
    rl_attempted_completion_over = 1;
    if (w && lexer_split(before, w, &bad, NULL) == 0)
        grammar_candidates(commands_book(), w, w->count, cl.materials, &cl.candidates);
    free(w);
    if (cl.candidates.paths)
        return rl_completion_matches(text, rl_filename_completion_function);
    return rl_completion_matches(text, next_candidate);
}

/* Named keys and the sequences readline expects for them (bound in cmdline_init, whatever
 * TERM's terminfo says); a key with Ctrl or Alt moves by words. */
static const struct {
    int key;
    bool modified;
    const char *sequence;
} KEY_SEQUENCES[] = {
    {KEY_LEFT, false, "\033[D"},    {KEY_RIGHT, false, "\033[C"}, {KEY_UP, false, "\033[A"},
    {KEY_DOWN, false, "\033[B"},    {KEY_HOME, false, "\033[H"},  {KEY_END, false, "\033[F"},
    {KEY_DC, false, "\033[3~"},     {KEY_ENTER, false, "\r"},     {KEY_LEFT, true, "\033[1;5D"},
    {KEY_RIGHT, true, "\033[1;5C"},
};

/* Ours for when readline's own set (from terminfo) lacks them: Delete is missing under vt100. */
static void bind_fed_sequences(void)
{
    Keymap maps[] = {emacs_standard_keymap, vi_insertion_keymap};
    for (size_t i = 0; i < sizeof maps / sizeof maps[0]; i++) {
        rl_bind_keyseq_if_unbound_in_map("\033[3~", rl_delete, maps[i]);
        rl_bind_keyseq_if_unbound_in_map("\033[1;5D", rl_backward_word, maps[i]);
        rl_bind_keyseq_if_unbound_in_map("\033[1;5C", rl_forward_word, maps[i]);
    }
}

void cmdline_init(const char *history_path, fb_line_fn on_line, void *user)
{
    memset(&cl, 0, sizeof cl);
    cl.on_line = on_line;
    cl.user = user;
    if (history_path)
        snprintf(cl.history_path, sizeof cl.history_path, "%s", history_path);
    /* readline must not touch the terminal, signals or LINES/COLUMNS: curses owns them. */
    rl_catch_signals = 0;
    rl_catch_sigwinch = 0;
    rl_change_environment = 0;
    rl_prep_term_function = no_terminal_prep;
    rl_deprep_term_function = no_terminal_deprep;
    rl_getc_function = read_key;
    rl_input_available_hook = key_waiting;
    rl_redisplay_function = redisplay;
    rl_attempted_completion_function = complete;
    rl_completion_display_matches_hook = list_matches;
    rl_readline_name = "fingerbench";
    rl_outstream = NULL;
    using_history();
    stifle_history(HISTORY_KEPT);
    if (cl.history_path[0]) {
        read_history(cl.history_path);
        /* append_history needs the file to exist. */
        int fd = open(cl.history_path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0600);
        if (fd >= 0)
            close(fd);
    }
    rl_callback_handler_install(":", line_done);
    bind_fed_sequences();
}

void cmdline_finish(void)
{
    rl_callback_handler_remove();
    if (cl.history_path[0] && !cl.history_failed)
        history_truncate_file(cl.history_path, HISTORY_KEPT);
}

const char *cmdline_take_problem(void)
{
    static char taken[sizeof cl.problem];
    snprintf(taken, sizeof taken, "%s", cl.problem);
    cl.problem[0] = '\0';
    return taken;
}

void cmdline_set_window(void *window)
{
    cl.window = window;
}

void cmdline_begin(void)
{
    cl.active = true;
    rl_replace_line("", 0);
    rl_point = rl_end = 0;
    curs_set(1);
    redisplay();
}

void cmdline_cancel(void)
{
    rl_callback_sigcleanup();
    rl_replace_line("", 0);
    rl_point = rl_end = 0;
    cl.active = false;
    curs_set(0);
    if (cl.window) {
        werase(cl.window);
        wnoutrefresh(cl.window);
    }
}

bool cmdline_active(void)
{
    return cl.active;
}

static void give(int byte)
{
    cl.pending_key = byte;
    cl.key_waiting = true;
    rl_callback_read_char();
}

static void give_sequence(const char *seq)
{
    for (; *seq && cl.active; seq++)
        give((unsigned char)*seq);
}

bool cmdline_feed(fb_keypress press)
{
    bool modified = press.mods & (FB_MOD_CTRL | FB_MOD_ALT);
    for (size_t i = 0; i < sizeof KEY_SEQUENCES / sizeof KEY_SEQUENCES[0]; i++)
        if (KEY_SEQUENCES[i].key == press.code && KEY_SEQUENCES[i].modified == modified) {
            give_sequence(KEY_SEQUENCES[i].sequence);
            return cl.active;
        }
    if (press.code < 0 || press.code > 255)
        return cl.active; /* a key readline has no use for (F1, PgDn), or an unknown sequence */
    if (press.mods & FB_MOD_ALT)
        give(27); /* Alt+key is ESC and the key, as readline's meta bindings expect */
    if (cl.active)
        give(press.code);
    return cl.active;
}

void cmdline_redraw(void)
{
    redisplay();
}

void cmdline_set_materials(const char *names)
{
    snprintf(cl.materials, sizeof cl.materials, "%s", names);
}

const char *cmdline_take_listing(void)
{
    static char taken[LISTING_LEN];
    snprintf(taken, sizeof taken, "%s", cl.listing);
    cl.listing[0] = '\0';
    return taken;
}
