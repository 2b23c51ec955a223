/* The pager keeps its lines already wrapped to the width they were added at; a resize keeps
 * them as they are (the bar and the page size follow the new window). */
#include "pager.h"

#include "fingerbench/base/array.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_LINES = 20000 };

void pager_clear(fb_pager *p)
{
    for (int i = 0; i < p->count; i++)
        free(p->lines[i]);
    p->count = p->top = 0;
    p->searching = false;
    p->query[0] = p->note[0] = '\0';
    memset(&p->table, 0, sizeof p->table);
}

void pager_free(fb_pager *p)
{
    pager_clear(p);
    free(p->lines);
    memset(p, 0, sizeof *p);
}

bool pager_is_open(const fb_pager *p)
{
    return p->count > 0;
}

/* A line of text[0, len) with `hang` spaces before it. */
static int add_line(fb_pager *p, size_t hang, const char *text, size_t len)
{
    if (p->count == MAX_LINES ||
        array_reserve((void **)&p->lines, &p->cap, p->count, sizeof *p->lines, 64))
        return -1;
    char *copy = malloc(hang + len + 1);
    if (!copy)
        return -1;
    memset(copy, ' ', hang);
    memcpy(copy + hang, text, len);
    copy[hang + len] = '\0';
    p->lines[p->count++] = copy;
    return 0;
}

/* The byte offset of the first `cols` characters of s[0, len) (UTF-8: a character is its lead
 * byte and the continuation bytes after it). */
static size_t bytes_of_cols(const char *s, size_t len, size_t cols)
{
    size_t i = 0;
    for (size_t n = 0; i < len && n < cols; n++)
        do
            i++;
        while (i < len && ((unsigned char)s[i] & 0xC0) == 0x80);
    return i;
}

/* Where to cut a line so that its first `width` characters stay: at the last space in the
 * second half, or hard (never inside a character). */
static size_t wrap_at(const char *s, size_t len, size_t width)
{
    size_t room = bytes_of_cols(s, len, width);
    if (room == len)
        return len;
    for (size_t i = room; i > room / 2; i--)
        if (s[i] == ' ')
            return i;
    return room;
}

/* How far a wrapped line's continuation is indented, so that its first column stands out: to
 * its second column (text after two spaces) when that starts in the left two thirds, else a
 * little past its own indent. */
static size_t hang_of(const char *s, size_t len, size_t width)
{
    size_t lead = 0;
    while (lead < len && s[lead] == ' ')
        lead++;
    for (size_t i = lead + 2; i < len && i <= width * 2 / 3; i++)
        if (s[i] != ' ' && s[i - 1] == ' ' && s[i - 2] == ' ' && i - 2 > lead)
            return i;
    return lead + 4 <= width / 2 ? lead + 4 : lead;
}

int pager_add(fb_pager *p, const char *text, int width)
{
    size_t room = width > 8 ? (size_t)width : 8;
    for (const char *line = text; line;) {
        const char *nl = strchr(line, '\n');
        size_t len = nl ? (size_t)(nl - line) : strlen(line);
        size_t hang = hang_of(line, len, room), indent = 0;
        do {
            size_t cut = wrap_at(line, len, room - indent);
            if (add_line(p, indent, line, cut))
                return -1;
            while (cut < len && line[cut] == ' ')
                cut++;
            line += cut;
            len -= cut;
            indent = hang;
        } while (len > 0);
        line = nl ? nl + 1 : NULL;
    }
    return 0;
}

/* The table's columns: runs of positions between gutters (blank on every line from..to-1, or
 * past its end); beyond the last one the rest is one column. Returns how many. */
static int find_columns(char *const *lines, int from, int to, fb_pager_table *t)
{
    size_t widest = 0;
    for (int i = from; i < to; i++) {
        size_t len = strlen(lines[i]);
        widest = len > widest ? len : widest;
    }
    t->columns = 0;
    bool *blank = malloc(widest + 1);
    if (!blank)
        return 0;
    memset(blank, 1, widest + 1);
    for (int i = from; i < to; i++)
        for (size_t k = 0; lines[i][k]; k++)
            blank[k] = blank[k] && lines[i][k] == ' ';
    for (size_t i = 0; i < widest; i++) {
        bool starts = !blank[i] && (i == 0 || blank[i - 1]);
        if (starts && t->columns < PAGER_MAX_COLUMNS)
            t->columns++;
        if (!blank[i] && t->columns > 0)
            t->end[t->columns - 1] = (int)i + 1;
    }
    free(blank);
    return t->columns;
}

