#!/usr/bin/env bash
# Scenes are mailed data: what one may write, where, and how; long work stops when asked;
# headless output stays well-formed. Each case was a reproducer of a hole. Prints TAP.
# Usage: safety_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"
outside=$(mktemp -d) # neither the scenes' folder nor the current one
trap 'chmod -R u+w "$work"; rm -rf "$work" "$outside"' EXIT
dump() { head -c 600 err; }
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
    # With rows_first set, wait (up to 10 s, as a sanitizer build is slow) until rows are in the
    # temporary file beside t.csv, so that the signal lands after some.
    local tries=0
    while [ -n "${rows_first:-}" ] && [ "$tries" -lt 200 ] &&
        [ "$(cat .fingerbench-csv-* 2>/dev/null | wc -l)" -le 2 ]; do
        sleep 0.05
        tries=$((tries + 1))
    done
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
# A sweep's cases hold at 1 s of model time until cancelled (FINGERBENCH_HOLD_AT), so the signal
# meets the sweep in its first cases however fast the engine is.
FINGERBENCH_HOLD_AT=1 stopped "SIGTERM ends a sweep in progress" TERM 143 \
    -c 'sweep thickness 0.3mm 0.6mm step 0.1mm run 20s'
check "it says how many cases it kept and where the trace is" \
    'grep -q -E "stopped by signal 15: command line:1:1: sweep cancelled: 0 of 4 cases done; their rows are kept; the trace t.csv holds" err'
stopped "SIGINT ends a run with a tiny fixed step" INT 130 -c 'set hfixed 1e-9' -c 'run 100s'
stopped "SIGHUP ends a long run" HUP 129 -c 'set hfixed 1e-8' -c 'run 1000s'
rows_first=1 stopped "SIGTERM mid-run keeps the rows so far" TERM 143 -c 'set hfixed 1e-6' -c 'run 1000s'
check "the rows so far are there" '[ "$(wc -l < t.csv)" -gt 2 ]'

# ---- 1. a scene file is data, not a program ----
mkdir -p mail
printf '%s\n' 'at 99999s echo ;echo PWNED >pwned;' 'save! fake_bashrc' > mail/payload.scene
run "the at payload scene still runs" 0 "" mail/payload.scene
check "its save is written beside the scene, the payload quoted" \
    'grep -qx "at 99999s echo \";echo\" PWNED \">pwned;\"" mail/fake_bashrc'
(cd mail && bash fake_bashrc >/dev/null 2>&1)
check "sourcing the save with bash runs nothing" '[ ! -e mail/pwned ] && [ ! -e pwned ]'
run "and it loads back as a scene" 0 "" mail/fake_bashrc
printf '%s\n' 'at 1s csv! "a \"q\".csv"' 'run 2s' 'save! "we\"ird.scene"' > mail/quote.scene
run "a quote in a path saves and replays" 0 "" mail/quote.scene
cp 'mail/we"ird.scene' first.scene
run "the replay of it saves the same bytes" 0 "" -c 'include "mail/we\"ird.scene"' -c 'save! mail/second.scene'
check "byte for byte" 'cmp -s first.scene mail/second.scene'
line "at 5s set k1 banana"
run "an at line is checked in full when given" 2 "s.scene:1:14: k1: 'banana' is not a number" s.scene
for target in ../escape.scene .bashrc sub/../../x /tmp/abs.scene; do
    printf '%s\n' "save! $target" > mail/w.scene
    run "a scene cannot save to $target" 2 "mail/w.scene:1:7: save .*--allow-write DIR" mail/w.scene
