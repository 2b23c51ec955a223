/* The curses-free parts of the workbench's drawing: where the finger figure goes in its pane
 * (checked on poses from the library's own kinematics), and which theme and glyphs a terminal
 * gets. */
#include "helpers.h"

#include "figure_fit.h"
#include "theme_choice.h"

#include "fingerbench/finger.h"

#include <math.h>

static const double DEG = M_PI / 180.0;

/* The box of the four joints of the default finger at angles q (deg), in mm. */
static fb_box pose_box(double q1, double q2, double q3)
{
    fb_config cfg;
    config_defaults(&cfg);
    fb_finger f;
    fb_error err;
    if (finger_build(&cfg, &f, &err))
        fail_msg("finger_build: %s", err.msg);
    const double q[3] = {q1 * DEG, q2 * DEG, q3 * DEG};
    double xy[4][2];
    finger_positions(&f, q, xy);
    fb_box b = box_empty();
    for (int i = 0; i < 4; i++)
        box_add(&b, xy[i][0] * 1e3, xy[i][1] * 1e3);
    return b;
}

/* The 80x24 finger pane: 34 columns, 16 canvas rows, braille (2x4 dots a cell). */
enum { PANE_COLS = 34, PANE_ROWS = 16 };

static void straight_finger_spans_thirty_columns(void **state)
{
    (void)state;
    fb_box b = pose_box(0, 0, 0);
    fb_figure_view v = {0};
    figure_view_fit(&v, &b, PANE_COLS * 2, PANE_ROWS * 4, 1.0);
    int x0 = figure_dot_x(&v, b.x0), x1 = figure_dot_x(&v, b.x1);
    assert_true(x0 >= 0 && x1 < PANE_COLS * 2);
    assert_true(x1 / 2 - x0 / 2 + 1 >= 30);
    /* Centred vertically: a flat box is widened, not drawn at the top edge. */
    int y = figure_dot_y(&v, 0.0);
    assert_true(y > PANE_ROWS * 4 / 4 && y < PANE_ROWS * 4 * 3 / 4);
}

static void full_curl_fills_the_pane(void **state)
{
    (void)state;
    fb_box b = pose_box(90, 110, 90);
    fb_figure_view v = {0};
    figure_view_fit(&v, &b, PANE_COLS * 2, PANE_ROWS * 4, 1.0);
    int w = figure_dot_x(&v, b.x1) - figure_dot_x(&v, b.x0);
    int h = figure_dot_y(&v, b.y0) - figure_dot_y(&v, b.y1);
    /* Zoomed to its own extent: the curl's taller side takes nearly all of the 64 dot rows. */
    assert_true(h >= 56 || w >= 60);
    assert_true(w / 2 >= 12 && h / 4 >= 8);
}

static void ascii_cells_count_x_double(void **state)
{
    (void)state;
    fb_box b = {0.0, -2.0, 10.0, 2.0};
    fb_figure_view v = {0};
    figure_view_fit(&v, &b, 100, 100, 2.0);
    /* 10 mm across and 10 mm down would be 2:1 in cells when the cells are twice as tall. */
    int across = figure_dot_x(&v, 10.0) - figure_dot_x(&v, 0.0);
    int down = figure_dot_y(&v, -2.0) - figure_dot_y(&v, 2.0);
    assert_near((double)across / down, 2.0 * 10.0 / 4.0, 0.1);
}

static void view_is_kept_through_small_moves(void **state)
{
    (void)state;
    fb_box b = pose_box(0, 0, 0);
    fb_figure_view v = {0};
    assert_true(figure_view_follow(&v, &b, 68, 64, 1.0));
    double scale = v.scale;
    fb_box moved = pose_box(2, 2, 2);
    assert_false(figure_view_follow(&v, &moved, 68, 64, 1.0));
    assert_near(v.scale, scale, 0.0);
    /* A full curl is far smaller: the view zooms in on it. */
    fb_box curl = pose_box(90, 110, 90);
    assert_true(figure_view_follow(&v, &curl, 68, 64, 1.0));
    assert_true(v.scale > 1.5 * scale);
    /* A box that leaves the view refits, and so does a new canvas size. */
    fb_box back = pose_box(0, 0, 0);
    assert_true(figure_view_follow(&v, &back, 68, 64, 1.0));
    assert_true(figure_view_follow(&v, &back, 40, 64, 1.0));
}

static void empty_or_point_boxes_stay_finite(void **state)
{
    (void)state;
    fb_box empty = box_empty(), point = box_empty();
    box_add(&point, 3.0, 3.0);
    box_add(&point, NAN, 1.0);
    fb_figure_view v = {0};
    figure_view_fit(&v, &empty, 10, 10, 1.0);
    assert_true(isfinite(v.scale) && v.scale > 0);
    figure_view_fit(&v, &point, 10, 10, 1.0);
    assert_true(isfinite(v.scale) && v.scale > 0);
    assert_int_equal(figure_dot_x(&v, 3.0), 5);
    figure_view_fit(&v, &point, 1, 1, 1.0);
    assert_true(isfinite(v.scale));
}

static void theme_follows_colorfgbg_and_no_color(void **state)
{
    (void)state;
    assert_int_equal(theme_default("0;15", false), THEME_LIGHT);
    assert_int_equal(theme_default("0;default;7", false), THEME_LIGHT);
    assert_int_equal(theme_default("15;0", false), THEME_DARK);
    assert_int_equal(theme_default("default;default", false), THEME_DARK);
    assert_int_equal(theme_default("12;8", false), THEME_DARK);
    assert_int_equal(theme_default("", false), THEME_DARK);
    assert_int_equal(theme_default(NULL, false), THEME_DARK);
    assert_int_equal(theme_default("0;15", true), THEME_MONO);
    assert_int_equal(theme_by_name("light"), THEME_LIGHT);
    assert_int_equal(theme_by_name("mono"), THEME_MONO);
    assert_int_equal(theme_by_name("Light"), -1);
    assert_int_equal(theme_by_name(NULL), -1);
    assert_string_equal(theme_name(THEME_DARK), "dark");
}

static void unicode_only_where_braille_renders(void **state)
{
    (void)state;
    assert_true(theme_unicode_ok("UTF-8", "xterm-256color", false));
    assert_true(theme_unicode_ok("UTF-8", "tmux-256color", false));
    assert_true(theme_unicode_ok("UTF-8", NULL, false));
    assert_false(theme_unicode_ok("UTF-8", "xterm-256color", true));
    assert_false(theme_unicode_ok("ANSI_X3.4-1968", "xterm", false));
    assert_false(theme_unicode_ok("UTF-8", "linux", false));
    assert_false(theme_unicode_ok("UTF-8", "vt100", false));
    assert_false(theme_unicode_ok("UTF-8", "vt220", false));
    assert_false(theme_unicode_ok(NULL, "xterm", false));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(straight_finger_spans_thirty_columns),
        cmocka_unit_test(full_curl_fills_the_pane),
        cmocka_unit_test(ascii_cells_count_x_double),
        cmocka_unit_test(view_is_kept_through_small_moves),
        cmocka_unit_test(empty_or_point_boxes_stay_finite),
        cmocka_unit_test(theme_follows_colorfgbg_and_no_color),
        cmocka_unit_test(unicode_only_where_braille_renders),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
