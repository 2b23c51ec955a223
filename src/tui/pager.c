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

static int add_line(fb_pager *p, const char *text, size_t len)
{
    if (p->count == MAX_LINES ||
        array_reserve((void **)&p->lines, &p->cap, p->count, sizeof *p->lines, 64))
        return -1;
    char *copy = malloc(len + 1);
    if (!copy)
        return -1;
    memcpy(copy, text, len);
    copy[len] = '\0';
    p->lines[p->count++] = copy;
    return 0;
}

/* Where to cut a line that is wider than `width` bytes: at the last space, or hard. UTF-8
 * continuation bytes are never split from their lead byte. */
static size_t wrap_at(const char *s, size_t len, size_t width)
{
    if (len <= width)
        return len;
    for (size_t i = width; i > width / 2; i--)
        if (s[i] == ' ')
            return i;
    size_t cut = width;
    while (cut > 1 && ((unsigned char)s[cut] & 0xC0) == 0x80)
        cut--;
    return cut;
}

int pager_add(fb_pager *p, const char *text, int width)
{
    size_t room = width > 8 ? (size_t)width : 8;
    for (const char *line = text; line;) {
        const char *nl = strchr(line, '\n');
        size_t len = nl ? (size_t)(nl - line) : strlen(line);
        do {
            size_t cut = wrap_at(line, len, room);
            if (add_line(p, line, cut))
                return -1;
            while (cut < len && line[cut] == ' ')
                cut++;
            line += cut;
            len -= cut;
        } while (len > 0);
        line = nl ? nl + 1 : NULL;
    }
    return 0;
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

fb_pager_action pager_key(fb_pager *p, int key, int page)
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

void pager_draw(const fb_pager *p, void *window)
{
    WINDOW *w = window;
    int rows = getmaxy(w), cols = getmaxx(w), room = rows - 1;
    werase(w);
    for (int row = 0; row < room && p->top + row < p->count; row++)
        mvwaddnstr(w, row, 0, p->lines[p->top + row], cols);
    char bar[160];
    int shown = p->top + room < p->count ? p->top + room : p->count;
    if (p->searching)
        snprintf(bar, sizeof bar, "/%s", p->query);
    else
        snprintf(bar, sizeof bar,
                 " %d-%d of %d%s%s  Spc/PgDn PgUp g G /find  q Esc Enter close  : cmd", p->top + 1,
                 shown, p->count, p->note[0] ? "  " : "", p->note);
    wattron(w, A_REVERSE);
    mvwaddnstr(w, rows - 1, 0, bar, cols);
    whline(w, ' ', cols);
    wattroff(w, A_REVERSE);
    if (p->searching)
        wmove(w, rows - 1, (int)strlen(bar) < cols ? (int)strlen(bar) : cols - 1);
}
