#include "fuzz_common.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void fuzz_enter_scratch(void)
{
    static int done;
    if (done)
        return;
    done = 1;
    char dir[] = "/tmp/fingerbench-fuzz-XXXXXX";
    if (mkdtemp(dir) && chdir(dir) == 0)
        return;
    abort();
}

char *fuzz_text(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        abort();
    for (size_t i = 0; i < size; i++)
        text[i] = data[i] ? (char)data[i] : ' ';
    text[size] = '\0';
    return text;
}

void fuzz_limit(fb_session *s)
{
    session_set_no_writes(s, true);
    session_set_time_budget(s, sim_time(session_sim(s)) + FUZZ_MODEL_TIME_S);
    session_set_line_budget(s, 100000);
}
