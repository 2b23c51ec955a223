#!/usr/bin/env bash
# What-if in the workbench, in tmux: a sweep runs in the background with its progress on the
# status line while the model, the screen and the knobs go on; its table opens in the overlay;
# Esc cancels one and says so, its rows in the overlay; `solve ... apply` answers and sets the
# value; `ghost FILE LABEL` pins a stored trace under its label.
# Prints TAP. Usage: whatif_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$(readlink -f "$1")
work=$(mktemp -d)
. "$here/tmux.sh"
model_time() { screen | grep -o ' t [0-9.]* s ' | head -1; }

start 80 24 TERM=xterm-256color
wait_for "q quit"
T send-keys -t fb ':' 'sweep thickness 0.3mm 0.6mm step 0.05mm run 20000s' Enter
check "the sweep's progress shows on the status line" 'wait_for "sweep: [0-9]+ of 7 cases"'
a=$(model_time); sleep 0.5; b=$(model_time)
check "the model keeps running during the sweep ($a, $b)" '[ -n "$a" ] && [ "$a" != "$b" ]'
check "the table opens when the sweep is done" 'wait_for "thickness_mm material" && wait_for "^ +0.6 abs"'
check "with every row" '[ "$(screen | grep -c "^ *0\.[3-6][05]* abs ")" = 7 ]'
T send-keys -t fb q
T send-keys -t fb ':' 'sweep thickness 0.3mm 0.6mm step 0.01mm run 20000s' Enter
wait_for "sweep: 0 of 31 cases"
# The knob is tried on this sweep, which is cancelled below: the first one may be done (and its
# table open, taking keys) before a key arrives on a quiet machine.
T send-keys -t fb '+'
check "a knob works during the sweep" 'wait_for "thick 0.45/0.45/0.45 mm"'
wait_for "sweep: [1-9][0-9]* of 31 cases"
T send-keys -t fb Escape
check "Esc cancels the sweep and says what was kept" 'wait_for "sweep cancelled: [0-9]+ of 31 cases done; their rows are kept"'
check "the cancelled sweep's rows open in the overlay like a finished one's" \
    'wait_for "thickness_mm material" && wait_for "^ +0.3 abs" && wait_for "^sweep cancelled: [1-9][0-9]* of 31 cases done"'
T send-keys -t fb Escape
check "and the workbench goes on" 'alive && wait_for "q quit"'
T send-keys -t fb ':' 'solve thickness for peak q1 = 5deg in 0.3mm 1mm apply' Enter
check "solve answers on the message line" 'wait_for "solve: thickness = 0.4[0-9]* mm gives peak q1 = 5.0000. deg"'
check "and apply sets it" 'wait_for "thick 0.4[0-9]/0.4[0-9]/0.4[0-9] mm"'
"$bin" --headless --quiet --csv "$work/nylon.csv" -c 'material nylon; power 3.4W/cm; run 10s'
T send-keys -t fb ':' "ghost $work/nylon.csv nylon10" Enter
check "ghost FILE LABEL loads a stored trace" 'wait_for "ghost nylon10: 1001 samples, 0 .. 10 s"'
check "and the plot's legend names it" 'screen | head -3 | grep -q "nylon10"'
T send-keys -t fb q q
wait_exit
check "it quits" '[ "$(cat "$work/status")" = 0 ]'
finish
