/* materials.h - the printable spring materials: Young's modulus, density and yield strength.
 * ABS and Nylon come from the paper; the others are typical FDM values; users may add more. */
#ifndef FINGERBENCH_MATERIALS_H
#define FINGERBENCH_MATERIALS_H

#include "fingerbench/base/error.h"

#include <stdbool.h>

enum { FB_MATERIAL_NAME_LEN = 32, FB_MATERIALS_MAX = 32 };

/* Room for every name of a full table joined by materials_list_names, so none is ever cut:
 * each name is at most FB_MATERIAL_NAME_LEN - 1 bytes, and ", " goes between them. */
enum { FB_MATERIAL_NAMES_LEN = FB_MATERIALS_MAX * (FB_MATERIAL_NAME_LEN + 1) };

/* The Young's modulus a material may have, GPa (macros, so help text can print them). */
#define FB_MATERIAL_E_MIN_GPA 0.001
#define FB_MATERIAL_E_MAX_GPA 500

typedef struct fb_material {
    char name[FB_MATERIAL_NAME_LEN];
    double youngs_pa;    /* E, Pa */
    double density_kgm3; /* rho, kg/m^3 */
    double yield_pa;     /* tensile yield strength of a printed part, Pa; NAN: not known */
    const char *source;  /* where the numbers come from, for display */
} fb_material;

/* The built-in table plus whatever the user defined; owned by the caller. */
typedef struct fb_material_table {
    fb_material items[FB_MATERIALS_MAX];
    int count;
} fb_material_table;

/* Fills the table with the built-in materials (abs, nylon, pla, petg, tpu). */
void materials_init(fb_material_table *table);

/* Finds a material by name, case-insensitively; NULL if there is none. */
const fb_material *materials_find(const fb_material_table *table, const char *name);

/* Adds or replaces a user material; refuses bad names and out-of-range values. A yield of NAN
 * is a strength not known. */
int materials_define(fb_material_table *table, const char *name, double youngs_pa,
                     double density_kgm3, double yield_pa, fb_error *err);

/* Writes the comma-separated list of names, for error messages and help. */
void materials_list_names(const fb_material_table *table, char *out, int outlen);

#endif
