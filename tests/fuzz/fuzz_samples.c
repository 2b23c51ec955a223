/* Fuzz target: the input-sample file reader (power file / force file). */
#include "fuzz_common.h"

#include "fingerbench/lang/outputs/samples_file.h"

#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_enter_scratch();
    FILE *f = fopen("samples.txt", "wb");
    if (!f)
        abort();
    fwrite(data, 1, size, f);
    fclose(f);
    fb_schedule s;
    fb_error err;
    if (samples_file_read("samples.txt", NULL, &s, &err) == 0)
        schedule_free(&s);
    return 0;
}
