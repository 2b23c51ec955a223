#!/usr/bin/env bash
# The spread in the workbench, in tmux: once a run's drawn parts have run, the plot draws their
# p5..p95 band around the live trace, in braille and in ASCII, named in the legend; `spread off`
# takes it away; `export plot` draws it too. Prints TAP. Usage: spread_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"
cat > "$work/spread.scene" <<'SCENE'
power 3.4W/cm
at 10s power off
spread E 10% thickness 0.03mm n 40
run 20s
SCENE
# The marks of the plot under the legend and above the time axis, left of the finger pane:
# braille cells (the finger pane's are the same before and after), or in ASCII '.'s right of the
# y axis. Cells, not rows: `spread off` rescales the y axis to the live trace alone, which then
# spans more rows than it did beside the band.
marks_of() {
    if [ "$1" = braille ]; then
        screen | sed -n '3,26p' | LC_ALL=C grep -o $'\xe2[\xa0-\xa3][\x80-\xbf]' | wc -l
    else
        screen | sed -n '3,26p' | cut -c9-60 | grep -o '[.]' | wc -l
    fi
}

for kind in braille ascii; do
    if [ $kind = braille ]; then
        start 100 30 TERM=xterm-256color -- "$work/spread.scene"
    else
        start 100 30 TERM=xterm-256color NO_COLOR=1 LANG=C LC_ALL=C -- "$work/spread.scene"
    fi
    check "$kind: the band is named in the legend once the parts have run" \
        'wait_for "p5\.\.p95 \(40 parts\)"'
    T send-keys -t fb Space
    wait_for "PAUSED"
    with=$(marks_of $kind)
    T send-keys -t fb ':' 'spread off' Enter
    check "$kind: spread off takes the band and its legend entry away" 'wait_gone "p5\.\.p95"'
    without=$(marks_of $kind)
    check "$kind: the band is drawn around the trace ($with marks with it, $without without)" \
        '[ "$with" -ge $((without + 50)) ]'
    T send-keys -t fb q
    wait_exit
done

start 100 30 TERM=xterm-256color -- "$work/spread.scene"
wait_for "p5\.\.p95 \(40 parts\)"
T send-keys -t fb ':' "export plot $work/band.svg" Enter
check "export plot draws the band as shown: both edges of each series" \
    'wait_for "band.svg" && sleep 0.3 && grep -q "id=\"q1_p5\"" "$work/band.svg" && grep -q "id=\"q3_p95\"" "$work/band.svg"'
check "named once per series in the figure's legend" \
    '[ "$(grep -c ">q[123] p5\.\.p95 (40 parts)</text>" "$work/band.svg")" = 3 ]'
T send-keys -t fb q
wait_exit
finish
