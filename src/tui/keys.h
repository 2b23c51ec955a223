/* keys.h - what the single live keys do: each knob turns into a command line for the loop
 * (so `save` records it), stopping at the end of its range with a message. */
#ifndef FINGERBENCH_TUI_KEYS_H
#define FINGERBENCH_TUI_KEYS_H

#include "loop.h"

#include <stddef.h>

/* The command for a knob key, or 0 if the key is not a knob. On a range end, the command is
 * empty and *note says why. The status is updated as if the command had run, so that keys
 * pressed faster than the loop answers still step from one another. */
int keys_knob_command(int key, fb_status *st, char *cmd, size_t cmdlen, char *note, size_t notelen);

/* The next speed factor for > or <, within 0.25x .. 64x. */
double keys_next_speed(int key, double speed);

/* The key bar for a terminal this wide (a shorter one below 100 columns). */
const char *keys_bar(int width);

#endif
