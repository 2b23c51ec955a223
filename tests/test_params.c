/* The parameter table: every entry is complete, ranges refuse bad values with the range in the
 * message, and a refused set leaves the config untouched. */
#include "helpers.h"

#include "fingerbench/lang/words/params.h"

#include <math.h>
#include <string.h>

static void every_entry_is_described(void **state)
{
    (void)state;
    int n = 0;
    const fb_param *table = params_table(&n);
    assert_true(n > 40);
    fb_config cfg;
    config_defaults(&cfg);
    for (int i = 0; i < n; i++) {
        assert_non_null(table[i].description);
        assert_non_null(table[i].source);
        assert_ptr_equal(params_find(table[i].name), &table[i]);
        if (table[i].kind == FB_PARAM_NUMBER) {
            assert_true(table[i].min_si <= table[i].max_si);
            double v = params_get(&cfg, &table[i]);
            if (!(v >= table[i].min_si && v <= table[i].max_si))
                fail_msg("default of %s = %g is outside its own range", table[i].name, v);
        }
    }
}

static void refuses_non_finite_and_out_of_range(void **state)
{
    (void)state;
    fb_config cfg, before;
    config_defaults(&cfg);
    before = cfg;
    fb_error err;
    const char *names[] = {"thickness", "k1", "l2", "m3", "damping", "rtol"};
    const double bad[] = {NAN, INFINITY, -INFINITY, -1.0, 0.0};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        for (size_t j = 0; j < sizeof bad / sizeof bad[0]; j++) {
            const fb_param *p = params_find(names[i]);
            if (bad[j] == 0.0 && p->min_si <= 0.0)
                continue;
            assert_int_equal(params_set_number(&cfg, p, bad[j], &err), -1);
            assert_non_null(strstr(err.msg, "valid:"));
        }
    assert_memory_equal(&cfg, &before, sizeof cfg);
    assert_int_equal(params_set_number(&cfg, params_find("thickness"), -0.4e-3, &err), -1);
    assert_non_null(strstr(err.msg, "0.05 .. 5 mm"));
    assert_int_equal(params_set_number(&cfg, params_find("l1"), 0.0, &err), -1);
    assert_int_equal(params_set_number(&cfg, params_find("k2"), -1e-3, &err), -1);
}

static void text_values_with_units(void **state)
{
    (void)state;
    fb_config cfg;
    config_defaults(&cfg);
    fb_material_table mats;
    materials_init(&mats);
    fb_error err;
    assert_int_equal(params_set_text(&cfg, params_find("thickness"), "0.6mm", NULL, &mats, &err),
                     0);
    assert_near(cfg.thickness_m[2], 0.6e-3, 1e-18);
    assert_int_equal(params_set_text(&cfg, params_find("k1"), "6.12e-4Nm/deg", NULL, &mats, &err),
                     0);
    assert_near(cfg.stiffness_fixed[0], 6.12e-4 * 180 / M_PI, 1e-15);
    assert_int_equal(cfg.stiffness_source[0], FB_STIFFNESS_FIXED);
    assert_int_equal(params_set_text(&cfg, params_find("phi0"), "-90", "deg", &mats, &err), 0);
    assert_near(cfg.phi0_rad, -M_PI / 2, 1e-15);
    assert_int_equal(params_set_text(&cfg, params_find("gravity"), "off", NULL, &mats, &err), 0);
    assert_false(cfg.gravity_on);
    assert_int_equal(params_set_text(&cfg, params_find("material"), "Nylon", NULL, &mats, &err), 0);
    assert_string_equal(cfg.material.name, "nylon");
    assert_int_equal(params_set_text(&cfg, params_find("material"), "wood", NULL, &mats, &err), -1);
    assert_non_null(strstr(err.msg, "abs, nylon"));
    assert_int_equal(params_set_text(&cfg, params_find("thickness"), "3N", NULL, &mats, &err), -1);
    assert_non_null(strstr(err.msg, "mm"));
    assert_int_equal(params_set_text(&cfg, params_find("model"), "fast", NULL, &mats, &err), -1);
    assert_non_null(strstr(err.msg, "full, paper"));
}

static void derived_entries_follow_their_sources(void **state)
{
    (void)state;
    fb_config cfg;
    config_defaults(&cfg);
    fb_error err;
    assert_int_equal(params_set_number(&cfg, params_find("l1"), 20e-3, &err), 0);
    assert_near(params_get(&cfg, params_find("lc1")), 10e-3, 1e-15);
    assert_int_equal(params_set_number(&cfg, params_find("lc2"), 10e-3, &err), -1);
    config_apply_preset(&cfg, FB_PRESET_PHYSICAL);
    assert_near(params_get(&cfg, params_find("i1")), 5.85e-4 * 12e-3 * 12e-3 / 12, 1e-20);
    assert_int_equal(params_set_number(&cfg, params_find("pitch"), 5e-3, &err), 0);
    assert_near(cfg.spiral[0].outer_radius_m, 22e-3, 1e-15);
    assert_string_equal(params_closest("thicknes"), "thickness");
    assert_string_equal(params_closest("dampin"), "damping");
    assert_null(params_closest("xyzzyq"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_entry_is_described),
        cmocka_unit_test(refuses_non_finite_and_out_of_range),
        cmocka_unit_test(text_values_with_units),
        cmocka_unit_test(derived_entries_follow_their_sources),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
