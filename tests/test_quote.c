/* Quoting for the files that are programs: a gnuplot string reads back as the text it quotes
 * and never forms a pipe, a command or a macro; a comment cannot be ended from inside; a saved
 * scene's word splits back into the same word through the project's own lexer. */
#include "helpers.h"

#include "fingerbench/base/quote.h"
#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/words/lexer.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const HOSTILE[] = {
    "x';system 'touch pwned';'.png",
    "<id>pwned;echo 0,0.csv",
    "|touch pwned",
    "''''",
    "'",
    "a\\'b\\",
    "include <../../secret.scad>",
    "system(\"touch pwned\")",
    "\"double\" and 'single'",
    "caf\xC3\xA9 \xE2\x88\x86 \xF0\x9F\x98\x80",
    "#hash; semicolon, comma",
    "",
};

/* gnuplot's reading of a single-quoted string: '' stands for ', nothing else is special. */
static char *gnuplot_unquote(const char *quoted)
{
    size_t n = strlen(quoted);
    assert_true(n >= 2 && quoted[0] == '\'' && quoted[n - 1] == '\'');
    char *out = malloc(n), *o = out;
    for (size_t i = 1; i + 1 < n; i++) {
        if (quoted[i] == '\'') {
            assert_int_equal(quoted[i + 1], '\''); /* a lone ' would end the string */
            i++;
        }
        *o++ = quoted[i];
    }
    *o = '\0';
    return out;
}

static void gnuplot_strings_read_back_as_given(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof HOSTILE / sizeof *HOSTILE; i++) {
        char quoted[256];
        fb_error err;
        assert_int_equal(quote_gnuplot(HOSTILE[i], quoted, sizeof quoted, &err), 0);
        char *back = gnuplot_unquote(quoted);
        assert_string_equal(back, HOSTILE[i]);
        free(back);
    }
}

static void gnuplot_file_names_never_start_a_pipe(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof HOSTILE / sizeof *HOSTILE; i++) {
        char quoted[256], want[256];
        fb_error err;
        assert_int_equal(quote_gnuplot_file(HOSTILE[i], quoted, sizeof quoted, &err), 0);
        char *back = gnuplot_unquote(quoted);
        snprintf(want, sizeof want, "./%s", HOSTILE[i]);
        assert_string_equal(back, want);
        free(back);
    }
    char quoted[64];
    assert_int_equal(quote_gnuplot_file("/tmp/x.png", quoted, sizeof quoted, NULL), 0);
    assert_string_equal(quoted, "'/tmp/x.png'");
}

static void what_gnuplot_cannot_quote_is_refused(void **state)
{
    (void)state;
    static const char *const bad[] = {
        "a`touch pwned`b",
        "@macro",
        "x@y.png",
        "a\nb",
        "a\rb",
        "tab\there",
        "esc\x1B[2J",
        "del\x7F",
        "\xFF\xFE",
        "c1 \xC2\x85",
        "overlong \xC0\xAF",
        "surrogate \xED\xA0\x80",
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        char quoted[64] = "untouched";
        fb_error err;
        assert_int_equal(quote_gnuplot(bad[i], quoted, sizeof quoted, &err), -1);
        assert_int_equal(quote_gnuplot_file(bad[i], quoted, sizeof quoted, &err), -1);
        assert_non_null(strstr(err.msg, "cannot go into a gnuplot script"));
    }
    char small[8];
    fb_error err;
    assert_int_equal(quote_gnuplot("much too long", small, sizeof small, &err), -1);
    assert_non_null(strstr(err.msg, "too long"));
}

static void gnuplot_script_names_are_not_commands(void **state)
{
    (void)state;
    static const char *const bad[] = {"<id>pwned;echo 0,0.gp", "|x.gp", "-e.gp", " <x.gp", ""};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++)
        assert_int_equal(quote_check_gnuplot_script(bad[i], NULL), -1);
    assert_int_equal(quote_check_gnuplot_script("a<b|c-.gp", NULL), 0);
    assert_int_equal(quote_check_gnuplot_script("fig.gp", NULL), 0);
}

static void comments_cannot_be_ended(void **state)
{
    (void)state;
    assert_int_equal(quote_check_comment("nylon-6 caf\xC3\xA9 include <x.scad> */ //", NULL), 0);
    static const char *const bad[] = {"a\ninclude <../secret.scad>", "a\rb", "\xFF", "a\x0B"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        fb_error err;
        assert_int_equal(quote_check_comment(bad[i], &err), -1);
        assert_null(strchr(err.msg, '\n')); /* the message shows it escaped */
    }
}

static void assert_round_trip(const char *word)
{
    char quoted[FB_MAX_LINE];
    assert_int_equal(lexer_quote(word, quoted, sizeof quoted), 0);
    assert_null(strchr(quoted, '\n'));
    fb_words w;
    int column;
    fb_error err;
    assert_int_equal(lexer_split(quoted, &w, &column, &err), 0);
    assert_int_equal(w.count, 1);
    assert_string_equal(w.word[0], word);
}

static void scene_words_split_back_into_themselves(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof HOSTILE / sizeof *HOSTILE; i++)
        assert_round_trip(HOSTILE[i]);
    assert_round_trip("$(touch pwned) `touch pwned` \\\" \\\\ \\$ # ; \t\r");
    /* Random words of every byte but NUL and the newline that ends a line. */
    srand(24);
    for (int k = 0; k < 5000; k++) {
        char word[40];
        int n = rand() % (int)sizeof word;
        for (int i = 0; i < n; i++) {
            word[i] = (char)(1 + rand() % 255);
            if (word[i] == '\n')
                word[i] = '\\';
        }
        word[n] = '\0';
        assert_round_trip(word);
    }
}

static void a_line_break_never_enters_a_word(void **state)
{
    (void)state;
    char quoted[64];
    assert_int_equal(lexer_quote("a\nrun 1e5s", quoted, sizeof quoted), -1);
    fb_words w;
    int column;
    fb_error err;
    assert_int_equal(lexer_split("echo \"a\nsave! x\"", &w, &column, &err), -1);
    assert_int_equal(column, 8);
    assert_non_null(strstr(err.msg, "line break"));
}

static void unprintable_text_is_found(void **state)
{
    (void)state;
    assert_null(str_unprintable("caf\xC3\xA9 \xF0\x9F\x98\x80 \xEF\xBF\xBD"));
    const char *s = "ok\xC3";
    assert_ptr_equal(str_unprintable(s), s + 2);
    s = "a\xF4\x90\x80\x80";
    assert_ptr_equal(str_unprintable(s), s + 1); /* past U+10FFFF */
    s = "ab\xEF\xBF\xBE";
    assert_ptr_equal(str_unprintable(s), s + 2); /* U+FFFE, which XML forbids */
    char shown[64];
    str_printable("b\xFF\xFE\x1B", shown, sizeof shown);
    assert_string_equal(shown, "b\\xFF\\xFE\\x1B");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gnuplot_strings_read_back_as_given),
        cmocka_unit_test(gnuplot_file_names_never_start_a_pipe),
        cmocka_unit_test(what_gnuplot_cannot_quote_is_refused),
        cmocka_unit_test(gnuplot_script_names_are_not_commands),
        cmocka_unit_test(comments_cannot_be_ended),
        cmocka_unit_test(scene_words_split_back_into_themselves),
        cmocka_unit_test(a_line_break_never_enters_a_word),
        cmocka_unit_test(unprintable_text_is_found),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
