#include "fingerbench/help.h"

#include <stddef.h>

/* The README's key table says the same. */
static const char *const KEY_LINES[] = {
    "keys (the workbench; F1, h or ? shows this)",
    "  space      pause / resume",
    "  r          reset: rest state, t = 0, settings kept",
    "  R          replay the loaded scene from t = 0 (built-in defaults first)",
    "  m          next material",
    "  + / -      spring thickness of all joints +/- 0.05 mm",
    "  ] / [      power +/- 0.1 W/cm (force +/- 0.1 N; under control: target +/- 1 deg, 0.5 mm)",
    "  > / <      speed x2 / /2 (0.25x .. 64x real time)",
    "  Tab        next plot: angles, per joint, speeds, forces, temp, power, defl",
    "  z / Z      zoom the plot's time axis in / out (see :window)",
    "  p / P      pin the trace (up to 4; :pin LABEL) / drop the newest pin",
    "  :          type a command (Tab completes, Up/Down history, Esc or Ctrl-C cancels)",
    "  Enter      the last message whole (a long one is cut on the message line)",
    "  Ctrl-L     repaint the whole screen",
    "  q, F10     quit (asks first when live changes are not saved)",
    "  Ctrl-C     pause; a second Ctrl-C within 4 s quits",
    "long output opens here, in the pager:",
    "  Space, PgDn / PgUp   page    Up / Down   line    g / G   top / end",
    "  /TEXT Enter          find    n           next    q, Esc, Enter   close",
    "  :                    close and type a command",
    "commands: help lists them, help COMMAND explains one, help set the parameters",
    NULL,
};

const char *const *help_key_lines(void)
{
    return KEY_LINES;
}
