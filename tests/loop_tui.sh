#!/usr/bin/env bash
# The compare loop of the classroom workbench, in tmux: r reruns the scene from t = 0 with the
# settings changed live kept, R replays it as written, and a key pressed with either is not lost;
# a sweep after r runs the scene's inputs for its 45 s and its table says so; a command that
# works answers a standing error; background progress takes the message line; Tab's list goes
# with the line; the `:` line splits on ';'; a second Ctrl-C says where the changes were kept.
# Prints TAP. Usage: loop_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"
message() { screen | sed -n 22p; }
model_time() { screen | grep -o ' t [0-9.]* s ' | head -1 | tr -dc '0-9.'; }
# Waits up to 20 s for the model to pass T seconds.
wait_model() {
    for _ in $(seq 200); do
        t=$(model_time); [ -n "$t" ] && awk "BEGIN{exit !($t > $1)}" && return 0; sleep 0.1
    done
    return 1
}

start 80 24 TERM=xterm-256color
wait_for "scene: running to 45 s"
check "the key bar says which of r and R is which" 'screen | tail -1 | grep -q "r rerun R orig"'
T send-keys -t fb '?'
check "and so does the help" \
    'wait_for "^  r +the scene again from t = 0, its inputs with your settings" && wait_for "^  R +the scene as written"'
T send-keys -t fb q

# The compare loop: past the power's end at 20 s, pin, change the material, and r again.
T send-keys -t fb '>>>>'
wait_model 21
T send-keys -t fb p m r
check "r keeps the material changed live" 'wait_for "^nylon E 0.793 GPa"'
check "and plays the scene's input from t = 0, not the power as it was (off)" \
    'wait_for "power 3.4 W/cm \(now 3.4 W/cm\)" && wait_for "scene: running to 45 s"'
check "it says what it kept" 'wait_for "rerun with your settings: material nylon"'
check "the rerun curls the finger again (its peak passes 10 deg)" \
    'for _ in $(seq 100); do screen | grep -qE "peak q (1[0-9]|[2-9][0-9])\." && break; sleep 0.1; done; screen | grep -qE "peak q (1[0-9]|[2-9][0-9])\."'
T send-keys -t fb p
check "and its pin joins the first" 'wait_for "pinned .nylon 0.4mm. \(2 of 4"'

# A key pressed with R or r (one read) turns the knob of the scene just started, every time.
lost=0
for i in 1 2 3; do
    T send-keys -t fb R +
    wait_for "^abs E 1.607 GPa  thick 0.45/0.45/0.45 mm" || lost=$((lost + 1))
done
check "R replays the scene as written, and + right after it is never lost ($lost of 3 lost)" '[ "$lost" = 0 ]'
T send-keys -t fb m
wait_for "^nylon"
T send-keys -t fb r +
check "r keeps the settings, and + right after it steps from them" \
    'wait_for "^nylon E 0.793 GPa  thick 0.50/0.50/0.50 mm"'

T send-keys -t fb r r R R +
check "keys pressed fast each say a line, open no pager, and the last still counts" \
    'wait_for "^abs E 1.607 GPa  thick 0.45/0.45/0.45 mm" && ! screen | grep -q "Esc Enter close"'
T send-keys -t fb m +
wait_for "^nylon E 0.793 GPa  thick 0.50/0.50/0.50 mm"

# A sweep after r runs the scene's inputs from t = 0 for its 45 s, as the headless runner does.
T send-keys -t fb '<<<<'
T send-keys -t fb '-' r
wait_for "^nylon E 0.793 GPa  thick 0.45/0.45/0.45 mm"
T send-keys -t fb ':' 'sweep thickness 0.3mm 0.4mm step 0.05mm columns peak_q1' Enter
check "its table says what each case ran" 'wait_for "^each case runs 45 s; power 3.4 W/cm, off at 20 s"'
wait_for "^ +0.4 nylon"
sed 's/material abs/material nylon/' "$here/../scenes/default.scene" > "$work/nylon.scene"
headless=$("$bin" --headless -q "$work/nylon.scene" -c 'sweep thickness 0.3mm 0.4mm step 0.05mm columns peak_q1' |
    grep ' nylon ' | tr -s ' ')
shown=$(screen | grep '^ *0\.[34]5* nylon ' | tr -s ' ')
check "with the rows a headless run of the scene gives ($(echo $shown))" '[ -n "$shown" ] && [ "$shown" = "$headless" ]'
T send-keys -t fb q

# A command that works replaces a standing error with a short acknowledgement.
T send-keys -t fb ':' 'thickness 7' Enter
wait_for "out of range"
T send-keys -t fb ':' 'thickness 0.45mm' Enter
check "a command that works answers the standing error" \
    'wait_for "^thickness 0.45 mm *$" && ! message | grep -q "out of range"'
T send-keys -t fb ':' 'thickness 7' Enter
wait_for "out of range"
T send-keys -t fb ':' 'sweep thickness 0.3mm 0.6mm step 0.05mm run 20000s' Enter
check "background progress takes the message line over a standing error" 'wait_for "^sweep: [0-9]+ of 7 cases"'
T send-keys -t fb Escape; sleep 0.1 # Esc alone, not Alt+key
wait_for "sweep cancelled"
T send-keys -t fb q
T send-keys -t fb ':' 'material ' Tab
sleep 0.3
T send-keys -t fb Tab
check "Tab lists the completions" 'wait_for "^abs  define  list"'
T send-keys -t fb Escape; sleep 0.1 # Esc alone, not Alt+key
check "and the list goes when the line closes" \
    'for _ in $(seq 20); do message | grep -q "abs  define" || break; sleep 0.1; done; ! message | grep -q "abs  define"'

# The `:` line splits on ';' outside quotes, as -c does.
T send-keys -t fb ':' 'reset; material tpu; echo "a;b"' Enter
check "the : line runs each command of a ';' list" 'wait_for "^tpu E" && wait_for "^a;b"'
check "without taking 'reset;' for a command" '! screen | grep -q "unknown command"'

# Ctrl-C twice with unsaved changes: the first warns as q does, the second says where they are.
T send-keys -t fb C-c
check "a first Ctrl-C with unsaved changes warns that an autosave is kept" \
    'wait_for "paused, unsaved live changes: Ctrl-C again quits \(an autosave is kept\)"'
T send-keys -t fb C-c
wait_exit
check "the second quits and says where the changes were kept" \
    'screen | tr -d "\n" | grep -q "unsaved live changes kept in .*autosave-[0-9-]*\.scene"'
check "in an autosave that holds them" 'grep -q "material tpu" "$work"/.local/state/fingerbench/autosave-*.scene'

# A restored autosave's settings are the user's: r plays the scene again with them.
start 80 24 TERM=xterm-256color
wait_for "unsaved session"
T send-keys -t fb ':' 'restore' Enter
wait_for "restored autosave"
T send-keys -t fb r
check "r after a restore keeps the restored settings and plays the scene" \
    'wait_for "rerun with your settings: .*material tpu" && wait_for "^tpu E" && wait_for "scene: running to 45 s"'
T send-keys -t fb q q
wait_exit
finish
