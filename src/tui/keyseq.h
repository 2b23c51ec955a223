/* keyseq.h - one key press from the terminal's bytes: an escape sequence (CSI, SS3, Alt+key) read
 * whole and named from a table of the sequences terminals send, whatever TERM says. No curses
 * calls.
 */
#ifndef FINGERBENCH_TUI_KEYSEQ_H
#define FINGERBENCH_TUI_KEYSEQ_H

#include <stdbool.h>

/* A sequence the table does not have: dropped whole, never read as keys. */
enum { FB_KEY_UNKNOWN = -1 };

/* The modifiers a key came with (xterm's CSI 1;5D is Ctrl+Left; ESC before a byte is Alt). */
enum { FB_MOD_SHIFT = 1, FB_MOD_ALT = 2, FB_MOD_CTRL = 4 };

typedef struct fb_keypress {
    int code; /* a byte (27: Esc alone), a curses key code (KEY_F(1), KEY_NPAGE ...), or
                 FB_KEY_UNKNOWN */
    int mods; /* FB_MOD_* */
} fb_keypress;

/* A key press being read: where in its sequence the bytes so far are. */
typedef struct fb_keyseq {
    int stage;
    bool done;
    bool alt;      /* ESC ESC: what follows came with Alt */
    int first;     /* a plain key's byte, the byte after ESC, or a sequence's '[' or 'O' */
    char body[16]; /* parameters, intermediates and the final byte of a CSI or SS3 */
    int len;       /* bytes in body; more than it holds: too long to be a key */
} fb_keyseq;

/* Starts a key press with the first byte (or curses code) read. */
void keyseq_begin(fb_keyseq *s, int first);

/* How long to wait for the next byte, in milliseconds; 0 once the key is whole. */
int keyseq_wait_ms(const fb_keyseq *s);

/* The next byte. false: it is not part of this key (it starts the next one), and the key is
 * whole as it stands. */
bool keyseq_add(fb_keyseq *s, int byte);

/* The key the bytes so far make; those of an unfinished sequence are what it is when no more
 * come (a lone ESC is Esc, an unfinished CSI is unknown). */
fb_keypress keyseq_key(const fb_keyseq *s);

#endif