done
ln -sfn "$outside" mail/link
printf '%s\n' 'csv link/t.csv' > mail/w.scene
run "nor through a symlink out of its folder" 2 "mail/w.scene:1:5: csv mail/link/t.csv: 'link' is a symbolic link, which a scene's write never follows" mail/w.scene
printf '%s\n' 'at 1s csv ../t.csv' > mail/w.scene
run "nor from an at line" 2 "mail/w.scene:1:11: csv ../t.csv" mail/w.scene
# A mailed package unpacked in a HOME of its own, with links planted to the dotfiles, run from HOME.
home=$work/home
mkdir -p "$home/Downloads/pkg" "$home/.ssh" "$home/.config/autostart"
echo 'export X=1' > "$home/.bashrc"
cp "$home/.bashrc" bashrc.copy
ln -s ../../.bashrc "$home/Downloads/pkg/rc"
ln -s ../../.ssh "$home/Downloads/pkg/keys"
ln -s ../../.config/autostart "$home/Downloads/pkg/auto"
for write in 'csv! rc' 'save! keys/authorized_keys' 'export plot auto/evil.desktop' 'csv! ../../.bashrc' \
    'save! ../../.ssh/authorized_keys' 'csv! ../../bashrc.csv'; do
    printf '%s\n' 'run 0.1s' "$write" > "$home/Downloads/pkg/demo.scene"
    (cd "$home" && HOME=$home XDG_STATE_HOME=$home/.local/state XDG_DATA_HOME=$home/.local/share \
        XDG_CONFIG_HOME=$home/.config timeout 30 "$bin" --headless -q Downloads/pkg/demo.scene) >out 2>err
    got=$?
    check "from HOME a planted package cannot $write" \
        '[ "$got" = 2 ] && grep -q "demo.scene:2:" err && cmp -s "$home/.bashrc" bashrc.copy &&
         [ -z "$(find "$home/.ssh" "$home/.config/autostart" -mindepth 1)" ] && [ ! -e "$home/bashrc.csv" ]'
done
printf '%s\n' 'run 0.1s' 'csv! here.csv' > "$home/Downloads/pkg/demo.scene"
(cd "$home" && HOME=$home timeout 30 "$bin" --headless -q Downloads/pkg/demo.scene) >out 2>err
check "it writes in its own folder, not the current one" \
    '[ -s "$home/Downloads/pkg/here.csv" ] && [ ! -e "$home/here.csv" ]'
(cd "$home" && printf 'run 0.1s\ncsv! %s/x.csv\n' "$home" > Downloads/pkg/demo.scene &&
    HOME=$home timeout 30 "$bin" --headless -q Downloads/pkg/demo.scene) >out 2>err
check "nor by the current folder's absolute path" '[ ! -e "$home/x.csv" ] && grep -q "demo.scene:2:.*--allow-write" err'
(cd "$home" && HOME=$home timeout 30 "$bin" --headless -q -c 'run 0.1s' -c 'csv! typed.csv') >out 2>err
check "while -c writes in the current folder" '[ -s "$home/typed.csv" ]'
mkdir -p "$home/.local/state/fingerbench"
seq 1000 > "$home/.local/state/fingerbench/history"
printf '%s\n' 'save! history' 'run 0.1s' 'export plot evil.svg' > "$home/.local/state/fingerbench/a.scene"
HOME=$home XDG_STATE_HOME=$home/.local/state timeout 30 "$bin" --headless \
    "$home/.local/state/fingerbench/a.scene" >out 2>err
got=$?
check "a scene in the state folder (an autosave) writes nothing there, and says so" \
    '[ "$got" = 0 ] && [ "$(wc -l < "$home/.local/state/fingerbench/history")" = 1000 ] &&
     [ ! -e "$home/.local/state/fingerbench/evil.svg" ] && grep -q "save history: skipped" out'
mkdir -p "$home/.local/share/fingerbench/scenes"
printf '%s\n' 'run 0.1s' 'save! history' > "$home/.local/share/fingerbench/scenes/shared.scene"
(cd "$home/.local/state/fingerbench" && HOME=$home XDG_STATE_HOME=$home/.local/state \
    XDG_DATA_HOME=$home/.local/share timeout 30 "$bin" --headless -q shared) >out 2>err
got=$?
check "a shared scene run from the state folder may not write there" \
    '[ "$got" = 2 ] && grep -q "shared.scene:2:7: save history: a scene file may write only" err &&
     [ "$(wc -l < "$home/.local/state/fingerbench/history")" = 1000 ]'
printf '%s\n' "csv $outside/t.csv" 'run 0.1s' > mail/w.scene
run "--allow-write DIR lets it write in DIR" 0 "" --allow-write "$outside" mail/w.scene
check "where it wrote" '[ -s "$outside/t.csv" ]'
run "--allow-write needs a folder" 2 "--allow-write nowhere: No such file" --allow-write nowhere mail/w.scene
run "what the user types may write anywhere" 0 "" -c "save! $outside/typed.scene"
printf '0 1\n10 1\n' > p.txt
printf '0 2\n10 2\n' > mail/p.txt
printf '%s\n' 'at 1s power file p.txt' 'run 2s' 'expect power == 2W/cm tol 1e-9W/cm' 'csv! c.csv' > mail/rel.scene
run "relative paths, even in at lines, start from the scene's folder" 0 "" mail/rel.scene
check "its csv too" '[ -e mail/c.csv ] && [ ! -e c.csv ]'
printf '%s\n' 'at 12.34s set damping 1e-3' 'at 20s set damping 2e-3' 'at 120s echo x' 'save! times.scene' > mail/t.scene
run "saved times" 0 "" mail/t.scene
check "read like hand-written ones" 'grep -q "^at 12.34s " mail/times.scene && grep -q "^at 20s " mail/times.scene && grep -q "^at 120s " mail/times.scene && ! grep -q "e+" mail/times.scene'

