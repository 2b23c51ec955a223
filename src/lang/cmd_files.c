/* Commands that read or write files: include and save (save! replaces an existing file). */
#include "cmd_files.h"

#include <limits.h>
#include <string.h>

int cmd_include(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a scene file", err) || call_end(c, 2, err))
        return -1;
    char path[PATH_MAX];
    session_resolve_path(s, c->words->word[1], path, sizeof path);
    c->bad_word = 1;
    return session_run_file(s, path, err);
}

int cmd_save(fb_session *s, fb_call *c, fb_error *err)
{
    if (call_need(c, 1, "a file name", err) || call_end(c, 2, err))
        return -1;
    c->bad_word = 1;
    bool overwrite = strcmp(c->words->word[0], "save!") == 0;
    if (session_save(s, c->words->word[1], overwrite, err))
        return -1;
    session_printf(s, "saved %s", c->words->word[1]);
    return 0;
}
