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

static int starts_with_word(const char *line, const char *word)
{
    while (*line == ' ' || *line == '\t')
        line++;
    size_t n = strlen(word);
    return strncmp(line, word, n) == 0 &&
           (line[n] == '\0' || line[n] == ' ' || line[n] == '\t' || line[n] == '!');
}

static int dropped(const char *line, int keep_runs)
{
    static const char *const WRITERS[] = {"save", "csv", "sweep"};
    for (size_t i = 0; i < sizeof WRITERS / sizeof WRITERS[0]; i++)
        if (starts_with_word(line, WRITERS[i]))
            return 1;
    return !keep_runs && starts_with_word(line, "run");
}

char *fuzz_text(const uint8_t *data, size_t size, int keep_runs)
{
    char *raw = malloc(size + 1), *out = malloc(size + 2);
    if (!raw || !out)
        abort();
    for (size_t i = 0; i < size; i++)
        raw[i] = data[i] ? (char)data[i] : ' ';
    raw[size] = '\0';
    size_t used = 0;
    for (char *line = raw; line;) {
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = '\0';
        if (!dropped(line, keep_runs)) {
            size_t n = strlen(line);
            memcpy(out + used, line, n);
            used += n;
            out[used++] = '\n';
        }
        line = nl ? nl + 1 : NULL;
    }
    out[used] = '\0';
    free(raw);
    return out;
}
