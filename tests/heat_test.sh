#!/usr/bin/env bash
# The muscle's heat as a user meets it (README, The model: Muscle): one warning line exactly when
# the muscle passes tmax (also under --quiet), ambient in C or K, the temp_C column only on
# request, the summaries of any column, and the commands' refusals.
# Prints TAP. Usage: heat_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"

# the paper's case peaks at 150.65 C with a 25 C room
paper='power 3.4W/cm; at 20s power 0; run 30s'
run "no warning below tmax" 0 '' -c "set tmax 151C; $paper"
check "  and it prints nothing below tmax" '[ ! -s out ] && [ ! -s err ]'
run "one warning line past tmax, under --quiet too" 0 \
    '^warning: the muscle passed tmax 150 C at t = 20.1[0-9] s \(peak 150.6[0-9] C\)$' \
    -c "set tmax 150C; $paper"
check "  exactly one" '[ "$(grep -c warning out)" = 1 ]'
run "a warmer room passes the same tmax" 0 '^warning: the muscle passed tmax 151 C' \
    -c "ambient 26C; set tmax 151C; $paper"
run "ambient in K" 0 'peak 150.6[0-9] C' -c "ambient 298.15K; set tmax 100C; $paper"
run "the limit keeps the muscle below tmax: no warning" 0 '' \
    -c "set tmax 150C; limit tmax on; $paper"
check "  and it prints nothing with the limit on" '[ ! -s out ]'
run "expect peak temp_C reads the absolute temperature" 0 '' \
    -c "$paper; expect peak temp_C < 151C; expect peak temp_C > 150C; expect peak temp < 126K"
run "expect final force, min and maxabs of any column" 0 '' \
    -c "$paper; expect final force < 1N; expect min tau1 >= 0Nm; expect maxabs w1 > 1deg/s; keep f peak force; expect peak force == \$f tol 0N"
run "t90 is for angles only" 2 't90 force: no such summary' -c "$paper; expect t90 force > 1s"
run "the default trace has no temp_C column" 0 '' --csv plain.csv -c 'power 3.4W/cm; run 0.1s'
check "  its header is the usual one" '! grep -q temp_C plain.csv && head -1 plain.csv | grep -q "stop3$"'
run "csv with temp_C adds it last" 0 '' -c 'csv hot.csv with temp_C; power 3.4W/cm; run 0.1s'
check "  after stop3, 25 C plus the rise" \
    'head -1 hot.csv | grep -q ",stop3,temp_C$" && awk -F, "NR==2 && \$NF==25" hot.csv | grep -q .'
run "csv with an unknown column is refused" 2 "csv with: no column 'tempC'" -c 'csv x.csv with tempC'
run "limit takes tmax only" 2 "limit: unexpected 'tpeak' \(usage: limit tmax on" -c 'limit tpeak on'
run "a band out of range is refused" 2 'band' -c 'limit tmax on band 0K'
run "cooling takes natural, fan F or water" 2 "cooling: unexpected 'ice'" -c 'cooling ice'
run "ambient takes a temperature" 2 "not a unit" -c 'ambient 25mm'
says() { timeout 30 "$bin" --headless "$@" >out 2>err </dev/null; }
says -c 'set tmax 1000C; control q1 pid target 8deg; tune control run 40s'
free=$(grep "after :" out)
says -c 'set tmax 150C; control q1 pid target 8deg; tune control run 40s'
check "tune control refuses gains whose run passes tmax" \
    'grep "after :" out | grep -qv "passes tmax" && [ "$(grep "after :" out)" != "$free" ]'
says -c 'set tmax 130C; control q1 pid target 8deg; tune control run 40s'
check "  and says when the gains it starts from pass it already" \
    'grep "before:" out | grep -q "; the muscle passes tmax$"'

says -c 'help summary'
check "help summary lists the columns of the table" 'grep -q "peak, min, maxabs, final of: t, power, temp, .*temp_C" out'
says -c "$paper"
check "the summary has the muscle's peak" 'grep -q "^muscle peak 150.6[0-9] C (rise 125.6[0-9] K)" out'
finish
