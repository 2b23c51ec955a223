#include "fingerbench/base/array.h"

#include <stdlib.h>

int array_reserve(void **items, int *cap, int count, size_t size, int first)
{
    if (count < *cap)
        return 0;
    int grown_cap = *cap ? 2 * *cap : first;
    void *grown = realloc(*items, size * (size_t)grown_cap);
    if (!grown)
        return -1;
    *items = grown;
    *cap = grown_cap;
    return 0;
}
