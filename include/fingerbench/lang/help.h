/* help.h - the help texts that are not rows of the command or parameter table: the workbench
 * keys, the units, what the summary's figures mean. Shared by `help` and the workbench's `?`. */
#ifndef FINGERBENCH_HELP_H
#define FINGERBENCH_HELP_H

/* NULL-terminated lists of lines. */
const char *const *help_key_lines(void);

/* The teaching part of `help COMMAND`: each argument with its unit and range, an example. */
typedef struct fb_command_help {
    const char *name;
    const char *arguments; /* lines separated by '\n' */
    const char *example;
} fb_command_help;

/* NULL for a command without an entry. */
const fb_command_help *help_for_command(const char *name);

#endif