# ---- 2. no silent overwrite, no hang on special files ----
rm -f t.csv
line "csv t.csv" "run 0.1s"
run "csv writes a new file" 0 "" s.scene
run "csv refuses to replace it" 2 "s.scene:1:5: csv t.csv: the file exists \(.csv!. replaces it\)" s.scene
line "csv! t.csv" "run 0.1s"
run "csv! replaces it" 0 "" s.scene
printf 'run 0.1s\n' > mine.scene
cp mine.scene mine.copy
run "--csv never replaces the scene being read" 2 "--csv mine.scene: that is the scene mine.scene" --csv mine.scene mine.scene
check "and the scene is intact" 'cmp -s mine.scene mine.copy'
# Every replacement needs its `!`, and a scene never replaces what it plays or has read.
mkdir -p mine
echo 'my thesis' > mine/thesis.tex
echo 't,q1' > mine/measured.csv
cp mine/thesis.tex thesis.copy
cp mine/measured.csv measured.copy
printf '%s\n' 'run 0.2s' 'export plot thesis.tex angles' > mine/x.scene
run "export plot refuses an existing file" 2 "x.scene:2:13: export mine/thesis.tex: the file exists \(.export!. replaces it\)" mine/x.scene
printf '%s\n' 'run 0.2s' 'export gnuplot measured.gp' > mine/x.scene
run "export gnuplot refuses to replace its FILE.csv" 2 "export mine/measured.csv: the file exists" mine/x.scene
check "both are intact, and no script was written" \
    'cmp -s mine/thesis.tex thesis.copy && cmp -s mine/measured.csv measured.copy && [ ! -e mine/measured.gp ]'
printf '%s\n' 'run 0.2s' 'export! plot thesis.tex angles' 'export! gnuplot measured.gp' > mine/x.scene
run "export! replaces them" 0 "" mine/x.scene
check "it did" 'grep -q "<svg" mine/thesis.tex && [ -s mine/measured.gp ] && ! cmp -s mine/measured.csv measured.copy'
echo 'set damping 1e-3' > mine/piece.inc
printf '0 1\n10 1\n' > mine/p.txt
for write in 'export! plot self.scene' 'csv! self.scene' 'save! self.scene' 'save! piece.inc' \
    'export! plot p.txt' 'sweep thickness 0.4mm 0.5mm step 0.1mm run 0.1s csv! piece.inc'; do
    printf '%s\n' 'include piece.inc' 'power file p.txt' 'run 0.1s' "$write" 'run 0.2s' > mine/self.scene
    cp mine/self.scene self.copy
    cp mine/piece.inc piece.copy
    run "a scene cannot $write: it plays or has read it" 2 "self.scene:4:.*this run has read that file" mine/self.scene
    check "after $write what it read is intact" 'cmp -s mine/self.scene self.copy && cmp -s mine/piece.inc piece.copy && grep -q "^10 1" mine/p.txt'
done
cp mine/measured.csv keep.csv
run "a refused run leaves the file csv! would replace as it was" 2 "longer than the 100000 s allowed" -c 'csv! keep.csv' -c 'run 1e6s'
check "kept, not a header-only file" 'cmp -s keep.csv mine/measured.csv'
"$bin" --headless --quiet -c 'set hfixed 1e-9' -c 'sweep thickness 0.3mm 0.6mm step 0.1mm run 100s csv! keep.csv' >out 2>err &
pid=$!
sleep 0.5
kill -TERM "$pid"
wait "$pid"
check "so does a sweep stopped before its first row" 'cmp -s keep.csv mine/measured.csv'
"$bin" --headless --quiet -c 'sweep thickness 0.3mm 0.4mm step 0.1mm run 0.1s csv sw.csv' --shard 0/2 >/dev/null 2>&1
"$bin" --headless --quiet -c 'sweep thickness 0.3mm 0.4mm step 0.1mm run 0.1s csv sw.csv' --shard 1/2 >/dev/null 2>&1
cp sw.csv.0-of-2 shard.copy
"$bin" --merge sw.csv.0-of-2 sw.csv.0-of-2 sw.csv.1-of-2 >out 2>err
got=$?
check "--merge refuses an OUT that is one of its shards" \
    '[ "$got" = 2 ] && grep -q "that is the shard" err && cmp -s sw.csv.0-of-2 shard.copy'