/* Whether column c holds a word (not a number, as a material's name) below the header. */
static bool holds_words(char *const *lines, int from, int to, const fb_pager_table *t, int c)
{
    int left = c ? t->end[c - 1] : 0, right = t->end[c];
    for (int i = from + 1; i < to; i++) {
        int len = (int)strlen(lines[i]), n = (len < right ? len : right) - left;
        char cell[64];
        if (n <= 0 || n >= (int)sizeof cell)
            continue;
        memcpy(cell, lines[i] + left, (size_t)n);
        cell[n] = '\0';
        char *word = cell + strspn(cell, " "), *end;
        word[strcspn(word, " ")] = '\0';
        strtod(word, &end);
        if (*word && *end)
            return true;
    }
    return false;
}

/* A caption is prose: it has a clause or a list in it (": ", "; ", ", "), which no cell of a
 * table (numbers, material and column names) has. */
static bool is_caption(const char *line)
{
    return strstr(line, ": ") || strstr(line, "; ") || strstr(line, ", ");
}

/* Where the table lies among the lines: captions above or below it (what each case ran, how
 * many cases a cancelled sweep did) are left out, as their words would fill its gutters. */
static void table_range(char *const *lines, int count, int *from, int *to, fb_pager_table *t)
{
    enum { MAX_CAPTION_LINES = 3 };
    *from = 0;
    *to = count;
    while (*from < count && *from < MAX_CAPTION_LINES && is_caption(lines[*from]))
        (*from)++;
    while (*to > *from && count - *to < MAX_CAPTION_LINES && is_caption(lines[*to - 1]))
        (*to)--;
    if (*to - *from < 2)
        t->columns = 0;
    else
        find_columns(lines, *from, *to, t);
}

/* Lines from..to-1 as prose, wrapped. */
static int add_prose(fb_pager *p, char *const *lines, int from, int to, int width)
{
    for (int i = from; i < to; i++)
        if (pager_add(p, lines[i], width))
            return -1;
    return 0;
}

/* text's lines, split in a copy (*data, to free). */
static char **split_copy(const char *text, char **data, int *count)
{
    *count = 0;
    *data = strdup(text);
    size_t n = 1;
    for (const char *c = text; *c; c++)
        n += *c == '\n';
    char **lines = *data ? malloc(n * sizeof *lines) : NULL;
    for (char *line = *data; lines && line && *line;) {
        lines[(*count)++] = line;
        line = strchr(line, '\n');
        if (line)
            *line++ = '\0';
    }
    return lines;
}

int pager_add_table(fb_pager *p, const char *text, int width)
{
    char *data = NULL;
    int count = 0, from = 0, to = 0, rc = 0;
    char **lines = split_copy(text, &data, &count);
    fb_pager_table t = {0};
    if (lines)
        table_range(lines, count, &from, &to, &t);
    if (!lines || t.columns < 2) {
        free(lines);
        free(data);
        return pager_add(p, text, width);
    }
    rc = add_prose(p, lines, 0, from, width);
    t.from = p->count;
    t.fixed = 1;
    while (t.fixed + 1 < t.columns && holds_words(lines, from, to, &t, t.fixed))
        t.fixed++;
    t.shift = t.fixed;
    for (int i = from; rc == 0 && i < to; i++)
        rc = add_line(p, 0, lines[i], strlen(lines[i]));
    t.to = p->count;
    p->table = t;
    if (rc == 0)
        rc = add_prose(p, lines, to, count, width);
    free(lines);
    free(data);
    return rc;
}

/* Whether the table is wider than the window, so that it scrolls sideways. */
static bool table_scrolls(const fb_pager *p, int width)
{
    const fb_pager_table *t = &p->table;
    return t->to > t->from && t->end[t->columns - 1] > width;
}

void pager_table_shown(const fb_pager *p, int width, int *last)
{
    const fb_pager_table *t = &p->table;
    if (t->columns < 2) {
        *last = t->columns - 1;
        return;
    }
    int k = t->shift, left = t->end[t->shift - 1];
    while (k + 1 < t->columns && t->end[t->fixed - 1] + t->end[k + 1] - left <= width)
        k++;
    *last = k;
}

/* Left/Right: a column at a time, until the last one is in view. */
static void shift_table(fb_pager *p, int dir, int width)
{
    fb_pager_table *t = &p->table;
    int last;
    if (!table_scrolls(p, width))
        return;
    pager_table_shown(p, width, &last);
    if (dir > 0 && last < t->columns - 1)
        t->shift++;
    else if (dir < 0 && t->shift > t->fixed)
        t->shift--;
}

static void scroll_to(fb_pager *p, int top, int page)
{
    int last = p->count - page;
    p->top = top > last ? last : top;
    if (p->top < 0)
        p->top = 0;
}

/* Finds the query from the line after the top one on, wrapping round to the start. */
static void search(fb_pager *p, int page)
{
    p->note[0] = '\0';
    if (!p->query[0])
        return;
    for (int k = 1; k <= p->count; k++) {
        int i = (p->top + k) % p->count;
        if (strstr(p->lines[i], p->query)) {
            scroll_to(p, i, page);
            if (p->top != i)
                snprintf(p->note, sizeof p->note, "found on line %d", i + 1);
            return;
        }
    }
    snprintf(p->note, sizeof p->note, "not found: %.40s", p->query);
}

