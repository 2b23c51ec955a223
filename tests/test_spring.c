/* The spiral spring of README, The model: Springs: length, Table 3, the two conventions. */
#include "helpers.h"

#include "fingerbench/model/materials.h"
#include "fingerbench/model/spring.h"

#include <math.h>
#include <string.h>

static const fb_spiral FIG1 = {7e-3, 19e-3, 3.0, 5e-3};

static void fig1_length_by_quadrature_and_closed_form(void **state)
{
    (void)state;
    double quad = 0.0;
    fb_error err;
    assert_int_equal(spiral_length_quadrature(&FIG1, &quad, &err), 0);
    double closed = spiral_length_closed_form(&FIG1);
    assert_near(quad * 1e3, 245.36, 0.005);
    assert_true(fabs(quad - closed) / closed < 1e-9);
}

static void bad_spiral_is_refused(void **state)
{
    (void)state;
    fb_spiral bad = {7e-3, 5e-3, 3.0, 5e-3};
    double len;
    fb_error err;
    assert_int_equal(spiral_length_quadrature(&bad, &len, &err), -1);
}

/* Rounds to the three significant digits Table 3 prints. */
static double three_digits(double v)
{
    double scale = pow(10.0, floor(log10(fabs(v))) - 2.0);
    return round(v / scale) * scale;
}

static void table3_abs_to_three_digits(void **state)
{
    (void)state;
    const double t[3] = {0.4e-3, 0.6e-3, 0.8e-3};
    const double printed[3] = {1.71e-4, 8.68e-4, 2.74e-3};
    for (int i = 0; i < 3; i++) {
        double per_deg = spring_stiffness_paper(1.607e9, t[i]) * M_PI / 180.0;
        assert_near(three_digits(per_deg), printed[i], printed[i] * 1e-9);
    }
}

static void table3_nylon_within_tolerance(void **state)
{
    (void)state;
    const double t[3] = {0.4e-3, 0.6e-3, 0.8e-3};
    const double printed[3] = {8.55e-5, 4.34e-4, 1.37e-3};
    fb_material_table table;
    materials_init(&table);
    double e_quoted = materials_find(&table, "nylon")->youngs_pa;
    for (int i = 0; i < 3; i++) {
        double quoted = spring_stiffness_paper(e_quoted, t[i]) * M_PI / 180.0;
        assert_true(fabs(quoted - printed[i]) / printed[i] < 0.015);
        /* The paper's slip: the rows follow E = 0.80 GPa rather than the quoted 0.793 GPa. They do
         * so only to 0.5 % (8.53e-5, 4.32e-4, 1.37e-3 against the printed row): closer, not
         * exact. */
        double at_080 = spring_stiffness_paper(0.80e9, t[i]) * M_PI / 180.0;
        assert_true(fabs(at_080 - printed[i]) / printed[i] < 0.005);
        assert_true(fabs(at_080 - printed[i]) < fabs(quoted - printed[i]));
    }
}

static void eq5_as_printed_is_180_times_smaller(void **state)
{
    (void)state;
    double t = 0.4e-3;
    double printed = spring_stiffness_strip(1.607e9, t, t, 20e-3 * M_PI) * M_PI / 180.0;
    double table = spring_stiffness_paper(1.607e9, t) * M_PI / 180.0;
    assert_near(table / printed, 180.0, 1e-9);
}

static void geometry_convention_uses_spiral_length(void **state)
{
    (void)state;
    double k = 0.0, len = 0.0;
    fb_error err;
    assert_int_equal(spring_stiffness_geometry(1.607e9, 1.6e-3, &FIG1, &k, &err), 0);
    assert_int_equal(spiral_length_quadrature(&FIG1, &len, &err), 0);
    assert_near(k, 1.607e9 * 5e-3 * pow(1.6e-3, 3) / (12.0 * len), 1e-15);
    assert_string_equal(spring_source_name(FB_STIFFNESS_GEOMETRY), "geometry");
}

static void materials_table_and_user_materials(void **state)
{
    (void)state;
    fb_material_table table;
    materials_init(&table);
    assert_non_null(materials_find(&table, "ABS"));
    assert_non_null(materials_find(&table, "tpu"));
    assert_non_null(strstr(materials_find(&table, "pla")->source, "not from the paper"));
    fb_error err;
    assert_int_equal(materials_define(&table, "mine", 2.0e9, 1100.0, NAN, &err), 0);
    assert_near(materials_find(&table, "mine")->youngs_pa, 2.0e9, 0.0);
    assert_int_equal(materials_define(&table, "abs", 2.0e9, 1100.0, NAN, &err), -1);
    assert_int_equal(materials_define(&table, "x", NAN, 1100.0, NAN, &err), -1);
    assert_int_equal(materials_define(&table, "9lives", 2e9, 1100.0, NAN, &err), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fig1_length_by_quadrature_and_closed_form),
        cmocka_unit_test(bad_spiral_is_refused),
        cmocka_unit_test(table3_abs_to_three_digits),
        cmocka_unit_test(table3_nylon_within_tolerance),
        cmocka_unit_test(eq5_as_printed_is_180_times_smaller),
        cmocka_unit_test(geometry_convention_uses_spiral_length),
        cmocka_unit_test(materials_table_and_user_materials),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