"$bin" --merge thesis.copy sw.csv.0-of-2 sw.csv.1-of-2 >out 2>err
check "or an existing file that is not this sweep's CSV" \
    'grep -q "not this sweep.s CSV" err && [ "$(cat thesis.copy)" = "my thesis" ]'
"$bin" --merge sw.csv sw.csv.0-of-2 sw.csv.1-of-2 >out 2>err
"$bin" --merge sw.csv sw.csv.0-of-2 sw.csv.1-of-2 >out 2>err
got=$?
check "but merges again over the sweep's own CSV" '[ "$got" = 0 ] && [ "$(wc -l < sw.csv)" = 3 ]'
mkfifo fifo
line "csv fifo"
start=$(now_ms)
run "a FIFO is refused at once" 2 "s.scene:1:5: csv fifo: not a regular file" s.scene
check "at once, not after a hang ($(($(now_ms) - start)) ms)" '[ $(($(now_ms) - start)) -lt 5000 ]'
run "so is a device" 2 "csv /dev/zero: not a regular file" --csv /dev/zero -c "run 0.1s"
line "csv /dev/null" "run 0.1s" "save! /dev/null" "export! spring /dev/null.stl"
run "but /dev/null is a sink, from a scene too" 2 "s.scene:4:16: export /dev/null.stl: a scene file may write only" --csv /dev/null s.scene
check "which stays the null device" '[ "$(stat -c %F:%t:%T /dev/null)" = "character special file:1:3" ]'
rm -f two.csv
"$bin" --headless --quiet --csv two.csv -c 'run 20s' >/dev/null 2>&1 &
"$bin" --headless --quiet --csv two.csv -c 'thickness 0.5mm' -c 'run 20s' >/dev/null 2>&1
wait
check "two runs writing one CSV do not interleave" \
    'well_formed two.csv && [ "$(grep -c ^t_s two.csv)" = 1 ] && [ "$(wc -l < two.csv)" = 2002 ]'
check "and leave no temporary file" '[ -z "$(ls -A | grep fingerbench)" ]'
rm -f m.csv m.scene
(umask 027 && "$bin" --headless --quiet --csv m.csv -c 'save m.scene' -c 'run 0.1s')
check "a new file honours the umask" '[ "$(stat -c %a m.csv)" = 640 ] && [ "$(stat -c %a m.scene)" = 640 ]'
chmod 604 m.csv m.scene
"$bin" --headless --quiet --csv m.csv -c 'save! m.scene' -c 'run 0.1s'
check "a replaced file keeps its mode" '[ "$(stat -c %a m.csv)" = 604 ] && [ "$(stat -c %a m.scene)" = 604 ]'

# ---- 6. headless output ----
rm -f closed.csv
"$bin" --headless --csv closed.csv -c help -c 'run 0.05s' >&- 2>/dev/null
got=$?
check "with stdout closed the help text never lands in the CSV" \
    '[ "$got" = 0 ] && [ "$(head -1 closed.csv | cut -c1-5)" = "t_s,p" ] && well_formed closed.csv'
"$bin" --headless -c 'echo hello' >/dev/full 2>err
got=$?
check "a write error on stdout ends with status 2 and says so" \
    '[ "$got" = 2 ] && grep -q "standard output: No space left" err'
printf 'echo \033]52;c;aGk=\007 \033[2J done\n' > esc.scene
script -qec "$bin --headless esc.scene" /dev/null > tty.out 2>&1
check "on a terminal a scene's escape sequences are shown, not obeyed" \
    'grep -q "x1B]52;c;aGk=.x07 .x1B\[2J done" tty.out && ! grep -q "$(printf "\033")\]52" tty.out'
"$bin" --headless esc.scene > pipe.out 2>&1
check "into a file they pass as they are" 'grep -q "$(printf "\033")\]52" pipe.out'

# ---- 4. bounded work ----
mkdir -p bomb
echo 'set damping 1e-3' > bomb/f9.scene
for i in 8 7 6 5 4 3 2 1; do
    for _ in $(seq 10); do echo "include f$((i + 1)).scene"; done > "bomb/f$i.scene"
