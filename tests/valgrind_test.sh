#!/usr/bin/env bash
# valgrind --error-exitcode=1 --leak-check=full on a headless replay of every shipped scene.
# Prints TAP; skipped where valgrind is not installed. Usage: valgrind_test.sh FINGERBENCH SCENES
set -u
bin=$(readlink -f "$1")
scenes=$(readlink -f "$2")
if ! command -v valgrind >/dev/null; then
    echo "1..0 # SKIP valgrind is not installed"
    exit 0
fi
n=0
failed=0
for scene in "$scenes"/*.scene; do
    n=$((n + 1))
    log=$(mktemp)
    if valgrind -q --error-exitcode=99 --leak-check=full \
            --errors-for-leak-kinds=definite,indirect,possible \
            "$bin" --headless --quiet "$scene" >"$log" 2>&1; then
        echo "ok $n - valgrind clean on $(basename "$scene")"
    else
        failed=$((failed + 1))
        echo "not ok $n - valgrind on $(basename "$scene")"
        sed 's/^/# /' "$log" | head -40
    fi
    rm -f "$log"
done
echo "1..$n"
[ "$failed" -eq 0 ]
