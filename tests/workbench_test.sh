#!/usr/bin/env bash
# The workbench in a classroom, in tmux at 80x24: nothing typed is lost or misread, the screen
# after any overlay equals a full repaint, messages fit or are shown whole, scenes replay,
# autosaves of two workbenches at once. Prints TAP. Usage: workbench_test.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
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
    'sleep 0.3; screen | grep -q "q Esc Enter close" && T send-keys -t fb q && wait_gone "Esc Enter close" && wait_for "^nylon E" && screen | grep -q "thick 0.40/0.40/0.40 mm" && screen | grep -q PAUSED'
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
escape
check "Esc closes the pager" 'wait_gone "Esc Enter close"'

# 15. Help that teaches, paged like the other overlays.
T send-keys -t fb ':' 'help power' Enter
check "help CMD in the pager: usage, arguments with units, an example" \
    'wait_for "^usage: power " && wait_for "VALUE  W/cm, 0 .. 50" && wait_for "^example: power 3.4W/cm" && wait_for "q Esc Enter close"'
T send-keys -t fb q
wait_gone "Esc Enter close"

# 2. No stale cells: the screen after the pager closes equals a full repaint (Ctrl-L).
T send-keys -t fb ':' 'info' Enter
wait_for "q Esc Enter close"
T send-keys -t fb Enter
wait_gone "Esc Enter close"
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
check "F10 quits, as in htop" 'wait_for "q again (quits|loses)" && T send-keys -t fb F10 && wait_exit'

# 5. r keeps the settings; load resets to the defaults and plays live; R replays; the end says so.
printf 'material pla\npower 3W/cm\nrun 3s\n' > "$work/short.scene"
start 80 24 TERM=xterm-256color
wait_for "scene: running to 45 s"
T send-keys -t fb ':' 'thickness 0.6mm' Enter
wait_for "thick 0.60/0.60/0.60 mm"
sleep 1
T send-keys -t fb r
check "r: t = 0, the settings kept" 'wait_for " t 0\.[0-9]+ s " && screen | grep -q "thick 0.60/0.60/0.60 mm"'
T send-keys -t fb ':' "load $work/short.scene" Enter
check "load: built-in defaults, then the scene live from t = 0" \
    'wait_for "^pla E" && wait_for "scene: running to 3 s" && screen | grep -q "thick 0.40/0.40/0.40 mm" && screen | grep -q "power 3 W/cm"'
check "when its last run ends the message line says so and names r and R" \
    'wait_for "the scene ended at t = 3 s: r reruns it with your settings, R as written"'
T send-keys -t fb ':' 'thickness 0.7mm' Enter
wait_for "thick 0.70/0.70/0.70 mm"
T send-keys -t fb R
check "R replays the loaded scene from t = 0 with its settings" \
    'wait_for "scene: running to 3 s" && wait_for "thick 0.40/0.40/0.40 mm" && screen | grep -q "^pla E"'
T send-keys -t fb ':' "load $work/nosuch.scene" Enter
check "load of a missing scene says so and changes nothing" \
    'wait_for "nosuch.scene: No such file" && screen | grep -q "^pla E"'
T send-keys -t fb q q
wait_exit

# 6 and 7. Two workbenches on one account: each its own autosave; a clean quit removes only its
# own; what a killed one leaves is offered, listed with its time, and restored whole.
second() { T kill-session -t fb2 2>/dev/null; T -f /dev/null new-session -d -s fb2 -x 80 -y 24 \
    "env HOME=$work LANG=C.UTF-8 TERM=xterm-256color $bin --ascii; sleep 60"; }
screen2() { T capture-pane -p -t fb2; }
rm -rf "$state"
start 80 24 TERM=xterm-256color
second
wait_for "q quit"
for _ in $(seq 50); do screen2 | grep -q "q quit" && break; sleep 0.1; done
T send-keys -t fb ':' 'thickness 0.55mm' Enter
T send-keys -t fb2 ':' 'thickness 0.65mm' Enter
T send-keys -t fb ':' 'echo from-first' Enter
T send-keys -t fb2 ':' 'echo from-second' Enter
sleep 2
check "each workbench keeps its own autosave" \
    '[ "$(grep -l "thickness 0.55mm" $state/autosave-*.scene | wc -l)" = 1 ] && [ "$(grep -l "thickness 0.65mm" $state/autosave-*.scene | wc -l)" = 1 ] && [ "$(ls $state/autosave-*.scene | wc -l)" = 2 ]'
