#!/usr/bin/env bash
# The workbench under a comma-decimal locale (de_DE.UTF-8; built with localedef into a scratch
# LOCPATH where it is not installed): typed numbers, knobs, the panel, a saved scene, the CSV,
# SVG and STL all use a decimal point, the saved scene replays headless, and the locale's
# character set still picks the UTF-8 drawing. Prints TAP. Usage: locale_tui.sh FINGERBENCH
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/tmux.sh"

comma=de_DE.UTF-8
locpath=""
if [ "$(env LC_ALL=$comma locale decimal_point 2>/dev/null)" != "," ]; then
    if ! command -v localedef >/dev/null; then
        echo "1..0 # SKIP no comma-decimal locale, and no localedef to build one (package locales)"
        exit 0
    fi
    locpath=$work/locales
    mkdir -p "$locpath"
    # localedef warns (status 1) about things a test does not need; the locale is checked below.
    localedef -i de_DE -f UTF-8 "$locpath/$comma" >/dev/null 2>&1
fi
check "the locale $comma has a decimal comma${locpath:+ (built by localedef into a scratch LOCPATH from the definitions of the package locales)}" \
    '[ "$(env ${locpath:+LOCPATH=$locpath} LC_ALL=$comma locale decimal_point)" = "," ]'

start 80 24 TERM=xterm-256color LC_ALL=$comma ${locpath:+LOCPATH=$locpath} \
    XDG_STATE_HOME=$work/state XDG_DATA_HOME=$work/data XDG_CONFIG_HOME=$work/config \
    -- -c "'power 3W/cm'" --csv "$work/trace.csv"
check "the panel shows numbers with a point" 'wait_for "^abs E 1\.607 GPa  thick 0\.40/0\.40/0\.40 mm"'
check "the locale's UTF-8 still draws braille and lines" 'screen | grep -q "┤" && screen | grep -q "⡇"'
T send-keys -t fb ':' 'thickness 0.6mm' Enter
check "a typed number with a point is read" 'wait_for "thick 0\.60/0\.60/0\.60 mm" && ! screen | grep -q "not a number"'
T send-keys -t fb '+'
check "+ sends thickness 0.65mm, which is taken" 'wait_for "thick 0\.65/0\.65/0\.65 mm"'
T send-keys -t fb ':' 'power 2.5W/cm' Enter
check "the panel shows the power with a point" 'wait_for "power 2\.5 W/cm"'
sleep 1
T send-keys -t fb ':' "save $work/saved.scene" Enter
T send-keys -t fb ':' "export plot $work/plot.svg" Enter
T send-keys -t fb ':' "export! spring 1 ascii $work/spring.stl" Enter
for _ in $(seq 100); do [ -s "$work/spring.stl" ] && break; sleep 0.1; done
dump() { cat "$work/saved.scene"; }
check "the saved scene writes its numbers with a point" \
    'grep -qE "^at [0-9]+\.[0-9]+s thickness 0\.65mm$" "$work/saved.scene" &&
     grep -qE "^at [0-9]+\.[0-9]+s power 2\.5W/cm$" "$work/saved.scene" &&
     grep -qE "^run to [0-9]+(\.[0-9]+)?s$" "$work/saved.scene" && ! grep -qE "[0-9],[0-9]" "$work/saved.scene"'
dump() { screen; }
check "and it replays headless, in the same locale" \
    'env ${locpath:+LOCPATH=$locpath} LC_ALL=$comma "$bin" --headless --quiet "$work/saved.scene" >/dev/null 2>"$work/err"'
check "the SVG's coordinates are x.xx,y.yy pairs" \
    'grep -qE "points=\"[0-9]+\.[0-9]+,[0-9]+\.[0-9]+ " "$work/plot.svg" && ! grep -qE "[0-9]+,[0-9]+,[0-9]+," "$work/plot.svg"'
check "the STL's vertices have points" \
    'grep -qE "vertex -?[0-9]+\.[0-9]+ -?[0-9]+\.[0-9]+ -?[0-9]+\.[0-9]+$" "$work/spring.stl" && ! grep -qE "[0-9],[0-9]" "$work/spring.stl"'
T send-keys -t fb q
sleep 0.3
T send-keys -t fb q
wait_exit
check "the CSV has as many fields on every row as in its header, and decimal points" \
    'awk -F, "NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad || NR < 10 }" "$work/trace.csv" &&
     grep -qE "^[0-9]+\.[0-9]+," "$work/trace.csv"'
finish
