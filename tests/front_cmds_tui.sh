#!/usr/bin/env bash
# The front end's commands are rows of the language's table: a scene's view command (plot,
# theme ...) played in the workbench acts on the screen; typed ones give the grammar's usage.
# Prints TAP. Usage: front_cmds_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"
export LC_ALL=C.UTF-8

printf 'force 20N\nrun 1s\nplot temperature\npin early\nrun 60s\n' > "$work/plot.scene"
start 100 30 TERM=xterm-256color -- "$work/plot.scene"
wait_for "scene: running to 61 s"
check "a scene's \`plot temperature\` switches the workbench's plot" \
    'wait_for "muscle temperature rise"'
check "a scene's \`pin early\` pins the trace under that label" 'wait_for "early"'
T send-keys -t fb : 'plot velocities' Enter
check "a typed \`plot velocities\` switches it too" 'wait_for "joint speeds"'
T send-keys -t fb : 'restore 1 2' Enter
check "a refused \`restore\` gives the grammar's usage" 'wait_for "usage: restore \[N \| list \| remove N\]"'
T send-keys -t fb : 'at +1s plot forces' Enter
check "an \`at\` of a view command acts when its time comes" \
    'wait_for "muscle and tendon force"'
T send-keys -t fb q q
wait_exit

out=$("$bin" --headless -c 'theme light; plot temperature; pin a' 2>&1)
check "headless, a workbench-only command says what it would do" \
    'echo "$out" | grep -q "^theme: changes only what the workbench shows"'
help=$("$bin" --headless -c 'help theme; help restore; help plot' 2>&1)
check "help of a workbench command shows its grammar's usage and where it acts" \
    'echo "$help" | grep -qx "usage: theme \[dark|light|mono\]" &&
     echo "$help" | grep -qx "  workbench: the colours; light draws nothing in white" &&
     echo "$help" | grep -qx "usage: restore \[N | list | remove N\]" &&
     echo "$help" | grep -qx "  what the plot shows.*"'
check "headless, \`plot\` says what \`export plot\` draws" \
    'echo "$out" | grep -q "^plot: temperature; .export plot FILE.svg. draws it"'
finish
