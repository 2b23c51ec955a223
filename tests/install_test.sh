#!/usr/bin/env bash
# `meson install` as a user meets it: installed into a temporary --destdir, the program run
# from another folder finds the installed scenes by name (and the current folder's and the
# user's before them) and writes into the current folder, --version names the git revision, the man page formats without a
# warning and documents every option and command the program has, and the bash completion
# offers the options and the installed scenes. Prints TAP.
# Usage: install_test.sh MESON BUILD_DIR PREFIX BINDIR DATADIR MANDIR SOURCE_DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
meson=$1 build=$2 prefix=$3 bindir=$4 datadir=$5 mandir=$6 source=$7
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tap.sh"
isolate_home "$work"
dump() { cat "$work/out" "$work/err" 2>/dev/null; }
# A relative option is under the prefix; an absolute one stands alone.
under() { case $1 in /*) echo "$work/dest$1" ;; *) echo "$work/dest$prefix/$1" ;; esac; }

dest=$work/dest
check "meson install --destdir installs" \
    '"$meson" install -C "$build" --destdir "$dest" --no-rebuild --quiet >"$work/out" 2>"$work/err"'
bin=$(under "$bindir")/fingerbench
share=$(under "$datadir")
man=$(under "$mandir")/man1/fingerbench.1
completion=$share/bash-completion/completions/fingerbench
check "the program, the man page, the completion and the README are installed" \
    '[ -x "$bin" ] && [ -f "$man" ] && [ -f "$completion" ] && [ -f "$share/doc/fingerbench/README.md" ]'
# What git has in scenes/ (the demo export's output beside it is not shipped); without git,
# what is there less that output.
shipped=$(git -C "$source" ls-files scenes 2>/dev/null | sed 's|^scenes/||' | sort)
[ -n "$shipped" ] || shipped=$(cd "$source/scenes" && ls | grep -v '^demo_spring_.*\.s[tc]' | sort)
check "the shipped scenes, and only they, are in \$datadir/fingerbench/scenes" \
    '[ "$(cd "$share/fingerbench/scenes" && ls | sort)" = "$shipped" ]'

mkdir -p "$work/elsewhere" "$work/xdg/fingerbench/scenes"
cd "$work/elsewhere" || exit 1
export XDG_DATA_HOME=$work/xdg HOME=$work
run() { "$bin" "$@" >"$work/out" 2>"$work/err" </dev/null; }
check "from another folder, 'fingerbench --headless fig7' runs the installed scene" \
    'run --headless fig7 && grep -q "peak fingertip deflection" "$work/out"'
check "an installed scene's includes are found beside it (fig6_abs: paper_case.inc, fig6_smaller.inc)" \
    'run --headless --quiet fig6_abs'
check "include NAME finds an installed scene" 'run --headless --quiet -c "include table3.scene"'
printf 'echo mine, including the installed piece\ninclude paper_case.inc\n' \
    >"$work/xdg/fingerbench/scenes/mine.scene"
check "a scene in \$XDG_DATA_HOME/fingerbench/scenes is found by name" \
    'run --headless mine && grep -q "^mine, including" "$work/out"'
printf 'echo the user'"'"'s own first\n' >"$work/xdg/fingerbench/scenes/table3.scene"
check "the user's scene comes before the installed one of the same name" \
    'run --headless table3 && grep -q "^the user.s own first" "$work/out"'
printf 'echo the current folder wins\n' >table3.scene
check "a scene in the current folder comes before both" \
    'run --headless table3 && grep -q "^the current folder wins" "$work/out"'
check "an installed scene writes into the current folder, not the installed one" \
    'run --headless --quiet demo_spring_export && [ -f demo_spring_mcp.stl ] &&
     ! ls "$share/fingerbench/scenes" | grep -q -e "\.stl$" -e "\.scad$"'
check "so it does when named by its installed path, or loaded by name with load" \
    'rm -f demo_spring_* && run --headless --quiet "$share/fingerbench/scenes/demo_spring_export.scene" &&
     [ -f demo_spring_mcp.stl ] && rm -f demo_spring_* &&
     run --headless --quiet -c "load demo_spring_export" && [ -f demo_spring_mcp.stl ] &&
     ! ls "$share/fingerbench/scenes" | grep -q -e "\.stl$" -e "\.scad$"'
printf 'csv mine.csv\nrun 0.1s\n' >"$work/xdg/fingerbench/scenes/writes.scene"
check "so does one from \$XDG_DATA_HOME/fingerbench/scenes, and include NAME of one" \
    'run --headless --quiet writes && [ -f mine.csv ] && rm mine.csv &&
     run --headless --quiet -c "include writes" && [ -f mine.csv ] &&
     [ ! -e "$work/xdg/fingerbench/scenes/mine.csv" ]'
check "a name found nowhere is an error that names it" \
    '! run --headless nowhere && grep -q "nowhere: No such file" "$work/err"'
check "help scenes lists the folders and the installed scenes" \
    'run --headless -c "help scenes" && grep -q "installed .*$share/fingerbench/scenes" "$work/out" &&
     grep -q "^    fig7  *Fig. 7" "$work/out" && grep -q "^    mine " "$work/out"'

check "--version prints the version and the git revision" \
    'run --version && grep -qE "^fingerbench [0-9]+\.[0-9]+\.[0-9]+ \(git [^ ]+\)$" "$work/out"'
if git -C "$source" rev-parse HEAD >/dev/null 2>&1; then
    built=$(sed -E 's/.*\(git ([^)]*)\)/\1/; s/-dirty$//; s/.*-g([0-9a-f]+)$/\1/' "$work/out")
    check "the revision is the source tree's ($built)" \
        '[ -n "$built" ] && git -C "$source" rev-parse HEAD | grep -q "^$built"'
fi

check "groff -man -ww -z formats the man page without a warning" \
    'groff -man -ww -z "$man" >"$work/out" 2>"$work/err" && [ ! -s "$work/out" ] && [ ! -s "$work/err" ]'
if command -v man >/dev/null; then
    check "man -l shows it" \
        'MANWIDTH=80 man -l "$man" 2>"$work/err" >"$work/out" && grep -q "^SYNOPSIS" "$work/out" &&
         grep -q "^EXIT STATUS" "$work/out" && [ ! -s "$work/err" ]'
fi
options=$("$bin" --help | grep -oE -- '(^|[ ,])--?[a-zA-Z][a-zA-Z-]*' | tr -d ' ,' | sort -u)
manual=$(groff -man -Tascii -P-cbou "$man" 2>/dev/null)
missing=$(for o in $options; do grep -qE -- "(^|[^-a-zA-Z])$o([^-a-zA-Z]|$)" <<<"$manual" || echo "$o"; done | xargs)
check "the man page documents every option of --help (missing: ${missing:-none})" \
    '[ -n "$options" ] && [ -z "$missing" ]'
commands=$("$bin" --headless -c help | sed -n 's/^  \([a-z!]*\) .*/\1/p' | sort -u)
section=$(sed -n '/^COMMANDS/,/^[A-Z]/p' <<<"$manual")
missing=$(for c in $commands; do grep -qE -- "(^|[^-a-z])$c([^-a-z]|$)" <<<"$section" || echo "$c"; done | xargs)
check "the man page's COMMANDS has every command of help (missing: ${missing:-none})" \
    '[ -n "$commands" ] && [ -z "$missing" ]'
keys=$("$bin" --headless -c "help keys" | sed -n '2,/^long output/p' | sed -n 's/^  \(.[^ ]*\( [/,]\? \?[^ ]\+\)*\)  .*/\1/p' |
    sed 's| / |\n|g; s|, |\n|g' | sort -u)
tags=$(sed -n '/^KEYS/,/^COMMANDS/p' <<<"$manual" | cut -c8-19 | sed 's/ *$//; s| / |\n|g; s|, |\n|g' |
    sed 's/ .*//' | sort -u)
missing=$(comm -23 <(echo "$keys") <(echo "$tags") | xargs)
check "the man page's KEYS has every key of help keys (missing: ${missing:-none})" \
    '[ "$(echo "$keys" | wc -l)" -ge 15 ] && [ -z "$missing" ]'

complete_words() {
    bash -c '. "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _fingerbench
             printf "%s\n" "${COMPREPLY[@]}"' _ "$completion" "$@" 2>/dev/null
}
offered=$(complete_words "$bin" - | sort -u)
check "bash completion offers every option of --help" '[ "$offered" = "$options" ]'
check "bash completion offers the themes after --theme" \
    '[ "$(complete_words "$bin" --theme l)" = light ]'
check "bash completion offers installed scene names" \
    'complete_words "$bin" fig | grep -qx fig7 && complete_words "$bin" fig | grep -qx fig6_abs'
finish