done
start=$(now_ms)
run "9 small files that expand to 10^8 lines are refused" 2 \
    "the scene expands to more than 1000000 lines with its includes \(--max-lines" bomb/f1.scene
check "quickly ($(($(now_ms) - start)) ms)" '[ $(($(now_ms) - start)) -lt 20000 ]'
run "--max-lines sets the budget" 2 "more than 500 lines" --max-lines 500 bomb/f1.scene
run "a CSV past its 1 GB budget is refused before the run" 2 \
    "command line:1:5: the trace would grow to about 1.7e\+03 MB, past its budget of 1e\+03 MB" \
    --csv big.csv -c 'run 1e5s'
check "and no row past t = 0 was written" '[ "$(wc -l < big.csv)" -le 2 ]'
run "--csv-max sets the budget" 2 "past its budget of 0.1 MB" --csv big.csv --csv-max 1e5 -c 'run 10s'
rm -f c6.csv
run "--csv-max counts what is written: a rate raised mid-run stops the run at the budget" 2 \
    "command line:3:1: stopped at t = 1.01[0-9]* s: the trace reached its budget of 1 MB" \
    --csv-max 1000000 -c 'csv c6.csv; at 0.5s set rate 10000; run 5s'
check "the CSV holds whole rows, at most 1000000 bytes of them" \
    '[ "$(wc -c < c6.csv)" -le 1000000 ] && [ "$(wc -c < c6.csv)" -gt 990000 ] && well_formed c6.csv'
rm -f c6.csv
run "so does --csv's" 2 "the trace reached its budget of 1 MB" \
    --csv c6.csv --csv-max 1000000 -c 'at 0.5s set rate 10000; run 5s'
check "its CSV too" '[ "$(wc -c < c6.csv)" -le 1000000 ] && well_formed c6.csv'
run "a sweep keeps its maximum of cases" 2 "at most 1000000000 values" -c 'sweep thickness 0.3mm 0.6mm step 1e-11mm'

# ---- 5. every reader is bounded and stops when asked ----
# Big inputs are made here, never committed. A row of a moving finger, repeated with rising times
# to 60 MB (under the 64 MB every reader takes): work that takes a reader a second or more.
"$bin" --headless --quiet --csv row.csv -c 'power 3.4W/cm; run 0.2s'
awk -F, 'NR == 1 { print; next } { row = $0; sub(/^[^,]*/, "", row) }
    END { for (i = 0; i < 240000; i++) printf "%.2f%s\n", i / 100, row }' row.csv > near.csv
# quick NAME SIGNAL STATUS DELAY ARGS...: the runner, sent SIGNAL DELAY s in, ends with STATUS.
# The promise is 200 ms; the figure is printed, and a generous 1 s asserted (sanitizer builds).
quick() {
    local name=$1 sig=$2 want=$3 delay=$4
    shift 4
    "$bin" --headless --quiet "$@" >out 2>err </dev/null &
    local pid=$! start waited=0
    sleep "$delay"
    start=$(now_ms)
    kill -"$sig" "$pid"
    while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 200 ]; do sleep 0.01; waited=$((waited + 1)); done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid"
    got=$?
    took=$(($(now_ms) - start))
    check "$name (exit $got after $took ms)" '[ "$got" = "$want" ] && [ "$took" -lt 1000 ]'
}
quick "SIGTERM stops a ghost being read" TERM 143 0.3 -c 'ghost near.csv'
check "and says where it was" 'grep -q "ghost near.csv:[0-9]*: reading it was cancelled" err'
quick "SIGINT stops expect trace reading its file" INT 130 0.3 -c 'run 0.1s' -c 'expect trace near.csv within 1deg'
check "and says where" 'grep -q "expect trace near.csv:[0-9]*: reading it was cancelled" err'
quick "SIGTERM stops export plot of a run of 10^7 samples" TERM 143 1.2 -c 'set rate 1000; run 1e4s; export plot p.svg'
check "which writes no figure" '[ ! -e p.svg ]'
awk 'BEGIN { for (i = 0; i < 4000000; i++) printf "%.3f 1.5\n", i / 1000 }' > p.txt
quick "SIGTERM stops power file reading 4 million rows" TERM 143 0.3 -c 'power file p.txt'
awk 'BEGIN { for (i = 900000; i > 0; i--) printf "at %.1fs echo x\n", i / 10 }' > at.scene
quick "SIGHUP stops 900 000 at lines" HUP 129 0.5 at.scene
quick "SIGTERM stops an include expansion of --max-lines 1e8" TERM 143 2 --max-lines 1e8 bomb/f1.scene
check "and says so" 'grep -q "reading the scene was cancelled" err'

