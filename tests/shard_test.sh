#!/usr/bin/env bash
# Sweeps across processes as a cluster runs them: 4 shards under GNU parallel, merged, give the
# bytes of the unsharded run; the progress line shows on a terminal only; results stay under
# --quiet; a scene's sweep csv is confined like its other writes. Prints TAP.
# Usage: shard_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"

cat > sweep.scene <<'SCENE'
power 3.4W/cm
at 20s power off
sweep thickness 0.3mm 0.8mm step 0.05mm material abs,nylon run 25s columns peak_q1,t90_q1,peak_defl csv sweep.csv
SCENE
"$bin" --headless --quiet sweep.scene >out 2>err
check "a sweep's rows are its output under --quiet" \
    '[ "$(grep -c " abs \| nylon " out)" = 22 ] && head -1 out | grep -q "thickness_mm material"'
check "its CSV has unit-named columns and a row per case" \
    '[ "$(head -1 sweep.csv)" = "thickness_mm,material,peak_q1_deg,t90_q1_s,peak_defl_mm" ] && [ "$(wc -l < sweep.csv)" = 23 ]'
check "the table and the CSV carry the same numbers" \
    '[ "$(tail -n +2 out | tr -s " " | sed "s/^ //; s/ /,/g")" = "$(tail -n +2 sweep.csv)" ]'
check "no progress line when stderr is not a terminal" '[ ! -s err ]'
mv sweep.csv whole.csv
if command -v parallel >/dev/null; then
    parallel --will-cite "$bin" --headless --quiet --shard {}/4 sweep.scene ::: 0 1 2 3 >/dev/null 2>&1
    "$bin" --merge merged.csv sweep.csv.3-of-4 sweep.csv.1-of-4 sweep.csv.0-of-4 sweep.csv.2-of-4 2>err
    check "4 shards run by GNU parallel merge into the unsharded bytes" 'cmp -s merged.csv whole.csv'
    check "--merge refuses a missing shard" \
        '! "$bin" --merge m.csv sweep.csv.0-of-4 sweep.csv.1-of-4 sweep.csv.3-of-4 2>err && grep -q "shard 2 of 4 is missing" err && [ ! -e m.csv ]'
else
    ok "# SKIP GNU parallel is not installed"
    ok "# SKIP GNU parallel is not installed"
fi
check "--shard takes K/N" '! "$bin" --headless --shard 4/4 sweep.scene 2>err && grep -q "0 <= K < N" err'
script -qfec "$bin --headless --quiet -c 'sweep thickness 0.3mm 1.5mm step 0.1mm run 60s'" /dev/null >out 2>&1 </dev/null
check "on a terminal the progress line shows" 'grep -q "sweep: [0-9]* of 13 cases" out'
printf 'sweep thickness 0.3mm 0.4mm step 0.1mm run 1s csv /tmp/fb-evil-%s.csv\n' "$$" > evil.scene
"$bin" --headless evil.scene >out 2>err
check "a scene's sweep csv outside its folder is refused" \
    'grep -q "evil.scene:1:" err && [ ! -e /tmp/fb-evil-$$.csv ]'
"$bin" --headless -c 'sweep thickness 0.3mm 0.4mm step 0.1mm run 1s csv whole.csv' >out 2>err
check "an existing file is kept unless csv!" 'grep -q "the file exists" err && cmp -s merged.csv whole.csv'
finish
