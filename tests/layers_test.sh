#!/bin/sh
# layers_test.sh - the include rules of README, Layout: base needs nothing of ours, the model
# needs only base, the language only model and base; no library file uses curses or readline,
# a private header beside the sources names a source file that exists, and the two front ends
# (src/tui and src/headless.c) are siblings: neither includes the other.
. "$(dirname "$0")/tap.sh"
root=$1
cd "$root" || exit 1
offending=""
dump() { printf '%s\n' "$offending"; }

# Files of layer $1 that include a header of layer $2 (from include/ or from a front end).
includes_of() {
    grep -Hn "#include \"$2" include/fingerbench/"$1"/*.h src/"$1"/*.c src/"$1"/*.h 2>/dev/null
}
offending=$( (includes_of base fingerbench/model; includes_of base fingerbench/lang) )
check "base includes nothing of the model or the language" '[ -z "$offending" ]'
offending=$(includes_of model fingerbench/lang)
check "the model includes nothing of the language" '[ -z "$offending" ]'

# A quoted include in the library names a public header or one beside its own source.
offending=$(for f in src/base/* src/model/* src/lang/* include/fingerbench/*/*; do
    dir=$(dirname "$f")
    sed -n 's/^#include "\(.*\)".*/\1/p' "$f" | while read -r h; do
        [ -f "include/$h" ] || [ -f "$dir/$h" ] || echo "$f: $h"
    done
done)
check "the library includes only its own headers" '[ -z "$offending" ]'
offending=$(grep -ln "curses\|readline" src/base/* src/model/* src/lang/* include/fingerbench/*/* \
    src/key_text.* 2>/dev/null | xargs -r grep -ln "#include <\(n\?curses\|readline\)")
check "no library file (nor the keys' words) uses curses or readline" '[ -z "$offending" ]'
offending=$(ls include/fingerbench/*.h 2>/dev/null)
check "every public header lives in a layer's folder" '[ -z "$offending" ]'
offending=$(for h in src/lang/cmd_*.h; do [ -f "${h%.h}.c" ] || echo "$h"; done)
check "every cmd_*.h names an existing cmd_*.c" '[ -z "$offending" ]'
# A command's folder and write root travel in its call (fb_call), not in session fields swapped
# around it: the session's folder is set once, as it is made (and a probe's, as it is synced).
offending=$(grep -Hn 's->base_dir = \|s->write_root' src/lang/*.c | grep -v 's->base_dir = ".";')
check "no command's folder or write root is swapped into the session" '[ -z "$offending" ]'
# The grammar is read by the command table, not the other way round: what its walk needs of the
# commands and the measures comes in a book (grammar.h), so no include runs back up.
offending=$(grep -Hn '#include "\(fingerbench/lang/\(commands\|session\|rerun\)\|quantity\|cmd_\)' \
    src/lang/grammar.c include/fingerbench/lang/grammar.h include/fingerbench/lang/args.h \
    src/lang/args.c src/lang/input_forms.c)
check "the grammar, its args and the input forms include nothing of the commands" '[ -z "$offending" ]'
offending=$(grep -Hn '#include "\(\.\./\)\?tui/' src/headless.c src/headless.h)
check "the headless runner includes nothing of the workbench" '[ -z "$offending" ]'
offending=$(grep -Hn '#include "\(\.\./\)\?headless\.h"' src/tui/*)
check "the workbench includes nothing of the headless runner" '[ -z "$offending" ]'
finish
