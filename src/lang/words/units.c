#include "fingerbench/lang/words/units.h"
#include "fingerbench/base/angle.h"

#include <ctype.h>
#include <errno.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct unit_word {
    const char *word;
    fb_dim dim;
    double to_si;
} unit_word;

static const double DEG_RAD = FB_RAD_PER_DEG;

/* The first word of each dimension is its display unit. */
/* One entry a line reads better than reflowed. */
/* clang-format off */
static const unit_word UNITS[] = {
    {"mm", FB_DIM_LENGTH, 1e-3},          {"m", FB_DIM_LENGTH, 1.0},
    {"cm", FB_DIM_LENGTH, 1e-2},          {"um", FB_DIM_LENGTH, 1e-6},
    {"deg", FB_DIM_ANGLE, DEG_RAD},       {"rad", FB_DIM_ANGLE, 1.0},
    {"g", FB_DIM_MASS, 1e-3},             {"kg", FB_DIM_MASS, 1.0},
    {"mg", FB_DIM_MASS, 1e-6},            {"kgm2", FB_DIM_INERTIA, 1.0},
    {"kg*m^2", FB_DIM_INERTIA, 1.0},      {"kgm^2", FB_DIM_INERTIA, 1.0},
    {"gmm2", FB_DIM_INERTIA, 1e-9},       {"g*mm^2", FB_DIM_INERTIA, 1e-9},
    {"Nm/deg", FB_DIM_STIFFNESS, 1.0 / DEG_RAD}, {"N*m/deg", FB_DIM_STIFFNESS, 1.0 / DEG_RAD},
    {"Nm/rad", FB_DIM_STIFFNESS, 1.0},    {"N*m/rad", FB_DIM_STIFFNESS, 1.0},
    {"mNm/rad", FB_DIM_STIFFNESS, 1e-3},  {"mNm/deg", FB_DIM_STIFFNESS, 1e-3 / DEG_RAD},
    {"Nms/rad", FB_DIM_ROT_DAMPING, 1.0}, {"N*m*s/rad", FB_DIM_ROT_DAMPING, 1.0},
    {"m/s^2", FB_DIM_ACCEL, 1.0},         {"m/s2", FB_DIM_ACCEL, 1.0},
    {"GPa", FB_DIM_MODULUS, 1e9},         {"MPa", FB_DIM_MODULUS, 1e6},
    {"kPa", FB_DIM_MODULUS, 1e3},         {"Pa", FB_DIM_MODULUS, 1.0},
    {"g/cm3", FB_DIM_DENSITY, 1e3},       {"g/cm^3", FB_DIM_DENSITY, 1e3},
    {"kg/m3", FB_DIM_DENSITY, 1.0},       {"kg/m^3", FB_DIM_DENSITY, 1.0},
    {"s", FB_DIM_TIME, 1.0},              {"ms", FB_DIM_TIME, 1e-3},
    {"us", FB_DIM_TIME, 1e-6},            {"min", FB_DIM_TIME, 60.0},
    {"Hz", FB_DIM_FREQ, 1.0},             {"kHz", FB_DIM_FREQ, 1e3},
    {"mHz", FB_DIM_FREQ, 1e-3},           {"W/cm", FB_DIM_POWER, 1.0},
    {"mW/cm", FB_DIM_POWER, 1e-3},        {"W/m", FB_DIM_POWER, 1e-2},
    {"N", FB_DIM_FORCE, 1.0},             {"mN", FB_DIM_FORCE, 1e-3},
    {"%", FB_DIM_RATIO, 1e-2},
    {"deg/s", FB_DIM_ANGVEL, DEG_RAD},    {"rad/s", FB_DIM_ANGVEL, 1.0},
    {"K", FB_DIM_TEMP, 1.0},              {"Nm", FB_DIM_TORQUE, 1.0},
    {"N*m", FB_DIM_TORQUE, 1.0},          {"mNm", FB_DIM_TORQUE, 1e-3},
    {"N/m", FB_DIM_LIN_STIFFNESS, 1.0},   {"kN/m", FB_DIM_LIN_STIFFNESS, 1e3},
    {"N/mm", FB_DIM_LIN_STIFFNESS, 1e3},  {"Ns/m", FB_DIM_LIN_DAMPING, 1.0},
    {"N*s/m", FB_DIM_LIN_DAMPING, 1.0},
    {"C", FB_DIM_CELSIUS, 1.0},           {"degC", FB_DIM_CELSIUS, 1.0},
    {"K", FB_DIM_CELSIUS, 1.0},
};

/* clang-format on */
enum { UNIT_COUNT = sizeof UNITS / sizeof UNITS[0] };

/* The unit of that word for dimension dim (a word may serve two: K), else its first. */
static const unit_word *find_unit_for(const char *word, fb_dim dim)
{
    const unit_word *first = NULL;
    /* The first letter first: every number a line gives asks, and its next word too. */
    for (int i = 0; i < UNIT_COUNT; i++)
        if (UNITS[i].word[0] == word[0] && strcmp(UNITS[i].word, word) == 0) {
            if (UNITS[i].dim == dim)
                return &UNITS[i];
            if (!first)
                first = &UNITS[i];
        }
    return first;
}

static const unit_word *find_unit(const char *word)
{
    return find_unit_for(word, FB_DIM_NONE);
}

