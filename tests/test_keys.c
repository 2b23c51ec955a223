/* The workbench's key table (src/tui/keys.c), without curses: every key found by its row, help
 * and an action for each, its words (key_text.c) named once and in order, the key bar at every
 * width, the help lines, the README's Markdown, and the knobs: their commands, their range ends,
 * and the status parts they keep. */
#include "helpers.h"

#include "keys.h"

#include "fingerbench/model/config.h"

#include <curses.h> /* the key codes only */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static fb_status abs_at_rest(void)
{
    fb_status st;
    memset(&st, 0, sizeof st);
    config_defaults(&st.cfg);
    snprintf(st.materials, sizeof st.materials, "abs, nylon, tpu");
    st.power_mode = true;
    st.now.power = 3.4;
    return st;
}

static void every_code_finds_its_own_row(void **state)
{
    (void)state;
    int n = 0;
    const fb_key *table = keys_table(&n);
    assert_true(n >= 15);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 4 && table[i].codes[j]; j++)
            assert_ptr_equal(keys_find(table[i].codes[j]), &table[i]);
    assert_null(keys_find('x'));
    assert_ptr_equal(keys_find('='), keys_find('+'));
}

static bool has_code(const fb_key *k, int code)
{
    for (int j = 0; j < 4 && k->codes[j]; j++)
        if (k->codes[j] == code)
            return true;
    return false;
}

static void every_key_has_help_and_something_to_do(void **state)
{
    (void)state;
    int n = 0;
    const fb_key *table = keys_table(&n);
    for (int i = 0; i < n; i++) {
        const fb_key *k = &table[i];
        assert_true(k->action >= FB_ACT_NONE && k->action < FB_ACT_COUNT);
        const fb_key_text *words = key_text(k->text);
        if (words) {
            assert_non_null(words->label);
            assert_non_null(words->note);
            /* one pager line at 80 columns, and nothing that breaks a Markdown table */
            assert_true(13 + strlen(words->note) <= 80);
            assert_null(strchr(words->note, '|'));
            assert_null(strchr(words->label, '|'));
        }
        assert_true(k->codes[0] || k->action == FB_ACT_NONE);
        assert_true(k->codes[0] || words);
        assert_true(k->action != FB_ACT_SEND || k->command);
        assert_true(k->action != FB_ACT_KNOB || (k->knob && k->sets[0].size));
        assert_true(!k->down || has_code(k, k->down));
        assert_true(!k->over_pager || has_code(k, k->over_pager));
        assert_true(!k->bar_wide || k->bar_narrow);
    }
}

/* The help and --keys list the words in their own order: the table's rows name each once, in it. */
static void the_rows_name_every_key_text_once_in_order(void **state)
{
    (void)state;
    int n = 0, next = KT_NONE + 1;
    const fb_key *table = keys_table(&n);
    for (int i = 0; i < n; i++)
        if (table[i].text != KT_NONE)
            assert_int_equal(table[i].text, next++);
    assert_int_equal(next, KT_COUNT);
    assert_null(key_text(KT_NONE));
    assert_null(key_text(KT_COUNT));
}

static void the_pager_takes_every_key_but_f10_and_a_resize(void **state)
{
    (void)state;
    assert_false(keys_over_pager(keys_find('q'), 'q'));
    assert_true(keys_over_pager(keys_find(KEY_F(10)), KEY_F(10)));
    assert_true(keys_over_pager(keys_find(KEY_RESIZE), KEY_RESIZE));
    assert_false(keys_over_pager(keys_find('m'), 'm'));
    assert_false(keys_over_pager(NULL, 'x'));
}

/* The bar as checked in tmux at 80x24 and 200x60: r and R both on it, saying which is which
 * (the speed keys give way first). */
