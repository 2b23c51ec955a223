/* Fuzz target: a whole scene file, includes resolved in the scratch folder, every `run`
 * clamped to a tenth of a second (and the session's budget caps the rest: sweeps, at). */
#include "fuzz_common.h"

#include "fingerbench/lang/interpreter/session.h"

#include <math.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_enter_scratch();
    fb_error err;
    fb_session *s = session_create(&err);
    if (!s)
        abort();
    fuzz_limit(s);
    char *text = fuzz_text(data, size);
    fb_script script;
    script_init(&script);
    if (script_add_text(&script, text, "fuzz.scene", ".", &err) == 0) {
        double target = 0.0;
        while (session_script_step(s, &script, &target, &err) == 1) {
            double now = sim_time(session_sim(s));
            if (session_run_to(s, fmin(target, now + 0.1), &err))
                break;
        }
    }
    script_free(&script);
    free(text);
    session_destroy(s);
    return 0;
}