T send-keys -t fb ':' "save $work/first.scene" Enter
wait_for "saved"
T send-keys -t fb q
wait_exit
check "a clean quit removes its own autosave only" \
    '! grep -q "thickness 0.55mm" $state/autosave-*.scene && grep -q "thickness 0.65mm" $state/autosave-*.scene'
kill -KILL "$(pgrep -f "^$bin --ascii\$")"
sleep 0.3
check "history has the lines of both sessions" \
    'grep -q "echo from-first" $state/history && grep -q "echo from-second" $state/history'
start 80 24 TERM=xterm-256color
check "a later start offers what the killed one left, in 80 columns" \
    'wait_for "1 unsaved session left \(latest [0-9:]+\): :restore replays it" && [ "$(msg | sed "s/ *$//" | wc -c)" -le 81 ]'
T send-keys -t fb ':' 'restore list' Enter
check "restore list shows it with its time" 'wait_for "1  20[0-9-]+ [0-9:]+  .*autosave-"'
T send-keys -t fb q ':' 'restore' Enter
check "restore resets and replays it whole (no 'in the past')" \
    'wait_for "restored autosave-" && wait_for "thick 0.65/0.65/0.65 mm" && ! screen | grep -q "in the past"'
check "the restored work is this session's autosave now, the old one gone" \
    '[ "$(grep -l "thickness 0.65mm" $state/autosave-*.scene | wc -l)" = 1 ] && ! ls $state/*.lock 2>/dev/null | grep -v "$(pgrep -f "^$bin\$")" | grep -q .'
kill -KILL "$(pgrep -f "^$bin\$")"
wait_exit
start 80 24 TERM=xterm-256color -- --restore
check "--restore at start replays the latest autosave" 'wait_for "restored autosave-" && wait_for "thick 0.65/0.65/0.65 mm"'
T send-keys -t fb q q
wait_exit
start 80 24 TERM=xterm-256color
wait_for "1 unsaved session left"
T send-keys -t fb ':' 'restore remove 1' Enter
check "restore remove N deletes one without replaying it" \
    'wait_for "removed that autosave" && [ "$(ls $state/autosave-*.scene 2>/dev/null | wc -l)" = 0 ]'
T send-keys -t fb q q
wait_exit

# 8. One options path: -c splits on ; in the workbench too, --csv records the live trace.
start 80 24 TERM=xterm-256color -- "-c 'material nylon; power 3W/cm'" --csv "$work/live.csv"
check "-c 'material nylon; power 3W/cm' works in the workbench" \
    'wait_for "^nylon E" && wait_for "power 3 W/cm \(now 3 W/cm\)"'
sleep 1
T send-keys -t fb q
wait_exit
check "--csv in the workbench records the live trace" \
    'head -1 "$work/live.csv" | grep -q "^t_s,power_Wcm" && [ "$(wc -l < "$work/live.csv")" -gt 50 ] && grep -q "^0.5,3," "$work/live.csv"'
check "--help says what applies where and what a -c run starts from" \
    '"$bin" --help | grep -q "both front ends" && "$bin" --help | grep -q "start from the built-in"'

# Nothing lost: no state folder is said at once, and q then warns; a queue overflow leaves the
# panel on the model's real state.
start 80 24 -u HOME -u XDG_STATE_HOME TERM=xterm-256color
check "without HOME or XDG_STATE_HOME it says at once there is no autosave" \
    'wait_for "no autosave or history: HOME and XDG_STATE_HOME are not set"'
T send-keys -t fb '+' q
check "and q warns that live changes will be lost" 'wait_for "no autosave: q again loses them; :save FILE keeps them$"'
T send-keys -t fb q
wait_exit
echo x > "$work/notadir"
start 80 24 TERM=xterm-256color XDG_STATE_HOME=$work/notadir
check "a state folder that cannot be made is said at once" 'wait_for "no autosave or history: cannot make"'
T send-keys -t fb q q
wait_exit
start 80 24 TERM=xterm-256color
wait_for "q quit"
T send-keys -t fb ':' 'sweep thickness 0.3mm 0.6mm step 0.01mm run 2000s' Enter
sleep 0.5
for _ in $(seq 300); do T send-keys -t fb m; done
escape
wait_for "cancelled"
sleep 1
for _ in 1 2 3; do
    T send-keys -t fb ':' 'get material' Enter
    wait_for "^material = " && break
done
real=$(screen | sed -n "s/^material = \([a-z]*\).*/\1/p")
check "after a queue overflow the panel shows the model's real material ($real)" \
    '[ -n "$real" ] && wait_for "^$real E "'
T send-keys -t fb q q
wait_exit

finish
