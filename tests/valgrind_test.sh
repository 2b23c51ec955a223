#!/usr/bin/env bash
# valgrind --error-exitcode --leak-check=full on a headless replay of every shipped scene.
# Prints TAP; skipped where valgrind is not installed. Usage: valgrind_test.sh FINGERBENCH SCENES
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$(readlink -f "$1")
scenes=$(readlink -f "$2")
if ! command -v valgrind >/dev/null; then
    echo "1..0 # SKIP valgrind is not installed"
    exit 0
fi
. "$here/tap.sh"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
dump() { cat "$log"; }
for scene in "$scenes"/*.scene; do
    check "valgrind clean on $(basename "$scene")" \
        'valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible "$bin" --headless --quiet "$scene" >"$log" 2>&1'
done
finish
