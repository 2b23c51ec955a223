/* Fuzz target: the number-and-unit parser, for every dimension. */
#include "fuzz_common.h"

#include "fingerbench/lang/words/units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    char *space = strchr(text, ' ');
    const char *unit = NULL;
    if (space) {
        *space = '\0';
        unit = space + 1;
    }
    for (int dim = 0; dim < FB_DIM_COUNT; dim++) {
        double si = 0.0;
        fb_error err;
        if (unit_parse(text, unit, (fb_dim)dim, &si, &err) == 0 && !isfinite(si))
            abort(); /* a value that parsed is always finite */
    }
    free(text);
    return 0;
}
