/* The key-sequence reader (src/tui/keyseq.c), without a terminal: the function keys, Home, End,
 * PgUp and PgDn as xterm, PuTTY, rxvt, the Linux console and screen send them, modifiers,
 * Alt+key, a lone Esc, and sequences the table lacks, each read whole and never split into keys.
 */
#include "helpers.h"

#include "keyseq.h"

#include <curses.h> /* the key codes only */
#include <string.h>

typedef struct read_result {
    fb_keypress key;
    size_t used; /* bytes the key took; the rest start the next one */
} read_result;

/* Reads one key from the bytes as the workbench does; the end of the bytes is a pause. */
static read_result read_one(const char *bytes)
{
    size_t n = strlen(bytes), used = 1;
    fb_keyseq s;
    keyseq_begin(&s, (unsigned char)bytes[0]);
    while (keyseq_wait_ms(&s) > 0 && used < n && keyseq_add(&s, (unsigned char)bytes[used]))
        used++;
    return (read_result){keyseq_key(&s), used};
}

static void assert_reads(const char *bytes, int code, int mods)
{
    read_result r = read_one(bytes);
    if (r.key.code != code || r.key.mods != mods || r.used != strlen(bytes))
        fail_msg("'\\e%s': code %d mods %d, %zu of %zu bytes; wanted code %d mods %d", bytes + 1,
                 r.key.code, r.key.mods, r.used, strlen(bytes), code, mods);
}

static void function_keys_from_every_terminal(void **state)
{
    (void)state;
    /* xterm, screen, tmux, vt100 */
    assert_reads("\033OP", KEY_F(1), 0);
    assert_reads("\033OS", KEY_F(4), 0);
    /* PuTTY and rxvt */
    assert_reads("\033[11~", KEY_F(1), 0);
    assert_reads("\033[14~", KEY_F(4), 0);
    assert_reads("\033[15~", KEY_F(5), 0);
    /* the Linux console */
    assert_reads("\033[[A", KEY_F(1), 0);
    assert_reads("\033[[E", KEY_F(5), 0);
    /* all of them from F6 on */
    const char *f6_on[] = {"\033[17~", "\033[18~", "\033[19~", "\033[20~",
                           "\033[21~", "\033[23~", "\033[24~"};
    for (int i = 0; i < 7; i++)
        assert_reads(f6_on[i], KEY_F(6 + i), 0);
}

static void home_end_and_pages_from_every_terminal(void **state)
{
    (void)state;
    const char *home[] = {"\033[H", "\033OH", "\033[1~", "\033[7~"};
    const char *end[] = {"\033[F", "\033OF", "\033[4~", "\033[8~"};
    for (int i = 0; i < 4; i++) {
        assert_reads(home[i], KEY_HOME, 0);
        assert_reads(end[i], KEY_END, 0);
    }
    assert_reads("\033[5~", KEY_PPAGE, 0);
    assert_reads("\033[6~", KEY_NPAGE, 0);
    assert_reads("\033[3~", KEY_DC, 0);
    assert_reads("\033[A", KEY_UP, 0);
    assert_reads("\033OD", KEY_LEFT, 0);
}

static void modifiers_come_with_the_key(void **state)
{
    (void)state;
    assert_reads("\033[1;5D", KEY_LEFT, FB_MOD_CTRL);
    assert_reads("\033[1;3C", KEY_RIGHT, FB_MOD_ALT);
    assert_reads("\033[1;2P", FB_KEY_UNKNOWN, 0); /* Shift+F1: not F1 */
    assert_reads("\033[5;5~", KEY_PPAGE, FB_MOD_CTRL);
    assert_reads("\033[15;2~", KEY_F(5), FB_MOD_SHIFT);
    assert_reads("\033\033[A", KEY_UP, FB_MOD_ALT); /* rxvt's Alt+Up */
    assert_reads("\033[1;99A", FB_KEY_UNKNOWN, 0);
}

static void alt_key_and_a_lone_esc(void **state)
{
    (void)state;
    assert_reads("\033", 27, 0);
    assert_reads("\033\033", 27, FB_MOD_ALT);
    assert_reads("\033b", 'b', FB_MOD_ALT);
    assert_reads("\033]", ']', FB_MOD_ALT);
    assert_reads("\033\177", 127, FB_MOD_ALT);
    assert_reads("[", '[', 0);
    assert_reads("q", 'q', 0);
    assert_reads("\033OM", KEY_ENTER, 0);
    assert_reads("\033Ok", '+', 0); /* the keypad's + in application mode */
}

static void unknown_sequences_are_read_whole(void **state)
{
    (void)state;
    const char *unknown[] = {
        "\033[99~",
        "\033[?1;2c",
        "\033[200~",
        "\033Oz",
        "\033[11^",
        "\033[2 q",
        "\033[1;2;3A",
        "\033[",
        "\033O",
        "\033[12;3",
        "\033[23$",
        "\033[[",
        "\033[1;2;3;4;5;6;7;8;9;10;11;12A", /* longer than any key */
    };
    for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; i++)
        assert_reads(unknown[i], FB_KEY_UNKNOWN, 0);
}

static void a_byte_outside_the_sequence_starts_the_next_key(void **state)
{
    (void)state;
    read_result r = read_one("\033[1\033[6~");
    assert_int_equal(r.key.code, FB_KEY_UNKNOWN);
    assert_int_equal(r.used, 3);
    r = read_one("\033\033\033");
    assert_int_equal(r.key.code, 27);
    assert_int_equal(r.key.mods, FB_MOD_ALT);
    assert_int_equal(r.used, 2);
    r = read_one("\033\033x");
    assert_int_equal(r.used, 2);
    r = read_one("\033[[A]");
    assert_int_equal(r.key.code, KEY_F(1));
    assert_int_equal(r.used, 4);
    fb_keyseq s;
    keyseq_begin(&s, 27);
    assert_false(keyseq_add(&s, KEY_RESIZE)); /* a curses code after ESC: Esc, then it */
    assert_int_equal(keyseq_key(&s).code, 27);
}

static void waits_are_short_for_esc_and_none_once_whole(void **state)
{
    (void)state;
    fb_keyseq s;
    keyseq_begin(&s, 'q');
    assert_int_equal(keyseq_wait_ms(&s), 0);
    keyseq_begin(&s, 27);
    int esc_wait = keyseq_wait_ms(&s);
    assert_true(esc_wait > 0 && esc_wait <= 50);
    assert_true(keyseq_add(&s, '['));
    assert_true(keyseq_wait_ms(&s) > 0);
    assert_true(keyseq_add(&s, 'A'));
    assert_int_equal(keyseq_wait_ms(&s), 0);
    assert_false(keyseq_add(&s, 'x'));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(function_keys_from_every_terminal),
        cmocka_unit_test(home_end_and_pages_from_every_terminal),
        cmocka_unit_test(modifiers_come_with_the_key),
        cmocka_unit_test(alt_key_and_a_lone_esc),
        cmocka_unit_test(unknown_sequences_are_read_whole),
        cmocka_unit_test(a_byte_outside_the_sequence_starts_the_next_key),
        cmocka_unit_test(waits_are_short_for_esc_and_none_once_whole),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
