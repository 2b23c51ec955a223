# tmux.sh - a private tmux server for the workbench tests: start the program at a size, read its
# screen, wait for text or for its exit. Sourced with the test's arguments: $bin is the program
# (the first), $work a scratch folder removed at exit; sources tap.sh.
bin=$(readlink -f "$1")
work=$(mktemp -d)
. "$(dirname "${BASH_SOURCE[0]}")/tap.sh"
isolate_home "$work"
sock="fb$$"
trap 'tmux -L "$sock" kill-server 2>/dev/null; rm -rf "$work"' EXIT
T() { tmux -L "$sock" "$@"; }
# A session that outlives the others keeps the server up: killing the last session stops the
# server, racing the next new-session.
T -f /dev/null new-session -d -s keep "sleep 600"
screen() { T capture-pane -p -t fb 2>/dev/null; }
# Esc alone: the workbench tells it from Alt+key by the pause after it (25 ms), so the next key
# is sent after a longer one.
escape() { T send-keys -t fb Escape; sleep 0.1; }
dump() { screen; }

# start W H [-u VAR]... [VAR=VALUE]... [-- ARG...]: the workbench in session fb, HOME in $work
# unless -u HOME unsets it (each -u goes after the defaults); its exit status and the
# terminal's modes afterwards land in $work/status and $work/stty.
start() {
    local w=$1 h=$2 unset="" vars="" args=""
    shift 2
    while [ "${1:-}" = -u ]; do unset="$unset -u $2"; shift 2; done
    while [ $# -gt 0 ] && [ "$1" != -- ]; do vars="$vars $1"; shift; done
    [ "${1:-}" = -- ] && shift && args="$*"
    rm -f "$work/status" "$work/stty" "$work/frames"
    T kill-session -t fb 2>/dev/null
    T -f /dev/null new-session -d -s fb -x "$w" -y "$h" \
        "env HOME=$work LANG=C.UTF-8 FINGERBENCH_FRAME_LOG=$work/frames env $unset $vars $bin $args; \
         rc=\$?; stty -a > $work/stty; echo \$rc > $work/status; sleep 60"
}

# Wait up to 10 s: for the screen to match a pattern, to match it no more, for the program to exit.
wait_for() { for _ in $(seq 100); do screen | grep -q -E "$1" && return 0; sleep 0.1; done; return 1; }
wait_gone() { for _ in $(seq 100); do screen | grep -q -E "$1" || return 0; sleep 0.1; done; return 1; }
wait_exit() { for _ in $(seq 100); do [ -s "$work/status" ] && return 0; sleep 0.1; done; return 1; }
alive() { pgrep -f "^$bin\$" >/dev/null; }
