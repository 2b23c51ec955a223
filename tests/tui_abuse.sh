#!/usr/bin/env bash
# The workbench under abuse in tmux: a burst of 10 000 keystrokes, a storm of resizes, 1x1 and
# 500x200 terminals, stdin closed, TERM unset, SIGTSTP and SIGCONT. It must never crash and must
# leave the terminal restored. The keys and sizes come from a seed it prints: FB_TEST_SEED=N
# replays them. Prints TAP. Usage: tui_abuse.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"
use_seed
quit() { escape; T send-keys -t fb q; sleep 0.3; T send-keys -t fb q; wait_exit; }

start 80 24 TERM=xterm-256color
wait_for "q quit"
# Every key but q, which would quit.
key_set="abcdefghijklmnoprstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 +-[]<>:?"
keys=$(random_text 10000 "$key_set")
check "the keys replay from the seed" \
    '[ ${#keys} = 10000 ] && [ "$(random_text 10000 "$key_set")" = "$keys" ] &&
     [ "$(seed=$((seed + 1)); random_text 10000 "$key_set")" != "$keys" ]'
T send-keys -t fb -l "$keys"
sleep 2
escape; escape
T send-keys -t fb C-u
T send-keys -t fb Enter
check "a burst of 10 000 keystrokes leaves it running" 'alive'
# The burst may still be queued (a rerun per `m`, a redraw per key, on a loaded machine): a
# command typed into its tail is garbled by the keys after it, so try again once they are read.
takes_commands() {
    for _ in 1 2 3 4 5 6; do
        escape
        T send-keys -t fb C-u Enter
        T send-keys -t fb ':' 'echo still here' Enter
        wait_for "still here" && return 0
    done
    return 1
}
check "and it still takes commands" 'takes_commands'
for i in $(seq 300); do
    T resize-window -t fb -x $((20 + RANDOM % 200)) -y $((5 + RANDOM % 60)) 2>/dev/null
    sleep 0.01
done
T resize-window -t fb -x 80 -y 24
check "300 resizes in 3 s leave it running and drawing" 'alive && wait_for "q quit"'
quit
check "it quits cleanly after all that" '[ "$(cat $work/status)" = 0 ] && grep -q " icanon" $work/stty'

start 1 1 TERM=xterm-256color
sleep 1
check "a 1x1 terminal does not crash it" 'alive'
T resize-window -t fb -x 80 -y 24
check "and it draws again when enlarged" 'wait_for "q quit"'
quit
start 500 200 TERM=xterm-256color
check "a 500x200 terminal draws" 'wait_for "q quit  spc pause"'
quit

# Ctrl-Z needs a shell with job control, as a user has: a tmux pane's own group is orphaned,
# and the kernel drops SIGTSTP there.
T kill-session -t fb 2>/dev/null
T -f /dev/null new-session -d -s fb -x 80 -y 24 "env -i PATH=$PATH HOME=$work TERM=xterm-256color LANG=C.UTF-8 PS1='shell> ' bash --norc --noprofile -i"
sleep 0.5
T send-keys -t fb "$bin" Enter
wait_for "q quit"
pid=$(pgrep -n -f "^$bin\$")
T send-keys -t fb C-z
check "Ctrl-Z stops it and gives the shell back" 'wait_for "shell> " && grep -q "^State:.*T" /proc/$pid/status'
T send-keys -t fb "fg" Enter
check "fg (SIGCONT) brings the screen back" 'wait_for "q quit" && alive'

# 3000 SIGTSTP and 3000 SIGCONT, in pairs and in bursts, some from two senders at once: curses'
# own handler nested one stop per signal and took up to 16 fg's to recover. The shell is held
# still meanwhile, as a busy one may be, so that the storm finds the workbench in the foreground.
storm() {
    local i
    for i in $(seq 1000); do kill -TSTP "$pid"; kill -CONT "$pid"; done
    for i in $(seq 20); do
        for _ in $(seq 50); do kill -TSTP "$pid"; done
        for _ in $(seq 50); do kill -CONT "$pid"; done
    done
    for i in 1 2; do (for _ in $(seq 500); do kill -TSTP "$pid"; done) & done
    (for _ in $(seq 999); do kill -CONT "$pid"; done) &
    wait
    kill -CONT "$pid"
}
stopped() { grep -q "^State:.*T" "/proc/$pid/status"; }
shell=$(T display -p -t fb '#{pane_pid}')
kill -STOP "$shell"
storm 2>/dev/null
kill -CONT "$shell"
sleep 0.5
fgs=0
while stopped && [ $fgs -lt 4 ]; do
    T send-keys -t fb "fg" Enter
    fgs=$((fgs + 1))
    sleep 0.5
done
check "after a SIGTSTP/SIGCONT storm one fg at most brings it back (took $fgs)" \
    '[ $fgs -le 1 ] && ! stopped && wait_for "q quit"'
T send-keys -t fb ' '
T send-keys -t fb ':' 'echo back after the storm' Enter
check "and it answers a key and a command" 'wait_for "PAUSED" && wait_for "back after the storm"'
sleep 1
check "and a second later it has not stopped itself again" '! stopped && wait_for "q quit"'
kill -INT "$pid"; sleep 0.2; kill -INT "$pid"
check "SIGINT twice quits cleanly" 'for _ in $(seq 50); do alive || break; sleep 0.1; done; ! alive && wait_for "shell> "'

start 80 24 TERM=xterm-256color
wait_for "q quit"
T send-keys -t fb ':' 'thickness 0.55mm' Enter
sleep 1.5
kill -KILL "$(pgrep -n -f "^$bin\$")"
check "kill -9 after a live change leaves it in the autosave" \
    'grep -q "thickness 0.55mm" $work/.local/state/fingerbench/autosave-*.scene'
start 80 24 TERM=xterm-256color
check "and the next start offers it back" 'wait_for "[0-9]+ unsaved sessions? left \(latest [0-9:]+\): :restore replays it"'
quit

T kill-session -t fb 2>/dev/null
rm -f "$work/status"
T -f /dev/null new-session -d -s fb -x 80 -y 24 \
    "env HOME=$work TERM=xterm-256color $bin <&-; echo \$? > $work/status; sleep 60"
check "stdin closed: a clear message, not a broken screen" 'wait_for "needs a terminal" && wait_exit'
start 80 24 -u TERM
check "TERM unset: a clear message" 'wait_for "TERM is not set" && wait_exit'

finish
