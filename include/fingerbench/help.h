/* help.h - the help texts that are not rows of the command or parameter table: the workbench
 * keys, the units, what the summary's figures mean. Shared by `help` and the workbench's `?`. */
#ifndef FINGERBENCH_HELP_H
#define FINGERBENCH_HELP_H

/* NULL-terminated lists of lines. */
const char *const *help_key_lines(void);

#endif
