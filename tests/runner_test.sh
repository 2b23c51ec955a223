#!/usr/bin/env bash
# The headless runner as a user meets it: exit codes 0/1/2, byte-identical CSV on every run,
# --help and --version, no terminal and no stdin needed, every shipped scene passing.
# Prints TAP. Usage: runner_test.sh FINGERBENCH SCENES_DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$(readlink -f "$1")
scenes=$(readlink -f "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
. "$here/tap.sh"
isolate_home "$work"
dump() { cat out err 2>/dev/null; }
status() { "$@" >out 2>err </dev/null; echo $?; }

for scene in "$scenes"/*.scene; do
    check "scene $(basename "$scene") passes its expectations" \
        '[ "$(status env -u TERM "$bin" --headless --quiet "$scene")" = 0 ]'
done
check "exit 0 when all is well" '[ "$(status "$bin" --headless -c "run 1s; expect t == 1s tol 0s")" = 0 ]'
check "exit 1 when an expectation failed" '[ "$(status "$bin" --headless -c "run 1s; expect q1 > 5deg")" = 1 ]'
check "the failure names the line and the values" 'grep -q "command line:2: expect failed: q1 = -1.2" out'
check "exit 2 on an error" '[ "$(status "$bin" --headless -c "run 1s; bogus")" = 2 ]'
check "the error says where" 'grep -q "command line:2:2: unknown command .bogus." err'
check "exit 2 for a missing scene" '[ "$(status "$bin" --headless nosuch.scene)" = 2 ] && grep -q "nosuch.scene: No such file" err'
check "a scene on standard input (-) plays" \
    '[ "$(printf "run 2s\nexpect t == 2s tol 0s\n" | "$bin" --headless -q - >out 2>err; echo $?)" = 0 ]'
check "its errors are named stdin:LINE" \
    '[ "$(printf "run 1s\nbogus\n" | "$bin" --headless -q - >out 2>err; echo $?)" = 2 ] && grep -q "^fingerbench: stdin:2:1: unknown command" err'
check "the workbench refuses a scene on standard input" \
    '[ "$(status "$bin" -)" = 2 ] && grep -q "standard input (-) is for --headless" err'
check "--opt=value is --opt value" \
    '[ "$(status "$bin" --headless --quiet --csv=eq.csv -c "run 1s")" = 0 ] && [ -s eq.csv ]'
printf 'run 1s\nexpect t == 1s tol 0s\n' > ./-dash.scene
check "-- ends the options: a scene named like an option plays" \
    '[ "$(status "$bin" --headless --quiet -- -dash.scene)" = 0 ]'
check "an unknown option is named" \
    '[ "$(status "$bin" --headless --frobnicate)" = 2 ] && grep -q "unknown option .--frobnicate." err'
check "an option without its value says so" \
    '[ "$(status "$bin" --headless --csv)" = 2 ] && grep -q "a value is needed after .--csv." err'
check "exit 2 for an unknown option" '[ "$(status "$bin" --frobnicate)" = 2 ]'
check "--help explains the options" '[ "$(status "$bin" --help)" = 0 ] && grep -q -- "--headless" out'
check "--version names the program" '[ "$(status "$bin" --version)" = 0 ] && grep -q "^fingerbench [0-9]" out'
"$bin" --headless --csv a.csv --quiet </dev/null
"$bin" --headless --csv b.csv --quiet <&-
check "the default scene gives the same CSV bytes every run (stdin closed too)" 'cmp -s a.csv b.csv'
check "the CSV has the header and t = 0 .. 45 s at 100 Hz" \
    '[ "$(head -1 a.csv | cut -d, -f1-17)" = "t_s,power_Wcm,temp_K,force_N,tendon_N,tau1_Nm,tau2_Nm,tau3_Nm,q1_deg,q2_deg,q3_deg,w1_degs,w2_degs,w3_degs,tip_x_mm,tip_y_mm,defl_mm" ] && [ "$(wc -l < a.csv)" = 4502 ] && [ "$(tail -1 a.csv | cut -d, -f1)" = 45 ]'
check "--csv - writes the trace to stdout and the rest to stderr" \
    '"$bin" --headless --csv - -c "run 0.05s" >out 2>err && [ "$(wc -l < out)" = 7 ] && grep -q summary err'
check "the sample on a step shows the value after it" 'grep -q "^20,0," a.csv && grep -q "^19.99,3.4," a.csv'
# A trace goes to a regular file or to standard output: a full disk shows on the latter.
check "a full disk is an error, not a silent loss" '"$bin" --headless --csv - -c "run 1s" >/dev/full 2>err; [ $? = 2 ] && grep -q "No space left" err'
# The sample at the end of a run counts for expect, summary and keep (the end summary has it).
check "expect sees the last sample of a run" \
    '[ "$(status "$bin" --headless -c "power 3.4W/cm; run 45s; expect peak q1 > 11.3475")" = 0 ]'
check "summary right after run counts every sample, the last one included" \
    '"$bin" --headless -c "power 3.4W/cm; run 45s; summary" >out 2>err && [ "$(grep -c "4501 samples" out)" = 2 ] && ! grep -q "4500 samples" out'
check "keep reads the same peak as the end summary" \
    '[ "$(status "$bin" --headless -c "power 3.4W/cm; run 45s; keep p peak q1; expect q1 == \$p tol 0deg")" = 0 ]'
# One display unit per parameter: a bare stiffness is N m/deg, as the panel shows it.
check "a bare stiffness is read in N m/deg, the unit shown" \
    '"$bin" --headless -c "set k1 1.714e-4; get k1; set k2 0.01Nm/rad; get k2" >out 2>err && grep -q "^k1 = 0.0001714 N m/deg" out && grep -q "^k2 = 0.000174533 N m/deg" out'
check "help set gives stiffness ranges in N m/deg" \
    '"$bin" --headless -c "help k1" >out 2>err && grep -q "valid 1e-11 .. 2 N m/deg" out'
# Help that teaches: usage, each argument with its unit and range, an example; keys, units.
check "help CMD gives the usage, the arguments with units and ranges, an example" \
    '"$bin" --headless -c "help thickness" >out 2>err && grep -q "^usage: thickness \[JOINT\] VALUE" out && grep -q "VALUE  a length, mm by default, 0.05 .. 5 mm" out && grep -q "^example: thickness 0.6mm" out'
check "every command has its help entry with an example" \
    '"$bin" --headless -c "help" >out 2>err && names=$(sed -n "s/^  \([a-z!]*\) .*/\1/p" out) && [ "$(echo "$names" | wc -l)" -gt 25 ] && [ -z "$(for c in $names; do "$bin" --headless -c "help $c" 2>/dev/null | grep -q "^example: " || echo "$c"; done)" ]'
check "help summary says what t90 and peak mean" \
    '"$bin" --headless -c "help summary" >out 2>err && grep -q "t90 .*90 % of its peak" out && grep -q "peak .*largest value" out'
check "help keys lists the workbench keys" '"$bin" --headless -c "help keys" >out 2>err && grep -q "R .*replay" out && grep -q "F10" out'
check "help units gives each kind's unit and the units it takes" \
    '"$bin" --headless -c "help units" >out 2>err && grep -q "stiffness .*shown in N m/deg .*Nm/rad" out'
finish
