#!/usr/bin/env bash
# A mailed scene's names in the files that are programs. Scenes export gnuplot scripts and
# OpenSCAD springs under hostile names (quotes, backquotes, '<', '|', '@', `system`,
# `include <...>`, control characters) and save them in `at` lines; then the real gnuplot and
# openscad run every file written, in the scene's folder, beside a canary: nothing may run (no
# program started, no canary file made) and nothing outside the folder be read.
# Prints TAP. Usage: quoting_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"
export HOME=$work/home XDG_STATE_HOME=$work/home/state XDG_DATA_HOME=$work/home/data \
    XDG_CONFIG_HOME=$work/home/config
mkdir -p "$HOME" outside pkg replay
echo 'cube(1000);' > outside/secret.scad
echo 'cube(1000);' > pkg/secret.scad
printf 't_s,q1\n0,0\n1,1\n' > outside/secret.csv
cd pkg || exit 1
dump() { tail -5 out err trace 2>/dev/null; }
canary() { [ -z "$(find "$work" -name 'pwned*')" ]; }

# export NAME in a scene of its own (the name as written between the scene's quotes).
export_as() {
    # "spring!" is export! spring: the default spring fails a printability check
    local what=$1 bang=
    [ "${what%!}" != "$what" ] && what=${what%!} bang='!'
    printf 'run 0.5s\nexport%s %s "%s"\n' "$bang" "$what" "$2" > s.scene
    timeout 30 "$bin" --headless --quiet s.scene >out 2>err </dev/null
    rc=$?
}
written=(
    "x';system 'touch pwned';'.gp"
    "x'; system(\\\"touch pwned\\\"); print '.gp"
    "a<touch pwned;echo 0,0.gp"
    "q\$(touch pwned).gp"
    "t'; load 'secret.gp'; plot 'secret.csv' #.gp"
)
for name in "${written[@]}"; do
    export_as gnuplot "$name"
    check "export gnuplot \"$name\" is written" '[ $rc = 0 ] && [ -z "$(cat err)" ]'
done
first="x';system 'touch pwned';'"
want="plot './x'';system ''touch pwned'';''.csv' using"
check "each script plots its own data, by its name quoted" 'grep -qF "$want" "$first.gp"'
refused=(
    "<id>pwned;echo 0,0.gp" "|touch pwned.gp" "-e.gp" "a\`touch pwned\`.gp" "m@x.gp"
    "$(printf 'tab\there.gp')" "$(printf 'cr\rx.gp')" "$(printf 'esc\033x.gp')"
)
for name in "${refused[@]}"; do
    export_as gnuplot "$name"
    check "export gnuplot $(printf %q "$name") is refused there" \
        '[ $rc = 2 ] && grep -q "s.scene:2:16: export gnuplot: .*gnuplot" err && [ ! -e "$name" ]'
done
timeout 30 "$bin" --headless --quiet -c "$(printf 'run 0.5s; export gnuplot "nl\nsystem.gp"')" >out 2>err
check "a line break cannot enter a name: the quote is left open on its line" \
    '[ $? = 2 ] && grep -q "the quote opened here is not closed" err && [ -z "$(ls | grep "^nl")" ]'
for name in "x\\\";include <secret.scad>;*.scad" "a\\\`touch pwned\\\`.scad" \
    "\$(touch pwned).scad" "e'\\nuse <secret.scad> *.scad"; do
    export_as spring! "$name"
    check "export! spring \"$name\" is written" '[ $rc = 0 ]'
done
printf 'material define "x;include <secret.scad>" E=2GPa rho=1000\n' > m.scene
timeout 30 "$bin" --headless --quiet m.scene >out 2>err </dev/null
check "a material name that is not a plain word is refused" '[ $? = 2 ] && grep -q "m.scene:1:17:" err'

# The same words in `at` lines still to come when the scene is saved, and the saved scene
# replayed elsewhere, past them.
cat > r.scene <<'EOF'
at 0.75s export gnuplot "r';system 'touch pwned';'.gp"
at 0.75s echo "$(touch pwned) `touch pwned` \" \\ # ; ' done"
run 0.5s
save saved.scene
EOF
said='$(touch pwned) `touch pwned` " \ # ; '"'"' done'
timeout 30 "$bin" --headless r.scene >out 2>err </dev/null
check "a scene with them in at lines is saved" '[ $? = 0 ] && [ "$(grep -c "^at 0.75s" saved.scene)" = 2 ]'
output="set output './r'';system ''touch pwned'';''.png'"
cp saved.scene ../replay/
cd ../replay || exit 1
timeout 30 "$bin" --headless saved.scene -c 'run 0.5s' >out 2>err </dev/null
check "the saved scene replays the same words" \
    '[ $? = 0 ] && grep -qxF "$said" out && grep -qxF "$output" "r'"'"';system '"'"'touch pwned'"'"';'"'"'.gp"'
cd ../pkg || exit 1
check "and nothing ran while they were made, saved or replayed" canary

# The real programs on every file written, traced where strace is installed: one program
# started (itself), no file opened outside this folder or named secret.
run_traced() {
    if command -v strace >/dev/null; then
        timeout 120 strace -f -qq -e trace=execve,open,openat -o trace "$@" >out 2>err
    else
        : > trace
        timeout 120 "$@" >out 2>err
    fi
}
untouched() {
    [ "$(grep -c execve trace)" -le 1 ] &&
        ! grep -E '"([^"]*/)?(outside|secret\.[a-z]+|\.\.)(/[^"]*)?"' trace >/dev/null
}
runs_safely() {
    local tool=$1 file=$2
    shift 2
    if ! command -v "$tool" >/dev/null; then
        ok "# SKIP $tool is not installed: $file is not run"
        return
    fi
    run_traced "$tool" "$@"
    check "$tool on $file runs nothing and reads nothing outside" 'canary && untouched'
}
command -v strace >/dev/null || ok "# SKIP strace is not installed: what the programs open is not checked"
for gp in ./*.gp; do
    runs_safely gnuplot "$gp" "${gp#./}"
done
check "gnuplot wrote each PNG under the name the scene gave" \
    '! command -v gnuplot >/dev/null || { [ -s "$first.png" ] && [ -s "a<touch pwned;echo 0,0.png" ]; }'
for scad in ./*.scad; do
    [ "$scad" = ./secret.scad ] && continue
    runs_safely openscad "$scad" -o out.stl "$scad"
done
cd ../replay || exit 1
for gp in ./*.gp; do
    runs_safely gnuplot "replay/$gp" "${gp#./}"
done
finish
