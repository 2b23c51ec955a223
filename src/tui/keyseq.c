/* Reads escape sequences by their grammar (ESC, '[' or 'O', parameters 0x30-0x3F, intermediates
 * 0x20-0x2F, one final 0x40-0x7E) before looking them up, so that one the table lacks is
 * dropped whole: curses maps only what terminfo lists for $TERM and hands the rest back as
 * keys, and PuTTY's F1 under TERM=xterm (ESC [ 1 1 ~) turned the power knob with its '['. */
#include "keyseq.h"

#include <curses.h> /* the key codes the rest of the workbench reads: macros, no calls */
#include <stdio.h>
#include <string.h>

/* A lone Esc is told from a sequence by the gap after it; once a sequence has begun, its bytes
 * come in one write, and waiting longer only delays a broken one, which is dropped anyway. */
static const int ESC_WAIT_MS = 25;
static const int SEQUENCE_WAIT_MS = 100;

enum stage {
    STAGE_PLAIN, /* a key that is not a sequence: whole */
    STAGE_ESC,   /* ESC, and nothing yet */
    STAGE_ALT,   /* ESC and a byte: Alt+byte, whole */
    STAGE_INTRO, /* ESC [ or ESC O, and nothing yet */
    STAGE_BODY,  /* parameters and intermediates so far */
    STAGE_LINUX, /* ESC [ [: the Linux console's F1..F5, one letter to come */
    STAGE_FINAL, /* a final byte came: whole */
};

/* The sequences known, without their ESC and without a modifier (xterm's CSI 1;5D is "[D"
 * with Ctrl). */
static const struct {
    const char *sequence;
    int code;
} KNOWN[] = {
    /* cursor keys, normal and application mode: every terminal */
    {"[A", KEY_UP},
    {"[B", KEY_DOWN},
    {"[C", KEY_RIGHT},
    {"[D", KEY_LEFT},
    {"OA", KEY_UP},
    {"OB", KEY_DOWN},
    {"OC", KEY_RIGHT},
    {"OD", KEY_LEFT},
    /* Home and End: xterm ([H, OH), PuTTY, the Linux console, screen and tmux ([1~, [4~),
     * rxvt ([7~, [8~) */
    {"[H", KEY_HOME},
    {"OH", KEY_HOME},
    {"[1~", KEY_HOME},
    {"[7~", KEY_HOME},
    {"[F", KEY_END},
    {"OF", KEY_END},
    {"[4~", KEY_END},
    {"[8~", KEY_END},
    {"[2~", KEY_IC},
    {"[3~", KEY_DC},
    {"[5~", KEY_PPAGE},
    {"[6~", KEY_NPAGE},
    {"[Z", KEY_BTAB},
    /* F1..F4: xterm, screen, tmux, vt100 (OP..OS); PuTTY and rxvt ([11~..); the Linux console
     * ([[A..); F5 and on: the VT220 numbers all of them share */
    {"OP", KEY_F(1)},
    {"OQ", KEY_F(2)},
    {"OR", KEY_F(3)},
    {"OS", KEY_F(4)},
    {"[11~", KEY_F(1)},
    {"[12~", KEY_F(2)},
    {"[13~", KEY_F(3)},
    {"[14~", KEY_F(4)},
    {"[15~", KEY_F(5)},
    {"[[A", KEY_F(1)},
    {"[[B", KEY_F(2)},
    {"[[C", KEY_F(3)},
    {"[[D", KEY_F(4)},
    {"[[E", KEY_F(5)},
    {"[17~", KEY_F(6)},
    {"[18~", KEY_F(7)},
    {"[19~", KEY_F(8)},
    {"[20~", KEY_F(9)},
    {"[21~", KEY_F(10)},
    {"[23~", KEY_F(11)},
    {"[24~", KEY_F(12)},
    /* the keypad in application mode (another program left it on, or PuTTY is set so) */
    {"OM", KEY_ENTER},
    {"Oj", '*'},
    {"Ok", '+'},
    {"Ol", ','},
    {"Om", '-'},
    {"On", '.'},
    {"Oo", '/'},
    {"Op", '0'},
    {"Oq", '1'},
    {"Or", '2'},
    {"Os", '3'},
    {"Ot", '4'},
    {"Ou", '5'},
    {"Ov", '6'},
    {"Ow", '7'},
    {"Ox", '8'},
    {"Oy", '9'},
    {"OX", '='},
};

static const fb_keypress UNKNOWN = {FB_KEY_UNKNOWN, 0};

