/* Fuzz target: one command line through a session, as typed at the workbench. */
#include "fuzz_common.h"

#include "fingerbench/lang/interpreter/session.h"

#include <stdlib.h>

static fb_session *session;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_enter_scratch();
    fb_error err;
    if (!session && !(session = session_create(&err)))
        abort();
    fuzz_limit(session);
    char *text = fuzz_text(data, size);
    fb_source where = {"fuzz", 1, NULL, true, NULL};
    session_execute(session, text, &where, &err);
    free(text);
    return 0;
}
