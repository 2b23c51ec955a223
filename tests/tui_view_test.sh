#!/usr/bin/env bash
# What the workbench's panes look like at 80x24 in tmux: the finger figure (size, marks, legend,
# ASCII where braille may not render), themes, the plot's window and axes, pinned traces.
# Prints TAP. Usage: tui_view_test.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$(readlink -f "$1")
work=$(mktemp -d)
. "$here/tmux.sh"
export LC_ALL=C.UTF-8

# The finger pane starts where its title does; at 80x24 its canvas is rows 2-17, its legend row
# 18. perl (always in Debian) counts characters, where cut and mawk count bytes.
pane_rows() { screen | perl -CSD -ne 'BEGIN { $l = 0 } chomp; $l = index($_, "finger") if $. == 1;
    print substr($_, $l < 0 ? 0 : $l), "\n" if $. >= '"$1"' && $. <= '"$2"; }
pane_left() { screen | head -1 | perl -CSD -ne 'print index($_, "finger")'; }
figure_canvas() { pane_rows 2 17; }
figure_legend() { pane_rows 18 18; }
# Columns from the leftmost to the rightmost cell holding any of the characters in $1.
span() { figure_canvas | perl -CSDA -ne 'BEGIN { $set = shift @ARGV; $lo = 1e9; $hi = -1 }
    chomp; for my $i (0 .. length($_) - 1) { if (index($set, substr($_, $i, 1)) >= 0) {
    $lo = $i if $i < $lo; $hi = $i if $i > $hi } } END { print $hi < 0 ? 0 : $hi - $lo + 1 }' "$1"; }
# On the row of the first joint mark ($1), the columns from that mark to the row's last cell.
joint_row_span() { figure_canvas | perl -CSDA -ne 'BEGIN { $m = shift @ARGV } chomp; s/\s+$//;
    if (!$done && ($i = index($_, $m)) >= 0) { print length($_) - $i; $done = 1 }' "$1"; }
count() { figure_canvas | grep -o "[$1]" | wc -l; }
rows_used() { figure_canvas | grep -c '[^ ]'; }
braille_on_screen() { screen | grep -cP '[\x{2801}-\x{28ff}]'; }

printf 'force 20N\nrun 60s\n' > "$work/curl.scene"

start 80 24 TERM=xterm-256color
wait_for "scene: running to 45 s"
sleep 0.3
check "the straight finger spans at least 30 columns ($(joint_row_span ●))" \
    '[ "$(joint_row_span ●)" -ge 30 ]'
check "the figure pane is at least 30 columns by 10 rows" \
    '[ $((80 - $(pane_left))) -ge 30 ] && [ "$(figure_canvas | wc -l)" -ge 10 ]'
check "three joints are drawn as marks" '[ "$(count ●■)" = 3 ]'
check "the links are heavy (two dots thick), the tendon dotted (single dots)" \
    '[ "$(count ⠛⠶⣤⠿)" -ge 20 ] && [ "$(count ⠁⠂⠄⠈⠐⠠⡀⢀)" -ge 8 ]'
check "a legend line names joint, stop, link and tendon by their glyphs" \
    'figure_legend | grep -q "●.*joint.*■.*stop.*⠶⠶.*link.*⠂⠂.*tendon"'
T send-keys -t fb q q
wait_exit

start 80 24 TERM=xterm-256color LANG=C
wait_for "scene: running to 45 s"
sleep 0.3
check "ASCII: the straight finger spans at least 30 columns ($(joint_row_span O))" \
    '[ "$(joint_row_span O)" -ge 30 ]'
check "ASCII: joints O, links #, tendon : every other cell" \
    '[ "$(count O)" = 3 ] && [ "$(count "#")" -ge 25 ] && [ "$(count :)" -ge 8 ]'
check "ASCII: the legend shows the glyphs drawn" 'figure_legend | grep -q "O *joint.*X *stop.*# *link.*: *tendon"'
T send-keys -t fb q q
wait_exit

start 80 24 TERM=xterm-256color -- "$work/curl.scene"
check "a joint on its stop is named in the title" 'wait_for "q[123].* on stop"'
sleep 3
check "and drawn with the stop mark" '[ "$(count ■)" -ge 1 ]'
check "the full curl is zoomed to fill the pane, not a knot ($(span "●■⠛⠶⣤⠿⣿⡇⢸⠉⣀") cols, $(rows_used) rows)" \
    '[ "$(span "●■⠛⠶⣤⠿⣿⡇⢸⠉⣀⠞⡴⠋⣠")" -ge 14 ] && [ "$(rows_used)" -ge 12 ]'
T send-keys -t fb q q
wait_exit

for env in "TERM=linux" "TERM=vt100" "LANG=C" "NO_COLOR=1" "--ascii"; do
    case $env in --*) start 80 24 TERM=xterm-256color -- "$env" ;; *) start 80 24 "$env" ;; esac
    wait_for "q quit"
    sleep 0.3
    check "$env: no braille anywhere, the figure in ASCII" \
        '[ "$(braille_on_screen)" = 0 ] && [ "$(count O)" = 3 ]'
    T send-keys -t fb q q
    wait_exit
done

finish
