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
offending=$(for f in src/base/* src/model/* src/lang/*/* include/fingerbench/*/*.h include/fingerbench/lang/*/*.h; do
    dir=$(dirname "$f")
    sed -n 's/^#include "\(.*\)".*/\1/p' "$f" | while read -r h; do
        [ -f "include/$h" ] || [ -f "$dir/$h" ] || echo "$f: $h"
    done
done)
check "the library includes only its own headers" '[ -z "$offending" ]'
offending=$(grep -ln "curses\|readline" src/base/* src/model/* src/lang/*/* include/fingerbench/*/*.h include/fingerbench/lang/*/*.h \
    src/key_text.* 2>/dev/null | xargs -r grep -ln "#include <\(n\?curses\|readline\)")
check "no library file (nor the keys' words) uses curses or readline" '[ -z "$offending" ]'
offending=$(ls include/fingerbench/*.h 2>/dev/null)
check "every public header lives in a layer's folder" '[ -z "$offending" ]'
# What a front end shows (its chart, its ghosts, its keys) is its own: the session keeps only
# the hooks it asks through (fb_view_hooks).
offending=$(grep -v '^ *\(/\*\|\*\)' src/lang/interpreter/session_internal.h |
    grep 'shown\|ghost\|key_help\|fb_chart' | grep -v 'fb_view_hooks view;')
check "the session keeps no front end's view state, only its view hooks" '[ -z "$offending" ]'
offending=$(for h in src/lang/*/cmd_*.h; do [ -f "${h%.h}.c" ] || echo "$h"; done)
check "every cmd_*.h names an existing cmd_*.c" '[ -z "$offending" ]'
# A command's folder and write root travel in its call (fb_call), not in session fields swapped
# around it: the session's folder is set once, as it is made (and a probe's, as it is synced).
offending=$(grep -Hn 's->base_dir = \|s->write_root' src/lang/*/*.c | grep -v 's->base_dir = ".";')
check "no command's folder or write root is swapped into the session" '[ -z "$offending" ]'
# The grammar is read by the command table, not the other way round: what its walk needs of the
# commands and the measures comes in a book (grammar.h), so no include runs back up.
offending=$(grep -Hn '#include "\(fingerbench/lang/\(commands\|session\|rerun\)\|quantity\|cmd_\)' \
    src/lang/interpreter/grammar.c include/fingerbench/lang/interpreter/grammar.h include/fingerbench/lang/words/args.h \
    src/lang/words/args.c src/lang/interpreter/input_forms.c)
check "the grammar, its args and the input forms include nothing of the commands" '[ -z "$offending" ]'
offending=$(grep -Hn '#include "\(\.\./\)\?tui/' src/headless.c src/headless.h)
check "the headless runner includes nothing of the workbench" '[ -z "$offending" ]'
offending=$(grep -Hn '#include "\(\.\./\)\?headless\.h"' src/tui/*)
check "the workbench includes nothing of the headless runner" '[ -z "$offending" ]'
# The language's rooms, lowest first (README, Layout): a file includes headers of its own room
# or of rooms below it, never of one above, so no include cycle runs between rooms; a room's
# private header is named from another room by its path (../interpreter/cmd_util.h).
rooms="words outputs interpreter studies verbs"
rank() { echo " $rooms " | sed "s/ $1 .*//" | wc -w; }
offending=$(for f in src/lang/*/* include/fingerbench/lang/*/*; do
    room=$(basename "$(dirname "$f")")
    case " $rooms " in *" $room "*) ;; *) echo "$f: in no room"; continue ;; esac
    sed -n 's/^#include "\(.*\)".*/\1/p' "$f" | while read -r h; do
        case $h in
        fingerbench/lang/*/*) to=${h#fingerbench/lang/} ;;
        fingerbench/lang/*) echo "$f: $h is in no room"; continue ;;
        ../*/*) to=${h#../} ;;
        */*) continue ;;
        *) to=$room ;;
        esac
        to=${to%%/*}
        [ "$(rank "$to")" -le "$(rank "$room")" ] || echo "$f: $h ($room includes $to, above it)"
    done
done)
check "a room of the language includes only its own and lower rooms (no cycle)" '[ -z "$offending" ]'
offending=$(ls src/lang/*.[ch] include/fingerbench/lang/*.h 2>/dev/null)
check "every file of the language lives in a room" '[ -z "$offending" ]'
offending=$(for d in src/lang/*/ include/fingerbench/lang/*/; do
    case " $rooms " in *" $(basename "$d") "*) ;; *) echo "$d" ;; esac
done)
check "the language's folders are its rooms" '[ -z "$offending" ]'
finish
