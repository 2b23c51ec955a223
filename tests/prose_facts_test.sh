#!/usr/bin/env bash
# prose_facts_test.sh - numbers and lists the prose repeats are the program's own: `help`
# prints the limits the commands enforce, and the README and the man page, written by hand,
# quote the same run limit, plot modes and themes; a long list of material names reaches
# suggestions whole. Prints TAP.
# Usage: prose_facts_test.sh FINGERBENCH README MANPAGE_SOURCE
set -u
readme=$(readlink -f "$2")
manpage=$(readlink -f "$3")
. "$(dirname "$0")/scratch.sh"

same() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a != "" && b != "" && a + 0 == b + 0) }'; }
say() { "$bin" --headless -c "$1" 2>&1; }
# all_same VALUE LIST...: LIST is not empty and each of it is VALUE.
all_same() {
    local want=$1 q
    shift
    [ $# -gt 0 ] || return 1
    for q in "$@"; do same "$q" "$want" || return 1; done
}

# The run limit: `help run`, the refusal of a longer run, and the hand-written copies.
helped=$(say 'help run' | sed -n 's/.*up to \([0-9.e+]*\) s in one go.*/\1/p')
refused=$(say 'run 1e9s' | sed -n 's/.*longer than the \([0-9.e+]*\) s allowed.*/\1/p')
dump() { echo "help: '$helped' refusal: '$refused'"; }
check "help run states the limit a longer run is refused at" 'same "$helped" "$refused"'
at_limit=$(say 'at 1e9s power 1' | sed -n 's/.*is outside 0 \.\. \([0-9.e+]*\) s.*/\1/p')
dump() { echo "at: '$at_limit' run: '$refused'"; }
check "at refuses times past the same limit" 'same "$at_limit" "$refused"'
num='\([0-9.e+]*\)'
quoted=$(sed -n "s/.*at most $num s per run.*/\\1/p; s/.*+-$num s, the longest run.*/\\1/p" \
    "$readme")
dump() { echo "README: '$quoted' program: '$refused'"; }
check "the README quotes the run limit twice, as the program has it" \
    '[ "$(echo "$quoted" | wc -l)" = 2 ] && all_same "$refused" $quoted'
quoted=$(sed -n "/or not finite, times that do not rise or pass/{n;s/^$num s,.*/\\1/p}" "$manpage")
dump() { echo "man page: '$quoted' program: '$refused'"; }
check "the man page quotes the run limit as the program has it" 'same "$quoted" "$refused"'

# The modulus a defined material may have: `help material` and the refusal say the same range.
range=$(say 'help material' | sed -n "s/.*E=MODULUS (GPa, $num \.\. $num).*/\\1 \\2/p")
refusal=$(say 'material define soft E=1e6GPa rho=1' |
    sed -n 's/.*E must be between \([0-9.e+]*\) and \([0-9.e+]*\) GPa.*/\1 \2/p')
dump() { echo "help: '$range' refusal: '$refusal'"; }
check "help material states the modulus range the table enforces" \
    '[ -n "$range" ] && [ "$range" = "$refusal" ]'
low=${range% *} high=${range#* }
dump() { cat out err 2>/dev/null | tail -20; }
check "a modulus at either end of that range is taken" \
    "\"\$bin\" --headless -c 'material define lo E=${low}GPa rho=1;
        material define hi E=${high}GPa rho=1' >out 2>err"

# The plot modes: the refusal of an unknown one lists the table; help, README and man page
# copy it by hand (the modes of a run: all but sweep, last).
modes=$(say 'plot nosuchmode' | sed -n 's/.*no plot .nosuchmode. (\([^)]*\)).*/\1/p' | sed 's/, /,/g')
run_modes=${modes%,sweep}
helped=$(say 'help plot' | sed -n 's/^  MODE  \(.*\) (Tab.s round);$/\1/p' | sed 's/, /,/g')
dump() { echo "help: '$helped' table: '$run_modes'"; }
check "help plot lists the modes of the table" '[ -n "$helped" ] && [ "$helped" = "$run_modes" ]'
quoted=$(tr '\n' ' ' <"$readme" | sed 's/| /|/g' |
    sed -n 's/.*export plot FILE\.svg \([a-z|]*\)`.*/\1/p' | tr '|' ',')
dump() { echo "README: '$quoted' table: '$modes'"; }
check "the README lists the modes of the table" '[ -n "$quoted" ] && [ "$quoted" = "$modes" ]'
quoted=$(sed -n '/^draws:$/{n;p}' "$manpage" | sed 's/^\.BR //; s/ ", " /,/g')
dump() { echo "man page: '$quoted' table: '$run_modes'"; }
check "the man page lists the modes of the table" '[ -n "$quoted" ] && [ "$quoted" = "$run_modes" ]'

# The theme names: the refusal of an unknown --theme lists theme_choice's table; every other
# copy, printed or hand-written, names the same themes in the same order.
themes=$("$bin" --theme nosuchtheme 2>&1 | sed -n 's/.*the themes are \(.*\)$/\1/p' |
    sed 's/, /,/g')
# flat: a list as written (a|b, a \| b, a ", " b, a, b) as a,b.
flat() { tr '\n' ' ' | sed 's/\\|/|/g; s/ *", " */,/g; s/ *[|,] */,/g; s/ *$//'; }
check_themes() {
    where=$1 got=$2
    dump() { echo "$where: '$got' table: '$themes'"; }
    check "$where names the themes of the table" '[ -n "$got" ] && [ "$got" = "$themes" ]'
}
check_themes "--help" "$("$bin" --help | sed -n 's/^  --theme NAME    \([a-z, ]*\) (.*/\1/p' |
    sed 's/, /,/g')"
check_themes "help theme's usage" \
    "$(say 'help theme' | sed -n 's/^usage: theme \[\(.*\)\]$/\1/p' | flat)"
check_themes "help theme" "$(say 'help theme' | sed -n 's/^  NAME  \([a-z, ]*\) (.*/\1/p' | flat)"
check_themes "the README's --theme" "$(sed -n 's/.*`--theme \([a-z|]*\)`.*/\1/p' "$readme" | flat)"
check_themes "the README's command table" \
    "$(sed -n 's/^| `theme \([a-z\\|]*\)` |.*/\1/p' "$readme" | flat)"
check_themes "the man page's theme command" \
    "$(sed -n 's/^\.BR theme " \[" \(.*\) \]$/\1/p' "$manpage" | flat)"
check_themes "the man page's --theme" "$(sed -n '/^\.BI \\-\\-theme " NAME"/,/^The default/p' \
    "$manpage" | sed -n 's/^\.BR* \([a-z]*\).*/\1/p' | paste -sd,)"
check_themes "bash completion" "$(sed -n '/--theme)/{n;s/.*-W "\([a-z ]*\)".*/\1/p}' \
    "$(dirname "$manpage")/fingerbench.bash" | tr ' ' ',')"

# A full table of long names: the suggestion for a misspelt last one names it, not an earlier one.
defines=""
for i in $(seq 10 36); do
    defines="$defines material define m${i}xxxxxxxxxxxxxxxxxxxxxxxxxxx E=1GPa rho=1;"
done
run "a misspelt name is matched against every defined material" 2 \
    "did you mean 'm36x{27}'" -c "$defines material m36xxxxxxxxxxxxxxxxxxxxxxxxxxy"
finish
