#!/bin/sh
# command_names_test.sh - the command table is the one place that knows the commands by name:
# no source outside src/lang/verbs/commands.c compares a word with a command's name (strcmp(w, "force"),
# strncmp(line, "at ", 3)), and no front end or command tells a command's forms apart by its word
# count (w->count == 2): each reads the table's flags and front ids, and the slots of its grammar.
. "$(dirname "$0")/tap.sh"
root=$1
cd "$root" || exit 1
offending=""
dump() { printf '%s\n' "$offending"; }

names=$(sed -n 's/^    {"\([^"]*\)", ".*/\1/p' src/lang/verbs/commands.c)
check "the command table's names are read" '[ "$(printf "%s\n" "$names" | wc -l)" -gt 30 ]'

# A comparison whose literal is a command's name, whole or followed by a space.
offending=$(for name in $names; do
    grep -rnE "(str(n)?(case)?cmp|memcmp)\([^;]*\"$name[ \"]" src --include='*.c' --include='*.h'
done | grep -v '^src/lang/commands\.c:')
check "no command name is compared as a string outside the command table" '[ -z "$offending" ]'

offending=$(grep -rnE '\b(w|words)(->|\.)count *(==|!=) *[1-9]' src --include='*.c')
check "no command's forms are told apart by the line's word count" '[ -z "$offending" ]'
finish
