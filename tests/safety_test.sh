#!/usr/bin/env bash
# Scenes are mailed data: what one may write, where, and how; long work stops when asked;
# headless output stays well-formed. Each case was a reproducer of a hole. Prints TAP.
# Usage: safety_test.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$(readlink -f "$1")
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
cd "$work" || exit 1
. "$here/tap.sh"
dump() { head -c 600 err; }

# run NAME EXPECTED_STATUS PATTERN ARGS...: the status, and PATTERN in the output.
run() {
    local name=$1 want=$2 pattern=$3
    shift 3
    timeout 30 "$bin" --headless --quiet "$@" >out 2>err </dev/null
    got=$?
    check "$name" '[ "$got" = "$want" ] && { [ -z "$pattern" ] || grep -q -E -- "$pattern" out err; }'
}
line() { printf '%s\n' "$@" > s.scene; }
now_ms() { date +%s%3N; }
# Every row of a CSV has the header's 24 fields.
well_formed() { awk -F, 'NF != 24 { bad = 1 } END { exit bad || NR < 1 }' "$1"; }

# stopped NAME SIGNAL STATUS ARGS...: the runner, sent SIGNAL after 0.5 s, ends with STATUS
# within 2 s (generous: it stops within a step) and leaves a well-formed CSV.
stopped() {
    local name=$1 sig=$2 want=$3
    shift 3
    rm -f t.csv
    "$bin" --headless --quiet --csv t.csv "$@" >out 2>err </dev/null &
    local pid=$!
    sleep 0.5
    local start
    start=$(now_ms)
    kill -"$sig" "$pid"
    local waited=0
    while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 100 ]; do sleep 0.05; waited=$((waited + 1)); done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid"
    got=$?
    took=$(($(now_ms) - start))
    check "$name (exit $got after $took ms)" \
        '[ "$got" = "$want" ] && [ "$took" -lt 2000 ] && well_formed t.csv'
}

# ---- 3. long work stops when asked ----
stopped "SIGTERM ends a sweep of long runs" TERM 143 -c 'sweep thickness 0.3mm 0.6mm step 0.01mm run 2000s'
stopped "SIGINT ends a run with a tiny fixed step" INT 130 -c 'set hfixed 1e-9' -c 'run 100s'
stopped "SIGHUP ends a long run" HUP 129 -c 'set hfixed 1e-8' -c 'run 1000s'
stopped "SIGTERM mid-run keeps the rows so far" TERM 143 -c 'set hfixed 1e-7' -c 'run 1000s'
check "the rows so far are there" '[ "$(wc -l < t.csv)" -gt 2 ]'

finish