void keyseq_begin(fb_keyseq *s, int first)
{
    memset(s, 0, sizeof *s);
    s->first = first;
    s->stage = first == 27 ? STAGE_ESC : STAGE_PLAIN;
    s->done = s->stage == STAGE_PLAIN;
}

int keyseq_wait_ms(const fb_keyseq *s)
{
    if (s->done)
        return 0;
    return s->stage == STAGE_ESC ? ESC_WAIT_MS : SEQUENCE_WAIT_MS;
}

static void keep(fb_keyseq *s, int byte)
{
    if (s->len < (int)sizeof s->body - 1)
        s->body[s->len] = (char)byte;
    s->len++;
}

static bool after_esc(fb_keyseq *s, int byte)
{
    if (byte == '[' || byte == 'O') {
        s->stage = STAGE_INTRO;
        s->first = byte;
        return true;
    }
    /* ESC ESC: Alt with a sequence (rxvt's Alt+Up is ESC ESC [ A), or Alt+Esc. */
    if (byte == 27 && !s->alt) {
        s->alt = true;
        return true;
    }
    s->done = true;
    if (byte > 255 || s->alt)
        return false; /* a curses code, or a byte after Alt+Esc, is a key of its own */
    s->stage = STAGE_ALT;
    s->first = byte;
    return true;
}

static bool in_sequence(fb_keyseq *s, int byte)
{
    if (s->stage == STAGE_INTRO && s->first == '[' && byte == '[') {
        keep(s, byte);
        s->stage = STAGE_LINUX;
        return true;
    }
    bool final = byte >= 0x40 && byte <= 0x7E;
    bool more = s->stage != STAGE_LINUX && byte >= 0x20 && byte <= 0x3F;
    if (!final && !more) {
        s->done = true; /* not of a sequence: the sequence so far is broken, and unknown */
        return false;
    }
    keep(s, byte);
    s->stage = final ? STAGE_FINAL : STAGE_BODY;
    s->done = final;
    return true;
}

bool keyseq_add(fb_keyseq *s, int byte)
{
    if (s->done)
        return false;
    return s->stage == STAGE_ESC ? after_esc(s, byte) : in_sequence(s, byte);
}

/* xterm's modifier parameter: 1 + Shift 1, Alt 2, Ctrl 4, Meta 8 (read as Alt); -1 if none. */
static int modifiers(const char *digits, int len)
{
    int m = 0;
    for (int i = 0; i < len; i++) {
        if (digits[i] < '0' || digits[i] > '9' || m > 16)
            return -1;
        m = m * 10 + digits[i] - '0';
    }
    if (len == 0 || m < 1 || m > 16)
        return -1;
    m--;
    return (m & 1 ? FB_MOD_SHIFT : 0) | (m & (2 | 8) ? FB_MOD_ALT : 0) | (m & 4 ? FB_MOD_CTRL : 0);
}

/* CSI 1;5D, CSI 5;5~: the sequence without its modifier, and the modifier. */
static fb_keypress look_up(char intro, const char *body, int len)
{
    char final = body[len - 1];
    const char *semi = memchr(body, ';', (size_t)(len - 1));
    int number = semi ? (int)(semi - body) : len - 1, mods = 0;
    if (semi) {
        mods = modifiers(semi + 1, (int)(body + len - 1 - (semi + 1)));
        if (mods < 0)
            return UNKNOWN;
        if (number == 1 && body[0] == '1' && final != '~')
            number = 0; /* CSI 1;5D is CSI D with Ctrl */
    }
    char plain[sizeof((fb_keyseq *)0)->body + 2];
    snprintf(plain, sizeof plain, "%c%.*s%c", intro, number, body, final);
    for (size_t i = 0; i < sizeof KNOWN / sizeof KNOWN[0]; i++)
        if (strcmp(KNOWN[i].sequence, plain) == 0)
            return (fb_keypress){KNOWN[i].code, mods};
    return UNKNOWN;
}

fb_keypress keyseq_key(const fb_keyseq *s)
{
    int alt = s->alt ? FB_MOD_ALT : 0;
    switch (s->stage) {
    case STAGE_PLAIN:
        return (fb_keypress){s->first, 0};
    case STAGE_ESC:
        return (fb_keypress){27, alt};
    case STAGE_ALT:
        return (fb_keypress){s->first, FB_MOD_ALT};
    case STAGE_FINAL:
        if (s->len < (int)sizeof s->body) {
            fb_keypress k = look_up((char)s->first, s->body, s->len);
            if (k.code != FB_KEY_UNKNOWN)
                k.mods |= alt;
            return k;
        }
        return UNKNOWN;
    default:
        return UNKNOWN; /* a sequence that never finished */
    }
}
