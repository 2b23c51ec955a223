#!/usr/bin/env bash
# The workbench in a classroom, in tmux at 80x24: nothing typed is lost or misread, the screen
# after any overlay equals a full repaint, messages fit or are shown whole, scenes replay,
# autosaves of two workbenches at once. Prints TAP. Usage: workbench_test.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$(readlink -f "$1")
work=$(mktemp -d)
. "$here/tmux.sh"
state=$work/.local/state/fingerbench
msg() { screen | tail -3 | head -1; }

# 1. An overlay never eats keys: `:` after `:info` opens the command line.
start 80 24 TERM=xterm-256color
wait_for "scene: running to 45 s"
T send-keys -t fb ':' 'info' Enter
check "info opens the pager" 'wait_for "q Esc Enter close"'
T send-keys -t fb ':' 'material nylon' Enter
check "typed over the pager, the command runs (material nylon)" 'wait_for "^nylon E 0.793 GPa"'
check "and no letter of it was a knob: no reset, no pause" \
    'screen | grep -q "x1 running" && ! screen | grep -q "PAUSED" && screen | grep -q "scene: running to 45 s"'
T send-keys -t fb ' '
wait_for "PAUSED"
T send-keys -t fb ':' 'help' Enter
wait_for "q Esc Enter close"
T send-keys -t fb m r + ']'
check "knob keys do nothing while the pager is open" \
    'sleep 0.3; screen | grep -q "q Esc Enter close" && T send-keys -t fb q && wait_for "^nylon E" && screen | grep -q "thick 0.40/0.40/0.40 mm" && screen | grep -q PAUSED'
T send-keys -t fb ':' 'help set' Enter
wait_for "1-17 of"
T send-keys -t fb ' '
check "space pages the pager down" 'wait_for " 18-34 of"'
T send-keys -t fb G
at_end() { [[ "$(screen)" =~ [0-9]+-([0-9]+)\ of\ ([0-9]+) ]] && [ "${BASH_REMATCH[1]}" = "${BASH_REMATCH[2]}" ]; }
check "G goes to the end" 'sleep 0.3; at_end'
T send-keys -t fb g
check "g goes back to the top" 'wait_for " 1-17 of"'
T send-keys -t fb / 'stop_k' Enter
check "/ finds a line" 'wait_for "^stop_k "'
T send-keys -t fb Escape
check "Esc closes the pager" 'for _ in $(seq 30); do screen | grep -q "Esc Enter close" || break; sleep 0.1; done; ! screen | grep -q "Esc Enter close"'

# 2. No stale cells: the screen after the pager closes equals a full repaint (Ctrl-L).
T send-keys -t fb ':' 'info' Enter
wait_for "q Esc Enter close"
T send-keys -t fb Enter
sleep 0.5
before=$(screen)
T send-keys -t fb C-l
sleep 0.5
after=$(screen)
check "after the pager closes the screen equals a full repaint" '[ "$before" = "$after" ]'
check "the x-axis label is clean" '! screen | grep -q -E "45s[a-z]"'

# 14. Messages: information expires, a long one is shown whole, t means time only.
T send-keys -t fb ':' 'echo short note' Enter
check "a short message shows on the message line" 'wait_for "^short note"'
check "and goes after a few seconds" 'sleep 6.5; ! screen | grep -q "^short note"'
touch "$work/exists.scene"
T send-keys -t fb ':' "save $work/exists.scene" Enter
check "an error wider than the screen says it is cut" 'wait_for "^command line: save .* \.\.\. Enter: all$"'
T send-keys -t fb Enter
check "and Enter shows it whole in the pager" 'wait_for "to replace it\)" && wait_for "q Esc Enter close"'
T send-keys -t fb q
check "thickness has its own label; t is time" 'wait_for "thick 0.40/0.40/0.40 mm" && screen | grep -q -E " t [0-9.]+ s "'
T send-keys -t fb F1
check "F1 opens the key help" 'wait_for "Ctrl-L +repaint the whole screen"'
T send-keys -t fb q h
check "h opens it too" 'wait_for "Ctrl-L +repaint the whole screen"'
T send-keys -t fb q
T resize-window -t fb -x 105 -y 24
check "between 100 and 110 columns the key bar keeps ? help" 'wait_for "\? help *$"'
T resize-window -t fb -x 80 -y 24
check "at 80 columns it keeps : cmd and ? help" 'wait_for ": cmd \? help *$"'
T send-keys -t fb F10
check "F10 quits, as in htop" 'wait_for "q again quits|changes will be lost" && T send-keys -t fb F10 && wait_exit'

finish
