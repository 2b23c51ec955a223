#!/usr/bin/env bash
# readme_keys_test.sh - the README's "Workbench keys" table is what `fingerbench --keys` prints
# from the key table, and `help keys` lists the same keys: the copies cannot drift. Prints TAP.
# Usage: readme_keys_test.sh FINGERBENCH README
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
readme=$2
. "$here/tap.sh"
readme_table=$(sed -n '/^### Workbench keys/,/^#/p' "$readme" | sed -n '/^|/p')
printed=$("$bin" --keys)
dump() { diff <(echo "$readme_table") <(echo "$printed"); }
check "--keys exits 0 and prints a table" '"$bin" --keys >/dev/null && [ "$(echo "$printed" | wc -l)" -ge 10 ]'
check "the README's key table is --keys's output" '[ "$readme_table" = "$printed" ]'
# The first column without Markdown's backquotes is help's key column.
labels=$(echo "$printed" | sed -n '3,$p' | sed 's/^| \([^|]*\) |.*/\1/; s/`//g')
helped=$("$bin" --headless -c "help keys" | sed -n '2,/^long output/p' | sed -n 's/^  \(.\{10\}\) .*/\1/p' |
    sed 's/ *$//')
dump() { diff <(echo "$labels") <(echo "$helped"); }
check "help keys names the same keys in the same order" '[ -n "$labels" ] && [ "$labels" = "$helped" ]'
finish
