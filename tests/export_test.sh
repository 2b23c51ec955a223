#!/usr/bin/env bash
# Figures for slides: `export plot`, `export finger` and `export gnuplot` of a headless run. The
# SVG must parse as XML (xmllint) and hold every series with every sample, the axes with units
# and the legend; the gnuplot script must draw its PNG when gnuplot is installed.
# Prints TAP. Usage: export_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"
points() { xmllint --xpath "string(//*[local-name()='polyline'][@id='$2']/@points)" "$1" | wc -w; }

"$bin" --headless --quiet -c 'power 3.4W/cm; at 20s power off; run 45s; export plot p.svg;
    export plot d.svg deflection; export finger f.svg; export gnuplot fig.gp' >out 2>err
check "the exports succeed" '[ $? = 0 ] && [ -s p.svg ] && [ -s f.svg ] && [ -s fig.gp ] && [ -s fig.csv ]'
if command -v xmllint >/dev/null; then
    check "the plot SVG is well-formed XML" 'xmllint --noout p.svg d.svg f.svg 2>err'
    check "it holds q1, q2 and q3, each with all 4501 samples" \
        '[ "$(points p.svg q1)" = 4501 ] && [ "$(points p.svg q2)" = 4501 ] && [ "$(points p.svg q3)" = 4501 ]'
    check "its axes name their units and its legend the series" \
        'grep -q ">t (s)<" p.svg && grep -q ">joint angles (deg)<" p.svg && grep -q ">q2</text>" p.svg'
    check "the deflection plot is in mm" 'grep -q "fingertip deflection (mm)" d.svg && [ "$(points d.svg defl)" = 4501 ]'
    check "the finger SVG has the four joints now and the fingertip's trail" \
        '[ "$(points f.svg finger)" = 4 ] && [ "$(points f.svg trail)" = 4501 ]'
else
    for _ in 1 2 3 4 5; do ok "# SKIP xmllint is not installed"; done
fi
check "the gnuplot data are the samples in display units" \
    '[ "$(head -1 fig.csv)" = "t_s,q1,q2,q3" ] && [ "$(wc -l < fig.csv)" = 4502 ]'
if command -v gnuplot >/dev/null; then
    check "gnuplot draws the script's PNG" 'gnuplot fig.gp 2>err && [ "$(head -c 4 fig.png | tail -c 3)" = PNG ]'
else
    ok "# SKIP gnuplot is not installed"
fi
"$bin" --headless -c 'export plot early.svg' >out 2>err
check "nothing to export before a run says so" '[ $? = 2 ] && grep -q "nothing has run yet" err'
printf 'run 1s\nexport plot /tmp/fb-evil-%s.svg\n' "$$" > evil.scene
"$bin" --headless evil.scene >out 2>err
check "a scene's export outside its folder is refused" 'grep -q "evil.scene:2:" err && [ ! -e /tmp/fb-evil-$$.svg ]'
finish
