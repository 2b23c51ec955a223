/* params.h - the one table of settable parameters: name, unit, valid range, description, source.
 * It drives `set`/`get`, help, completion and validation; a set is range-checked, then applied
 * whole. */
#ifndef FINGERBENCH_PARAMS_H
#define FINGERBENCH_PARAMS_H

#include "fingerbench/base/error.h"
#include "fingerbench/lang/words/units.h"
#include "fingerbench/model/config.h"
#include "fingerbench/model/materials.h"

#include <stdbool.h>
#include <stddef.h>

typedef enum fb_param_kind {
    FB_PARAM_NUMBER,
    FB_PARAM_SWITCH,  /* on / off */
    FB_PARAM_CHOICE,  /* one of a list of words */
    FB_PARAM_MATERIAL /* a name from the material table */
} fb_param_kind;

typedef struct fb_param fb_param;

struct fb_param {
    const char *name;
    fb_param_kind kind;
    fb_dim dim;
    double min_si, max_si;
    const char *description;
    const char *source;         /* "paper Table 2", "our choice (l/2)" ... */
    size_t offset;              /* where the value lives in fb_config */
    int index;                  /* which joint or link, for per-joint entries */
    const char *const *choices; /* NULL-terminated, for FB_PARAM_CHOICE */
    double (*get)(const fb_config *cfg, const fb_param *p);
    void (*put)(fb_config *cfg, const fb_param *p, double si);
    /* How runs are computed (stepper, tolerances, sample rate, threads), not the finger: a
     * sweep, solve or fit varies the model only, so none of them takes it. */
    bool run_setting;
};

const fb_param *params_table(int *count);
const fb_param *params_find(const char *name);

/* The known name closest to a misspelt one (edit distance <= 2), or NULL. */
const char *params_closest(const char *name);

/* A number of the model (not a run setting): what a sweep, solve or fit may vary. */
bool params_is_model_number(const fb_param *p);

double params_get(const fb_config *cfg, const fb_param *p);

/* Sets a number (SI) after checking it is finite and within the range, then the whole config;
 * on any refusal cfg is left as it was and the message gives the valid range. */
int params_set_number(fb_config *cfg, const fb_param *p, double si, fb_error *err);

/* Sets a switch, choice or material from its word. */
int params_set_word(fb_config *cfg, const fb_param *p, const char *word,
                    const fb_material_table *materials, fb_error *err);

/* Parses the value words (a number with or without a unit, or a word) and sets it. */
int params_set_text(fb_config *cfg, const fb_param *p, const char *value, const char *unit,
                    const fb_material_table *materials, fb_error *err);

/* "0.4 mm", "on", "abs" ... */
void params_format(const fb_config *cfg, const fb_param *p, char *out, size_t outlen);

/* "0.05 .. 5 mm" */
void params_format_range(const fb_param *p, char *out, size_t outlen);

#endif
