# scratch.sh - what the headless runner's shell tests share: the program ($bin, the first
# argument), a scratch folder ($work) as the current one, removed at exit even where a test took
# its write bit away, TAP from tap.sh, and run/line for one-run cases. Sourced after `set -u`.
here=$(cd "$(dirname "$0")" && pwd)
bin=$(readlink -f "$1")
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
cd "$work" || exit 1
. "$here/tap.sh"
isolate_home "$work"
dump() { cat out err 2>/dev/null | tail -20; }

# run NAME EXPECTED_STATUS PATTERN ARGS...: the status, and PATTERN in the output.
run() {
    local name=$1 want=$2 pattern=$3
    shift 3
    timeout 30 "$bin" --headless --quiet "$@" >out 2>err </dev/null
    got=$?
    check "$name" '[ "$got" = "$want" ] && { [ -z "$pattern" ] || grep -q -E -- "$pattern" out err; }'
}
line() { printf '%s\n' "$@" > s.scene; }