static void the_bar_fits_and_keeps_quit_command_and_help(void **state)
{
    (void)state;
    assert_string_equal(
        keys_bar(80),
        "q quit spc pause m mat +- thk ][ pwr Tab plot p pin r rerun R orig : cmd ? help");
    assert_string_equal(keys_bar(200), "q quit  spc pause  m material  +/- thickness  ]/[ power  "
                                       ">/< speed  Tab plot  p pin  r rerun (yours)  R as written  "
                                       ": command  ? help");
    assert_string_equal(keys_bar(100), "q quit spc pause m mat +- thk ][ pwr >< spd Tab plot p pin "
                                       "r rerun R orig : cmd ? help");
    for (int width = 40; width <= 240; width++) {
        const char *bar = keys_bar(width);
        assert_true((int)strlen(bar) <= width);
        assert_non_null(strstr(bar, "q quit"));
        assert_non_null(strstr(bar, ": c"));
        assert_non_null(strstr(bar, "? help"));
    }
}

static void help_has_a_line_for_every_key(void **state)
{
    (void)state;
    char text[4096], line[128];
    int len = keys_help_text(text, sizeof text);
    assert_int_equal(len, (int)strlen(text));
    char small[16];
    assert_int_equal(keys_help_text(small, sizeof small), len); /* as snprintf */
    assert_true(text[len - 1] != '\n');
    int n = 0;
    const fb_key *table = keys_table(&n);
    for (int i = 0; i < n; i++) {
        const fb_key_text *words = key_text(table[i].text);
        if (!words)
            continue;
        snprintf(line, sizeof line, "\n  %-10s %s\n", words->label, words->note);
        assert_non_null(strstr(text, line));
    }
    for (char *p = text, *end; *p; p = *end ? end + 1 : end) {
        end = strchr(p, '\n');
        end = end ? end : p + strlen(p);
        assert_true(end - p <= 80);
    }
}

static void markdown_marks_one_character_keys_as_code(void **state)
{
    (void)state;
    char *out = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&out, &size);
    keys_print_markdown(f);
    fclose(f);
    assert_true(strncmp(out, "| key | does |\n|---|---|\n", 25) == 0);
    assert_non_null(strstr(out, "\n| `q`, F10 | quit "));
    assert_non_null(strstr(out, "\n| space | pause / resume |\n"));
    assert_non_null(strstr(out, "\n| `+` / `-` | spring thickness"));
    assert_non_null(strstr(out, "\n| `?`, `h`, F1 | "));
    assert_non_null(strstr(out, "\n| Ctrl-L | repaint the whole screen |\n"));
    int rows = 0, n = 0;
    const fb_key *table = keys_table(&n);
    for (int i = 0; i < n; i++)
        rows += key_text(table[i].text) != NULL;
    int lines = 0;
    for (const char *p = out; *p; p++)
        lines += *p == '\n';
    assert_int_equal(lines, rows + 2);
    free(out);
}

/* The command a key sends from st (updated as the loop would), and its note. */
static void press(int code, fb_status *st, char *cmd, char *note)
{
    const fb_key *k = keys_find(code);
    assert_non_null(k);
    keys_command(k, keys_direction(k, code), st, cmd, 128, note, 160);
}