const char *unit_display(fb_dim dim)
{
    if (dim == FB_DIM_INERTIA)
        return "kg m^2";
    if (dim == FB_DIM_STIFFNESS)
        return "N m/deg"; /* the paper's unit (Table 3), and the panel's */
    if (dim == FB_DIM_ROT_DAMPING)
        return "N m s/rad";
    if (dim == FB_DIM_RATIO)
        return "";
    if (dim == FB_DIM_TORQUE)
        return "N m";
    if (dim == FB_DIM_LIN_DAMPING)
        return "N s/m";
    for (int i = 0; i < UNIT_COUNT; i++)
        if (UNITS[i].dim == dim)
            return UNITS[i].word;
    return "";
}

double unit_display_scale(fb_dim dim)
{
    if (dim == FB_DIM_RATIO || dim == FB_DIM_NONE)
        return 1.0;
    for (int i = 0; i < UNIT_COUNT; i++)
        if (UNITS[i].dim == dim)
            return UNITS[i].to_si;
    return 1.0;
}

void unit_header(const char *name, fb_dim dim, char *out, size_t len)
{
    const char *unit = unit_display(dim);
    size_t n = (size_t)snprintf(out, len, "%s", name);
    if (!*unit || n + 1 >= len)
        return;
    out[n++] = '_';
    for (; *unit && n + 1 < len; unit++)
        if (isalnum((unsigned char)*unit))
            out[n++] = *unit;
    out[n] = '\0';
}

const char *unit_si_word(fb_dim dim)
{
    for (int i = 0; i < UNIT_COUNT; i++)
        if (UNITS[i].dim == dim && UNITS[i].to_si == 1.0)
            return UNITS[i].word;
    return "";
}

int unit_is_known(const char *word)
{
    return find_unit(word) != NULL;
}

void unit_list(fb_dim dim, char *out, size_t outlen)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < UNIT_COUNT && used < outlen; i++)
        if (UNITS[i].dim == dim)
            used += (size_t)snprintf(out + used, outlen - used, "%s%s", used ? ", " : "",
                                     UNITS[i].word);
    if (used == 0)
        snprintf(out, outlen, "no unit");
}

/* strtod also reads hex, inf and nan; a value here is decimal only. */
static size_t decimal_prefix(const char *s)
{
    size_t n = 0;
    if (s[n] == '+' || s[n] == '-')
        n++;
    while ((s[n] >= '0' && s[n] <= '9') || s[n] == '.')
        n++;
    if ((s[n] == 'e' || s[n] == 'E') &&
        ((s[n + 1] >= '0' && s[n + 1] <= '9') ||
         ((s[n + 1] == '+' || s[n + 1] == '-') && s[n + 2] >= '0' && s[n + 2] <= '9'))) {
        n += 2;
        while (s[n] >= '0' && s[n] <= '9')
            n++;
    }
    return n;
}

static int parse_number(const char *text, double *value, const char **rest, fb_error *err)
{
    const char *digits = text + (text[0] == '+' || text[0] == '-');
    if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X'))
        return fb_fail(err, "'%s': write numbers in decimal (hexadecimal is not read)", text);
    size_t n = decimal_prefix(text);
    char buf[64];
    if (n == 0 || n >= sizeof buf ||
        (n == 1 && (text[0] == '+' || text[0] == '-' || text[0] == '.')))
        return fb_fail(err, "'%s' is not a number", text);
    memcpy(buf, text, n);
    buf[n] = '\0';
    errno = 0;
    char *end = NULL;
    double v = strtod(buf, &end);
    if (*end != '\0')
        return fb_fail(err, "'%s' is not a number", text);
    if (errno == ERANGE || !isfinite(v))
        return fb_fail(err, "'%s' is out of the range of numbers (too large or too small)", buf);
    *value = v;
    *rest = text + n;
    return 0;
}

/* The one unit that is not a scale: an absolute temperature in K is 273.15 K above 0 C. */
static double unit_offset(const unit_word *u)
{
    return u->dim == FB_DIM_CELSIUS && strcmp(u->word, "K") == 0 ? -273.15 : 0.0;
}

int unit_parse(const char *number, const char *unit, fb_dim dim, double *si, fb_error *err)
{
    double v = 0.0;
    const char *attached = "";
    if (parse_number(number, &v, &attached, err))
        return -1;
    if (*attached && unit)
        return fb_fail(err, "'%s %s': two units", number, unit);
    const char *word = *attached ? attached : unit;
    if (!word || !*word) {
        *si = v * unit_display_scale(dim);
    } else {
        const unit_word *u = find_unit_for(word, dim);
        if (!u || u->dim != dim) {
            char allowed[256];
            unit_list(dim, allowed, sizeof allowed);
            return fb_fail(err, "'%s' is not a unit for this value (use %s)", word, allowed);
        }
        *si = v * u->to_si + unit_offset(u);
    }
    /* A bare number is scaled too (it is in the display unit), so it can overflow as well. */
    if (!isfinite(*si))
        return fb_fail(err, "'%s%s' is too large", number, unit ? unit : "");
    return 0;
}

void unit_format(double si, fb_dim dim, char *out, size_t outlen)
{
    const char *u = unit_display(dim);
    double shown = si / unit_display_scale(dim);
    snprintf(out, outlen, "%.6g%s%s", shown, *u ? " " : "", u);
}

int unit_check_range(double si, fb_dim dim, double lo, double hi, const char *what, fb_error *err)
{
    if (si >= lo && si <= hi)
        return 0;
    char shown[48], lo_s[48], hi_s[48];
    unit_format(si, dim, shown, sizeof shown);
    unit_format(lo, dim, lo_s, sizeof lo_s);
    unit_format(hi, dim, hi_s, sizeof hi_s);
    return fb_fail(err, "%s %s is out of range (valid: %s .. %s)", what, shown, lo_s, hi_s);
}
