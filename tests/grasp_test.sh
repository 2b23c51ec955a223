#!/usr/bin/env bash
# Objects from the command line (README, The model: Objects): every shipped scene without an
# object writes no contact columns, and with an object that never touches writes the same
# trace byte for byte; the command's range checks and warning; summaries, solve and sweep read
# the contact columns. Prints TAP. Usage: grasp_test.sh FINGERBENCH SCENES_DIR
set -u
scenes=$(readlink -f "$2")
. "$(cd "$(dirname "$0")" && pwd)/scratch.sh"

for scene in "$scenes"/*.scene; do
    name=$(basename "$scene")
    "$bin" --headless -q --csv plain.csv "$scene" >/dev/null 2>&1 </dev/null
    "$bin" --headless -q --csv far.csv -c "object circle 1mm at 900mm 900mm; include $scene" \
        >/dev/null 2>&1 </dev/null
    if grep -q '^object' "$scene"; then
        check "$name: its object gives the contact columns" \
            '[ "$(head -1 plain.csv | cut -d, -f25-)" = "contact_N,contact1_N,contact2_N,contact3_N" ]'
        continue
    fi
    check "$name: no object, no contact columns" \
        '[ "$(head -1 plain.csv | tr , "\n" | tail -1)" = stop3 ]'
    check "$name: an object that never touches leaves every column byte-identical" \
        'cut -d, -f1-24 far.csv | cmp -s - plain.csv'
done

run "a radius of 0 is refused" 2 "command line:1:15: object: the radius must be above 0" \
    -c "object circle 0mm at 30mm 10mm"
run "a negative stiffness is refused" 2 "command line:1:42: the stiffness -1 N/m is out of range .valid: 0 N/m .. 100000 N/m." \
    -c "object circle 5mm at 30mm 10mm stiffness -1N/m"
run "a negative damping is refused" 2 "the damping -1 N s/m is out of range .valid: 0 N s/m .. 100 N s/m." \
    -c "object circle 5mm at 30mm 10mm damping -1"
run "a unit of another kind is refused" 2 "command line:1:42: object: 'Nm' is not a unit" \
    -c "object circle 5mm at 30mm 10mm stiffness 3 Nm"
run "a fifth object is refused" 2 "object: at most 4 objects" \
    -c "object circle 1mm at 900mm 0mm; object circle 1mm at 900mm 1mm; object circle 1mm at 900mm 2mm; object circle 1mm at 900mm 3mm; object circle 1mm at 900mm 4mm"
run "an object over the straight finger is taken, with a warning" 0 \
    "object 1: warning: it overlaps the straight finger" -c "object circle 3mm at 20mm 1mm; run 0.1s"
run "object off leaves no contact columns" 0 "" --csv off.csv \
    -c "object circle 5mm at 30mm 10mm; object off; run 0.1s"
check "  (the trace ends at stop3)" '[ "$(head -1 off.csv | tr , "\n" | tail -1)" = stop3 ]'
run "expect reads the final contact force by the CSV header's name" 0 "" \
    -c "object circle 5mm at 30mm 10mm; power 3.4W/cm; run 20s; expect final contact_N > 0.02N; keep f final contact3; expect peak contact3_N >= \$f; expect min contact1 == 0N tol 0N"
run "solve finds the power for a squeeze" 0 "gives final contact = 0.05000 N" \
    -c "object circle 5mm at 30mm 10mm; solve power for final contact_N = 0.05N in 1W/cm 8W/cm run 20s"
run "sweep columns final_contact_N, and plot sweep of it" 0 "final_contact_N" \
    -c "object circle 5mm at 30mm 10mm; sweep power 2 4 step 1 run 20s columns final_contact_N; plot sweep final_contact_N; export plot squeeze.svg"
check "  (the squeeze-force curve's title names the column against the power)" \
    'grep -q "final_contact against power" squeeze.svg'
check "  (the squeeze grows with the power)" \
    'awk "/^ *[0-9]/ { v[n++] = \$3 } END { exit !(n == 3 && v[0] < v[1] && v[1] < v[2]) }" out'
"$bin" --headless -c "object circle 5mm at 30mm 10mm; power 3.4W/cm; run 20s; summary" >out 2>err
check "the summary has the contact forces" 'grep -q -E "^contact N +0\.0[0-9]+ +0\.00000" out'

run "save keeps every object" 0 "" \
    -c "object circle 5mm at 30mm 10mm; object circle 2mm at 10mm 8mm stiffness 1e4; run 1s; save kept.scene"
check "  (both object lines are in the saved scene)" '[ "$(grep -c "^object circle" kept.scene)" = 2 ]'
run "export finger draws each object" 0 "" \
    -c "object circle 5mm at 31mm 14mm pad 1mm; object circle 3mm at 10mm -8mm; power 3.4W/cm; run 20s; export finger fig.svg"
check "  (an outline and a legend entry per object, in a valid SVG)" \
    'grep -q "id=\"object1\"" fig.svg && grep -q "id=\"object2\"" fig.svg && grep -q ">object 2<" fig.svg && { ! command -v xmllint >/dev/null || xmllint --noout fig.svg; }'
finish
