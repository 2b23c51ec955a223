/* help.h - the help texts that are not rows of the command or parameter table: each command's
 * arguments and example. (The workbench's keys are its own table, src/tui/keys.c.) */
#ifndef FINGERBENCH_HELP_H
#define FINGERBENCH_HELP_H

/* The teaching part of `help COMMAND`: each argument with its unit and range, an example. */
typedef struct fb_command_help {
    const char *name;
    const char *arguments; /* lines separated by '\n' */
    const char *example;
} fb_command_help;

/* NULL for a command without an entry. */
const fb_command_help *help_for_command(const char *name);

#endif