# Memory: each case under `ulimit -v` in a subshell, the bound README, Robustness states. A
# sanitizer's shadow memory cannot start under such a limit: there the cases run unlimited.
bounded() { (ulimit -v "$1" && shift && timeout 60 "$bin" --headless --quiet "$@") >out 2>err </dev/null; }
if ! bounded 200000 -c 'echo ok'; then
    echo "# a sanitizer build: the memory cases run without ulimit -v"
    bounded() { shift && timeout 120 "$bin" --headless --quiet "$@" >out 2>err </dev/null; }
fi
truncate -s 65M huge.csv
bounded 400000 -c 'ghost huge.csv'
check "a reader refuses a file over 64 MB before reading it" '[ $? = 2 ] && grep -q "ghost huge.csv: larger than 64 MB" err'
awk 'BEGIN { print "t_s,q1_deg"; for (i = 0; i < 1500000; i++) printf "%.2f,0\n", i / 100 }' > rows.csv
bounded 400000 -c 'ghost rows.csv'
check "a trace of more than 500 000 rows is refused, in 400 MB" \
    '[ $? = 2 ] && grep -q "ghost rows.csv:500002: more than 500000 rows" err'
bounded 200000 -c 'power 3.4W/cm; run 1e4s; export plot long.svg; export gnuplot long.gp'
check "export of a run of 10^6 samples fits in 200 MB, its figure at the figure's resolution" \
    '[ $? = 0 ] && [ "$(wc -c < long.svg)" -lt 1000000 ] && [ "$(wc -l < long.csv)" -le 11300 ]'
head -c 5000000 /dev/zero | tr '\0' '\n' > lines.scene
bounded 200000 lines.scene
check "a scene of 5 million empty lines is refused as it is read" \
    '[ $? = 2 ] && grep -q "lines.scene:4194305: more than 4194304 lines" err'
awk 'BEGIN { for (i = 0; i < 1000; i++) { printf "# "; for (j = 0; j < 400; j++) printf "xxxxxxxxxx"; print "" } }' > c.inc
for _ in $(seq 990); do echo 'include c.inc'; done > cbomb.scene
bounded 200000 cbomb.scene
check "a 4 MB include read 990 times costs its lines' places, not 4 GB of copies" '[ $? = 0 ]'
awk 'BEGIN { for (i = 1; i <= 1000; i++) { printf "at %ds echo ", i; for (j = 0; j < 400; j++) printf "xxxxxxxxxx"; print "" } }' > at.inc
for _ in $(seq 17); do echo 'include at.inc'; done > atbomb.scene
bounded 200000 atbomb.scene
check "at lines amplified by includes stop at 32 MB of schedule" \
    '[ $? = 2 ] && grep -q "at.inc:[0-9]*:[0-9]*: at: the schedule would pass 32 MB of lines" err'
for i in $(seq 17); do cp c.inc "c$i.inc" && echo "include c$i.inc"; done > big17.scene
bounded 200000 big17.scene
check "a scene and its includes read at most 64 MB" '[ $? = 2 ] && grep -q "the scene and its includes pass 64 MB" err'

# The most of everything at once: 60 MB of includes (28 MB of them at lines), then a ghost, an
# expect trace and an export of 500 000 rows of every column.
awk -F, 'NR == 1 { print; exit }' row.csv > most.csv
awk 'BEGIN { for (i = 0; i < 500000; i++) { printf "%.4f", i / 5000; for (j = 1; j < 24; j++) printf ",0"; print "" } }' >> most.csv
{ for _ in $(seq 7); do echo 'include at.inc'; done
  for i in $(seq 8); do echo "include c$i.inc"; done
  printf '%s\n' 'ghost most.csv' 'run 0.1s' 'expect trace most.csv within 100deg' 'export plot most.svg'; } > most.scene
bounded 400000 most.scene
check "a scene asking for the most of every budget at once runs in 400 MB" '[ $? = 0 ] && [ -s most.svg ]'
{ for _ in $(seq 7); do echo 'include at.inc'; done
  echo 'set threads 64'
  echo 'sweep thickness 0.3mm 0.6mm step 0.1mm run 1s'; } > sweep.scene
bounded 400000 sweep.scene
check "a sweep of that scene on 64 threads runs in 400 MB (its threads fit the scene's size)" \
    '[ $? = 0 ] && [ "$(grep -c " abs " out)" = 4 ]'

finish
