/* commands.h - the command language's one table: name, usage, summary and the function that runs
 * it. Parsing, help and completion all read this table. */
#ifndef FINGERBENCH_COMMANDS_H
#define FINGERBENCH_COMMANDS_H

#include "fingerbench/base/error.h"
#include "fingerbench/lang/session.h"

typedef struct fb_call fb_call;

enum {
    FB_CMD_RECORDED = 1, /* changes the run: kept in the record that `save` writes */
    FB_CMD_NOT_IN_AT = 2, /* makes no sense at a scheduled time (run, include ...) */
    FB_CMD_INPUT = 4      /* takes an input schedule: usage lists the schedule table's forms */
};

typedef struct fb_command {
    const char *name;
    const char *usage;
    const char *summary;
    unsigned flags;
    int (*exec)(fb_session *s, fb_call *call, fb_error *err);
} fb_command;

const fb_command *commands_table(int *count);

/* The usage line: the entry's, followed for FB_CMD_INPUT by the forms of input_forms.h. */
void commands_usage(const fb_command *cmd, char *out, size_t outlen);
const fb_command *commands_find(const char *name);

/* The command name closest to a misspelt one, or NULL. */
const char *commands_closest(const char *name);

#endif
