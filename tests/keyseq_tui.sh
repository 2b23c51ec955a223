#!/usr/bin/env bash
# The keys of xterm, PuTTY, rxvt, the Linux console and screen/tmux, typed as their bytes (tmux
# send-keys -H) under TERM=xterm, xterm-256color, screen, linux and vt100: none turns a knob,
# F1, PgDn and F10 do their job whatever TERM says, a sequence the workbench does not know is
# dropped whole (in the pager too), and readline still gets Home, End and Delete on the : line.
# Prints TAP. Usage: keyseq_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"

# send SEQUENCE...: each one's bytes, written as printf's %b reads them (\033 is ESC).
send() {
    local seq
    for seq in "$@"; do
        T send-keys -t fb -H $(printf '%b' "$seq" | od -An -tx1)
    done
}

# Each terminal's F1 .. F12 (F1 and F10 left out: they open the help and quit), Home, End,
# PgUp, PgDn, Insert, Delete and arrows, some with Shift, Ctrl or Alt.
xterm='\033OQ \033OR \033OS \033[15~ \033[17~ \033[18~ \033[19~ \033[20~ \033[23~ \033[24~
    \033[H \033[F \033OH \033OF \033[5~ \033[6~ \033[2~ \033[3~ \033[A \033[B \033[C \033[D
    \033OA \033OD \033[1;5H \033[1;2P \033[5;5~ \033[1;3D \033[1;5C \033[Z'
putty='\033[12~ \033[13~ \033[14~ \033[15~ \033[1~ \033[4~ \033[5~ \033[6~'
rxvt='\033[12~ \033[7~ \033[8~ \033[11^ \033[7$ \033[a \033Od \033\033[A'
linux='\033[[B \033[[C \033[[D \033[[E \033[1~ \033[4~ \033[17~'
screen_keys='\033OQ \033OR \033OS \033[1~ \033[4~ \033[5~ \033[6~'
# And sequences no terminal sends for a key of ours: dropped whole, Alt+key too.
unknown='\033[99~ \033[?1;2c \033[200~ \033Oz \033] \033- \033m \033+ \033p \033R \033[1;2;3A
    \033[1;2;3;4;5;6;7;8;9;10;11;12A \033[2\x20q'
f1s='\033OP \033[11~ \033[[A'

pager_closed() { for _ in $(seq 50); do screen | grep -q "Enter close" || return 0; sleep 0.1; done; return 1; }
panel_is_untouched() {
    screen | grep -q "^abs E 1.607 GPa  thick 0.40/0.40/0.40 mm" &&
        screen | grep -q "power 3 W/cm (now 3 W/cm)  t [0-9.]* s x1 running" &&
        [ -z "$(screen | sed -n 22p | tr -d ' ')" ] && ! screen | grep -q "Enter close"
}

for term in xterm xterm-256color screen linux vt100; do
    home=$work/$term
    mkdir -p "$home"
    start 80 24 TERM=$term HOME=$home XDG_STATE_HOME=$home/state XDG_DATA_HOME=$home/data \
        XDG_CONFIG_HOME=$home/config INPUTRC=/dev/null -- -c "'power 3W/cm'"
    wait_for "q quit"
    # shellcheck disable=SC2086 # the lists split on spaces
    send $xterm $putty $rxvt $linux $screen_keys $unknown
    sleep 0.5
    check "TERM=$term: no key of xterm, PuTTY, rxvt, the Linux console or screen, and no unknown sequence, moves a knob or opens anything" \
        'panel_is_untouched'
    for f1 in $f1s; do
        send "$f1"
        check "TERM=$term: F1 as '${f1#\\033}' opens the help" 'wait_for "Ctrl-L +repaint the whole screen"'
        send "$f1"
        T send-keys -t fb q
        pager_closed
    done
    send '\033[11~'
    wait_for "^ 1-[0-9]+ of [0-9]+ "
    # shellcheck disable=SC2086
    send $unknown '\033[1~' '\033[5~'
    sleep 0.3
    check "TERM=$term: in the pager, unknown sequences are dropped and do not close it" \
        'screen | grep -q "^ 1-[0-9]* of [0-9]* "'
    send '\033[6~'
    check "TERM=$term: PgDn pages the help" 'wait_for "^ [2-9][0-9]*-[0-9]+ of [0-9]+ "'
    send '\033[[E' '\033[7~'
    check "TERM=$term: Home (rxvt's) goes back to its top" 'wait_for "^ 1-[0-9]+ of [0-9]+ "'
    escape
    sleep 0.3
    check "TERM=$term: and nothing moved meanwhile" 'panel_is_untouched'
    T send-keys -t fb ':' 'xhickness 0.5m'
    send '\033[1~' '\033[3~' '\033[4~' '\033[99~' '\033[11~'
    T send-keys -t fb m
    send '\033OH' '\033[1;5C'
    T send-keys -t fb X
    send '\033[D' '\033[3~' '\033[1;5D'
    T send-keys -t fb t
    send '\033[F'
    T send-keys -t fb Enter
    check "TERM=$term: Home, End, Delete, arrows and Ctrl+arrows edit the : line, unknown keys are not typed" \
        'wait_for "thick 0.50/0.50/0.50 mm" && screen | grep -q "^abs E" && ! screen | grep -q -E "unknown command|not a"'
    send '\033[21~'
    check "TERM=$term: F10 asks first" 'wait_for "q again"'
    send '\033[21~'
    check "TERM=$term: and F10 again quits" 'wait_exit && [ "$(cat "$work/status")" = 0 ]'
done
finish