static void knobs_step_and_stop_at_range_ends(void **state)
{
    (void)state;
    char cmd[128], note[160];
    fb_status st = abs_at_rest();
    press('+', &st, cmd, note);
    assert_string_equal(cmd, "thickness 0.45mm");
    press('=', &st, cmd, note);
    assert_string_equal(cmd, "thickness 0.5mm");
    press('-', &st, cmd, note);
    assert_string_equal(cmd, "thickness 0.45mm");
    assert_near(st.cfg.thickness_m[2], 0.45e-3, 1e-12);
    for (int i = 0; i < 200 && !note[0]; i++)
        press('+', &st, cmd, note);
    assert_string_equal(cmd, "");
    assert_non_null(strstr(note, "thickness stays at 5 mm: the range is 0.05 .. 5 mm"));
    assert_true(st.cfg.thickness_m[0] == 5e-3); /* the knob's range (knob.h) holds its ends */
    press(']', &st, cmd, note);
    assert_string_equal(cmd, "power 3.5W/cm");
    assert_string_equal(note, "");
    st.now.power = 0.0;
    press('[', &st, cmd, note);
    assert_string_equal(cmd, "");
    assert_string_equal(note, "power stays at 0 W/cm: the range is 0 .. 50 W/cm");
    st.power_mode = false;
    press(']', &st, cmd, note);
    assert_string_equal(cmd, "force 0.1N");
    st.now.control_on = true;
    st.now.target = 10.0;
    press(']', &st, cmd, note);
    assert_string_equal(cmd, "control target 11deg");
    press('m', &st, cmd, note);
    assert_string_equal(cmd, "material nylon");
    press('m', &st, cmd, note);
    press('m', &st, cmd, note);
    assert_string_equal(cmd, "material abs");
    press('r', &st, cmd, note);
    assert_string_equal(cmd, ""); /* r and R are commands the UI carries out, not the loop */
    assert_string_equal(keys_find('r')->command, "rerun");
    assert_string_equal(keys_find('R')->command, "replay");
    press('q', &st, cmd, note);
    assert_string_equal(cmd, "");
}

/* What a knob changes in the status is exactly what keys_keep_knobs carries over: a status
 * from the loop that is older than the queued knob commands cannot undo a press. */
static void knobs_keep_every_part_they_set(void **state)
{
    (void)state;
    int n = 0;
    const fb_key *table = keys_table(&n);
    for (int control = 0; control < 2; control++)
        for (int power = 0; power < 2; power++)
            for (int i = 0; i < n; i++)
                for (int j = 0; j < 4 && table[i].codes[j]; j++) {
                    if (table[i].action != FB_ACT_KNOB)
                        continue;
                    fb_status before = abs_at_rest(), ours, fresh, stale;
                    before.now.control_on = control;
                    before.power_mode = power;
                    before.now.force = 2.0;
                    ours = before;
                    char cmd[128], note[160];
                    press(table[i].codes[j], &ours, cmd, note);
                    assert_true(cmd[0]);
                    memset(&stale, 0x5a, sizeof stale);
                    memcpy(&fresh, &stale, sizeof fresh);
                    keys_keep_knobs(&fresh, &ours);
                    const unsigned char *b = (const void *)&before, *o = (const void *)&ours,
                                        *f = (const void *)&fresh;
                    for (size_t at = 0; at < sizeof before; at++)
                        if (b[at] != o[at] && f[at] != o[at])
                            fail_msg("%s: byte %zu of fb_status is set but not kept",
                                     key_text(table[i].text)->label, at);
                }
}

static void speed_doubles_and_halves_within_its_range(void **state)
{
    (void)state;
    const fb_key *k = keys_find('<');
    assert_ptr_equal(k, keys_find('>'));
    assert_int_equal(keys_direction(k, '<'), -1);
    assert_int_equal(keys_direction(k, '>'), 1);
    assert_near(keys_next_speed(1, 1.0), 2.0, 0);
    assert_near(keys_next_speed(-1, 1.0), 0.5, 0);
    assert_near(keys_next_speed(1, 64.0), 64.0, 0);
    assert_near(keys_next_speed(-1, 0.25), 0.25, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_code_finds_its_own_row),
        cmocka_unit_test(every_key_has_help_and_something_to_do),
        cmocka_unit_test(the_rows_name_every_key_text_once_in_order),
        cmocka_unit_test(the_pager_takes_every_key_but_f10_and_a_resize),
        cmocka_unit_test(the_bar_fits_and_keeps_quit_command_and_help),
        cmocka_unit_test(help_has_a_line_for_every_key),
        cmocka_unit_test(markdown_marks_one_character_keys_as_code),
        cmocka_unit_test(knobs_step_and_stop_at_range_ends),
        cmocka_unit_test(knobs_keep_every_part_they_set),
        cmocka_unit_test(speed_doubles_and_halves_within_its_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
