/* Fuzz target: the CSV reader, through each of its users: ghost, expect trace, fit, power file
 * and force file (one session, the library's limits on), and the shard merge (into the null
 * sink, so it writes nothing). Fits look at the first 0.05 s only: the reader is the target,
 * not the solver. */
#include "fuzz_common.h"

#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/lang/outputs/shard.h"

#include <stdio.h>
#include <stdlib.h>

static const char *const LINES[] = {
    "run 0.05s",
    "ghost f.csv",
    "expect trace f.csv within 1deg",
    "expect trace f.csv within 1N columns force,tendon",
    "fit damping to f.csv to 0.05s",
    "fit muscle to f.csv to 0.05s",
    "power file f.csv",
    "force file f.csv",
    "run 0.05s",
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_enter_scratch();
    FILE *f = fopen("f.csv", "wb");
    if (!f || fwrite(data, 1, size, f) != size || fclose(f) != 0)
        abort();
    fb_error err;
    fb_session *s = session_create(&err);
    if (!s)
        abort();
    fuzz_limit(s);
    fb_source where = {"fuzz", 1, NULL, true, NULL};
    for (size_t i = 0; i < sizeof LINES / sizeof LINES[0]; i++)
        session_execute(s, LINES[i], &where, &err);
    session_destroy(s);
    const char *const shards[] = {"f.csv"};
    shard_merge("/dev/null", shards, 1, &err);
    return 0;
}
