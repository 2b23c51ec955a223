#!/usr/bin/env bash
# The workbench with an object (README, The model: Objects): the finger pane draws it (a braille
# circle, or a ring of o in ASCII) within its zoomed view, marks where a link presses on it, and
# names it in the legend; the panel shows the contact force. Prints TAP.
# Usage: grasp_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"
export LC_ALL=C.UTF-8

# The finger pane's canvas: from its title's column, the rows between the title and the legend.
canvas() { screen | perl -CSD -ne 'BEGIN { $l = -1 } chomp; $l = index($_, "finger") if $. == 1;
    $end = 1 if /[●O] ?joint/; print substr($_, $l), "\n" if $. > 1 && !$end && $l >= 0'; }
legend() { screen | grep -E '[●O] ?joint'; }
count() { canvas | grep -o "[$1]" | wc -l; }

printf 'object circle 5mm at 31mm 14mm pad 1mm\nforce 2N\nrun 60s\n' > "$work/grasp.scene"
printf 'object circle 6mm at 70mm 40mm\nrun 60s\n' > "$work/far.scene"

start 100 30 TERM=xterm-256color -- "$work/grasp.scene"
check "the panel shows the contact force once the finger presses" 'wait_for "contact 0\.0[0-9]*[1-9]"'
sleep 0.3
check "the contact point is marked on the figure" '[ "$(count ◉)" -ge 1 ]'
check "the legend names the object by the glyph it is drawn in" 'legend | grep -q "⢎⡱ \?object"'
check "the object is a braille circle: many cells besides the finger's" \
    '[ "$(canvas | grep -oP "[\x{2801}-\x{28ff}]" | wc -l)" -ge 40 ]'
T send-keys -t fb q q
wait_exit

start 80 24 TERM=xterm-256color -- "$work/grasp.scene"
check "80x24: the panel says which link presses" 'wait_for "contact 0\.0[0-9]* N at link 3"'
check "80x24: the legend still names the object" 'legend | grep -q "⢎⡱ \?object"'
T send-keys -t fb q q
wait_exit

start 100 30 TERM=xterm-256color LANG=C -- "$work/grasp.scene"
check "ASCII: the contact force in the panel" 'wait_for "contact 0\.0[0-9]*[1-9]"'
sleep 0.3
check "ASCII: the object is a ring of o" '[ "$(count o)" -ge 12 ]'
check "ASCII: the contact point is a *" '[ "$(count "*")" -ge 1 ]'
check "ASCII: the legend names it" 'legend | grep -q "o \?object"'
T send-keys -t fb q q
wait_exit

start 100 30 TERM=xterm-256color LANG=C -- "$work/far.scene"
wait_for "q quit"
sleep 0.5
check "an object away from the finger is zoomed into view with it" \
    '[ "$(count o)" -ge 12 ] && [ "$(count O)" = 3 ]'
check "without contact the panel shows 0 N" 'wait_for "contact 0\.0000 N"'
T send-keys -t fb q q
wait_exit
finish