static void search_key(fb_pager *p, int key, int page)
{
    size_t len = strlen(p->query);
    if (key == 27) {
        p->searching = false;
    } else if (key == '\r' || key == '\n' || key == KEY_ENTER) {
        p->searching = false;
        search(p, page);
    } else if ((key == 127 || key == 8) && len > 0) {
        p->query[len - 1] = '\0';
    } else if (key >= 32 && key < 256 && key != 127 && len + 1 < sizeof p->query) {
        p->query[len] = (char)key;
        p->query[len + 1] = '\0';
    }
}

fb_pager_action pager_key(fb_pager *p, int key, int page, int width)
{
    if (p->searching) {
        search_key(p, key, page);
        return PAGER_KEPT;
    }
    p->note[0] = '\0';
    switch (key) {
    case 27:
    case 'q':
    case '\r':
    case '\n':
    case KEY_ENTER:
        pager_clear(p);
        return PAGER_CLOSED;
    case ':':
        pager_clear(p);
        return PAGER_COMMAND;
    case ' ':
    case 'f':
    case KEY_NPAGE:
        scroll_to(p, p->top + page, page);
        break;
    case 'b':
    case KEY_PPAGE:
        scroll_to(p, p->top - page, page);
        break;
    case 'j':
    case KEY_DOWN:
        scroll_to(p, p->top + 1, page);
        break;
    case 'k':
    case KEY_UP:
        scroll_to(p, p->top - 1, page);
        break;
    case 'g':
    case KEY_HOME:
        scroll_to(p, 0, page);
        break;
    case 'G':
    case KEY_END:
        scroll_to(p, p->count, page);
        break;
    case KEY_RIGHT:
    case KEY_LEFT:
        shift_table(p, key == KEY_RIGHT ? 1 : -1, width);
        break;
    case '/':
        p->searching = true;
        p->query[0] = '\0';
        break;
    case 'n':
        search(p, page);
        break;
    default:
        snprintf(p->note, sizeof p->note, "q closes");
        break;
    }
    return PAGER_KEPT;
}

/* A row of the table in view: its fixed columns, then the columns from the shift on. */
static void draw_table_row(const fb_pager *p, WINDOW *w, int row, const char *line, int cols)
{
    const fb_pager_table *t = &p->table;
    int len = (int)strlen(line), last;
    pager_table_shown(p, cols, &last);
    int fixed = t->end[t->fixed - 1], first = fixed < len ? fixed : len;
    int from = t->end[t->shift - 1];
    int to = t->end[last] < len ? t->end[last] : len;
    mvwaddnstr(w, row, 0, line, first);
    if (from < to)
        waddnstr(w, line + from, to - from < cols - first ? to - from : cols - first);
}

/* The bar: where the page is, the columns of a wide table, the keys. */
static void format_bar(const fb_pager *p, int room, int cols, char *bar, size_t len)
{
    if (p->searching) {
        snprintf(bar, len, "/%s", p->query);
        return;
    }
    char shown[64] = "";
    if (table_scrolls(p, cols)) {
        int last;
        pager_table_shown(p, cols, &last);
        snprintf(shown, sizeof shown, "  columns %s%d,%d-%d of %d (Left/Right)",
                 p->table.fixed > 1 ? "1-" : "", p->table.fixed, p->table.shift + 1, last + 1,
                 p->table.columns);
    }
    int end = p->top + room < p->count ? p->top + room : p->count;
    snprintf(bar, len, " %d-%d of %d%s%s%s  Spc/PgDn PgUp g G /find  q Esc Enter close  : cmd",
             p->top + 1, end, p->count, shown, p->note[0] ? "  " : "", p->note);
}

void pager_draw(const fb_pager *p, void *window)
{
    WINDOW *w = window;
    int rows = getmaxy(w), cols = getmaxx(w), room = rows - 1;
    bool sideways = table_scrolls(p, cols);
    werase(w);
    for (int row = 0; row < room && p->top + row < p->count; row++) {
        int i = p->top + row;
        if (sideways && i >= p->table.from && i < p->table.to)
            draw_table_row(p, w, row, p->lines[i], cols);
        else
            mvwaddnstr(w, row, 0, p->lines[i], cols);
    }
    char bar[200];
    format_bar(p, room, cols, bar, sizeof bar);
    wattron(w, A_REVERSE);
    mvwaddnstr(w, rows - 1, 0, bar, cols);
    whline(w, ' ', cols);
    wattroff(w, A_REVERSE);
    if (p->searching)
        wmove(w, rows - 1, (int)strlen(bar) < cols ? (int)strlen(bar) : cols - 1);
}
