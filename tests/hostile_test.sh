#!/usr/bin/env bash
# Hostile and broken input to the headless runner: each case must give a clear one-line error
# that says where and what (exit 2), or be read correctly (exit 0), never a crash or a hang.
# The garbage comes from a seed it prints: FB_TEST_SEED=N replays it. Prints TAP.
# Usage: hostile_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"
use_seed
dump() { head -c 600 err; }

: > empty.scene
run "an empty scene is fine" 0 "" empty.scene
random_bytes 4096 > garbage.scene
run "binary garbage is refused as not text or as bad words" 2 "garbage.scene:" garbage.scene
printf 'set damping 1e-3\nthick\0ness 0.4mm\n' > nul.scene
run "a NUL byte mid-line" 2 "nul.scene:2: line 2 holds a NUL byte" nul.scene
{ printf 'echo '; head -c 1048576 /dev/zero | tr '\0' 'x'; printf '\n'; } > long.scene
run "a 1 MB line" 2 "long.scene:1: line 1 is 1048581 bytes long; the most is 4096" long.scene
for i in $(seq 100000); do echo "set damping 1e-3"; done > many.scene
run "100 000 lines" 0 "" many.scene
printf 'thickness 0.6mm\r\nrun 1s\r\nexpect k1 > 0Nm/rad\r\n' > crlf.scene
run "CRLF line ends" 0 "" crlf.scene
printf '\xef\xbb\xbfthickness 0.6mm\nrun 0.1s\n' > bom.scene
run "a UTF-8 BOM" 0 "" bom.scene
printf 'echo caf\xc3\xa9 \xff\xfe\nmat\xffrial abs\n' > utf8.scene
run "invalid UTF-8 is shown escaped" 2 "utf8.scene:2:1: unknown command 'mat.xFFrial'" utf8.scene
"$bin" --headless --quiet --csv ref.csv -c 'run 0.1s' >/dev/null 2>&1
printf 'ghost ref.csv "b\xff\xfe"\n' > ghost.scene
run "a ghost's label with invalid UTF-8 is refused where it is written" 2 \
    "ghost.scene:1:15: ghost: the label 'b.xFF.xFE' holds a control character or invalid UTF-8" ghost.scene
printf 'pin "a\x01b"\n' > pin.scene
run "so is a pin's with a control character" 2 "pin.scene:1:5: pin: the label 'a.x01b' holds" pin.scene
printf 'ghost ref.csv "%s"\n' "$(printf 'x%.0s' $(seq 32))" > long_label.scene
run "and a label over 31 bytes" 2 "long_label.scene:1:15: ghost: a label is at most 31 bytes" long_label.scene
cp ref.csv "$(printf 'r\xc3.csv')"
printf 'ghost "r\xc3.csv"\n' > named.scene
timeout 30 "$bin" --headless named.scene >out 2>err </dev/null
check "the label taken from a file name that is not UTF-8 shows it escaped" \
    '[ $? = 0 ] && grep -q "^ghost r.xC3: 11 samples" out'
for v in 1e999 nan inf 0x10 1e-400; do
    line "set damping $v"
    run "the number $v" 2 "s.scene:1:13: " s.scene
done
line "set phi0 -0" "expect phi0 == 0deg tol 0deg"
run "-0 is zero" 0 "" s.scene
line "thickness 3N"
run "a unit that does not fit" 2 "s.scene:1:11: thickness: 'N' is not a unit for this value \(use mm" s.scene
line "set damping"
run "a missing value" 2 "s.scene:1:5: set: a word is missing at the end \(usage: set NAME VALUE\)" s.scene
line "set damping 1e-3 1e-3"
run "an extra word" 2 "s.scene:1:18: set: unexpected '1e-3' \(usage: set NAME VALUE\)" s.scene
line "include s.scene"
run "include of itself" 2 "s.scene includes itself \(an include cycle\)" s.scene
line "include nowhere.scene"
run "include of a missing file" 2 "s.scene:1:9: nowhere.scene: No such file or directory" s.scene
mkdir -p adir
line "include adir"
run "include of a directory" 2 "adir: not a regular file" s.scene
line "include /dev/zero"
run "include of /dev/zero" 2 "/dev/zero: not a regular file" s.scene
for i in $(seq 0 11); do echo "include d$((i + 1)).scene" > "d$i.scene"; done
echo "echo bottom" > d12.scene
run "a deep include chain" 2 "includes nest deeper than 8" d0.scene
line "run 5s" "at 2s power 1"
run "at a time in the past" 2 "s.scene:2:4: at 2 s is in the past: the model is at 5 s" s.scene
line "at -3s power 1"
run "at a negative time" 2 "s.scene:1:4: at: -3 s is outside 0 .. 100000 s" s.scene
line "run -1s"
run "run of a negative duration" 2 "s.scene:1:5: run: a duration must be >= 0 s" s.scene
line "run 1e9s"
run "run of an absurd duration" 2 "s.scene:1:5: a run of 1e\+09 s is longer than the 100000 s allowed" s.scene
printf '0 1\n2 3\n1 2\n' > unsorted.txt
line "power file unsorted.txt"
run "power file with unsorted times" 2 "unsorted.txt:3: field 1: time 1 s is not after the previous 2 s" s.scene
printf '0 1\n1\n' > column.txt
line "power file column.txt"
run "power file with a missing column" 2 "column.txt:2: 1 field where each row has 2" s.scene
printf '0 1\n' > one.txt
line "power file one.txt"
run "power file with one row" 2 "need at least two rows" s.scene
printf 'time,power\n0,0\n1,3.4\n5,3.4\n6,0\n' > good.txt
line "power file good.txt" "run 3s" "expect power == 3.4W/cm tol 1e-9W/cm"
run "a good power file with a header" 0 "" s.scene
mkdir -p ro && chmod 500 ro
line "save ro/x.scene"
if [ "$(id -u)" = 0 ]; then
    ok "save to a read-only folder # SKIP root writes anywhere"
else
    run "save to a read-only folder" 2 "save ro/x.scene: cannot write in its folder" s.scene
fi
line "save adir"
run "save to a path that is a directory" 2 "save adir: that is a folder" s.scene
run "save to /dev/full" 2 "save /dev/full: not a regular file" -c "save! /dev/full"
run "a CSV to a device is refused at once" 2 "csv /dev/full: not a regular file" --csv /dev/full -c "run 1s"
# Standard output a pipe whose reader has gone (`| true`): the FIFO's only reader has closed it
# before the run starts, so every write meets EPIPE.
mkfifo gone
(exec 3<gone) &
exec 4>gone
wait $!
timeout 30 "$bin" --headless --csv closed.csv -c 'help; help set; run 45s' >&4 2>err </dev/null
got=$?
exec 4>&-
check "a closed standard output is reported, not a death by SIGPIPE" \
    '[ "$got" = 2 ] && grep -q "^fingerbench: standard output: Broken pipe$" err'
check "and the --csv file is written whole, with no temporary file left" \
    '[ "$(wc -l < closed.csv)" = 4502 ] && [ -z "$(ls -A | grep "^\.fingerbench-csv-")" ]'
line "preset physical" "set stepper rk4" "set hfixed 10ms" "power 3.4" "run 10s"
run "a blow-up stops with the last good state, not a crash" 2 \
    "s.scene:5:1: the solver stopped at t = [0-9.e-]+ s: .*; the last good state is kept" s.scene
line "preset physical" "set stepper rkf45" "set maxsteps 1000" "power 3.4" "run 5s"
run "too stiff for the stepper: said, with advice" 2 "too stiff for it \(try .set stepper msbdf." s.scene
finish
