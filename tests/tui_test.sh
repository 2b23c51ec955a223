#!/usr/bin/env bash
# End-to-end tests of the workbench in a real terminal: tmux runs it, send-keys types,
# capture-pane reads the screen. Prints TAP. Usage: tui_test.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"

figure_pane() { screen | cut -c 55- | head -17; }

start 80 24 TERM=xterm-256color
check "the default scene starts" 'wait_for "scene: running to 45 s"'
a=$(figure_pane); sleep 1.5; b=$(figure_pane)
check "the finger moves (two captures of its pane differ)" '[ "$a" != "$b" ]'
check "the key bar fits 80 columns" 'screen | tail -1 | grep -q "? help"'

T send-keys -t fb ':' 'material nylon' Enter
T send-keys -t fb ':' 'thickness 0.6' Enter
check "material nylon shows in the parameter pane" 'wait_for "^nylon E 0.793 GPa"'
check "thickness 0.6 and its stiffness show" 'wait_for "thick 0.60/0.60/0.60 mm  k 4.282e-04 N m/deg \[paper\]"'
T send-keys -t fb '+'
check "+ adds 0.05 mm to the thickness shown" 'wait_for "thick 0.65/0.65/0.65 mm"'
T send-keys -t fb ':' 'frobnicate 3' Enter
check "an unknown command shows an error" 'wait_for "unknown command .frobnicate."'
T send-keys -t fb '+'
check "and the program goes on" 'wait_for "thick 0.70/0.70/0.70 mm"'

T send-keys -t fb ':' 'mat' Tab
check "Tab completes a command" 'wait_for "^:material"'
T send-keys -t fb C-u 'set stepper rod' Tab
check "Tab completes a parameter's value from the tables" 'wait_for "^:set stepper rodas4"'
T send-keys -t fb C-u 'at 5s power pw' Tab
check "Tab completes an input form after at TIME" 'wait_for "^:at 5s power pwm"'
T send-keys -t fb C-u 'help' Enter
check "help lists the commands over the plot" 'wait_for "set NAME VALUE +set a parameter"'
T send-keys -t fb q

T resize-window -t fb -x 60 -y 20
check "60x20 still draws the workbench" 'wait_for "q quit"'
T resize-window -t fb -x 40 -y 10
check "40x10 says the terminal is too small" 'wait_for "terminal too small \(need 60x18\)"'
T resize-window -t fb -x 200 -y 60
check "200x60 draws the wide layout" 'wait_for "q quit  spc pause  m material"'
T resize-window -t fb -x 80 -y 24
sleep 0.3

T send-keys -t fb q
check "q with unsaved live changes asks first" 'wait_for "unsaved live changes: q again quits"'
T send-keys -t fb q
check "the second q exits with status 0" 'wait_exit && [ "$(cat $work/status)" = 0 ]'
check "the alternate screen is left" '[ "$(T display -p -t fb "#{alternate_on}")" = 0 ]'
check "the terminal modes are restored" 'grep -q " icanon" $work/stty && grep -q " echo " $work/stty'
check "an autosave scene was kept" 'grep -q "thickness 0.7mm" $work/.local/state/fingerbench/autosave-*.scene'
check "the history file was written" 'grep -q "material nylon" $work/.local/state/fingerbench/history'

start 80 24 TERM=xterm-256color
check "a later start offers the autosave" 'wait_for "[0-9]+ unsaved sessions? left \(latest [0-9:]+\): :restore replays it"'
T send-keys -t fb ':' Up
check "history is kept between sessions" 'wait_for "^:help"'
T send-keys -t fb C-c
pid=$(pgrep -n -f "^$bin\$")
kill -HUP "$pid"
check "SIGHUP exits cleanly, with the status 129 a shell expects" 'wait_exit && [ "$(cat $work/status)" = 129 ] && grep -q " icanon" $work/stty'

start 80 24 TERM=xterm-256color
check "the workbench is up again" 'wait_for "q quit"'
T send-keys -t fb ':' 'reset' Enter
T send-keys -t fb ':' " include $here/../scenes/demo_pwm.scene" Enter
# Live: the scene's pwm is on while model time is still early in its 60 s run.
check "an include typed after a space plays live" \
    'wait_for "power pwm 3.4 W/cm" && screen | grep -qE "^t [0-9]\.[0-9]+ s x1 running"'
for _ in 1 2 3 4 5 6 7 8; do T send-keys -t fb '>'; done
check "speed stops at 64x and says so" 'wait_for "x64 running" && wait_for "speed stays at its end"'
kill -TERM "$(pgrep -n -f "^$bin\$")"
check "SIGTERM exits cleanly" 'wait_exit && grep -q " icanon" $work/stty'

start 80 24 TERM=xterm-256color
T send-keys -t fb ':' 'control q1 pid target 60deg' Enter
check "control shows its target and the saturation" 'wait_for "control q1 .* -> 60.00 deg" && wait_for "SATURATED at 10 W/cm"'
T send-keys -t fb ']'
check "] moves the control target up 1 deg" 'wait_for "control q1 .* 61.00 deg"'
T send-keys -t fb '[' '['
check "[ moves it down" 'wait_for "control q1 .* 59.00 deg"'
kill -TERM "$(pgrep -n -f "^$bin\$")"
wait_exit

for term in xterm screen tmux-256color linux vt100; do
    start 80 24 TERM=$term
    check "TERM=$term draws" 'wait_for "q quit"'
    T send-keys -t fb q
    wait_exit
done

start 80 24 TERM=xterm-256color NO_COLOR=1 LANG=C
check "ASCII without colour marks the series with glyphs" 'wait_for "1q1"'
T send-keys -t fb ' '
check "space pauses" 'wait_for "PAUSED"'
T send-keys -t fb C-c
check "Ctrl-C pauses and says how to quit" 'wait_for "Ctrl-C again to quit"'
T send-keys -t fb C-c
check "Ctrl-C twice quits" 'wait_exit'

# While work runs, the first Ctrl-C cancels it and the second quits, as it does when idle.
start 80 24 TERM=xterm-256color
wait_for "q quit"
T send-keys -t fb ':' 'sweep thickness 0.3mm 0.6mm step 0.001mm run 20000s' Enter
wait_for "sweep: [0-9]+ of 301 cases"
T send-keys -t fb C-c
check "Ctrl-C during a sweep cancels it" \
    'wait_for "cancelling the work in progress: Ctrl-C again to quit|sweep cancelled: [0-9]+ of 301"'
T send-keys -t fb C-c
check "and Ctrl-C again quits while it runs" 'wait_exit && [ "$(cat "$work/status")" = 0 ]'

start 80 24 TERM=dumb
check "TERM=dumb gets advice instead of a broken screen" 'wait_for "cannot draw the workbench" && wait_exit'

finish
