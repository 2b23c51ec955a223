#!/usr/bin/env bash
# The workbench always stops when asked, in tmux: q, SIGTERM and SIGHUP end it within a
# generous 2 s whatever the loop is doing (a sweep in progress, a tiny fixed step, a ghost being
# read: there within 1 s, the figure printed), with the
# exit status a shell expects; Ctrl-C and Esc cancel the work in progress and keep it running.
# Prints TAP. Usage: safety_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"
now_ms() { date +%s%3N; }
pid_of() { pgrep -f "^$bin\$" | head -1; }
# Its cases hold at 1 s of model time until cancelled (FINGERBENCH_HOLD_AT in busy): the sweep is
# in progress when the key or the signal comes, however fast the engine is.
SWEEP='sweep thickness 0.3mm 0.6mm step 0.1mm run 20s'

# busy COMMAND: a fresh workbench, stuck in COMMAND for a second.
busy() {
    start 80 24 TERM=xterm-256color FINGERBENCH_HOLD_AT=1
    wait_for "q quit"
    T send-keys -t fb ':' "$1" Enter
    sleep 1
}
# ended_by NAME STATUS ACTION...: ACTION ends it within 2 s (or $limit ms) with STATUS, nothing
# left running.
ended_by() {
    local name=$1 want=$2 start_ms bound=${limit:-2000}
    shift 2
    start_ms=$(now_ms)
    "$@"
    for _ in $(seq 40); do [ -s "$work/status" ] && break; sleep 0.05; done
    local took=$(($(now_ms) - start_ms)) got
    got=$(cat "$work/status" 2>/dev/null)
    check "$name (status $got after $took ms)" \
        '[ "$got" = "$want" ] && [ "$took" -lt "$bound" ] && ! alive'
}
quit_keys() { T send-keys -t fb q; sleep 0.1; T send-keys -t fb q; }
signal() { kill -"$1" "$(pid_of)"; }

busy "$SWEEP"
ended_by "q ends a sweep in progress" 0 quit_keys
busy "set hfixed 1e-9"
ended_by "q ends a run with a tiny fixed step" 0 quit_keys
busy "$SWEEP"
ended_by "SIGTERM ends it during a sweep" 143 signal TERM
busy "$SWEEP"
ended_by "SIGHUP (an SSH drop) during a sweep leaves nothing running" 129 signal HUP

busy "$SWEEP"
T send-keys -t fb C-c
check "Ctrl-C cancels a sweep and says what was kept" 'wait_for "cancelled" && alive'
T send-keys -t fb ':' 'echo still here' Enter
check "and the workbench goes on" 'wait_for "still here"'
escape # closes the cancelled sweep's rows, if some were done
T send-keys -t fb ':' "$SWEEP" Enter
sleep 1
escape
sleep 0.5
T send-keys -t fb ':' 'echo after escape' Enter
check "Esc cancels one too" 'wait_for "after escape" && alive'
ended_by "and after the cancels it quits" 0 quit_keys

# A trace of 60 MB (under the 64 MB a reader takes), made here: a ghost takes a second to read.
"$bin" --headless --quiet --csv "$work/row.csv" -c 'power 3.4W/cm; run 0.2s'
awk -F, 'NR == 1 { print; next } { row = $0; sub(/^[^,]*/, "", row) }
    END { for (i = 0; i < 240000; i++) printf "%.2f%s\n", i / 100, row }' "$work/row.csv" > "$work/near.csv"
# loading: a fresh workbench, 0.2 s into reading that ghost.
loading() {
    start 160 24 TERM=xterm-256color
    wait_for "q quit"
    T send-keys -t fb ':' "ghost $work/near.csv" Enter
    sleep 0.2
}
loading
sleep 0.1 # Esc cancels work busy for more than 0.15 s (a quick slice is left alone)
escape
check "Esc cancels a ghost being read" 'wait_for "cancelled: paused at t = " && alive'
sleep 2
T send-keys -t fb ':' 'echo next' Enter
check "and 2 s later no ghost was pinned" 'wait_for "next" && ! screen | grep -q near'
ended_by "and after the cancelled ghost it quits" 0 quit_keys
# The promise is 200 ms; the figure is printed, a generous 1 s asserted (sanitizer builds).
loading
limit=1000 ended_by "q q ends it during a ghost's read" 0 quit_keys
loading
limit=1000 ended_by "SIGTERM ends it during a ghost's read" 143 signal TERM
loading
limit=1000 ended_by "SIGHUP ends it during a ghost's read" 129 signal HUP

start 100 24 TERM=xterm-256color -- --csv "$work/trace.csv" --csv-max 1e5 -c "'run 10s'"
check "--csv-max holds in the workbench too: a run of a bigger CSV is refused" \
    'wait_for "about 0.17 MB, past its budget of 0.1 MB" && wait_for "q quit"'
T send-keys -t fb ':' 'run 20s' Enter
check "a typed one as well" 'wait_for "about 0\.3[0-9]* MB, past its budget of 0.1 MB"'
ended_by "and after the refused runs it quits" 0 quit_keys

start 100 24 TERM=xterm-256color
wait_for "q quit"
T send-keys -t fb ':' 'csv -' Enter
check "csv - is refused in the workbench (it would write over the screen)" \
    'wait_for "standard output is the workbench.s screen"'
T send-keys -t fb ':' 'csv /dev/tty' Enter
check "so is /dev/tty" 'wait_for "csv /dev/tty: not a regular file"'
ended_by "and after the refused screen writes it quits" 0 quit_keys
# A mailed scene's writes, left in an autosave by a killed session, replayed by restore: they
# are skipped, never made with the state folder's rights. An autosave someone else could have
# written is not offered.
state=$work/.local/state/fingerbench
mkdir -p "$state"
rm -f "$state"/autosave-* # the cases above left theirs
seq 1000 > "$state/history"
cp "$state/history" "$work/history.copy"
printf '%s\n' '# fingerbench scene, saved at model time 1' 'save! history' 'at 0.5s save! history' \
    'at 0.5s export plot evil.svg' 'at 0.5s csv! evil.csv' 'run to 1s' > "$state/autosave-1-1.scene"
printf '%s\n' 'thickness 0.7mm' 'save! history' 'run to 1s' > "$state/autosave-2-2.scene"
chmod 600 "$state/autosave-1-1.scene"
chmod 664 "$state/autosave-2-2.scene"
touch -d '1 minute ago' "$state/autosave-1-1.scene"
if [ "$(id -u)" = 0 ]; then
    cp "$state/autosave-2-2.scene" "$state/autosave-3-3.scene"
    chmod 600 "$state/autosave-3-3.scene"
    chown nobody "$state/autosave-3-3.scene"
fi
start 100 24 TERM=xterm-256color
check "an autosave writable by others, or not the user's, is not offered" \
    'wait_for "1 unsaved session left"'
T send-keys -t fb ':' 'restore' Enter
check "restore replays the one left" 'wait_for "restored autosave-1-1"'
T send-keys -t fb ':' 'restore list' Enter
sleep 0.5
check "its writes were skipped: the history is whole, nothing new in the state folder" \
    'head -1000 "$state/history" | cmp -s - "$work/history.copy" && ! grep -q "fingerbench scene" "$state/history" &&
     [ ! -e "$state/evil.svg" ] && [ ! -e "$state/evil.csv" ] && [ ! -e "$work/evil.svg" ]'
ended_by "and after the refused writes it quits" 0 quit_keys
finish
