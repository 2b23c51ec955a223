#include "fingerbench/model/materials.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

static const char SOURCE_PAPER[] = "paper (tensile test, Table 1)";
static const char SOURCE_TYPICAL[] = "typical FDM value, not from the paper";
static const char SOURCE_USER[] = "user-defined";

/* Moduli of printed parts vary with infill and raster; these sit mid-range of
 * published FDM tensile tests, and the table says they are not the paper's. The paper gives no
 * strength: the yield strengths are printed parts' tensile strengths (README, Printable springs,
 * names the source of each). */
static const fb_material BUILTIN[] = {
    {"abs", 1.607e9, 1040.0, 33e6, SOURCE_PAPER},  {"nylon", 0.793e9, 1060.0, 30e6, SOURCE_PAPER},
    {"pla", 3.5e9, 1240.0, 50e6, SOURCE_TYPICAL},  {"petg", 2.1e9, 1270.0, 45e6, SOURCE_TYPICAL},
    {"tpu", 0.026e9, 1210.0, 8e6, SOURCE_TYPICAL},
};

void materials_init(fb_material_table *table)
{
    int n = (int)(sizeof BUILTIN / sizeof BUILTIN[0]);
    memcpy(table->items, BUILTIN, sizeof BUILTIN);
    table->count = n;
}

/* The index of the material named `name` (any case), or -1. */
static int material_index(const fb_material_table *table, const char *name)
{
    for (int i = 0; i < table->count; i++)
        if (strcasecmp(table->items[i].name, name) == 0)
            return i;
    return -1;
}

const fb_material *materials_find(const fb_material_table *table, const char *name)
{
    int i = material_index(table, name);
    return i < 0 ? NULL : &table->items[i];
}

static int valid_material_name(const char *name)
{
    size_t len = strlen(name);
    if (len == 0 || len >= FB_MATERIAL_NAME_LEN || !isalpha((unsigned char)name[0]))
        return 0;
    for (size_t i = 0; i < len; i++)
        if (!isalnum((unsigned char)name[i]) && name[i] != '_' && name[i] != '-')
            return 0;
    return 1;
}

int materials_define(fb_material_table *table, const char *name, double youngs_pa,
                     double density_kgm3, double yield_pa, fb_error *err)
{
    if (!valid_material_name(name))
        return fb_fail(err,
                       "material name '%s': use a letter then letters, digits, '_' or '-' "
                       "(at most %d characters)",
                       name, FB_MATERIAL_NAME_LEN - 1);
    if (!isfinite(youngs_pa) || youngs_pa < FB_MATERIAL_E_MIN_GPA * 1e9 ||
        youngs_pa > FB_MATERIAL_E_MAX_GPA * 1e9)
        return fb_fail(err, "material %s: E must be between %g and %g GPa", name,
                       FB_MATERIAL_E_MIN_GPA, (double)FB_MATERIAL_E_MAX_GPA);
    if (!isfinite(density_kgm3) || density_kgm3 < 100.0 || density_kgm3 > 25000.0)
        return fb_fail(err, "material %s: rho must be between 0.1 and 25 g/cm3", name);
    if (!isnan(yield_pa) && !(yield_pa >= 1e5 && yield_pa <= 1e10))
        return fb_fail(err, "material %s: yield must be between 0.1 and 10000 MPa", name);
    int found = material_index(table, name);
    fb_material *slot = found < 0 ? NULL : &table->items[found];
    if (slot && slot->source != SOURCE_USER)
        return fb_fail(err, "material %s is built in; define it under another name", name);
    if (!slot) {
        if (table->count >= FB_MATERIALS_MAX)
            return fb_fail(err, "at most %d materials can be defined", FB_MATERIALS_MAX);
        slot = &table->items[table->count++];
    }
    snprintf(slot->name, sizeof slot->name, "%s", name);
    for (char *c = slot->name; *c; c++)
        *c = (char)tolower((unsigned char)*c);
    slot->youngs_pa = youngs_pa;
    slot->density_kgm3 = density_kgm3;
    slot->yield_pa = yield_pa;
    slot->source = SOURCE_USER;
    return 0;
}

void materials_list_names(const fb_material_table *table, char *out, int outlen)
{
    int used = 0;
    out[0] = '\0';
    for (int i = 0; i < table->count && used < outlen; i++)
        used += snprintf(out + used, (size_t)(outlen - used), "%s%s", i ? ", " : "",
                         table->items[i].name);
}
