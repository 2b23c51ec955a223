#!/usr/bin/env bash
# How a headless run ends: `help` is an answer (--quiet prints it, no empty summary follows), the
# summary table only after something ran, and a tally of the expectations when there were any.
# Prints TAP. Usage: headless_report_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"

# says NAME ARGS...: runs without --quiet (run from scratch.sh adds it)
says() { timeout 30 "$bin" --headless "$@" >out 2>err </dev/null; got=$?; }

run "--quiet prints help, the answer asked for" 0 '^commands \(help COMMAND' -c 'help'
run "--quiet prints help units" 0 'angle +shown in deg' -c 'help units'
says -c 'help units'
check "help is not followed by an empty summary table" '[ $got = 0 ] && grep -q "shown in deg" out && ! grep -q "^summary:" out'
says -c 'material nylon; thickness 0.6mm'
check "a run with no run prints no summary" '[ $got = 0 ] && ! grep -q "summary" out err'
says -c 'run 1s'
check "a run prints its summary" '[ $got = 0 ] && grep -q "^summary: t = 1 s, 101 samples" out'
check "no expectations, no tally" '! grep -q "expectation" out'

says -c 'run 1s; expect q1 < 5deg; expect q1 > 5deg; expect t == 1s tol 0s'
check "the run ends with the tally" '[ $got = 1 ] && [ "$(tail -1 out)" = "3 expectations: 2 passed, 1 failed" ]'
says -c 'run 1s; expect q1 < 5deg'
check "one expectation is one" '[ $got = 0 ] && [ "$(tail -1 out)" = "1 expectation: 1 passed, 0 failed" ]'
run "--quiet says the tally when one failed" 1 '^2 expectations: 1 passed, 1 failed$' \
    -c 'run 1s; expect q1 < 5deg; expect q1 > 5deg'
timeout 30 "$bin" --headless --quiet -c 'run 1s; expect q1 < 5deg' >out 2>err </dev/null
check "--quiet stays silent when all passed" '[ $? = 0 ] && [ ! -s out ] && [ ! -s err ]'
says --csv - -c 'run 0.05s; expect q1 < 5deg'
check "with the trace on standard output the tally goes to standard error" \
    '[ $got = 0 ] && grep -q "^1 expectation: 1 passed, 0 failed" err && ! grep -q expectation out'
says -c 'run 1s; expect q1 < 5deg; reset; run 1s; expect q1 > 5deg'
check "reset starts the tally again, as it does the failures" '[ $got = 1 ] && [ "$(tail -1 out)" = "1 expectation: 0 passed, 1 failed" ]'
finish
